<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="DbDtCalculator" class="vtkMRNavDbDtCalculator" label="DbDt Calculator">
      <Documentation
        long_help="dB/dt of a gradient waveform (mT/m over time) and its compliance with the IEC 60601-2-33 nerve-stimulation limits."
        short_help="dB/dt and IEC 60601-2-33 compliance of gradient waveforms.">
        dB/dt = slew rate x Distance (the seed's eq (14), 0.5 m) per axis and in magnitude, also at
        PatientRadius. Each axis is split into ramps (runs of one slew sign); a ramp's duration is
        the effective stimulus duration t, and its intervals must stay under the IEC limits:
        normal mode 0.8 x 20 T/s x (1 + 0.36 ms / t), first level 1.0 x 20 T/s x (1 + 0.36 ms / t),
        cardiac 20 T/s / (1 - exp(-t / 3 ms)). The FDA names no number in T/s; IEC is the
        operational limit. Output: one row per sample interval; field data the peaks, the worst
        margins and the time of the worst ramp.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <InputArrayDomain name="single_columns" attribute_type="row" number_of_components="1"/>
        <InputArrayDomain name="gradient_columns" attribute_type="row" number_of_components="3" optional="1"/>
        <Documentation>A table of time (s) and gradient (mT/m), e.g. the simulator's GradientWaveform port.</Documentation>
      </InputProperty>
      <StringVectorProperty name="TimeArrayName" label="Time Array Name" command="SetTimeArrayName" number_of_elements="1" default_values="Time">
        <ArrayListDomain name="array_list" input_domain_name="single_columns">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The time column (s).</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="GradientArrayName" label="Gradient Array Name" command="SetGradientArrayName" number_of_elements="1" default_values="Gradient">
        <ArrayListDomain name="array_list" input_domain_name="gradient_columns">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>The gradient as one 3-component column (mT/m); None (typed in Python) uses the three columns below.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="GradientXArrayName" panel_visibility="advanced" label="Gradient X Array Name" command="SetGradientXArrayName" number_of_elements="1" default_values="GradientX">
        <ArrayListDomain name="array_list" input_domain_name="single_columns">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Gx column (mT/m), used when Gradient Array Name is None.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="GradientYArrayName" panel_visibility="advanced" label="Gradient Y Array Name" command="SetGradientYArrayName" number_of_elements="1" default_values="GradientY">
        <ArrayListDomain name="array_list" input_domain_name="single_columns">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Gy column (mT/m), used when Gradient Array Name is None.</Documentation>
      </StringVectorProperty>
      <StringVectorProperty name="GradientZArrayName" panel_visibility="advanced" label="Gradient Z Array Name" command="SetGradientZArrayName" number_of_elements="1" default_values="GradientZ">
        <ArrayListDomain name="array_list" input_domain_name="single_columns">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Gz column (mT/m), used when Gradient Array Name is None.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="Distance" command="SetDistance" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(m) Distance from the isocentre at which dB/dt is computed (seed eq (14): 0.5 m).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PatientRadius" label="Patient Radius" command="SetPatientRadius" number_of_elements="1" default_values="0.25">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(m) A second distance at which the dB/dt magnitude is reported.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="MRNav"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

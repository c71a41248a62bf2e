<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="BloodFlowWaveform" class="vtkMRNavBloodFlowWaveform" label="Blood Flow Waveform">
      <Documentation
        long_help="A blood flow rate waveform Q(t): steady, a normal or fast heart rate arterial cycle, or a table file."
        short_help="Blood flow rate waveform (Time s, FlowRate ml/s).">
        Steady: the constant MeanFlowRate. Normal (70 bpm) and Tachycardia (130 bpm): an arterial
        cycle with the systolic peak at about twice the mean and a dicrotic notch, systole lasting
        Weissler's ejection time 413 - 1.7 HR ms, so a faster heart shortens diastole more than
        systole. Table: a two-column (time, flow) file such as openBF's inlets. Output: a table
        Time (s), FlowRate (ml/s); field data Period (s) and HeartRate (bpm).
      </Documentation>
      <IntVectorProperty name="Preset" command="SetPreset" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Steady"/>
          <Entry value="1" text="Normal"/>
          <Entry value="2" text="Tachycardia"/>
          <Entry value="3" text="Table"/>
        </EnumerationDomain>
        <Documentation>The waveform: Steady, Normal, Tachycardia, or Table (from FileName).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="HeartRate" label="Heart Rate" command="SetHeartRate" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="250"/>
        <Documentation>(bpm) Heart rate of the Normal and Tachycardia cycles; 0 takes the preset's own (70 and 130 bpm).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MeanFlowRate" label="Mean Flow Rate" command="SetMeanFlowRate" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(ml/s) Mean flow over a cycle (seed: 1 ml/s; common carotid about 6.5 ml/s).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Duration" label="Duration" command="SetDuration" number_of_elements="1" default_values="5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(s) Length of the table (s); the simulator repeats the cycle beyond it.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SampleInterval" panel_visibility="advanced" label="Sample Interval" command="SetSampleInterval" number_of_elements="1" default_values="0.005">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(s) Time between the table's samples.</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="FileName" label="File Name" command="SetFileName" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>Table preset: a two-column text file, time (s) and flow.</Documentation>
        <Hints>
          <FileChooser extensions="dat txt csv" file_description="Flow waveform tables"/>
        </Hints>
      </StringVectorProperty>
      <IntVectorProperty name="FlowUnit" label="Flow Unit" command="SetFlowUnit" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="ml/s"/>
          <Entry value="1" text="m3/s"/>
          <Entry value="2" text="l/min"/>
        </EnumerationDomain>
        <Documentation>Table preset: unit of the file's flow column (openBF's inlets are in m3/s).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="MRNav"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

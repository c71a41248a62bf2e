<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="FlowWaveformReader" class="vtkMRNavFlowWaveformReader" label="Flow Waveform Reader">
      <Documentation
        long_help="Reads a blood flow waveform (time, flow) from a two-column text table such as openBF's inlet .dat files."
        short_help="Reads a (time, flow) waveform table.">
        One sample per line: time (s) then flow, separated by blanks, a comma or a semicolon;
        lines starting with # are comments. Times must increase. Output: a table with the
        columns Time (s) and FlowRate (ml/s).
      </Documentation>
      <StringVectorProperty name="FileName" command="SetFileName" number_of_elements="1" panel_visibility="never">
        <FileListDomain name="files"/>
        <Documentation>The waveform table.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="FlowUnit" label="Flow Unit" command="SetFlowUnit" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="ml/s"/>
          <Entry value="1" text="m3/s"/>
          <Entry value="2" text="l/min"/>
        </EnumerationDomain>
        <Documentation>
          Unit of the file's flow column (openBF's inlets are in m3/s). The output FlowRate is in ml/s.
        </Documentation>
      </IntVectorProperty>
      <Hints>
        <ReaderFactory extensions="dat" file_description="MRNav flow waveform (time, flow)"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="CenterlineExtraction" class="vtkMRNavCenterlineExtraction" label="Centerline Extraction">
      <Documentation
        long_help="Centerlines of a vessel label image: minimal paths through the lumen from a source to each target."
        short_help="Centerlines from a label image by fast marching.">
        The distance to the wall D (Danielsson distance map) sets the speed (D / Dmax)^p of a
        fast-marching front from the source; each target joins the source by steepest descent on
        the arrival time, so the lines share their trunk. Points snap to the nearest lumen voxel;
        without targets the ends of the longest geodesic path are used, moved in from the vessel's tips to where the lumen is half the line's median radius. Point array
        MaximumInscribedSphereRadius (mm), cell array Length (mm). Feeds CenterlinePCHIP.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>A label image (VesselSegmentation's Label, or point scalars above 0.5 in the lumen).</Documentation>
      </InputProperty>
      <IntVectorProperty name="UseSourcePoint" label="Use Source Point" command="SetUseSourcePoint" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Start at Source Point; otherwise at one end of the longest geodesic path.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SourcePoint" label="Source Point" command="SetSourcePoint" number_of_elements="3" default_values="0 0 0">
        <Documentation>(mm, the image's physical frame) Where the lines start.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TargetPoints" label="Target Points" command="AddTargetPoint" clean_command="RemoveAllTargetPoints"
        repeat_command="1" number_of_elements_per_command="3" number_of_elements="0">
        <Documentation>(mm) Where the lines end, one line per target; none: the far end of the longest geodesic path.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="CostPower" panel_visibility="advanced" label="Cost Power" command="SetCostPower" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Exponent p of the speed (D / Dmax)^p: larger keeps the paths nearer the lumen's middle.</Documentation>
      </DoubleVectorProperty>
      <!-- A handle in the 3-D view; with the mouse over a surface, P picks the point on it. -->
      <PropertyGroup label="Source Point" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="SourcePoint"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MRNav"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="CenterlineExtraction" class="vtkMRNavCenterlineExtraction" label="Centerline Extraction">
      <Documentation
        long_help="Centerlines of a vessel label image: minimal paths through the lumen from a source to each target."
        short_help="Centerlines from a label image by fast marching.">
        The distance to the wall D (Danielsson distance map) sets the speed (D / Dmax)^p of a
        fast-marching front from the source; each target joins the source by steepest descent on
        the arrival time, so the lines share their trunk. Points snap to the nearest lumen voxel;
        without targets every outlet of the tree reached from the source is one (the longest
        line first, then each branch of at least Minimum Branch Length and Minimum Branch Radius,
        twice as long as it is wide); automatic ends are moved in from the vessel's tips, off the
        wall and across the tip's cap, to within half the local radius (over four radii from the
        tip), so a tapering vessel keeps its thin end. Point array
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
        <Documentation>Start at Source Point; otherwise at the tree's inlet, the end whose branch is the widest.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SourcePoint" label="Source Point" command="SetSourcePoint" number_of_elements="3" default_values="0 0 0">
        <Documentation>(mm, the image's physical frame) Where the lines start.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TargetPoints" label="Target Points" command="AddTargetPoint" clean_command="RemoveAllTargetPoints"
        repeat_command="1" number_of_elements_per_command="3" number_of_elements="0">
        <Documentation>(mm) Where the lines end, one line per target; none: every outlet of the tree reached from the source.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumBranchLength" label="Minimum Branch Length" command="SetMinimumBranchLength" number_of_elements="1" default_values="5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(mm) Without Target Points: the shortest branch, beyond the lumen the longer lines claim, that counts as an outlet (shorter ones are wall bulges and tips). Ignored, with a warning, when Target Points are given.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MinimumBranchRadius" label="Minimum Branch Radius" command="SetMinimumBranchRadius" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(mm) Without Target Points: the narrowest branch (its median distance to the wall) that counts as an outlet; 0 keeps every one. Ignored, with a warning, when Target Points are given.</Documentation>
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

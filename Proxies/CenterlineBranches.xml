<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="CenterlineBranches" class="vtkMRNavCenterlineBranches" label="Centerline Branches">
      <Documentation
        long_help="Splits centerlines that share a trunk into branches and bifurcations, with VMTK's CenterlineIds, TractIds, GroupIds and Blanking."
        short_help="Branches of a centerline tree, as VMTK's branch extractor gives them.">
        Lines from one source to several targets (Centerline Extraction's, VMTK's) share their
        trunk. Each line is cut where it parts from another line (within Shared Tolerance) and
        where it leaves the other's lumen (its radius): the part between is the bifurcation
        (Blanking 1). Tracts that the same lines run through share a GroupIds value, so colour by
        GroupIds to see the branches, or Threshold on it to extract one. Output 0: one polyline per
        tract with the input's point arrays and the cell arrays CenterlineIds, TractIds,
        GroupIds, Blanking and Length (mm). Output 1: the bifurcation points.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="radius_array" attribute_type="point" number_of_components="1" optional="1"/>
        <Documentation>Centerline polylines in mm, one per source-to-target line.</Documentation>
      </InputProperty>
      <OutputPort name="Branches" index="0"/>
      <OutputPort name="Bifurcations" index="1"/>
      <StringVectorProperty name="RadiusArrayName" label="Radius Array Name" command="SetRadiusArrayName"
        number_of_elements="1" default_values="Automatic">
        <ArrayListDomain name="array_list" input_domain_name="radius_array" none_string="Automatic">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Point array with the lumen radius (mm), which ends each bifurcation. Automatic (default):
          Radius, else VMTK's MaximumInscribedSphereRadius. None: a bifurcation ends where the
          lines part.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="SharedTolerance" panel_visibility="advanced" label="Shared Tolerance" command="SetSharedTolerance"
        number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Lines closer than this (mm) share their course: the trunk.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="MRNav"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

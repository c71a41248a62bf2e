<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="VirtualFixtureTube" class="vtkMRNavVirtualFixtureTube" label="Virtual Fixture Tube">
      <Documentation
        long_help="The virtual-fixture corridor around a centerline: lumen radius less the sphere radius less a safety margin."
        short_help="Corridor surface, CorridorRadius and Fits along a centerline.">
        Corridor radius = lumen radius - Sphere Radius - Safety Margin at each point; Fits is 0
        where it is below zero (the sphere cannot pass). Output 0: the corridor surface (the
        seed's white boundary), a tube of varying radius that pinches where the sphere does not
        fit. Output 1: the centerline with CorridorRadius and Fits. Output 2 (Sample Function):
        the corridor, or the lumen, as VMTK's vtkvmtkPolyBallLine implicit function (mm^2,
        negative inside) on an image over the centerline's bounds padded by twice the largest
        radius, as vmtkcenterlinemodeller samples it.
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
        <Documentation>A centerline (mm) with the lumen radius, e.g. CenterlinePCHIP's output.</Documentation>
      </InputProperty>
      <OutputPort name="Corridor" index="0"/>
      <OutputPort name="Centerline" index="1"/>
      <OutputPort name="TubeFunction" index="2"/>
      <StringVectorProperty name="RadiusArrayName" label="Radius Array Name" command="SetRadiusArrayName" number_of_elements="1" default_values="Automatic">
        <ArrayListDomain name="array_list" input_domain_name="radius_array" none_string="Automatic">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Point array with the lumen radius (mm). Automatic (default): Radius, else MaximumInscribedSphereRadius.</Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="SphereRadius" label="Sphere Radius" command="SetSphereRadius" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(mm) Radius of the sphere the corridor must hold (seed: 0.3 mm).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SafetyMargin" label="Safety Margin" command="SetSafetyMargin" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(mm) Clearance kept between the sphere and the wall.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSides" panel_visibility="advanced" label="Number Of Sides" command="SetNumberOfSides" number_of_elements="1" default_values="24">
        <IntRangeDomain name="range" min="3" max="256"/>
        <Documentation>Sides of the corridor tube's cross-section.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SampleFunction" label="Sample Function" command="SetSampleFunction" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Also sample the implicit tube function on an image (output 2).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SampleDimensions" panel_visibility="advanced" label="Sample Dimensions" command="SetSampleDimensions" number_of_elements="3" default_values="64 64 64">
        <IntRangeDomain name="range" min="2 2 2"/>
        <Documentation>Image size of the sampled function (VMTK's modeller default: 64 x 64 x 64).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FunctionRadius" label="Function Radius" command="SetFunctionRadius" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Corridor"/>
          <Entry value="1" text="Lumen"/>
        </EnumerationDomain>
        <Documentation>Sample the corridor (default) or the lumen itself (VMTK's tube function).</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="MRNav"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

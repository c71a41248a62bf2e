<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="sources">
    <SourceProxy name="SyntheticAngiogram" class="vtkMRNavSyntheticAngiogram" label="Synthetic Angiogram">
      <Documentation
        long_help="A synthetic angiogram of known geometry (a trunk forking into two branches) and its true centerlines."
        short_help="An angiogram of known geometry, to try the image filters on.">
        A trunk (radius 4 mm x Radius Scale) along x through the middle of the box forks at 40 %
        into branches of 2.5 and 1.5 mm towards opposite corners: bright (1000) on dark (100),
        with a one-voxel partial-volume wall and Gaussian noise. Output 0: the image (Intensity).
        Output 1: the true centerlines from the trunk's inlet to each outlet, with
        MaximumInscribedSphereRadius (mm), to compare extracted centerlines with.
      </Documentation>
      <OutputPort name="Image" index="0"/>
      <OutputPort name="Centerlines" index="1"/>
      <IntVectorProperty name="Dimensions" label="Dimensions" command="SetDimensions" number_of_elements="3" default_values="128 96 64">
        <IntRangeDomain name="range" min="8 8 8"/>
        <Documentation>Voxels along x, y and z.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Spacing" label="Spacing" command="SetSpacing" number_of_elements="1" default_values="0.4">
        <DoubleRangeDomain name="range" min="0.01"/>
        <Documentation>(mm) The voxel size, the same on every axis.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RadiusScale" label="Radius Scale" command="SetRadiusScale" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0.05"/>
        <Documentation>Multiplies the vessel radii (4, 2.5 and 1.5 mm).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Noise" label="Noise" command="SetNoise" number_of_elements="1" default_values="50">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Standard deviation of the Gaussian noise (the lumen is 900 above the background).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="Seed" panel_visibility="advanced" label="Seed" command="SetSeed" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Seed of the noise.</Documentation>
      </IntVectorProperty>
      <Hints>
        <ShowInMenu category="MRNav"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

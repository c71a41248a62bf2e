<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="VesselSegmentation" class="vtkMRNavVesselSegmentation" label="Vessel Segmentation">
      <Documentation
        long_help="Vessels of an MR or CT angiogram: multi-scale Hessian vesselness, a threshold and one connected component."
        short_help="Vesselness, label image and lumen surface of an angiogram.">
        Multi-scale Hessian vesselness (ITK's HessianToObjectnessMeasureImageFilter inside
        MultiScaleHessianBasedMeasureImageFilter: the generalised Frangi measure), a threshold
        (Otsu's on the voxels with vesselness, or a value), the connected component holding the
        seed point or else the largest, grown to the lumen's half-maximum edge, and optional hole
        filling. Output 0: the image with Label
        and Vesselness. Output 1: the lumen surface in the same physical frame. With VMTK's
        vmtkimagevesselenhancement defaults (sigma 1 mm, one step, alpha = beta = 0.5, gamma 5,
        unscaled, bright) the vesselness equals VMTK's.
      </Documentation>
      <InputProperty name="Input" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkImageData"/>
        </DataTypeDomain>
        <Documentation>An angiogram (3-D image, intensity as point scalars).</Documentation>
      </InputProperty>
      <OutputPort name="Label" index="0"/>
      <OutputPort name="Surface" index="1"/>
      <IntVectorProperty name="AutomaticScales" label="Automatic Scales" command="SetAutomaticScales" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Choose the vesselness scales from the image: from about 1.5 voxels to a third of the largest lumen radius found in the vessel holding the seed point (else in the brightest structures), measured on a copy decimated to 2 million voxels, at most six scales a factor of two apart. The scales used are in the output's field data (SigmaMinimumUsed, SigmaMaximumUsed, NumberOfSigmaStepsUsed). Turn off to set Sigma Minimum, Sigma Maximum and Number Of Sigma Steps by hand. An image of two values (a binary label) is taken as the lumen itself, with no vesselness, either way.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SigmaMinimum" label="Sigma Minimum" command="SetSigmaMinimum" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(mm) With Automatic Scales off: the smallest scale of the vesselness, about the smallest vessel radius sought.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AutomaticScales" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SigmaMaximum" label="Sigma Maximum" command="SetSigmaMaximum" number_of_elements="1" default_values="3">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(mm) With Automatic Scales off: the largest scale, about the largest vessel radius sought.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AutomaticScales" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="NumberOfSigmaSteps" panel_visibility="advanced" label="Number Of Sigma Steps" command="SetNumberOfSigmaSteps" number_of_elements="1" default_values="3">
        <IntRangeDomain name="range" min="1" max="20"/>
        <Documentation>With Automatic Scales off: the scales between the two, spaced logarithmically.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="AutomaticScales" value="0"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="Alpha" panel_visibility="advanced" command="SetAlpha" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Frangi's alpha (plate-like versus line-like).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Beta" panel_visibility="advanced" command="SetBeta" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Frangi's beta (blob-like versus line-like).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Gamma" panel_visibility="advanced" command="SetGamma" number_of_elements="1" default_values="5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Frangi's gamma (structureness against background noise), in intensity units.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ScaleVesselness" panel_visibility="advanced" label="Scale Vesselness" command="SetScaleVesselness" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>ITK's ScaleObjectnessMeasure (VMTK leaves it off).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="BrightVessels" label="Bright Vessels" command="SetBrightVessels" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Vessels brighter than the background (MR angiography, CTA).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="ThresholdMode" label="Threshold Mode" command="SetThresholdMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Otsu"/>
          <Entry value="1" text="Value"/>
        </EnumerationDomain>
        <Documentation>Otsu's threshold of the voxels with vesselness, or Threshold Value.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ThresholdValue" label="Threshold Value" command="SetThresholdValue" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Vesselness threshold of the Value mode.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="UseSeedPoint" label="Use Seed Point" command="SetUseSeedPoint" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Keep the component holding Seed Point; otherwise the largest.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SeedPoint" label="Seed Point" command="SetSeedPoint" number_of_elements="3" default_values="0 0 0">
        <Documentation>(mm, the image's physical frame) A point inside the vessel to keep.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="GrowToEdge" label="Grow To Edge" command="SetGrowToEdge" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Grow the vesselness core out to the lumen's edge. The Hessian's response falls off inside the wall, so the thresholded vesselness alone is the vessel's core (radius about a quarter short).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="EdgeFraction" panel_visibility="advanced" label="Edge Fraction" command="SetEdgeFraction" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0.01" max="0.99"/>
        <Documentation>The edge's intensity, as the fraction of the way from the background's median intensity to the lumen's (0.5: the half-maximum edge). The lumen's: the median over the core's interior, or along the vesselness's ridge in it where the interior's contrast is under half the ridge's (the interior is then mostly the blur around a thin vessel).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaximumGrowth" panel_visibility="advanced" label="Maximum Growth" command="SetMaximumGrowth" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(mm) How far beyond the core the label may grow; it keeps the growth from leaking into bright neighbours.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="FillHoles" panel_visibility="advanced" label="Fill Holes" command="SetFillHoles" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Fill cavities inside the label (e.g. a dark lumen centre at large scales).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SurfaceSmoothingIterations" panel_visibility="advanced" label="Surface Smoothing Iterations" command="SetSurfaceSmoothingIterations" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="200"/>
        <Documentation>Windowed-sinc smoothing passes of the lumen surface (0: none).</Documentation>
      </IntVectorProperty>
      <!-- A handle in the 3-D view; with the mouse over a surface, P picks the point on it. -->
      <PropertyGroup label="Seed Point" panel_widget="InteractiveHandle">
        <Property function="WorldPosition" name="SeedPoint"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MRNav"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <!-- The model MRbotNavigationSimulator and NavigabilityMap share (not in any menu). -->
  <ProxyGroup name="mrnav_internal">
    <SourceProxy name="SphereModel" class="vtkMRNavSphereModel">
      <InputProperty name="Path" port_index="0" command="SetInputConnection">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkPolyData"/>
        </DataTypeDomain>
        <InputArrayDomain name="radius_array" attribute_type="point" number_of_components="1" optional="1"/>
        <Documentation>The planned path: a polyline in mm with the lumen radius (mm), e.g. CenterlinePCHIP's output; its Curvature (1/mm) sets the speed.</Documentation>
      </InputProperty>
      <InputProperty name="Flow" port_index="1" command="SetInputConnection" null_on_empty="1">
        <ProxyGroupDomain name="groups">
          <Group name="sources"/>
          <Group name="filters"/>
        </ProxyGroupDomain>
        <DataTypeDomain name="input_type">
          <DataType value="vtkTable"/>
        </DataTypeDomain>
        <Hints>
          <Optional/>
        </Hints>
        <Documentation>Optional blood flow table (Time s, FlowRate ml/s), e.g. from BloodFlowWaveform; without it the flow is MeanFlowRate.</Documentation>
      </InputProperty>
      <StringVectorProperty name="RadiusArrayName" label="Radius Array Name" command="SetRadiusArrayName"
        number_of_elements="1" default_values="Automatic">
        <ArrayListDomain name="array_list" input_domain_name="radius_array" none_string="Automatic">
          <RequiredProperties>
            <Property name="Path" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>Point array with the lumen radius (mm). Automatic (default): Radius, else MaximumInscribedSphereRadius.</Documentation>
      </StringVectorProperty>
      <IntVectorProperty name="PathIndex" label="Path Index" command="SetPathIndex" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Which line of the input to navigate (0 is the first).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SphereRadius" label="Sphere Radius" command="SetSphereRadius" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(mm) Radius of the ferromagnetic sphere (seed: 0.3 mm).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SphereDensity" label="Sphere Density" command="SetSphereDensity" number_of_elements="1" default_values="8120">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(kg/m3) Density of the sphere: 8120 kg/m3 for permendur (FeCo).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Magnetization" label="Magnetization" command="SetMagnetization" number_of_elements="1" default_values="1.9496e6">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(A/m) Magnetisation of the sphere (seed: 1.9496e6 A/m, saturated permendur: mu0 M = 2.45 T). Force = volume x M x gradient (seed eq (13)).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BloodDensity" panel_visibility="advanced" label="Blood Density" command="SetBloodDensity" number_of_elements="1" default_values="1025">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(kg/m3) Blood density, 1025 kg/m3 (the seed's "1.025 kg/m3" is a unit slip).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="BloodViscosity" panel_visibility="advanced" label="Blood Viscosity" command="SetBloodViscosity" number_of_elements="1" default_values="3.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(mPa s) Newtonian blood viscosity (3.5 mPa s).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CarreauViscosity" panel_visibility="advanced" label="Carreau Viscosity" command="SetCarreauViscosity" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Shear-thinning blood (Carreau, Cho and Kensey 1991) at the shear rate |u - v| / sphere radius, instead of the Newtonian value.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FlowProfile" panel_visibility="advanced" label="Flow Profile" command="SetFlowProfile" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Plug"/>
          <Entry value="1" text="Poiseuille"/>
        </EnumerationDomain>
        <Documentation>Plug: the mean velocity Q/(pi R^2) everywhere. Poiseuille: 2 x mean x (1 - (r/R)^2) at distance r from the axis.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FlowDirection" label="Flow Direction" command="SetFlowDirection" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="With travel"/>
          <Entry value="1" text="Against travel"/>
        </EnumerationDomain>
        <Documentation>Whether the blood flows with the direction of travel along the path or against it.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MeanFlowRate" label="Mean Flow Rate" command="SetMeanFlowRate" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(ml/s) Steady flow used when no Flow table is connected (seed: 1 ml/s).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="FlowFraction" label="Flow Fraction" command="SetFlowFraction" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>The share of the flow left by an occlusion upstream (a balloon catheter), from 0 (no flow) to 1 (none: the full flow). The Navigability Map's RequiredFlowFraction says which share would make the path navigable.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="DragModel" panel_visibility="advanced" label="Drag Model" command="SetDragModel" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Seed"/>
          <Entry value="1" text="Stokes"/>
          <Entry value="2" text="SchillerNaumann"/>
        </EnumerationDomain>
        <Documentation>Seed: the seed's eq (2) with the square it dropped, 1/2 Cd rho A |w| w, Cd 0.47 (too small 2-7x at the particle Reynolds numbers met, 15-100). Stokes: 6 pi mu R w (Re below 0.3). SchillerNaumann (default): Cd = 24/Re (1 + 0.15 Re^0.687), 0.44 above Re 1000.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SeedDragCoefficient" panel_visibility="advanced" label="Seed Drag Coefficient" command="SetSeedDragCoefficient" number_of_elements="1" default_values="0.47">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Cd of the Seed drag model.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="WallEffect" panel_visibility="advanced" label="Wall Effect" command="SetWallEffect" number_of_elements="1" default_values="0">
        <BooleanDomain name="bool"/>
        <Documentation>Multiply the drag by Francis's (1933) wall factor ((1 - 0.475 k)/(1 - k))^4, k = sphere / lumen diameter.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="Gravity" label="Gravity" command="SetGravity" number_of_elements="3" default_values="0 -9.81 0">
        <DoubleRangeDomain name="range" min="-100 -100 -100" max="100 100 100"/>
        <Documentation>(m/s2) Gravity in scanner coordinates; all zeros disables gravity and buoyancy (as the seed does).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ScannerProfile" label="Scanner Profile" command="SetScannerProfile" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Clinical"/>
          <Entry value="1" text="HighGradientInsert"/>
          <Entry value="2" text="Custom"/>
        </EnumerationDomain>
        <Documentation>The scanner's gradient limits. Clinical: a whole-body scanner, 40 mT/m per axis and 200 T/m/s. HighGradientInsert: a dedicated steering insert, 443 mT/m per axis (the Maxwell pair of Mathieu and Martel 2007, which gives no slew rate: 200 T/m/s kept). Custom (default): Max Gradient and Max Slew Rate as set (40 mT/m and 200 T/m/s unless changed).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MaxGradient" label="Max Gradient" command="SetMaxGradient" number_of_elements="3" default_values="40 40 40">
        <DoubleRangeDomain name="range" min="0 0 0"/>
        <Documentation>(mT/m) Largest gradient amplitude per axis (clinical scanners: 30-45 mT/m); used when Scanner Profile is Custom.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ScannerProfile" value="2"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxSlewRate" label="Max Slew Rate" command="SetMaxSlewRate" number_of_elements="1" default_values="200">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(T/m/s) Gradients move between commands as ramps no steeper than this; used when Scanner Profile is Custom.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ScannerProfile" value="2"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="V0" label="V0" command="SetV0" number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(mm/s) Base speed of the set-point V = V0/(1 + K/K0) + (Rs - R_GC)/R0 (seed eq (3)).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="K0" panel_visibility="advanced" label="K0" command="SetK0" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(1/mm) Curvature at which the set-point speed halves (seed eq (3)).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="R0" panel_visibility="advanced" label="R0" command="SetR0" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(s) Time scale turning the radius difference (Rs - R_GC) into a speed (seed eq (3)).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="RGC" panel_visibility="advanced" label="RGC" command="SetRGC" number_of_elements="1" default_values="0.3">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(mm) Read as the radius of the guide catheter that releases the sphere: (Rs - R_GC)/R0 is a constant speed offset, zero by default (R_GC = Rs). The seed gives no value.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="SafetyMargin" label="Safety Margin" command="SetSafetyMargin" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(mm) Virtual fixture: the corridor radius is the lumen radius less the sphere radius less this margin.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Sphere">
        <Property name="SphereRadius"/>
        <Property name="SphereDensity"/>
        <Property name="Magnetization"/>
      </PropertyGroup>
      <PropertyGroup label="Blood">
        <Property name="BloodDensity"/>
        <Property name="BloodViscosity"/>
        <Property name="CarreauViscosity"/>
        <Property name="FlowProfile"/>
        <Property name="FlowDirection"/>
        <Property name="MeanFlowRate"/>
        <Property name="FlowFraction"/>
        <Property name="DragModel"/>
        <Property name="SeedDragCoefficient"/>
        <Property name="WallEffect"/>
        <Property name="Gravity"/>
      </PropertyGroup>
      <PropertyGroup label="Path and set-point">
        <Property name="RadiusArrayName"/>
        <Property name="PathIndex"/>
        <Property name="V0"/>
        <Property name="K0"/>
        <Property name="R0"/>
        <Property name="RGC"/>
        <Property name="SafetyMargin"/>
      </PropertyGroup>
      <PropertyGroup label="Scanner">
        <Property name="ScannerProfile"/>
        <Property name="MaxGradient"/>
        <Property name="MaxSlewRate"/>
      </PropertyGroup>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

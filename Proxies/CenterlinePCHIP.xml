<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="CenterlinePCHIP" class="vtkMRNavCenterlinePCHIP" label="Centerline PCHIP">
      <Documentation
        long_help="Resamples centerline polylines (mm) by PCHIP and computes curvature, torsion, the Frenet frame, length and tortuosity."
        short_help="PCHIP resampling of centerlines with their geometry.">
        Each line cell is handled on its own. Consecutive duplicate points are dropped and the
        parameter is the cumulative chord length s. Positions and the radius come from the
        piecewise cubic Hermite interpolant with Fritsch-Butland slopes (SciPy's
        PchipInterpolator, MATLAB's pchip), sampled at s = 0, h, 2h, ... and at the end point.
        Point arrays: Abscissa (mm), Curvature (1/mm), Torsion (1/mm), FrenetTangent,
        FrenetNormal, FrenetBinormal, the radius (mm, input name kept) and, with Flow Split
        Murray and a radius, FlowShare (the share of the inlet's flow at each point). Cell arrays:
        Length (mm) and Tortuosity (Length / chord - 1, as VMTK defines it).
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
        <Documentation>Polydata with one or more centerline polylines, coordinates in mm.</Documentation>
      </InputProperty>
      <StringVectorProperty name="RadiusArrayName" label="Radius Array Name" command="SetRadiusArrayName"
        number_of_elements="1" default_values="Automatic">
        <ArrayListDomain name="array_list" input_domain_name="radius_array" none_string="Automatic">
          <RequiredProperties>
            <Property name="Input" function="Input"/>
          </RequiredProperties>
        </ArrayListDomain>
        <Documentation>
          Point array with the lumen radius (mm), interpolated by PCHIP and written under its own
          name. Automatic (default): Radius, else VMTK's MaximumInscribedSphereRadius, if present.
          None: resample without a radius.
        </Documentation>
      </StringVectorProperty>
      <DoubleVectorProperty name="StepLength" label="Step Length" command="SetStepLength"
        number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Distance between output samples along the line (mm). 0 keeps the input points (after
          dropping duplicates). The end point is always included.
        </Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="CurvatureMethod" label="Curvature Method" command="SetCurvatureMethod"
        number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Smooth"/>
          <Entry value="1" text="SeedPCHIP"/>
          <Entry value="2" text="Discrete"/>
        </EnumerationDomain>
        <Documentation>
          Smooth (default): from the C2 not-a-knot cubic spline through the same points (torsion
          from its third derivative averaged over +-0.5 mm); accurate on unevenly spaced points.
          SeedPCHIP: the seed paper's eq (1) on the PCHIP derivatives; PCHIP is only C1, so this
          curvature jumps at every input point (noisy, kept for comparison with the paper).
          Discrete: VMTK's vtkvmtkCenterlineGeometry finite differences on the output points.
          Positions always come from PCHIP.
        </Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="SmoothingMethod" label="Smoothing Method" command="SetSmoothingMethod"
        number_of_elements="1" default_values="3">
        <EnumerationDomain name="enum">
          <Entry value="3" text="Automatic"/>
          <Entry value="0" text="None"/>
          <Entry value="1" text="Laplacian"/>
          <Entry value="2" text="Spline"/>
        </EnumerationDomain>
        <Documentation>
          How the input points are smoothed before PCHIP and the curvature are fitted to them.
          Automatic (default): for a line from an image (an ImageSpacing field array, as Centerline
          Extraction writes) with a radius, the spline at the vessel's own scale (wiggles shorter
          than 8 local radii and 12 voxels taken out, no point moved by more than half its radius
          or a voxel, shared trunks kept shared); from an image without a radius, Spline at Spline
          Tolerance; else None. Spline: a penalised smoothing spline
          (cubic P-spline, third-difference penalty) whose RMS distance from the points is the
          Spline Tolerance: it removes the voxel staircase without flattening the vessel.
          Laplacian: VMTK's passes (Smoothing Iterations, Smoothing Factor), which flatten bends
          as much as they remove noise. None: the points as they are.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SplineTolerance" panel_visibility="advanced" label="Spline Tolerance" command="SetSplineTolerance"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Spline smoothing: the RMS scatter of the input points across the path (mm). 0
          (default): a tenth of the mean voxel size in the input's ImageSpacing, else estimated
          from the points by generalised cross-validation (at least 10 points per line). Automatic
          at the vessel's scale does not read it. The tolerance used (at the vessel's scale: the RMS
          distance of the path from the points) is written per line as the SplineTolerance cell array.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="CompositeDecorator">
            <Expression type="or">
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SmoothingMethod" value="2"/>
              <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SmoothingMethod" value="3"/>
            </Expression>
          </PropertyWidgetDecorator>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="SmoothingIterations" panel_visibility="advanced" label="Smoothing Iterations"
        command="SetSmoothingIterations" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="10000"/>
        <Documentation>
          Laplacian smoothing: passes applied to the input points before fitting (0: none, at
          most 10000). VMTK uses 100 passes.
        </Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SmoothingMethod" value="1"/>
        </Hints>
      </IntVectorProperty>
      <DoubleVectorProperty name="SmoothingFactor" panel_visibility="advanced" label="Smoothing Factor" command="SetSmoothingFactor"
        number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Laplacian smoothing: each pass moves a point by this fraction towards the mean of its neighbours (ends fixed).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SmoothingMethod" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="ComputeGeometry" label="Compute Geometry" command="SetComputeGeometry"
        number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Off: write positions, Abscissa and the radius only (no curvature, torsion or Frenet arrays).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="FlowSplit" label="Flow Split" command="SetFlowSplit"
        number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="Murray"/>
          <Entry value="0" text="Conserved"/>
        </EnumerationDomain>
        <Documentation>
          How the inlet's flow divides among the lines of a tree that leave one source, written as
          the FlowShare point array that the Navigability Map, the simulator, the Ensemble Study and
          the Navigation Predictor read. Murray (default, with a radius): where a vessel divides,
          its flow divides as the cubes of the daughters' radii (Murray, Proc. Natl Acad. Sci. 12
          (1926) 207), each branch's from its median radius; across a bifurcation the share runs
          from the parent's to the daughter's; within a branch the flow is conserved, so a stenosis
          still speeds it up. A single vessel carries all of it. Conserved: every line carries the
          inlet's whole flow to its outlet (no FlowShare array), as before: a thin daughter then
          carries its parent's flow.
        </Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MinimumLumenRadius" label="Minimum Lumen Radius" command="SetMinimumLumenRadius"
        number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>
          Lines whose lumen radius falls to this (mm) or below anywhere are left out of the output:
          a sphere of this radius cannot pass them (the navigation filters refuse such a line). The
          flow is divided among all lines first, so the lines kept carry the shares of the whole
          tree. Each line left out is listed in the field arrays LeftOutLineEnd (its end, mm),
          LeftOutNarrowestRadius and LeftOutNarrowestAbscissa (mm). 0 (default): every line is
          kept. Needs a radius.
        </Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Resampling">
        <Property name="RadiusArrayName"/>
        <Property name="StepLength"/>
        <Property name="MinimumLumenRadius"/>
      </PropertyGroup>
      <PropertyGroup label="Geometry">
        <Property name="CurvatureMethod"/>
        <Property name="ComputeGeometry"/>
        <Property name="SmoothingMethod"/>
        <Property name="SplineTolerance"/>
        <Property name="SmoothingIterations"/>
        <Property name="SmoothingFactor"/>
      </PropertyGroup>
      <PropertyGroup label="Flow">
        <Property name="FlowSplit"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MRNav"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="NavigabilityMap" class="vtkMRNavNavigabilityMap" label="Navigability Map"
      base_proxygroup="mrnav_internal" base_proxyname="SphereModel">
      <Documentation
        long_help="Point by point along a path: the gradient needed to levitate, hold and steer the sphere, and whether the scanner gives it."
        short_help="Where the scanner can navigate the sphere.">
        For each path point, on the vessel axis at the peak of the flow and at the planned speed
        (the Predictive plan: the cruising speed V0 unless the curvature, the tracking delay or
        the scanner's push against the flow asks for less): LevitationGradient (net weight),
        HoldingGradient (drag at that speed), CurvatureGradient (centripetal force),
        RequiredGradient (vector, mT/m), PointRequiredMaxGradient (the per-axis limit at which
        the point becomes navigable, to 5 %), Navigable
        and GradientMargin against MaxGradient, CorridorRadius and MaxSphereRadius (mm). Field
        data: Navigable, CanLevitate, WorstMargin, WorstAbscissa, NonNavigableLength (mm) and
        SweptLength (the part of it where the flow sweeps the sphere on however hard the
        scanner brakes); the
        scanner's MaxGradient and MaxSlewRate after its Scanner Profile; and what it would take:
        RequiredMaxGradient (mT/m per axis), LargestSphereRadius (mm) and RequiredFlowFraction
        (the share of the flow an occlusion upstream must leave for the path to be navigable at
        MaxGradient; 1 when none is needed, 0 when no cut suffices).
      </Documentation>
      <DoubleVectorProperty name="TrackingPeriod" label="Tracking Period" command="SetTrackingPeriod" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(s) Time between tracked positions, as the simulator's: the plan slows in a bend so that the sphere stays within half the corridor over one tracking delay (seed: 0.1 and 0.2 s).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LumenRadiusOffset" panel_visibility="advanced" label="Lumen Radius Offset" command="SetLumenRadiusOffset" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="-5" max="5"/>
        <Documentation>(mm) Added to the lumen radius along the whole path before it is mapped; negative narrows it. The study maps at minus the lumen's uncertainty (half a voxel by default), the narrowest lumen the Ensemble Study draws, where a narrower lumen carries faster blood; an offset that leaves the sphere no room is refused. 0: the lumen as given.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Tracking">
        <Property name="TrackingPeriod"/>
      </PropertyGroup>
      <PropertyGroup label="Lumen">
        <Property name="LumenRadiusOffset"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MRNav"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

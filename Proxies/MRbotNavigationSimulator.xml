<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="MRbotNavigationSimulator" class="vtkMRNavMRbotNavigationSimulator" label="MRbot Navigation Simulator"
      base_proxygroup="mrnav_internal" base_proxyname="NavigationProperties">
      <Documentation
        long_help="Simulates a magnetised sphere steered along a vessel path by MRI gradients under a PID + feedforward controller."
        short_help="MRI-gradient navigation of a sphere along a path.">
        The seed paper's navigation (PID + feedforward on tracked positions, gradients every
        GradientUpdatePeriod, limited by MaxGradient and MaxSlewRate) with blood flow, drag,
        gravity and buoyancy, and the lumen as a hard wall. Output 0: the trajectory (mm) with
        Time, Abscissa, Velocity, SetpointVelocity, PositionError, Gradient, MagneticForce,
        DragForce, FlowVelocity, Reynolds, CorridorClearance, WallContact, and field data
        Reached, EndReason, EndExplanation, TimeToTarget, RMSError, MaxError, WallContacts,
        CorridorViolations, PeakGradient, PeakSlewRate. Output 1: the same as a table for line
        charts. Output 2: the sphere at the animation time. Output 3: the gradient waveform
        exactly (its breakpoints), for the dB/dt Calculator.
      </Documentation>
      <OutputPort name="Trajectory" index="0"/>
      <OutputPort name="Series" index="1"/>
      <OutputPort name="Sphere" index="2"/>
      <OutputPort name="GradientWaveform" index="3"/>
      <DoubleVectorProperty name="TrackingPeriod" label="Tracking Period" command="SetTrackingPeriod" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(s) Time between tracked positions (seed: 0.1 and 0.2 s); at most Max Time.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NoiseSeed" panel_visibility="advanced" label="Noise Seed" command="SetNoiseSeed" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Seed of the tracking noise (runs are reproducible).</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="OutputEvery" panel_visibility="advanced" label="Output Every" command="SetOutputEvery" number_of_elements="1" default_values="100">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Record one sample every this many steps (keeps memory bounded for long runs).</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Tracking and recording">
        <Property name="TrackingPeriod"/>
        <Property name="NoiseSeed"/>
        <Property name="OutputEvery"/>
      </PropertyGroup>
      <DoubleVectorProperty name="TimestepValues" repeatable="1" information_only="1">
        <TimeStepsInformationHelper/>
        <Documentation>The sphere's animation times: one per tracking period up to Max Time.</Documentation>
      </DoubleVectorProperty>
      <Hints>
        <ShowInMenu category="MRNav"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <!-- The navigation MRbotNavigationSimulator and EnsembleStudy share (not in any menu): the
       sphere model's properties and those of the scanner, tracking, controller and integration.
       What one run takes and the ensemble varies (Tracking Period, Noise Seed) or does not
       record (Output Every) is the simulator's own (MRbotNavigationSimulator.xml). -->
  <ProxyGroup name="mrnav_internal">
    <SourceProxy name="NavigationProperties" class="vtkMRNavMRbotNavigationSimulator"
      base_proxygroup="mrnav_internal" base_proxyname="SphereModel">
      <IntVectorProperty name="SafetyMode" label="Safety Mode" command="SetSafetyMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="None"/>
          <Entry value="1" text="Normal"/>
          <Entry value="2" text="FirstLevel"/>
        </EnumerationDomain>
        <Documentation>Plan each gradient ramp so that its dB/dt at Safety Distance stays inside this IEC 60601-2-33 mode (None: ramps limited by Max Slew Rate only).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SafetyDistance" panel_visibility="advanced" label="Safety Distance" command="SetSafetyDistance" number_of_elements="1" default_values="0.5">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(m) Distance from the isocentre at which ramps are kept inside the limit (seed eq (14): 0.5 m).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="GradientUpdatePeriod" panel_visibility="advanced" label="Gradient Update Period" command="SetGradientUpdatePeriod" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(s) Time between gradient commands (seed: 100 ms); at most Max Time. Also the controller's step delta.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="PropulsionDutyCycle" panel_visibility="advanced" label="Propulsion Duty Cycle" command="SetPropulsionDutyCycle" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0" max="1"/>
        <Documentation>Part of each update period spent pushing; the rest is imaging (gradient zero).</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TrackingNoise" label="Tracking Noise" command="SetTrackingNoise" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(mm) Standard deviation per axis of Gaussian noise on each tracked position.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TrackingLatency" panel_visibility="advanced" label="Tracking Latency" command="SetTrackingLatency" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(s) Delay before a tracked position reaches the controller.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="ReleaseTiming" label="Release Timing" command="SetReleaseTiming" number_of_elements="1" default_values="1">
        <EnumerationDomain name="enum">
          <Entry value="1" text="AfterSystolicPeak"/>
          <Entry value="0" text="AtOnce"/>
        </EnumerationDomain>
        <Documentation>When the guide catheter releases the sphere into a pulsatile flow. AfterSystolicPeak (default): the sphere waits at the catheter until Release Phase of a cardiac cycle after the systolic peak, so that the controller takes hold in falling flow rather than in the systolic surge (the wait counts in the time to target). AtOnce: at time 0, wherever the waveform starts (the presets start with ejection). Steady flow releases at once.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="ReleasePhase" panel_visibility="advanced" label="Release Phase" command="SetReleasePhase" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="0.999"/>
        <Documentation>Fraction of a cardiac cycle after the systolic peak at which the sphere is released, in [0, 1).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ReleaseTiming" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="ControllerMode" label="Controller Mode" command="SetControllerMode" number_of_elements="1" default_values="2">
        <EnumerationDomain name="enum">
          <Entry value="2" text="Predictive"/>
          <Entry value="0" text="SeedPID"/>
          <Entry value="1" text="OpenLoop"/>
        </EnumerationDomain>
        <Documentation>Predictive (default): a model-predictive controller that predicts where the sphere is now from its last tracked position and chooses the gradients of the next Prediction Horizon within the per-axis limits, at a speed planned from what the scanner can push against the flow, the corridor and the curvature. SeedPID: the seed's eqs (3)-(8), (11), (12) (see Kp). OpenLoop: the constant ConstantGradient, for validation.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="PredictionHorizon" panel_visibility="advanced" label="Prediction Horizon" command="SetPredictionHorizon" number_of_elements="1" default_values="0.2">
        <DoubleRangeDomain name="range" min="0" max="2"/>
        <Documentation>(s) Predictive: how far ahead the controller plans, rounded to whole gradient update periods (at least one, at most 20; no longer than Max Time).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ControllerMode" value="2"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="ConstantGradient" label="Constant Gradient" command="SetConstantGradient" number_of_elements="3" default_values="0 0 0">
        <DoubleRangeDomain name="range" min="-1000 -1000 -1000" max="1000 1000 1000"/>
        <Documentation>(mT/m) The gradient of the OpenLoop mode.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ControllerMode" value="1"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Kr" panel_visibility="advanced" label="Kr" command="SetKr" number_of_elements="1" default_values="0.7">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(1/s) Weight of the position error in the velocity error (seed eq (4)).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ControllerMode" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Kp" panel_visibility="advanced" label="Kp" command="SetKp" number_of_elements="1" default_values="2">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>Proportional gain (seed: 2). The PID output, a velocity, becomes a force through the sphere's Stokes drag coefficient 6 pi mu Rs, so Kp is dimensionless, Ki and Kr in 1/s and Kd in s.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ControllerMode" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Ki" panel_visibility="advanced" label="Ki" command="SetKi" number_of_elements="1" default_values="1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(1/s) Integral gain (seed: 1); integration pauses on a saturated axis (no wind-up).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ControllerMode" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="Kd" panel_visibility="advanced" label="Kd" command="SetKd" number_of_elements="1" default_values="0.01">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(s) Derivative gain (seed: 0.01); the first command takes no derivative kick.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="ControllerMode" value="0"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TimeStep" panel_visibility="advanced" label="Time Step" command="SetTimeStep" number_of_elements="1" default_values="1e-4">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(s) Integration step (seed: 1e-4 s); at most the tracking and update periods.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxTime" label="Max Time" command="SetMaxTime" number_of_elements="1" default_values="120">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(s) The run ends after this time if the sphere has not reached the end.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="StallTime" panel_visibility="advanced" label="Stall Time" command="SetStallTime" number_of_elements="1" default_values="10">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(s) The run ends when the sphere gains less than 0.1 mm along the path for this long.</Documentation>
      </DoubleVectorProperty>
      <PropertyGroup label="Gradient waveform">
        <Property name="SafetyMode"/>
        <Property name="SafetyDistance"/>
        <Property name="GradientUpdatePeriod"/>
        <Property name="PropulsionDutyCycle"/>
      </PropertyGroup>
      <PropertyGroup label="Tracking">
        <Property name="TrackingNoise"/>
        <Property name="TrackingLatency"/>
      </PropertyGroup>
      <PropertyGroup label="Release">
        <Property name="ReleaseTiming"/>
        <Property name="ReleasePhase"/>
      </PropertyGroup>
      <PropertyGroup label="Controller">
        <Property name="ControllerMode"/>
        <Property name="PredictionHorizon"/>
        <Property name="ConstantGradient"/>
        <Property name="Kr"/>
        <Property name="Kp"/>
        <Property name="Ki"/>
        <Property name="Kd"/>
      </PropertyGroup>
      <PropertyGroup label="Integration">
        <Property name="TimeStep"/>
        <Property name="MaxTime"/>
        <Property name="StallTime"/>
      </PropertyGroup>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="EnsembleStudy" class="vtkMRNavEnsembleStudy" label="Ensemble Study"
      base_proxygroup="mrnav_internal" base_proxyname="NavigationProperties">
      <Documentation
        long_help="Navigates the path under a grid (or a random sample) of scenarios, or each scenario over a procedure's uncertainty, and tabulates one row per run; runs are split over MPI processes."
        short_help="Many navigations of one path, one table row each.">
        The scenario axes: Flows (Steady, Normal, Tachycardia, or the Flow input's table),
        Heart Rates (bpm; 0 is the preset's own: 70, tachycardia 130), Tracking Periods (s),
        Noise Seeds (of Tracking Noise), Sphere Radii (mm) and Max Gradients (mT/m, every axis);
        0 in the last two keeps Sphere Radius and Max Gradient. Every other property is the MRbot
        Navigation Simulator's. Each run is a navigation plus the dB/dt analysis of its exact
        gradient waveform (IEC 60601-2-33 normal mode at 0.5 m). Columns: Scenario, Flow,
        HeartRate, TrackingPeriod, NoiseSeed, SphereRadius, MaxGradient, Reached, EndReason,
        TimeToTarget (s), RMSError and MaxError (mm), WallContacts, CorridorViolations,
        PeakGradient (mT/m), PeakSlewRate (T/m/s), PeakDbDt and WorstMarginNormal (T/s),
        CompliantNormal, Nominal (the combination a run is a draw of), MeanFlowRate (ml/s),
        MagnetizationScale, LumenRadiusOffset (mm), ReleasePhase. Sampling Mode Uncertainty runs
        every combination Number Of Samples times over what a procedure does not control (the
        mean flow, heart rate and magnetisation within their fractions, the lumen radius within
        Lumen Radius Uncertainty, the release phase over the cycle, a new tracking-noise sequence
        each draw; draw j the same for every combination), and the Summary output gives each
        combination's Runs, Clean (reached, no time step in contact with the wall), WallContact,
        NotReached, CleanProbability and its Wilson 95 % interval CleanIntervalLow and
        CleanIntervalHigh. Under MPI (pvbatch, pvserver) each process runs every N-th scenario and
        the table is gathered: it is the same for any number of processes.
      </Documentation>
      <OutputPort name="Runs" index="0"/>
      <OutputPort name="Summary" index="1"/>
      <IntVectorProperty name="Flows" label="Flows" command="AddFlow" clean_command="RemoveAllFlows"
        repeat_command="1" number_of_elements_per_command="1" number_of_elements="3" default_values="0 1 2">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Steady"/>
          <Entry value="1" text="Normal"/>
          <Entry value="2" text="Tachycardia"/>
          <Entry value="3" text="Input"/>
        </EnumerationDomain>
        <Documentation>Flow presets (mean Mean Flow Rate), or Input for the Flow input's table.</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="HeartRates" label="Heart Rates" command="AddHeartRate" clean_command="RemoveAllHeartRates"
        repeat_command="1" number_of_elements_per_command="1" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0" max="250"/>
        <Documentation>(bpm) Heart rates of the pulsatile presets; 0 is the preset's own.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="TrackingPeriods" label="Tracking Periods" command="AddTrackingPeriod"
        clean_command="RemoveAllTrackingPeriods" repeat_command="1" number_of_elements_per_command="1"
        number_of_elements="2" default_values="0.1 0.2">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(s) Tracking periods Tp (the seed: 0.1 and 0.2 s).</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="NoiseSeeds" panel_visibility="advanced" label="Noise Seeds" command="AddNoiseSeed" clean_command="RemoveAllNoiseSeeds"
        repeat_command="1" number_of_elements_per_command="1" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Seeds of the tracking noise (with Tracking Noise above 0, each seed is another noise sequence).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="SphereRadii" label="Sphere Radii" command="AddSphereRadius" clean_command="RemoveAllSphereRadii"
        repeat_command="1" number_of_elements_per_command="1" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(mm) Sphere radii; 0 is Sphere Radius.</Documentation>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MaxGradients" label="Max Gradients" command="AddMaxGradient" clean_command="RemoveAllMaxGradients"
        repeat_command="1" number_of_elements_per_command="1" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(mT/m, every axis) Scanner gradient limits; 0 is Max Gradient.</Documentation>
      </DoubleVectorProperty>
      <IntVectorProperty name="SamplingMode" label="Sampling Mode" command="SetSamplingMode" number_of_elements="1" default_values="0">
        <EnumerationDomain name="enum">
          <Entry value="0" text="Grid"/>
          <Entry value="1" text="Random"/>
          <Entry value="2" text="Uncertainty"/>
        </EnumerationDomain>
        <Documentation>Grid: every combination of the axes. Random: Number Of Samples distinct combinations, drawn with Random Seed. Uncertainty: every combination, each Number Of Samples times over the procedure's uncertainty (drawn with Random Seed); the Summary output gives each one's clean-arrival probability.</Documentation>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfSamples" label="Number Of Samples" command="SetNumberOfSamples" number_of_elements="1" default_values="20">
        <IntRangeDomain name="range" min="1"/>
        <Documentation>Combinations drawn in the Random mode; draws per combination in the Uncertainty mode.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SamplingMode" value="0" inverse="1"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="RandomSeed" panel_visibility="advanced" label="Random Seed" command="SetRandomSeed" number_of_elements="1" default_values="1">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Seed of the Random mode's draw (the same seed gives the same scenarios).</Documentation>
      </IntVectorProperty>
      <DoubleVectorProperty name="MeanFlowUncertainty" label="Mean Flow Uncertainty" command="SetMeanFlowUncertainty" number_of_elements="1" default_values="0.15">
        <DoubleRangeDomain name="range" min="0" max="0.99"/>
        <Documentation>Uncertainty mode: the mean flow rate drawn within +- this fraction of Mean Flow Rate (a patient's flow between visits; 0.15).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SamplingMode" value="2"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="HeartRateUncertainty" label="Heart Rate Uncertainty" command="SetHeartRateUncertainty" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0" max="0.99"/>
        <Documentation>Uncertainty mode: the pulsatile presets' heart rate drawn within +- this fraction (0.10).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SamplingMode" value="2"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="MagnetizationUncertainty" label="Magnetization Uncertainty" command="SetMagnetizationUncertainty" number_of_elements="1" default_values="0.05">
        <DoubleRangeDomain name="range" min="0" max="0.99"/>
        <Documentation>Uncertainty mode: the sphere's magnetisation drawn within +- this fraction (a sphere's tolerance; 0.05).</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SamplingMode" value="2"/>
        </Hints>
      </DoubleVectorProperty>
      <DoubleVectorProperty name="LumenRadiusUncertainty" label="Lumen Radius Uncertainty" command="SetLumenRadiusUncertainty" number_of_elements="1" default_values="0">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(mm) Uncertainty mode: the lumen radius along the whole path drawn within +- this (half a voxel of the image the path came from is usual; 0 keeps it exact). A draw that leaves the sphere no room ends DoesNotFit, not clean.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SamplingMode" value="2"/>
        </Hints>
      </DoubleVectorProperty>
      <IntVectorProperty name="FirstSample" panel_visibility="advanced" label="First Sample" command="SetFirstSample" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0"/>
        <Documentation>Uncertainty mode: the draws start at this one of Random Seed's sequence (0: the first), so that an ensemble is extended by running its new draws alone; draws first to first + Number Of Samples - 1.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SamplingMode" value="2"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="ReleasePhaseUncertainty" label="Release Phase Uncertainty" command="SetReleasePhaseUncertainty" number_of_elements="1" default_values="1">
        <BooleanDomain name="bool"/>
        <Documentation>Uncertainty mode: the release phase drawn over the whole cardiac cycle (the heart's phase when the catheter lets go is not controlled); off keeps Release Phase.</Documentation>
        <Hints>
          <PropertyWidgetDecorator type="GenericDecorator" mode="visibility" property="SamplingMode" value="2"/>
        </Hints>
      </IntVectorProperty>
      <IntVectorProperty name="NumberOfThreads" panel_visibility="advanced" label="Number Of Threads" command="SetNumberOfThreads" number_of_elements="1" default_values="0">
        <IntRangeDomain name="range" min="0" max="256"/>
        <Documentation>Threads that run the scenarios side by side; 0: every core on one process, one per process under MPI (the processes share the cores). The table is the same for any number.</Documentation>
      </IntVectorProperty>
      <PropertyGroup label="Scenarios">
        <Property name="Flows"/>
        <Property name="HeartRates"/>
        <Property name="TrackingPeriods"/>
        <Property name="NoiseSeeds"/>
        <Property name="SphereRadii"/>
        <Property name="MaxGradients"/>
        <Property name="SamplingMode"/>
        <Property name="NumberOfSamples"/>
        <Property name="RandomSeed"/>
      </PropertyGroup>
      <PropertyGroup label="Uncertainty">
        <Property name="MeanFlowUncertainty"/>
        <Property name="HeartRateUncertainty"/>
        <Property name="MagnetizationUncertainty"/>
        <Property name="LumenRadiusUncertainty"/>
        <Property name="ReleasePhaseUncertainty"/>
        <Property name="FirstSample"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MRNav"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

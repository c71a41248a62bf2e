<!-- SPDX-License-Identifier: BSD-3-Clause -->
<ServerManagerConfiguration>
  <ProxyGroup name="filters">
    <SourceProxy name="NavigationPredictor" class="vtkMRNavNavigationPredictor" label="Navigation Predictor"
      base_proxygroup="mrnav_internal" base_proxyname="NavigationProperties">
      <Documentation
        long_help="Predicts for every line whether the default controller arrives cleanly, in what time and with what error, from the path's features and the conditions (XGBoost trained on MRNav's own simulations)."
        short_help="Navigability of every line in microseconds, learned from simulations.">
        For each input line (CenterlinePCHIP's or CenterlineBranches' output, with its lumen
        radius and Curvature), the features of the path under the conditions set here (the MRbot
        Navigation Simulator's properties) go through gradient-boosted trees trained on the
        simulator's own runs over seeded path families (docs/guide.md: Navigation Predictor; the model's
        card.json gives its data, ranges and validation). Cell data per line:
        CleanArrivalProbability, PredictedTimeToTarget (s) and PredictedRMSError (mm) with their
        Ranges (the spread models' factor either side), CleanArrivalContributions (each feature's
        share of the log-odds: what limits the path), LimitedMostBy (the feature of the lowest
        share) and NavigationFeatures. Conditions or path features (length, curvature, torsion,
        lumen) outside the training ranges, or options the training kept at their defaults, are
        refused with an error that names them (simulate such a path instead); the output then holds only the field data OutsideTrainingRanges and
        OutsideTrainingRangesBy. Path Index is not used: every line is predicted.
      </Documentation>
      <DoubleVectorProperty name="TrackingPeriod" label="Tracking Period" command="SetTrackingPeriod" number_of_elements="1" default_values="0.1">
        <DoubleRangeDomain name="range" min="0"/>
        <Documentation>(s) Time between tracked positions (seed: 0.1 and 0.2 s).</Documentation>
      </DoubleVectorProperty>
      <StringVectorProperty name="ModelDirectory" label="Model Directory" command="SetModelDirectory" number_of_elements="1" default_values="">
        <FileListDomain name="files"/>
        <Documentation>Folder of a model written by train_predictor.py (scripts/train-predictor.sh). Empty (default): the bundled model, trained with gravity off and supine, 20-450 mT/m (its card.json gives every range).</Documentation>
        <Hints>
          <UseDirectoryName/>
        </Hints>
      </StringVectorProperty>
      <PropertyGroup label="Tracking and model">
        <Property name="TrackingPeriod"/>
        <Property name="ModelDirectory"/>
      </PropertyGroup>
      <Hints>
        <ShowInMenu category="MRNav"/>
      </Hints>
    </SourceProxy>
  </ProxyGroup>
</ServerManagerConfiguration>

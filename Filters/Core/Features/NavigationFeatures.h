// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: the features of a vessel path under given navigation conditions, the
// inputs of the Navigation Predictor (VTK-free).
//
// Geometry (length, tortuosity, curvature, turning, torsion on a 1 mm scale, radius, stenosis,
// the tightest corridor),
// the flow as the sphere meets it (its mean, pulsatility and heart rate, the peak axial speed,
// the quantities behind the speed plan's floors: kappa u D of the braking bound and the rise of
// the flow along the path), the scanner and tracker (gradient and slew limits, the full-scale
// ramp that the safety mode plans, tracking period and noise, the sphere, gravity across the
// path) and one Navigability Map at these conditions (the largest per-axis gradient it needs, its
// smallest margin, the shares of the path swept or not navigable, the planned time from the
// start of the flow, the release's wait included as in the time to target). Each is a few passes
// over the path's points: microseconds, where the simulation takes milliseconds.
#pragma once

#include "NavigationSimulator.h"

#include <string>
#include <vector>

namespace mrnav
{

/// The names of the features, in the order NavigationFeatures returns them (units in the name).
const std::vector<std::string>& NavigationFeatureNames();

/// How many of the features lead the list that are the path's alone (LengthMm to StenosisDepth).
constexpr std::size_t PathFeatureCount = 10;

/// The path's own features (its geometry and lumen), under no conditions: a row of every
/// feature with those first and NaN for the rest. No options to check, so a path can be judged
/// before conditions that it may fail too (a sphere wider than its lumen).
std::vector<double> NavigationPathFeatures(const NavigationPath& path);

/// The features of `path` in `flow` (times options.FlowFraction) under `options` (the heart
/// rate is the flow's: 60 / its period, 0 when steady). Throws std::invalid_argument as
/// SimulateNavigation does.
std::vector<double> NavigationFeatures(
  const NavigationPath& path, const PeriodicFlow& flow, const NavigationOptions& options);

/// The options that the training set kept at NavigationOptions' defaults and that `options`
/// changes (the controller, the release, the tracker's latency, the gradient update and duty
/// cycle, the drag and blood models, the sphere's material, the plan's cruise and the margin), as
/// one sentence naming them; "" when none is changed. A model knows nothing of what it never saw.
std::string UntrainedOptions(const NavigationOptions& options);

} // namespace mrnav

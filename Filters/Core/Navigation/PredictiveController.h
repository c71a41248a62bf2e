// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: the predictive controller, the navigation's default (VTK-free, SI units).
//
// A short-horizon model-predictive controller with box constraints, in the manner of Belharet,
// Folio & Ferreira (BioRob 2010, doi 10.1109/BIOROB.2010.5628063: MPC of a ferromagnetic
// microrobot along a 3-D vessel path in pulsatile flow) and Folio & Ferreira (IEEE T-RO 2017,
// doi 10.1109/TRO.2016.2638446: MR navigation under +-15 mT/m gradient bounds), on the same
// sphere-in-blood model as the simulator. The tracked position is a tracking period (plus
// latency) old and a command acts for the next update period, so the controller (1) keeps the
// model's prediction of its own past, moves it onto each new tracked position at the time that
// position was sampled (a filtering gain below one cost more wall contacts in the benchmark suite
// than the noise it removed: a sphere that the model wrongly believes on the axis meets slower
// flow than predicted), and rolls it forward to now under the gradients it commanded; (2) chooses
// the gradients of the next H update periods (H = PredictionHorizon in whole periods) that keep
// the predicted sphere on the planned speed (SpeedPlan.h) and bring it back to the axis over
// three update periods, within the per-axis limits: one Gauss-Newton step from the previous plan
// (the sensitivities carried along the roll-out by the tangent model), at most 40 mT/m per axis
// (a trust region), its box-constrained quadratic solved by projected Gauss-Seidel; (3) applies
// the first.
#pragma once

#include "NavigationControllers.h"

#include <memory>

namespace mrnav
{

/// The predictive controller (MakeController's for ControllerMode::Predictive), with the same
/// arguments.
std::unique_ptr<NavigationController> MakePredictiveController(const NavigationPath& path,
  const PeriodicFlow& flow, const NavigationModel& model, double updateInterval, double pushInterval);

} // namespace mrnav

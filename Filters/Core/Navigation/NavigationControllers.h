// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: the gradient controllers of the navigation (VTK-free, SI units).
//
//  - SeedPID (seed eqs (4)-(8), (11), (12)) with the seed's set-point speed, eq (3); normalised so
//    that its gains are dimensionless (kp), 1/s (ki, Kr) and s (kd): the PID output, a velocity,
//    becomes a force through the sphere's Stokes drag coefficient 6 pi mu Rs. The feedforward
//    cancels the drag at the set-point velocity and the net weight. Conditional integration stops
//    wind-up while an axis is saturated; the first update takes no derivative kick.
//  - OpenLoop: the constant ConstantGradient, for validation.
//  - Predictive (default): a short-horizon model-predictive controller on the planned speed
//    (PredictiveController.h, SpeedPlan.h).
#pragma once

#include "NavigationParts.h"

#include <memory>

namespace mrnav
{

class NavigationController
{
public:
  virtual ~NavigationController() = default;
  /// The command (T/m, within MaxGradient) at update time t from what the tracker shows.
  virtual Vector3 Command(double t, const TrackedPosition& seen) = 0;
  /// The velocity the controller aims at after its last command (m/s).
  Vector3 SetpointVelocity() const { return this->Setpoint; }

protected:
  Vector3 Setpoint = Vector3::Zero();
};

/// The controller of options.Controller. `updateInterval` and `pushInterval`: the update period
/// and the part of it spent pushing, as the step grid realises them (s).
std::unique_ptr<NavigationController> MakeController(const NavigationPath& path, const PeriodicFlow& flow,
  const NavigationModel& model, double updateInterval, double pushInterval);

} // namespace mrnav

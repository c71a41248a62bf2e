// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: the gradient controllers of the navigation and the speed plan
// (VTK-free, SI units).
//
//  - SeedPID (seed eqs (4)-(8), (11), (12)) with the seed's set-point speed, eq (3); normalised so
//    that its gains are dimensionless (kp), 1/s (ki, Kr) and s (kd): the PID output, a velocity,
//    becomes a force through the sphere's Stokes drag coefficient 6 pi mu Rs. The feedforward
//    cancels the drag at the set-point velocity and the net weight. Conditional integration stops
//    wind-up while an axis is saturated; the first update takes no derivative kick.
//  - OpenLoop: the constant ConstantGradient, for validation.
//  - Predictive (default): a short-horizon model-predictive controller with box constraints, in
//    the manner of Belharet, Folio & Ferreira (BioRob 2010, doi 10.1109/BIOROB.2010.5628063: MPC
//    of a ferromagnetic microrobot along a 3-D vessel path in pulsatile flow) and Folio & Ferreira
//    (IEEE T-RO 2017, doi 10.1109/TRO.2016.2638446: MR navigation under +-15 mT/m gradient
//    bounds), on the same sphere-in-blood model as the simulator. The tracked position
//    is a tracking period (plus latency) old and a command acts for the next update period, so the
//    controller (1) keeps the model's prediction of its own past, moves it onto each new tracked
//    position at the time that position was sampled (a filtering gain below one cost more wall
//    contacts in the benchmark suite than the noise it removed: a sphere that the model wrongly
//    believes on the axis meets slower flow than predicted), and rolls it forward to now under
//    the gradients it commanded; (2) chooses the gradients of the next H update periods
//    (H = PredictionHorizon in whole periods) that keep the predicted sphere on the planned
//    speed and bring it back to the axis over three update periods, within the per-axis limits:
//    one Gauss-Newton step from the previous plan (the sensitivities carried along the roll-out
//    by the tangent model), at most 40 mT/m per axis (a trust region), its box-constrained
//    quadratic solved by projected Gauss-Seidel;
//    (3) applies the first.
//  - The speed plan (eq (3) generalised, Predictive): at each path point the least of the
//    cruising speed V0, a curvature limit (the sphere moves v D between the moment it is seen and
//    the moment the next command ends, D = TrackingPeriod + TrackingLatency +
//    GradientUpdatePeriod; the chord of that arc departs by kappa (v D)^2 / 2 from the axis, kept
//    within half the corridor) and what the scanner can push against the local peak flow with
//    80 % of its per-axis limits once the weight is held; never below V0 / 10 (slower than that a
//    path is better called not navigable), nor below the speed at which the flow carries the
//    sphere on the axis when the scanner brakes with all it has (at peak flow); then the least
//    over the stretch D V0 ahead, so the sphere slows before a bend rather than in it; in
//    steady flow, not below a floor that lies within one delay's travel at its speed ahead.
#pragma once

#include "NavigationParts.h"

#include <memory>

namespace mrnav
{

/// The planned speed along a path, at peak flow.
struct SpeedPlan
{
  std::vector<double> Speed; ///< m/s at each path point: Predictive's plan, or the seed's eq (3)
  /// Per point, whether the scanner braking with all it has leaves the sphere faster than V0:
  /// there it is swept along, not navigated (Predictive's plan only).
  std::vector<bool> Swept;
};
SpeedPlan PlanSpeed(const NavigationPath& path, const PeriodicFlow& flow, const NavigationModel& model);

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

// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: the planned speed along a path (VTK-free, SI units).
//
// The speed plan (eq (3) generalised, Predictive): at each path point the least of the cruising
// speed V0, a curvature limit (the sphere moves v D between the moment it is seen and the moment
// the next command that sees it anew ends, D = ControlDelay in NavigationModel.h; the chord
// of that arc departs by kappa (v D)^2 / 2 from the axis, kept within half the corridor) and what
// the scanner can push against the local peak flow with 80 % of its per-axis limits once the
// weight is held; never below V0 / 10 (slower than that a path is better called not navigable),
// nor below the speed at which the flow carries the sphere on the axis when the scanner brakes
// with all it has (at peak flow); then the least over the stretch D V0 ahead, so the sphere slows
// before a bend rather than in it; in steady flow, not below a floor that lies within one delay's
// travel at its speed ahead. The other controllers plan the seed's eq (3).
#pragma once

#include "NavigationModel.h"

#include <vector>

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

} // namespace mrnav

// SPDX-License-Identifier: BSD-3-Clause
#include "SpeedPlan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <utility>

namespace mrnav
{
namespace
{
// The share of each axis's limit the speed plan may spend on pushing along the path: the rest
// stays for corrections across it.
constexpr double PlanBudget = 0.8;

// The bound on kappa |u - v| D in a bend (below). Braking against the flow u, the force points
// back along the tangent of where the controller believes the sphere is; an error ds of that
// belief along a bend of curvature kappa tilts it by kappa ds and pushes the sphere across the
// lumen at |u - v| kappa ds, which off the axis meets slower blood and grows the error further.
// Over the delay D in which nothing corrects it the push moves the sphere kappa |u - v| D ds
// across. Measured on the controller suite: of the bounds 1, 1.5, 2, 3, 4 and 8 on its seeds 1-3,
// 4 gave the most clean runs (below 3 the faster sphere lost more in the noise-free runs than
// it gained); against no bound on seeds 1-12 it took the clean share from 84.0 to 85.9 % of 2592
// runs, gaining most with 0.3 mm of tracking noise and at Tp 0.3 s.
constexpr double BrakingTurnBound = 4.0;

// How far off the axis, in standard deviations of the tracking noise, the blood must still carry
// a braked sphere on (below). Braked to v against a Poiseuille flow u0 on the axis, the sphere
// moves backwards wherever u0 (1 - (r/R)^2) < u0 - v, beyond r = R sqrt(v / u0). The controller
// steers by noisy positions, so the sphere strays as far from the axis as the noise reaches, and
// beyond that radius the brake drives it upstream and against the wall. So the plan brakes no
// further than to v = u0 (NoiseReach sigma / R)^2, the reach capped at the corridor. Measured on
// the controller suite's seeds 1-18 (steady flow, curved paths, Tp 0.2 s, 0.3 mm of noise): 58
// of 90 runs clean without it, 76 with a reach of 4 sigma, 83 with 6; but over all 3888 runs of
// those seeds 6 sigma gave 91.8 % clean against 93.1 % with 4 (docs/results.md: the controller suite).
constexpr double NoiseReach = 4.0;

// The range [low, high] of push f along the unit tangent t (N) for which f t - W (the push plus
// the force that holds the weight W) fits the per-axis force limits `limit`; empty when low > high.
std::pair<double, double> PushRange(const Vector3& t, const Vector3& weight, const Vector3& limit)
{
  double low = -std::numeric_limits<double>::infinity(), high = -low;
  for (int k = 0; k < 3; ++k)
  {
    if (std::abs(t[k]) < 1e-12)
    {
      if (std::abs(weight[k]) > limit[k])
      {
        return { 1.0, -1.0 };
      }
      continue;
    }
    double a = (weight[k] - limit[k]) / t[k], b = (weight[k] + limit[k]) / t[k];
    if (a > b)
    {
      std::swap(a, b);
    }
    low = std::max(low, a);
    high = std::min(high, b);
  }
  return { low, high };
}

// The speed along the path (m/s, signed) that a push f (N, signed along the tangent) holds in blood
// moving at `axial` along it: the slip at which the drag balances |f|.
double HeldSpeed(const NavigationModel& model, double axial, double push)
{
  const NavigationOptions& o = model.Options();
  const double slip = TerminalSlip(
    o.Drag, o.SeedDragCoefficient, o.BloodDensity, o.BloodViscosity, model.SphereRadius(), std::abs(push));
  return axial + (push >= 0.0 ? slip : -slip);
}
// Raises each speed to every floor that lies within one delay's travel at that floor's speed
// ahead: speed[i] >= floor[j] wherever s_j - floor[j] D <= s_i <= s_j. Braked below the speed at
// which the flow will sweep it on just ahead, the sphere sits at an unstable balance where the
// flow quickens along the path (the narrowing daughter of a bifurcation: a little ahead the
// faster flow sweeps it on, a little behind the same brake pushes it back). A sweep from the end
// with a heap of the floors still in reach, O(n log n).
void RaiseBeforeFloors(
  const NavigationPath& path, const std::vector<double>& floor, double delay, std::vector<double>& speed)
{
  std::priority_queue<std::pair<double, double>> reach; // (floor, the abscissa where its reach starts)
  for (std::size_t i = floor.size(); i-- > 0;)
  {
    const double s = path.AbscissaAt(i);
    if (floor[i] > 0.0)
    {
      reach.emplace(floor[i], s - floor[i] * delay);
    }
    while (!reach.empty() && reach.top().second > s)
    {
      reach.pop(); // out of reach here, and so everywhere before
    }
    if (!reach.empty())
    {
      speed[i] = std::max(speed[i], reach.top().first);
    }
  }
}
} // namespace

SpeedPlan PlanSpeed(const NavigationPath& path, const PeriodicFlow& flow, const NavigationModel& model)
{
  const NavigationOptions& o = model.Options();
  const std::size_t n = path.NumberOfPoints();
  SpeedPlan plan{ std::vector<double>(n), std::vector<bool>(n, false) };
  if (o.Controller != ControllerMode::Predictive)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      plan.Speed[i] = model.SeedSetpointSpeed(path.CurvatureAt(i));
    }
    return plan;
  }
  const double delay = ControlDelay(o);
  const double slowest = 0.1 * o.V0;
  std::vector<double> speed(n), forced(n, 0.0); // the plan without its floors; the floors
  for (std::size_t i = 0; i < n; ++i)
  {
    double v = o.V0;
    const double kappa = path.CurvatureAt(i);
    const double axial = model.AxialVelocity(flow.Peak() * path.FlowShareAt(i), path.RadiusAt(i));
    if (kappa > 0.0)
    {
      v = std::min(v, std::sqrt(std::max(0.0, model.Corridor(path.RadiusAt(i))) / kappa) / delay);
      forced[i] = axial - BrakingTurnBound / (kappa * delay);
    }
    const double R = path.RadiusAt(i);
    const double reach = std::min(NoiseReach * o.TrackingNoise, std::max(0.0, model.Corridor(R)));
    forced[i] = std::max(forced[i], model.AxialSlowdown(flow.Peak() * path.FlowShareAt(i), R, reach));
    if (model.Moment() > 0.0)
    {
      auto range = PushRange(path.TangentAt(i), model.Weight(), PlanBudget * model.Moment() * o.MaxGradient);
      if (range.first > range.second)
      {
        range = PushRange(path.TangentAt(i), model.Weight(), model.Moment() * o.MaxGradient);
      }
      if (range.first <= range.second)
      {
        v = std::min(v, HeldSpeed(model, axial, range.second));
        const double braked = HeldSpeed(model, axial, range.first); // the flow's speed at full braking
        forced[i] = std::max(forced[i], braked);
        plan.Swept[i] = braked > o.V0 * (1.0 + 1e-9);
      }
    }
    speed[i] = v;
  }
  // Slow down before what lies within reach of one delay ahead.
  const double reach = o.V0 * delay;
  for (std::size_t i = 0; i < n; ++i)
  {
    double v = speed[i];
    for (std::size_t j = i + 1; j < n && path.AbscissaAt(j) - path.AbscissaAt(i) <= reach; ++j)
    {
      v = std::min(v, speed[j]);
    }
    plan.Speed[i] = std::max({ v, forced[i], slowest });
  }
  // Only in steady flow: in pulsatile flow the floors, taken at the peak, hold in systole alone,
  // and raising the speed before them lost clean runs in the benchmark suite (seeds 1-3: 84 to
  // 72 %; in steady flow it gained on each of the 18 seeds' sets).
  if (flow.Steady())
  {
    RaiseBeforeFloors(path, forced, delay, plan.Speed);
  }
  return plan;
}

} // namespace mrnav

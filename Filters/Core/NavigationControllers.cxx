// SPDX-License-Identifier: BSD-3-Clause
#include "NavigationControllers.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace mrnav
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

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
  const double delay = o.TrackingPeriod + o.TrackingLatency + o.GradientUpdatePeriod;
  const double slowest = 0.1 * o.V0;
  std::vector<double> speed(n), forced(n, 0.0); // the plan without its floors; the floors
  for (std::size_t i = 0; i < n; ++i)
  {
    double v = o.V0;
    const double kappa = path.CurvatureAt(i);
    const double axial = model.AxialVelocity(flow.Peak(), path.RadiusAt(i));
    if (kappa > 0.0)
    {
      v = std::min(v, std::sqrt(std::max(0.0, model.Corridor(path.RadiusAt(i))) / kappa) / delay);
      forced[i] = axial - BrakingTurnBound / (kappa * delay);
    }
    const double R = path.RadiusAt(i);
    const double reach = std::min(NoiseReach * o.TrackingNoise, std::max(0.0, model.Corridor(R)));
    forced[i] = std::max(forced[i], model.AxialSlowdown(flow.Peak(), R, reach));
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

namespace
{
class OpenLoopController final : public NavigationController
{
public:
  explicit OpenLoopController(const Vector3& gradient)
    : Gradient(gradient)
  {
  }
  Vector3 Command(double, const TrackedPosition&) override { return this->Gradient; }

private:
  Vector3 Gradient;
};

class SeedPIDController final : public NavigationController
{
public:
  SeedPIDController(
    const NavigationPath& path, const PeriodicFlow& flow, const NavigationModel& model, double updateInterval)
    : Path(path)
    , Flow(flow)
    , Model(model)
    , Interval(updateInterval)
    , Stokes(6.0 * Pi * model.Options().BloodViscosity * model.SphereRadius())
  {
  }

  Vector3 Command(double t, const TrackedPosition& seen) override
  {
    const NavigationOptions& o = this->Model.Options();
    const Vector3 measured = seen.Valid ? seen.Position : this->Path.PointAt(0);
    const NavigationPath::Location target = this->Path.Locate(measured, this->Hint);
    this->Hint = target.Segment;
    this->Setpoint = this->Model.SeedSetpointSpeed(target.Curvature) * target.Tangent;
    const Vector3 error = seen.Velocity - this->Setpoint + o.Kr * (measured - target.Point);
    if (this->First)
    {
      this->PreviousError = error; // no derivative kick at start-up
      this->First = false;
    }
    const Vector3 proportional = -o.Kp * error;
    const Vector3 candidateIntegral = this->Integral - error * this->Interval * o.Ki;
    const Vector3 derivative = -o.Kd * (error - this->PreviousError) / this->Interval;
    this->PreviousError = error;
    const Vector3 w = this->Model.BloodVelocity(this->Flow.At(t), target, measured) - this->Setpoint;
    const Vector3 feedforward = -this->Model.Drag(w, target.Radius) - this->Model.Weight();
    const Vector3 force = this->Stokes * (proportional + candidateIntegral + derivative) + feedforward;
    const double moment = this->Model.Moment();
    const Vector3 wanted = moment > 0.0 ? Vector3(force / moment) : Vector3::Zero(); // seed eq (12)
    for (int axis = 0; axis < 3; ++axis)
    {
      const bool saturated = std::abs(wanted[axis]) > o.MaxGradient[axis];
      // Conditional integration: no wind-up while this axis is saturated.
      if (!saturated ||
        std::signbit(candidateIntegral[axis] - this->Integral[axis]) != std::signbit(wanted[axis]))
      {
        this->Integral[axis] = candidateIntegral[axis];
      }
    }
    return wanted.cwiseMax(-o.MaxGradient).cwiseMin(o.MaxGradient);
  }

private:
  const NavigationPath& Path;
  const PeriodicFlow& Flow;
  const NavigationModel& Model;
  double Interval, Stokes;
  Vector3 Integral = Vector3::Zero(), PreviousError = Vector3::Zero();
  bool First = true;
  std::size_t Hint = 0;
};

class PredictiveController final : public NavigationController
{
public:
  PredictiveController(const NavigationPath& path, const PeriodicFlow& flow, const NavigationModel& model,
    double updateInterval, double pushInterval)
    : Path(path)
    , Flow(flow)
    , Model(model)
    , Speeds(PlanSpeed(path, flow, model).Speed)
    , Interval(updateInterval)
    , Push(pushInterval)
  {
    const NavigationOptions& o = model.Options();
    // Sub-steps of at most 10 ms: the sphere's velocity relaxes in 10-50 ms, and the drag is
    // integrated implicitly, so the roll-outs are stable and close at a fraction of the cost.
    this->SubSteps = std::max(SamplesPerPeriod, static_cast<int>(std::ceil(updateInterval / 1e-2)));
    this->SubSteps = (this->SubSteps + SamplesPerPeriod - 1) / SamplesPerPeriod * SamplesPerPeriod;
    this->Horizon =
      std::clamp(static_cast<int>(std::lround(o.PredictionHorizon / updateInterval)), 1, MaxHorizon);
    this->Keep = o.TrackingLatency + 2.0 * o.TrackingPeriod + 2.0 * updateInterval; // History's span (s)
    this->Base.resize(this->Horizon * SamplesPerPeriod);
    this->J.resize(3 * this->Horizon * SamplesPerPeriod, 3 * this->Horizon);
    this->Q.resize(3 * this->Horizon, 3 * this->Horizon);
    this->B.resize(3 * this->Horizon);
  }

  Vector3 Command(double t, const TrackedPosition& seen) override
  {
    if (!this->Started)
    {
      this->Now = State{ seen.Valid ? seen.Position : this->Path.PointAt(0), Vector3::Zero(), 0 };
      this->History.emplace_back(t, this->Now.X);
      this->Started = true;
    }
    else if (seen.Valid && seen.Time > this->LastSeen)
    {
      this->Correct(seen);
    }
    if (seen.Valid)
    {
      this->LastSeen = seen.Time;
    }

    // The reference: the path ahead at the planned speed, sampled SamplesPerPeriod per period.
    NavigationPath::Location here = this->Path.Locate(this->Now.X, this->Now.Hint);
    const int samples = this->Horizon * SamplesPerPeriod;
    const double spacing = this->Interval / SamplesPerPeriod;
    std::vector<NavigationPath::Location> reference(samples);
    double s = here.Abscissa;
    std::size_t hint = here.Segment;
    // Off the axis, the reference returns to it with a time constant of 1.5 update periods rather
    // than at once: a correction within one period would pass the tracker's noise straight to the
    // gradients. Three periods (as before) were slower than the errors grow at Tp 0.2-0.3 s: on
    // the controller suite's seeds 1-18, 88.7 % of the runs clean against 90.1 % now, at steady
    // flow, curved and Tp 0.2 s 227 against 232 of 270 (docs/results.md: the controller suite).
    Vector3 offset = this->Now.X - here.Point;
    offset -= offset.dot(here.Tangent) * here.Tangent;
    const double returnTime = 1.5 * this->Interval;
    for (int j = 0; j < samples; ++j)
    {
      s += this->SpeedAt(s, hint) * spacing;
      reference[j] = this->Path.At(s, hint);
      hint = reference[j].Segment;
      const Vector3& tangent = reference[j].Tangent;
      reference[j].Point +=
        (offset - offset.dot(tangent) * tangent) * std::exp(-(j + 1) * spacing / returnTime);
    }
    this->Setpoint = this->SpeedAt(here.Abscissa, here.Segment) * here.Tangent;

    // Warm start from the previous plan, moved on by one period (or, at first, the feedforward
    // that holds the planned velocity against the flow and the weight).
    if (this->Plan.empty())
    {
      const Vector3 u = this->Model.BloodVelocity(this->Flow.At(t), here, this->Now.X);
      const Vector3 hold = -this->Model.Drag(u - this->Setpoint, here.Radius) - this->Model.Weight();
      const double pushing = this->Push / this->Interval * this->Model.Moment();
      const Vector3 g = pushing > 0.0 ? Vector3(hold / pushing) : Vector3::Zero();
      this->Plan.assign(this->Horizon, this->Clamp(g));
    }
    else
    {
      std::rotate(this->Plan.begin(), this->Plan.begin() + 1, this->Plan.end());
      this->Plan.back() = this->Plan[this->Horizon > 1 ? this->Horizon - 2 : 0];
    }
    for (int step = 0; step < this->Model.Options().PlanIterations; ++step)
    {
      if (this->Optimise(t, reference) < 1e-6) // T/m: the plan has converged
      {
        break;
      }
    }
    const Vector3 command = this->Plan.front();

    // Predict where this command takes the sphere by the next update, remembering the way.
    this->Now = this->Roll(this->Now, t, &command, 1, nullptr, true);
    while (!this->History.empty() && this->History.front().first < t - this->Keep)
    {
      this->History.pop_front();
    }
    return command;
  }

private:
  static constexpr int SamplesPerPeriod = 4;
  // The prediction of the sphere itself (Roll with `remember`) takes sub-steps half the
  // optimiser's: at 10 ms the implicit drag lags the sphere's 20 ms relaxation. On a helix in
  // 0.86 ml/s (Tp 0.2 s, no noise) that prediction drifted 0.13-0.81 mm from the sphere in each
  // tracking period and the run stuck at the wall; at 5 ms it drifts 0.08-0.45 mm and arrives
  // (at 1 ms 0.01-0.13 mm, but the controller then cost 0.84 of SeedPID's steps per second
  // against 0.92, for the same clean share on the controller suite).
  static constexpr int PredictionRefinement = 2;
  static constexpr int MaxHorizon = 20; // periods (ValidateNavigationOptions)
  // T/m: how far one update may move each command of the plan. The linearised model holds near
  // the previous plan only: on the bundled phantom at 443 mT/m (steady flow, Tp 0.2 s) unbounded
  // steps touched the wall 20 times on line 0, bounded ones 5; 10 mT/m was too slow to brake
  // where the lumen narrows and the flow speeds up (47 contacts on line 1). The benchmark suite
  // at 40 mT/m is the same with or without it.
  static constexpr double TrustRadius = 0.040;
  struct State
  {
    Vector3 X, V;
    std::size_t Hint;
  };

  Vector3 Clamp(const Vector3& g) const
  {
    const Vector3& limit = this->Model.Options().MaxGradient;
    return g.cwiseMax(-limit).cwiseMin(limit);
  }

  double SpeedAt(double s, std::size_t hint) const
  {
    const NavigationPath::Location l = this->Path.At(s, hint);
    const double t = (s - this->Path.AbscissaAt(l.Segment)) /
      (this->Path.AbscissaAt(l.Segment + 1) - this->Path.AbscissaAt(l.Segment));
    return this->Speeds[l.Segment] +
      std::clamp(t, 0.0, 1.0) * (this->Speeds[l.Segment + 1] - this->Speeds[l.Segment]);
  }

  // Moves the prediction onto a tracked position at the time it was sampled, and every later
  // predicted position with it (the roll-out from there under the commands since).
  void Correct(const TrackedPosition& seen)
  {
    Vector3 predicted = this->History.front().second;
    for (std::size_t k = 1; k < this->History.size(); ++k)
    {
      const auto& a = this->History[k - 1];
      const auto& b = this->History[k];
      if (b.first >= seen.Time)
      {
        const double f = std::clamp((seen.Time - a.first) / (b.first - a.first), 0.0, 1.0);
        predicted = a.second + f * (b.second - a.second);
        break;
      }
      predicted = b.second;
    }
    const Vector3 shift = seen.Position - predicted;
    for (auto& entry : this->History)
    {
      if (entry.first >= seen.Time)
      {
        entry.second += shift;
      }
    }
    this->Now.X += shift;
    NavigationPath::Location here = this->Path.Locate(this->Now.X, this->Now.Hint);
    this->Model.ConstrainToLumen(this->Path, this->Now.X, this->Now.V, here);
    this->Now.Hint = here.Segment;
  }

  // Integrates the model from state `s` at time t over `periods` update periods under
  // `commands` (one per period, pushing only during the first Push seconds of each), writing the
  // positions at the SamplesPerPeriod sample times of each period to `samples` (if given).
  // `remember`: the prediction of the sphere itself, inside the lumen and kept in History.
  // Otherwise the roll-out is the optimiser's: it passes through the wall (so that a sphere
  // pressed against it still shows which way the gradient moves it), meeting there the blood of
  // the nearest place inside the lumen it can reach (not the still fluid beyond the wall, where a
  // sphere braked against the flow would seem to shoot upstream), and, with `sensitivity`,
  // carries the derivatives of the samples by the commands along, one row triple per sample: the
  // tangent model, the drag linearised about the slip (its secant across it, its slope along it)
  // and the blood turning with the path as the sphere moves along it. The blood's change across
  // the lumen is left out: with it the suite's clean share fell from 81 % to 62 %.
  State Roll(State s, double t, const Vector3* commands, int periods, Vector3* samples, bool remember,
    Eigen::MatrixXd* sensitivity = nullptr)
  {
    const int subSteps = remember ? PredictionRefinement * this->SubSteps : this->SubSteps;
    const double h = this->Interval / subSteps;
    const double inverseMass = 1.0 / this->Model.Inertia();
    const int stride = subSteps / SamplesPerPeriod;
    NavigationPath::Location here = this->Path.Locate(s.X, s.Hint);
    Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 3 * MaxHorizon> dx, dv;
    if (sensitivity)
    {
      dx.setZero(3, 3 * periods);
      dv.setZero(3, 3 * periods);
    }
    int sample = 0;
    for (int p = 0; p < periods; ++p)
    {
      const Vector3 pushing = this->Model.Moment() * commands[p];
      for (int k = 0; k < subSteps; ++k)
      {
        // The share of this sub-step within the push window: the mean force over it.
        const double share = std::clamp((this->Push - k * h) / h, 0.0, 1.0);
        const double time = t + (p * subSteps + k) * h;
        Vector3 inLumen = s.X; // where the optimiser's sphere meets the blood (below)
        if (!remember)
        {
          const Vector3 offset = this->Path.AxisOffset(here, s.X);
          const double r = offset.norm(), limit = here.Radius - this->Model.SphereRadius();
          if (r > limit && limit > 0.0)
          {
            inLumen -= (r - limit) / r * offset;
          }
        }
        const Vector3 u = this->Model.BloodVelocity(this->Flow.At(time), here, inLumen);
        const Vector3 w = u - s.V;
        const double slip = w.norm();
        // The drag linearised about the current slip (its secant), taken implicitly.
        const double c = this->Model.DragCoefficient(slip, here.Radius);
        const double a = 1.0 + h * c * inverseMass;
        s.V = (s.V + h * inverseMass * (c * u + share * pushing + this->Model.Weight())) / a;
        s.X += h * s.V;
        if (sensitivity)
        {
          // dv' = M^-1 (dv + h/m share moment dG), M = a I + b w^ w^T (Sherman-Morrison).
          const double slope = slip > 1e-9
            ? (this->Model.DragCoefficient(1.001 * slip, here.Radius) * 1.001 - c) / 0.001
            : c; // d(c |w|) / d|w| by a forward difference
          const double b = h * (slope - c) * inverseMass;
          dv.middleCols<3>(3 * p).diagonal().array() += h * inverseMass * share * this->Model.Moment();
          // The blood turns with the path as the sphere moves along it: d(drag) = D du with
          // du = turn dx, D = c I + (slope - c) w^ w^T.
          const Eigen::Matrix3d turn =
            this->Model.BloodVelocityTurn(here, this->Path.NormalAt(here.Segment), u);
          const Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, 3 * MaxHorizon> du = turn * dx;
          dv += (h * inverseMass * c) * du;
          if (slip > 1e-9)
          {
            const Vector3 direction = w / slip;
            dv += (h * inverseMass * (slope - c)) * direction * (direction.transpose() * du);
            dv -= (b / (a + b)) * direction * (direction.transpose() * dv);
          }
          dv /= a;
          dx += h * dv;
        }
        if (remember)
        {
          this->Model.ConstrainToLumen(this->Path, s.X, s.V, here);
          this->History.emplace_back(time + h, s.X);
        }
        else
        {
          here = this->Path.Locate(s.X, here.Segment);
        }
        if ((k + 1) % stride == 0)
        {
          if (samples)
          {
            samples[sample] = s.X;
          }
          if (sensitivity)
          {
            sensitivity->middleRows<3>(3 * sample).leftCols(3 * periods) = dx;
          }
          ++sample;
        }
      }
      t += this->Interval;
    }
    s.Hint = here.Segment;
    return s;
  }

  // One Gauss-Newton step of the box-constrained least squares on the plan; returns how far it
  // moved the plan (T/m, the largest change of any command).
  double Optimise(double t, const std::vector<NavigationPath::Location>& reference)
  {
    const int H = this->Horizon, n = 3 * H, samples = H * SamplesPerPeriod;
    const Vector3& limit = this->Model.Options().MaxGradient;
    this->Roll(this->Now, t, this->Plan.data(), H, this->Base.data(), false, &this->J);
    // Cost: the offset from the reference point, across the path in full and along it at a
    // tenth (falling behind is cheaper than leaving the axis).
    this->Q.setZero();
    this->B.setZero();
    for (int j = 0; j < samples; ++j)
    {
      const Vector3& tangent = reference[j].Tangent;
      const Eigen::Matrix3d W = Eigen::Matrix3d::Identity() - 0.9 * tangent * tangent.transpose();
      const auto Jj = this->J.middleRows<3>(3 * j);
      this->Q.noalias() += Jj.transpose() * W * Jj;
      this->B.noalias() += Jj.transpose() * (W * (this->Base[j] - reference[j].Point));
    }
    this->Q.diagonal().array() += 1e-6 * this->Q.diagonal().mean() + 1e-30;
    // Projected Gauss-Seidel on the step within the box and the trust region.
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3 * MaxHorizon> step = Eigen::VectorXd::Zero(n);
    // Until no command moves by more than 1e-9 T/m (a millionth of a mT/m): a few sweeps, where
    // a fixed thirty took a fifth of the simulator's time.
    for (int sweep = 0; sweep < 30; ++sweep)
    {
      double moved = 0.0;
      for (int i = 0; i < n; ++i)
      {
        const double g = this->Plan[i / 3][i % 3];
        const double residual = this->B[i] + this->Q.row(i).dot(step) - this->Q(i, i) * step[i];
        const double next = std::clamp(-residual / this->Q(i, i), std::max(-limit[i % 3] - g, -TrustRadius),
          std::min(limit[i % 3] - g, TrustRadius));
        moved = std::max(moved, std::abs(next - step[i]));
        step[i] = next;
      }
      if (moved < 1e-9)
      {
        break;
      }
    }
    double moved = 0.0;
    for (int p = 0; p < H; ++p)
    {
      const Vector3 next = this->Clamp(this->Plan[p] + step.segment<3>(3 * p));
      moved = std::max(moved, (next - this->Plan[p]).cwiseAbs().maxCoeff());
      this->Plan[p] = next;
    }
    return moved;
  }

  const NavigationPath& Path;
  const PeriodicFlow& Flow;
  const NavigationModel& Model;
  std::vector<double> Speeds;
  double Interval, Push, Keep = 0.0, LastSeen = -1.0;
  int SubSteps = 4, Horizon = 1;
  bool Started = false;
  State Now{ Vector3::Zero(), Vector3::Zero(), 0 };
  std::deque<std::pair<double, Vector3>> History; ///< the model's past positions (s, m)
  std::vector<Vector3> Plan;                      ///< T/m for each period of the horizon
  std::vector<Vector3> Base;                      ///< the samples of the plan's roll-out
  Eigen::MatrixXd J, Q;                           ///< their sensitivities; the quadratic's matrix
  Eigen::VectorXd B;                              ///< and its linear term
};
} // namespace

std::unique_ptr<NavigationController> MakeController(const NavigationPath& path, const PeriodicFlow& flow,
  const NavigationModel& model, double updateInterval, double pushInterval)
{
  switch (model.Options().Controller)
  {
    case ControllerMode::OpenLoop:
      return std::make_unique<OpenLoopController>(model.Options().ConstantGradient);
    case ControllerMode::SeedPID:
      return std::make_unique<SeedPIDController>(path, flow, model, updateInterval);
    default:
      return std::make_unique<PredictiveController>(path, flow, model, updateInterval, pushInterval);
  }
}

} // namespace mrnav

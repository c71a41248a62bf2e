// SPDX-License-Identifier: BSD-3-Clause
#include "PredictiveController.h"

#include "SpeedPlan.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <utility>
#include <vector>

namespace mrnav
{
namespace
{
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
    this->Steps = o.PlanIterations > 0 ? o.PlanIterations : (flow.Steady() ? 1 : PulsatileSteps);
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
    for (int step = 0; step < this->Steps; ++step)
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
  // Gauss-Newton steps per update in pulsatile flow (PlanIterations 0). Chosen on the controller
  // suite's seeds 1-3 (1, 3, 4 and 8 steps: 90.7, 93.5, 93.8 and 93.8 % of the main runs clean);
  // in steady flow more than one lost runs, so one is kept there.
  static constexpr int PulsatileSteps = 4;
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
          const double r = offset.norm(), limit = this->Model.LumenLimit(here.Radius);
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
  int SubSteps = 4, Horizon = 1, Steps = 1;
  bool Started = false;
  State Now{ Vector3::Zero(), Vector3::Zero(), 0 };
  std::deque<std::pair<double, Vector3>> History; ///< the model's past positions (s, m)
  std::vector<Vector3> Plan;                      ///< T/m for each period of the horizon
  std::vector<Vector3> Base;                      ///< the samples of the plan's roll-out
  Eigen::MatrixXd J, Q;                           ///< their sensitivities; the quadratic's matrix
  Eigen::VectorXd B;                              ///< and its linear term
};
} // namespace

std::unique_ptr<NavigationController> MakePredictiveController(const NavigationPath& path,
  const PeriodicFlow& flow, const NavigationModel& model, double updateInterval, double pushInterval)
{
  return std::make_unique<PredictiveController>(path, flow, model, updateInterval, pushInterval);
}

} // namespace mrnav

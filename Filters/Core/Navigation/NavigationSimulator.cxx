// SPDX-License-Identifier: BSD-3-Clause
#include "NavigationSimulator.h"
#include "SpeedPlan.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace mrnav
{

const char* EndReasonName(EndReason reason)
{
  switch (reason)
  {
    case EndReason::Reached:
      return "Reached";
    case EndReason::MaxTime:
      return "MaxTime";
    case EndReason::Stalled:
      return "Stalled";
    case EndReason::DoesNotFit:
      return "DoesNotFit";
    default:
      return "CannotLevitate";
  }
}

std::vector<NavigabilityPoint> AssessNavigability(
  const NavigationPath& path, const PeriodicFlow& flow, const NavigationOptions& o)
{
  ValidateNavigationOptions(o, path);
  const PeriodicFlow scaled = flow.Scaled(o.FlowFraction);
  const NavigationModel model(o);
  const SpeedPlan plan = PlanSpeed(path, scaled, model);
  const double toGradient = model.Moment() > 0.0 ? 1.0 / model.Moment() : 0.0;
  const bool levitates = model.CanLevitate(o.MaxGradient);
  std::vector<NavigabilityPoint> points(path.NumberOfPoints());
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    NavigabilityPoint& p = points[i];
    const double R = path.RadiusAt(i);
    const Vector3 tangent = path.TangentAt(i);
    p.SetpointSpeed = plan.Speed[i];
    const double axial = model.AxialVelocity(scaled.Peak() * path.FlowShareAt(i), R);
    p.PeakFlowVelocity = std::abs(axial);
    const Vector3 drag = model.Drag((axial - p.SetpointSpeed) * tangent, R);
    const Vector3 centripetal =
      model.Inertia() * p.SetpointSpeed * p.SetpointSpeed * path.CurvatureAt(i) * path.NormalAt(i);
    p.LevitationGradient = model.LevitationGradient();
    p.HoldingGradient = drag.norm() * toGradient;
    p.CurvatureGradient = centripetal.norm() * toGradient;
    p.RequiredGradient = (centripetal - drag - model.Weight()) * toGradient;
    p.Margin = (o.MaxGradient - p.RequiredGradient.cwiseAbs()).minCoeff();
    // Where the flow sweeps the sphere along however hard the scanner brakes, it is not navigated.
    p.Swept = plan.Swept[i];
    p.Navigable = model.Moment() > 0.0 && levitates && !p.Swept && p.Margin >= 0.0;
    p.Abscissa = path.AbscissaAt(i);
    p.CorridorRadius = model.Corridor(R);
    p.MaxSphereRadius = R - o.SafetyMargin;
  }
  return points;
}

namespace
{
bool NavigableEverywhere(const std::vector<NavigabilityPoint>& map)
{
  return std::all_of(map.begin(), map.end(), [](const NavigabilityPoint& p) { return p.Navigable; });
}
} // namespace

NavigabilityRequirements AssessRequirements(
  const NavigationPath& path, const PeriodicFlow& flow, const NavigationOptions& o)
{
  NavigabilityRequirements r;
  r.LargestSphereRadius = std::numeric_limits<double>::infinity();
  double needed = 0.0; // the largest per-axis need at the planned speeds
  for (const NavigabilityPoint& p : AssessNavigability(path, flow, o))
  {
    needed = std::max(needed, p.RequiredGradient.cwiseAbs().maxCoeff());
    r.LargestSphereRadius = std::min(r.LargestSphereRadius, p.MaxSphereRadius);
  }
  if (!(o.Sphere.MagneticMoment() > 0.0))
  {
    r.RequiredMaxGradient = std::numeric_limits<double>::infinity();
    r.PointRequiredMaxGradient.assign(path.NumberOfPoints(), r.RequiredMaxGradient);
    return r; // no gradient moves it, nor does any flow
  }
  // The planned speeds depend on the limit (a weaker scanner plans slower), so the smallest
  // navigable limit is found by bisection, from the need at the current plan.
  auto mapAt = [&](double limit)
  {
    NavigationOptions trial = o;
    trial.MaxGradient = Vector3::Constant(limit);
    return AssessNavigability(path, flow, trial);
  };
  auto navigableAt = [&](double limit) { return NavigableEverywhere(mapAt(limit)); };
  double high = std::max(needed, 1e-6);
  bool enough = navigableAt(high);
  for (int k = 0; k < 60 && !enough; ++k)
  {
    high *= 2.0;
    enough = navigableAt(high);
  }
  if (!enough)
  {
    high = std::numeric_limits<double>::infinity(); // no gradient suffices: report it, do not bisect
  }
  double low = 0.0;
  while (std::isfinite(high) && high - low > 1e-4 * high)
  {
    const double middle = 0.5 * (low + high);
    (navigableAt(middle) ? high : low) = middle;
  }
  r.RequiredMaxGradient = high;
  // Point by point, the first limit of a 5 % scale up to the whole path's at which it is navigable.
  r.PointRequiredMaxGradient.assign(path.NumberOfPoints(), high);
  std::vector<bool> found(path.NumberOfPoints(), false);
  for (double limit = std::min(1e-4, high); std::isfinite(high) && limit < high; limit *= 1.05)
  {
    const auto map = mapAt(limit);
    for (std::size_t i = 0; i < map.size(); ++i)
    {
      if (!found[i] && map[i].Navigable)
      {
        found[i] = true;
        r.PointRequiredMaxGradient[i] = limit;
      }
    }
  }
  // Less flow is not always easier (the sphere also drags against still blood), so the fractions
  // are scanned from the full flow down, then the first navigable one refined by bisection.
  auto navigable = [&](double fraction)
  {
    NavigationOptions trial = o;
    trial.FlowFraction = fraction;
    return NavigableEverywhere(AssessNavigability(path, flow, trial));
  };
  r.RequiredFlowFraction = navigable(1.0) ? 1.0 : 0.0;
  for (int k = 99; r.RequiredFlowFraction == 0.0 && k >= 0; --k)
  {
    if (navigable(k / 100.0))
    {
      double lowFraction = k / 100.0, highFraction = (k + 1) / 100.0;
      while (highFraction - lowFraction > 1e-4)
      {
        const double middle = 0.5 * (lowFraction + highFraction);
        (navigable(middle) ? lowFraction : highFraction) = middle;
      }
      r.RequiredFlowFraction = lowFraction;
    }
  }
  return r;
}

namespace
{
// The run's samples, corridor violations and error statistics.
class Recorder
{
public:
  Recorder(NavigationResult& result, int every, long long maxSteps)
    : Result(result)
    , Output{ every, 1 % every } // fires after each `every` steps
  {
    result.Samples.reserve(static_cast<std::size_t>(std::min(maxSteps / every, 100000LL)) + 3);
  }
  /// One step's corridor clearance and squared distance from the path (m, m^2).
  void Step(double clearance, double squaredError, double t, double abscissa)
  {
    if (clearance < 0.0 && !this->InViolation)
    {
      this->Result.Violations.push_back({ t, abscissa });
    }
    this->InViolation = clearance < 0.0;
    this->SquaredErrorSum += squaredError;
    ++this->ErrorSamples;
    this->LargestSquaredError = std::max(this->LargestSquaredError, squaredError);
  }
  bool Due() { return this->Output.Tick(); }
  void Keep(const NavigationSample& sample) { this->Result.Samples.push_back(sample); }
  void Close()
  {
    this->Result.RMSError = this->ErrorSamples ? std::sqrt(this->SquaredErrorSum / this->ErrorSamples) : 0.0;
    this->Result.MaxError = std::sqrt(this->LargestSquaredError);
  }

private:
  NavigationResult& Result;
  Clock Output;
  bool InViolation = false;
  double SquaredErrorSum = 0.0, LargestSquaredError = 0.0;
  long long ErrorSamples = 0;
};
} // namespace

double ReleaseTime(const PeriodicFlow& flow, const NavigationOptions& o)
{
  return o.Release == ReleaseTiming::AfterSystolicPeak ? flow.TimeAfterPeak(o.ReleasePhase) : 0.0;
}

NavigationResult SimulateNavigation(const NavigationPath& path, const PeriodicFlow& flow,
  const NavigationOptions& o, const std::function<void(double)>& progress)
{
  return SimulateNavigation(
    path, flow, o,
    [&](const PeriodicFlow& scaled, const NavigationModel& model, double updateInterval, double pushInterval)
    { return MakeController(path, scaled, model, updateInterval, pushInterval); },
    progress);
}

NavigationResult SimulateNavigation(const NavigationPath& path, const PeriodicFlow& fullFlow,
  const NavigationOptions& o, const ControllerFactory& makeController,
  const std::function<void(double)>& progress)
{
  ValidateNavigationOptions(o, path);
  const PeriodicFlow flow = fullFlow.Scaled(o.FlowFraction);
  NavigationResult result;
  const NavigationModel model(o);
  const double Rs = model.SphereRadius();
  const double dt = o.TimeStep;

  // Levitation: the scanner must at least hold the net weight along gravity.
  if (!model.CanLevitate(o.MaxGradient) && model.Moment() > 0.0)
  {
    result.Reason = EndReason::CannotLevitate;
    result.Explanation = model.LevitationShortfall(o.MaxGradient);
    NavigationSample start;
    start.Position = path.PointAt(0);
    result.Samples.push_back(start);
    return result;
  }

  // The catheter holds the sphere until the release; the wait counts in MaxTime and the time to target.
  const double release = ReleaseTime(flow, o);
  const long long maxSteps = std::max(1LL, static_cast<long long>(std::ceil((o.MaxTime - release) / dt)));
  const long long trackingEvery = std::max(1LL, std::llround(o.TrackingPeriod / dt));
  const long long updateEvery = std::max(1LL, std::llround(o.GradientUpdatePeriod / dt));
  const long long pushSteps = std::max(1LL, std::llround(o.PropulsionDutyCycle * updateEvery));
  // The periods as the step grid realises them (a period need not be a whole number of steps).
  Tracker tracker(o, trackingEvery * dt);
  GradientRamp ramp(o, dt);
  const std::unique_ptr<NavigationController> controller =
    makeController(flow, model, updateEvery * dt, pushSteps * dt);
  Recorder recorder(result, o.OutputEvery, maxSteps);

  Vector3 x = path.PointAt(0), v = Vector3::Zero(), command = Vector3::Zero();
  NavigationPath::Location here = path.Locate(x, 0);
  NavigationSample start;
  start.Position = x;
  start.CorridorClearance = model.Corridor(here.Radius);
  recorder.Keep(start);
  if (release > 0.0)
  {
    start.Time = release;
    recorder.Keep(start);
  }

  double best = 0.0, bestTime = release;
  bool inContact = false;
  Clock trackingClock{ trackingEvery }, updateClock{ updateEvery },
    progressClock{ std::max(1LL, maxSteps / 100) };
  long long step = 0;
  for (;; ++step)
  {
    const double t = release + step * dt;
    const long long intoUpdate = updateClock.Phase;
    const bool sample = trackingClock.Tick(), update = updateClock.Tick();
    tracker.Advance(sample, t, dt, x);
    if (update)
    {
      command = controller->Command(t, tracker.Latest()).cwiseMax(-o.MaxGradient).cwiseMin(o.MaxGradient);
    }
    // The gradient ramps towards the command (zero while imaging), limited by the slew rate.
    const Vector3& gradient = ramp.Advance(intoUpdate < pushSteps ? command : Vector3::Zero(), t);

    // Forces and one semi-implicit Euler step.
    const Vector3 u = model.BloodVelocity(flow.At(t), here, x);
    const Vector3 dragForce = model.Drag(u - v, here.Radius);
    v += model.Acceleration(dragForce, gradient) * dt;
    x += v * dt;
    const NavigationModel::WallContact wall = model.ConstrainToLumen(path, x, v, here);
    if (wall.Touching && !inContact)
    {
      ++result.WallContacts;
    }
    inContact = wall.Touching;
    const double clearance = model.Corridor(here.Radius) - std::min(wall.Offset, wall.Limit);
    const double squaredError = (x - here.Point).squaredNorm();
    recorder.Step(clearance, squaredError, t, here.Abscissa);

    // Progress and the end of the run.
    if (here.Abscissa > best + 1e-4)
    {
      best = here.Abscissa;
      bestTime = t;
    }
    const bool reached = here.Abscissa >= path.Length() - Rs;
    const bool stalled = t - bestTime > o.StallTime;
    const bool timeUp = step + 1 >= maxSteps;
    if (recorder.Due() || reached || stalled || timeUp)
    {
      NavigationSample s;
      s.Time = t + dt;
      s.Abscissa = here.Abscissa;
      s.Position = x;
      s.Velocity = v;
      s.SetpointVelocity = controller->SetpointVelocity();
      s.PositionError = std::sqrt(squaredError);
      s.Gradient = gradient;
      s.MagneticForce = model.Moment() * gradient;
      s.DragForce = dragForce;
      s.FlowVelocity = u;
      s.Reynolds = model.Reynolds((u - v).norm());
      s.CorridorClearance = clearance;
      s.WallContact = wall.Touching;
      recorder.Keep(s);
    }
    if (progressClock.Tick() && progress)
    {
      progress(static_cast<double>(step) / maxSteps);
    }
    if (reached || stalled || timeUp)
    {
      result.Reached = reached;
      result.Reason = reached ? EndReason::Reached : (stalled ? EndReason::Stalled : EndReason::MaxTime);
      std::ostringstream s;
      if (reached)
      {
        result.TimeToTarget = t + dt;
        s << "the sphere reached the end of the path.";
      }
      else if (stalled)
      {
        s << "no progress for " << o.StallTime << " s, stuck at " << best * 1e3 << " mm of "
          << path.Length() * 1e3 << " mm.";
      }
      else
      {
        s << "MaxTime " << o.MaxTime << " s ran out at " << here.Abscissa * 1e3 << " mm of "
          << path.Length() * 1e3 << " mm.";
      }
      result.Explanation = s.str();
      break;
    }
  }
  result.Steps = step + 1;
  result.GradientWaveform = ramp.Waveform(release + (step + 1) * dt);
  result.PeakGradient = ramp.PeakGradient();
  result.PeakSlewRate = ramp.PeakSlewRate();
  recorder.Close();
  return result;
}

DbDtSummary AnalyzeGradientWaveform(const NavigationResult& result, const DbDtOptions& options)
{
  std::vector<double> time, gradient;
  for (const auto& [t, g] : result.GradientWaveform)
  {
    time.push_back(t);
    gradient.insert(gradient.end(), { g.x(), g.y(), g.z() });
  }
  return AnalyzeDbDt(time.data(), gradient.data(), time.size(), options, DbDtArrays{});
}

} // namespace mrnav

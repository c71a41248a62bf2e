// SPDX-License-Identifier: BSD-3-Clause
#include "NavigationModel.h"

#include "VirtualFixture.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace mrnav
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

void Require(bool condition, const std::string& message)
{
  if (!condition)
  {
    throw std::invalid_argument(message);
  }
}

bool Finite(const Vector3& v)
{
  return v.allFinite();
}
} // namespace

NavigationPath::NavigationPath(
  const double* xyz, const double* radius, const double* curvature, std::size_t n, const double* flowShare)
{
  Require(radius != nullptr,
    "the path has no radius array: give it the lumen radius (e.g. MaximumInscribedSphereRadius from a "
    "centerline, resampled by CenterlinePCHIP).");
  for (std::size_t i = 0; i < n; ++i)
  {
    const Vector3 p(xyz[3 * i] * 1e-3, xyz[3 * i + 1] * 1e-3, xyz[3 * i + 2] * 1e-3);
    Require(Finite(p) && std::isfinite(radius[i]) && (!curvature || std::isfinite(curvature[i])),
      "path point " + std::to_string(i) + " has a NaN or infinite coordinate, radius or curvature.");
    Require(radius[i] > 0.0, "path point " + std::to_string(i) + " has a lumen radius <= 0 mm.");
    Require(!flowShare || (flowShare[i] >= 0.0 && flowShare[i] <= 1.0),
      "path point " + std::to_string(i) +
        " has a FlowShare outside [0, 1]: it is the share of the inlet's flow.");
    if (!this->Points.empty() && (p - this->Points.back()).norm() <= 1e-12)
    {
      continue;
    }
    this->Abscissa.push_back(
      this->Points.empty() ? 0.0 : this->Abscissa.back() + (p - this->Points.back()).norm());
    this->Points.push_back(p);
    this->Radius.push_back(radius[i] * 1e-3);
    this->Curvature.push_back(curvature ? curvature[i] * 1e3 : 0.0);
    this->FlowShare.push_back(flowShare ? flowShare[i] : 1.0);
  }
  Require(
    this->Points.size() >= 2, "the path has fewer than two distinct points: it has no length to navigate.");
  for (std::size_t k = 0; k + 1 < this->Points.size(); ++k)
  {
    this->Edges.push_back(this->Points[k + 1] - this->Points[k]);
    this->InverseEdgeLength2.push_back(1.0 / this->Edges.back().squaredNorm());
    this->Tangents.push_back(this->Edges.back().normalized());
  }
}

double NavigationPath::MinimumRadius() const
{
  return *std::min_element(this->Radius.begin(), this->Radius.end());
}

NavigationPath NavigationPath::Widened(double offset) const
{
  NavigationPath widened = *this;
  for (double& r : widened.Radius)
  {
    r = std::max(r + offset, 1e-9); // a closed lumen still has a radius: the sphere never fits
  }
  return widened;
}

Vector3 NavigationPath::TangentAt(std::size_t i) const
{
  const std::size_t k = std::min(i, this->Edges.size() - 1);
  return this->Tangents[k];
}

double NavigationPath::Distance2(std::size_t k, const Vector3& x, double& t) const
{
  const Vector3 d = x - this->Points[k];
  t = std::clamp(d.dot(this->Edges[k]) * this->InverseEdgeLength2[k], 0.0, 1.0);
  return (d - t * this->Edges[k]).squaredNorm();
}

NavigationPath::Location NavigationPath::Locate(const Vector3& x, std::size_t hint) const
{
  const std::size_t segments = this->Edges.size();
  std::size_t bestSegment = std::min(hint, segments - 1);
  double bestT;
  double best = this->Distance2(bestSegment, x, bestT);
  // Walk along the path while the foot sits at a segment's end and the neighbour beyond is
  // closer: the sphere moves continuously, so this follows the nearest local centerline point
  // in one or two evaluations per step.
  while (true)
  {
    const bool forward = bestT >= 1.0 && bestSegment + 1 < segments;
    const bool backward = bestT <= 0.0 && bestSegment > 0;
    if (!forward && !backward)
    {
      break;
    }
    const std::size_t j = forward ? bestSegment + 1 : bestSegment - 1;
    double t;
    const double d2 = this->Distance2(j, x, t);
    if (!(d2 < best))
    {
      break;
    }
    best = d2;
    bestT = t;
    bestSegment = j;
  }
  return this->Interpolate(bestSegment, bestT);
}

NavigationPath::Location NavigationPath::Interpolate(std::size_t k, double t) const
{
  Location l;
  l.Segment = k;
  l.Point = this->Points[k] + t * this->Edges[k];
  l.Tangent = this->Tangents[k];
  l.Abscissa = this->Abscissa[k] + t * (this->Abscissa[k + 1] - this->Abscissa[k]);
  l.Radius = this->Radius[k] + t * (this->Radius[k + 1] - this->Radius[k]);
  l.Curvature = this->Curvature[k] + t * (this->Curvature[k + 1] - this->Curvature[k]);
  l.FlowShare = this->FlowShare[k] + t * (this->FlowShare[k + 1] - this->FlowShare[k]);
  return l;
}

NavigationPath::Location NavigationPath::At(double s, std::size_t hint) const
{
  s = std::clamp(s, 0.0, this->Length());
  std::size_t k = std::min(hint, this->Edges.size() - 1);
  while (k + 1 < this->Edges.size() && this->Abscissa[k + 1] < s)
  {
    ++k;
  }
  while (k > 0 && this->Abscissa[k] > s)
  {
    --k;
  }
  return this->Interpolate(k, (s - this->Abscissa[k]) / (this->Abscissa[k + 1] - this->Abscissa[k]));
}

Vector3 NavigationPath::NormalAt(std::size_t i) const
{
  const std::size_t n = this->NumberOfPoints();
  const Vector3 turn = this->TangentAt(std::min(i + 1, n - 2)) - this->TangentAt(i > 0 ? i - 1 : 0);
  return turn.norm() > 1e-12 ? Vector3(turn.normalized()) : Vector3::Zero();
}

Vector3 NavigationPath::AxisOffset(const Location& l, const Vector3& x) const
{
  Vector3 offset = x - l.Point;
  if (l.Abscissa > 0.0 && l.Abscissa < this->Length())
  {
    offset -= offset.dot(l.Tangent) * l.Tangent;
  }
  return offset;
}

const char* ScannerProfileName(ScannerProfile profile)
{
  switch (profile)
  {
    case ScannerProfile::Clinical:
      return "Clinical";
    case ScannerProfile::HighGradientInsert:
      return "HighGradientInsert";
    default:
      return "Custom";
  }
}

void ApplyScannerProfile(ScannerProfile profile, NavigationOptions& o)
{
  switch (profile)
  {
    case ScannerProfile::Clinical:
      o.MaxGradient = Vector3::Constant(0.040);
      o.MaxSlewRate = 200.0;
      break;
    case ScannerProfile::HighGradientInsert:
      o.MaxGradient = Vector3::Constant(0.443);
      o.MaxSlewRate = 200.0;
      break;
    case ScannerProfile::Custom:
      break;
    default:
      throw std::invalid_argument(
        "ScannerProfile must be Clinical (0), HighGradientInsert (1) or Custom (2).");
  }
}

void ValidateNavigationOptions(const NavigationOptions& o, const NavigationPath& path)
{
  auto positive = [](double v) { return v > 0.0 && std::isfinite(v); };
  Require(positive(o.Sphere.Radius), "SphereRadius must be finite and > 0 mm.");
  Require(
    positive(o.Sphere.Density) && positive(o.BloodDensity), "SphereDensity and BloodDensity must be > 0.");
  Require(o.Sphere.Magnetization >= 0.0 && std::isfinite(o.Sphere.Magnetization),
    "Magnetization must be >= 0 A/m.");
  Require(positive(o.BloodViscosity), "BloodViscosity must be > 0 Pa s.");
  Require(o.FlowFraction >= 0.0 && o.FlowFraction <= 1.0,
    "FlowFraction must lie in [0, 1]: the share of the flow left by an occlusion upstream (1: none).");
  Require(positive(o.TimeStep), "TimeStep must be > 0 s.");
  Require(positive(o.GradientUpdatePeriod) && positive(o.TrackingPeriod),
    "GradientUpdatePeriod and TrackingPeriod must be > 0 s.");
  Require(o.TimeStep <= o.TrackingPeriod && o.TimeStep <= o.GradientUpdatePeriod,
    "TimeStep must not exceed TrackingPeriod or GradientUpdatePeriod: the controller could not see every "
    "sample.");
  Require(
    positive(o.MaxTime) && o.MaxTime / o.TimeStep <= 1e10, "MaxTime must be > 0 s and at most 1e10 steps.");
  // Bounded by MaxTime, every period's count of time steps is bounded too (at most 1e10).
  Require(o.TrackingPeriod <= o.MaxTime && o.GradientUpdatePeriod <= o.MaxTime,
    "TrackingPeriod and GradientUpdatePeriod must not exceed MaxTime: the run would end before its "
    "second sample or update; shorten the periods or lengthen MaxTime.");
  Require(positive(o.StallTime), "StallTime must be > 0 s.");
  Require(std::isfinite(o.TrackingNoise) && o.TrackingNoise >= 0.0 && o.TrackingLatency >= 0.0 &&
      o.TrackingLatency < o.MaxTime,
    "TrackingNoise must be finite and >= 0, TrackingLatency >= 0 s and shorter than MaxTime.");
  Require(
    o.PropulsionDutyCycle > 0.0 && o.PropulsionDutyCycle <= 1.0, "PropulsionDutyCycle must lie in (0, 1].");
  Require(o.MaxGradient.minCoeff() >= 0.0 && Finite(o.MaxGradient),
    "MaxGradient must be finite and >= 0 mT/m on each axis.");
  Require(positive(o.MaxSlewRate), "MaxSlewRate must be > 0 T/m/s.");
  Require(positive(o.SafetyDistance), "SafetyDistance must be > 0 m.");
  Require(o.OutputEvery >= 1, "OutputEvery must be >= 1.");
  // A recorded sample is about 220 bytes in the core and as much again in the filter's arrays.
  Require(o.MaxTime / o.TimeStep / o.OutputEvery <= 2e6,
    "MaxTime / (TimeStep x OutputEvery) would record more than 2e6 samples (about 1 GB); raise OutputEvery "
    "or "
    "lower MaxTime.");
  Require(o.SafetyMargin >= 0.0 && std::isfinite(o.SafetyMargin), "SafetyMargin must be finite and >= 0 mm.");
  Require(o.Release == ReleaseTiming::AtOnce || o.Release == ReleaseTiming::AfterSystolicPeak,
    "Release must be AtOnce (0) or AfterSystolicPeak (1).");
  Require(o.ReleasePhase >= 0.0 && o.ReleasePhase < 1.0,
    "ReleasePhase must lie in [0, 1): the fraction of a cardiac cycle after the systolic peak.");
  Require(Finite(o.Gravity) && Finite(o.ConstantGradient), "Gravity and ConstantGradient must be finite.");
  Require(o.K0 > 0.0 && o.R0 > 0.0 && std::isfinite(o.V0), "K0 and R0 must be > 0 (V0 finite).");
  Require(o.Controller == ControllerMode::SeedPID || o.Controller == ControllerMode::OpenLoop ||
      o.Controller == ControllerMode::Predictive,
    "ControllerMode must be SeedPID (0), OpenLoop (1) or Predictive (2).");
  if (o.Controller == ControllerMode::Predictive)
  {
    Require(positive(o.V0), "V0, the cruising speed of the Predictive plan, must be > 0 mm/s.");
    Require(positive(o.PredictionHorizon), "PredictionHorizon must be > 0 s.");
    Require(o.PredictionHorizon <= o.MaxTime,
      "PredictionHorizon (" + std::to_string(o.PredictionHorizon) + " s) is longer than MaxTime (" +
        std::to_string(o.MaxTime) + " s): shorten the horizon (a few update periods suffice).");
    Require(o.PredictionHorizon <= 20.0 * o.GradientUpdatePeriod,
      "PredictionHorizon spans more than 20 gradient update periods: shorten it (a few suffice).");
    Require(o.PlanIterations >= 0 && o.PlanIterations <= 100,
      "PlanIterations must be 1 to 100 Gauss-Newton steps per update, or 0 (the default: 1 in "
      "steady flow, 4 in pulsatile flow).");
  }
  Require(o.Sphere.Radius < path.MinimumRadius(),
    "the sphere (radius " + std::to_string(o.Sphere.Radius * 1e3) +
      " mm) is larger than the lumen (narrowest " + std::to_string(path.MinimumRadius() * 1e3) +
      " mm): choose a smaller SphereRadius or another path.");
}

double ControlDelay(const NavigationOptions& o)
{
  // In whole time steps, as the simulator runs both clocks from one start.
  auto steps = [&](double period) { return std::llround(period / o.TimeStep); };
  const long long update = std::max(1LL, steps(o.GradientUpdatePeriod));
  const long long common = std::gcd(std::max(1LL, steps(o.TrackingPeriod)), update);
  const long long past = steps(o.TrackingLatency) % common;
  const long long wait = update - (past > 0 ? past : common);
  return o.TrackingPeriod + o.TrackingLatency + o.GradientUpdatePeriod +
    static_cast<double>(wait) * o.TimeStep;
}

NavigationModel::NavigationModel(const NavigationOptions& o)
  : O(o)
  , Rs(o.Sphere.Radius)
  , MagneticMoment(o.Sphere.MagneticMoment())
  , Mass((o.Sphere.Density + 0.5 * o.BloodDensity) * o.Sphere.Volume())
  , InverseMass(1.0 / Mass)
  , NetWeight((o.Sphere.Density - o.BloodDensity) * o.Sphere.Volume() * o.Gravity)
{
}

double NavigationModel::AxialVelocity(double flowRate, double R) const
{
  const double mean = flowRate * 1e-6 / (Pi * R * R);
  return this->O.FlowDirection * mean * (this->O.Profile == FlowProfile::Poiseuille ? 2.0 : 1.0);
}

double NavigationModel::AxialSlowdown(double flowRate, double R, double offset) const
{
  if (this->O.Profile != FlowProfile::Poiseuille)
  {
    return 0.0;
  }
  const double f = offset / R;
  return this->AxialVelocity(flowRate, R) * f * f;
}

Vector3 NavigationModel::BloodVelocity(
  double flowRate, const NavigationPath::Location& l, const Vector3& x) const
{
  const double mean = l.FlowShare * flowRate * 1e-6 / (Pi * l.Radius * l.Radius);
  double factor = 1.0;
  if (this->O.Profile == FlowProfile::Poiseuille)
  {
    const double r2 = (x - l.Point).squaredNorm() / (l.Radius * l.Radius);
    factor = std::max(0.0, 2.0 * (1.0 - r2));
  }
  return Vector3(this->O.FlowDirection * mean * factor * l.Tangent);
}

Eigen::Matrix3d NavigationModel::BloodVelocityTurn(
  const NavigationPath::Location& l, const Vector3& normal, const Vector3& u) const
{
  return l.Curvature * u.dot(l.Tangent) * normal * l.Tangent.transpose();
}

double NavigationModel::Viscosity(double slip) const
{
  return this->O.CarreauBlood ? CarreauViscosity(slip / this->Rs) : this->O.BloodViscosity;
}

Vector3 NavigationModel::Drag(const Vector3& w, double lumenRadius) const
{
  const double wall = this->O.WallEffect ? FrancisWallFactor(this->Rs / lumenRadius) : 1.0;
  // Only Carreau needs the slip's norm: the constant viscosity skips it on the hot path.
  const double viscosity = this->O.CarreauBlood ? this->Viscosity(w.norm()) : this->O.BloodViscosity;
  return DragForce(
    this->O.Drag, this->O.SeedDragCoefficient, this->O.BloodDensity, viscosity, this->Rs, w, wall);
}

double NavigationModel::DragCoefficient(double slip, double lumenRadius) const
{
  const double wall = this->O.WallEffect ? FrancisWallFactor(this->Rs / lumenRadius) : 1.0;
  return mrnav::DragCoefficient(this->O.Drag, this->O.SeedDragCoefficient, this->O.BloodDensity,
    this->Viscosity(slip), this->Rs, slip, wall);
}

double NavigationModel::Reynolds(double slip) const
{
  return ParticleReynolds(this->O.BloodDensity, this->Viscosity(slip), this->Rs, slip);
}

double NavigationModel::SeedSetpointSpeed(double curvature) const
{
  return std::max(0.0, this->O.V0 / (1.0 + curvature / this->O.K0) + (this->Rs - this->O.RGC) / this->O.R0);
}

double NavigationModel::Corridor(double lumenRadius) const
{
  return CorridorRadius(lumenRadius, this->Rs, this->O.SafetyMargin);
}

double NavigationModel::LevitationGradient() const
{
  return this->MagneticMoment > 0.0 ? this->NetWeight.norm() / this->MagneticMoment : 0.0;
}

bool NavigationModel::CanLevitate(const Vector3& maxGradient) const
{
  if (!(this->NetWeight.norm() > 0.0))
  {
    return true;
  }
  // The strongest gradient along gravity within the per-axis box, relative to the weight's need
  // (a relative tolerance: a limit equal to the requirement levitates).
  const Vector3 down = this->NetWeight.normalized();
  return this->MagneticMoment > 0.0 &&
    maxGradient.dot(down.cwiseAbs()) >= this->LevitationGradient() * (1.0 - 1e-12);
}

std::string NavigationModel::LevitationShortfall(const Vector3& maxGradient) const
{
  const Vector3 down = this->NetWeight.normalized();
  std::ostringstream s;
  s << "the net weight in blood, " << this->NetWeight.norm() * 1e6 << " uN, needs "
    << this->LevitationGradient() * 1e3 << " mT/m along gravity, but MaxGradient gives at most "
    << maxGradient.dot(down.cwiseAbs()) * 1e3 << " mT/m in that direction: the sphere cannot be levitated.";
  return s.str();
}

NavigationModel::WallContact NavigationModel::ConstrainToLumen(
  const NavigationPath& path, Vector3& x, Vector3& v, NavigationPath::Location& here) const
{
  here = path.Locate(x, here.Segment);
  const Vector3 radial = path.AxisOffset(here, x);
  WallContact c;
  c.Offset = radial.norm();
  c.Limit = this->LumenLimit(here.Radius);
  c.Touching = c.Offset > c.Limit;
  if (c.Touching)
  {
    const Vector3 normal = radial / c.Offset;
    x -= (c.Offset - c.Limit) * normal;
    v -= std::max(0.0, v.dot(normal)) * normal;
    here = path.Locate(x, here.Segment);
  }
  return c;
}

} // namespace mrnav

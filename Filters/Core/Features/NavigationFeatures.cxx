// SPDX-License-Identifier: BSD-3-Clause
#include "NavigationFeatures.h"

#include "GradientSafety.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace mrnav
{

const std::vector<std::string>& NavigationFeatureNames()
{
  static const std::vector<std::string> names = { "LengthMm", "Tortuosity", "MaxCurvaturePerMm",
    "MeanCurvaturePerMm", "TotalTurningRad", "MaxTorsionPerMm", "MeanTorsionPerMm", "MinRadiusMm",
    "MedianRadiusMm", "StenosisDepth", "TightestCorridorMm", "MeanFlowMlPerS", "Pulsatility", "HeartRateBpm",
    "PeakAxialVelocityMmPerS", "MaxBrakingTurn", "MeanBrakingTurn", "HardBendLengthMm", "MaxFlowRisePerS",
    "TrackingPeriodS", "TrackingNoiseMm", "SphereRadiusMm", "MaxGradientMTPerM", "MaxSlewRateTPerMPerS",
    "FullRampMs", "GravityAcrossMPerS2", "PeakRequiredGradientMTPerM", "SmallestMarginMTPerM", "SweptShare",
    "NotNavigableShare", "PlannedTimeS" };
  return names;
}

namespace
{
double Median(std::vector<double> values)
{
  const std::size_t middle = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + middle, values.end());
  return values[middle];
}

// |torsion| on a 1 mm scale: the angle between the osculating planes of point triples 1 mm apart,
// per length. The span averages out the noise of a centerline's points, which the third
// derivative at the sample spacing would amplify; the angle is folded to [0, pi/2] so that the
// inflection of a planar bend (where the plane's normal flips) is no torsion, and points where the
// path is straight within 1 mrad are skipped. Returns the largest and the length-weighted mean.
std::pair<double, double> Torsion(const NavigationPath& path)
{
  const std::size_t n = path.NumberOfPoints();
  const double length = std::max(path.Length(), 1e-12);
  const std::size_t k = std::max<std::size_t>(1, std::lround(1e-3 * double(n - 1) / length));
  std::vector<Vector3> normal(n, Vector3::Zero());
  for (std::size_t i = k; i + k < n; ++i)
  {
    const Vector3 before = path.PointAt(i) - path.PointAt(i - k),
                  after = path.PointAt(i + k) - path.PointAt(i);
    const Vector3 b = before.cross(after);
    if (b.norm() > 1e-3 * before.norm() * after.norm())
    {
      normal[i] = b.normalized();
    }
  }
  double largest = 0.0, total = 0.0;
  for (std::size_t i = k; i + 2 * k < n; ++i)
  {
    if (normal[i].isZero() || normal[i + k].isZero())
    {
      continue;
    }
    const double angle = std::acos(std::min(1.0, std::abs(normal[i].dot(normal[i + k]))));
    const double tau = angle / std::max(path.AbscissaAt(i + k) - path.AbscissaAt(i), 1e-12);
    largest = std::max(largest, tau);
    total += tau * (path.AbscissaAt(i + 1) - path.AbscissaAt(i));
  }
  return { largest, total / length };
}
} // namespace

std::vector<double> NavigationPathFeatures(const NavigationPath& path)
{
  const std::size_t n = path.NumberOfPoints();
  double maxCurvature = 0.0, turning = 0.0;
  std::vector<double> radius(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    radius[i] = path.RadiusAt(i);
    maxCurvature = std::max(maxCurvature, path.CurvatureAt(i));
    if (i + 1 < n)
    {
      turning +=
        0.5 * (path.CurvatureAt(i) + path.CurvatureAt(i + 1)) * (path.AbscissaAt(i + 1) - path.AbscissaAt(i));
    }
  }
  const double length = path.Length();
  const double chord = (path.PointAt(n - 1) - path.PointAt(0)).norm();
  const double minRadius = *std::min_element(radius.begin(), radius.end());
  const double median = Median(radius);
  const auto [maxTorsion, meanTorsion] = Torsion(path);
  std::vector<double> row(NavigationFeatureNames().size(), std::numeric_limits<double>::quiet_NaN());
  const std::vector<double> geometry = { length * 1e3, chord > 0.0 ? length / chord : 1e3,
    maxCurvature * 1e-3, turning / std::max(length, 1e-12) * 1e-3, turning, maxTorsion * 1e-3,
    meanTorsion * 1e-3, minRadius * 1e3, median * 1e3, 1.0 - minRadius / median };
  std::copy(geometry.begin(), geometry.end(), row.begin());
  return row;
}

std::vector<double> NavigationFeatures(
  const NavigationPath& path, const PeriodicFlow& fullFlow, const NavigationOptions& o)
{
  const std::vector<NavigabilityPoint> map = AssessNavigability(path, fullFlow, o); // validates
  const PeriodicFlow flow = fullFlow.Scaled(o.FlowFraction);
  const NavigationModel model(o);
  const std::size_t n = path.NumberOfPoints();
  const double delay = ControlDelay(o);

  double brakingTurn = 0.0, brakingTurnIntegral = 0.0, hardBend = 0.0, flowRise = 0.0, peakAxial = 0.0,
         gravityAcross = 0.0;
  // The plan's time counts from the start of the flow, as the time to target does: the release's
  // wait and then the plan's speeds.
  double required = 0.0, margin = std::numeric_limits<double>::infinity(), plannedTime = ReleaseTime(flow, o);
  std::size_t swept = 0, notNavigable = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double kappa = path.CurvatureAt(i), R = path.RadiusAt(i);
    const double axial = std::abs(model.AxialVelocity(flow.Peak() * path.FlowShareAt(i), R));
    peakAxial = std::max(peakAxial, axial);
    brakingTurn = std::max(brakingTurn, kappa * axial * delay);
    const Vector3 t = path.TangentAt(i);
    gravityAcross += (o.Gravity - o.Gravity.dot(t) * t).norm();
    const NavigabilityPoint& p = map[i];
    required = std::max(required, p.RequiredGradient.cwiseAbs().maxCoeff());
    margin = std::min(margin, p.Margin);
    swept += p.Swept;
    notNavigable += !p.Navigable;
    if (i + 1 < n)
    {
      const double ds = path.AbscissaAt(i + 1) - path.AbscissaAt(i);
      brakingTurnIntegral += kappa * axial * delay * ds;
      hardBend += kappa * axial * delay > 2.0 ? ds : 0.0; // half the plan's braking bound
      plannedTime += ds / std::max(0.5 * (map[i].SetpointSpeed + map[i + 1].SetpointSpeed), 1e-9);
      const double ahead =
        std::abs(model.AxialVelocity(flow.Peak() * path.FlowShareAt(i + 1), path.RadiusAt(i + 1)));
      flowRise = std::max(flowRise, (ahead - axial) / std::max(ds, 1e-12));
    }
  }
  const double length = path.Length();
  const double heartRate = flow.Steady() ? 0.0 : 60.0 / flow.Period();
  // The ramp from zero to full scale as the safety mode plans it: how the IEC limits slow the
  // gradient's answer (the slew rate's alone when no mode is asked for).
  const double fullRamp =
    ShortestSafeRamp(o.MaxGradient.minCoeff(), o.MaxSlewRate, o.RampSafety, o.SafetyDistance);
  std::vector<double> row = NavigationPathFeatures(path);
  const std::vector<std::string>& names = NavigationFeatureNames();
  const double minRadius = row[std::find(names.begin(), names.end(), "MinRadiusMm") - names.begin()] * 1e-3;
  const std::vector<double> conditions = { model.Corridor(minRadius) * 1e3, flow.Mean(),
    flow.Mean() > 0.0 ? flow.Peak() / flow.Mean() : 1.0, heartRate, peakAxial * 1e3, brakingTurn,
    brakingTurnIntegral / std::max(length, 1e-12), hardBend * 1e3, flowRise, o.TrackingPeriod,
    o.TrackingNoise * 1e3, o.Sphere.Radius * 1e3, o.MaxGradient.minCoeff() * 1e3, o.MaxSlewRate,
    fullRamp * 1e3, gravityAcross / n, required * 1e3, margin * 1e3, double(swept) / n,
    double(notNavigable) / n, plannedTime };
  std::copy(conditions.begin(), conditions.end(), row.begin() + PathFeatureCount);
  return row;
}

std::string UntrainedOptions(const NavigationOptions& o)
{
  const NavigationOptions d; // what the training set ran with
  // Equal but for the rounding of a unit conversion (the properties are in mm, mPa s, ...).
  auto same = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b)); };
  const std::vector<std::pair<const char*, bool>> kept = {
    { "ControllerMode", o.Controller == d.Controller },
    { "ReleaseTiming", o.Release == d.Release },
    { "ReleasePhase", same(o.ReleasePhase, d.ReleasePhase) },
    { "TrackingLatency", same(o.TrackingLatency, d.TrackingLatency) },
    { "GradientUpdatePeriod", same(o.GradientUpdatePeriod, d.GradientUpdatePeriod) },
    { "PropulsionDutyCycle", same(o.PropulsionDutyCycle, d.PropulsionDutyCycle) },
    { "PredictionHorizon", same(o.PredictionHorizon, d.PredictionHorizon) },
    { "PlanIterations", o.PlanIterations == d.PlanIterations },
    { "DragModel", o.Drag == d.Drag },
    { "FlowProfile", o.Profile == d.Profile },
    { "FlowDirection", same(o.FlowDirection, d.FlowDirection) },
    { "CarreauViscosity", o.CarreauBlood == d.CarreauBlood },
    { "WallEffect", o.WallEffect == d.WallEffect },
    { "BloodDensity", same(o.BloodDensity, d.BloodDensity) },
    { "BloodViscosity", same(o.BloodViscosity, d.BloodViscosity) },
    { "SphereDensity", same(o.Sphere.Density, d.Sphere.Density) },
    { "Magnetization", same(o.Sphere.Magnetization, d.Sphere.Magnetization) },
    { "V0", same(o.V0, d.V0) },
    { "SafetyMargin", same(o.SafetyMargin, d.SafetyMargin) },
  };
  std::string changed;
  for (const auto& [name, same] : kept)
  {
    if (!same)
    {
      changed += (changed.empty() ? "" : ", ") + std::string(name);
    }
  }
  return changed.empty() ? changed : "the training set kept " + changed + " at the default";
}

} // namespace mrnav

// SPDX-License-Identifier: BSD-3-Clause
#include "ControllerSuite.h"

#include "CenterlineResampler.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <random>
#include <thread>

namespace mrnav::suite
{
namespace
{
constexpr double Pi = 3.14159265358979323846;

struct Drawn
{
  std::mt19937 Random;
  explicit Drawn(unsigned seed)
    : Random(seed * 7919u + 17u)
  {
  }
  double Uniform(double low, double high)
  {
    return std::uniform_real_distribution<double>(low, high)(this->Random);
  }
};

// The plain feedforward baseline: at each update, from the last tracked position, the gradient
// that holds the seed's set-point velocity along the local tangent plus a pull back to the axis
// (over a second) against the drag of the local flow and the weight, clamped per axis.
class FeedforwardController final : public NavigationController
{
public:
  FeedforwardController(const NavigationPath& path, const PeriodicFlow& flow, const NavigationModel& model)
    : Path(path)
    , Flow(flow)
    , Model(model)
  {
  }
  Vector3 Command(double t, const TrackedPosition& seen) override
  {
    const Vector3 x = seen.Valid ? seen.Position : this->Path.PointAt(0);
    const NavigationPath::Location here = this->Path.Locate(x, this->Hint);
    this->Hint = here.Segment;
    this->Setpoint = this->Model.SeedSetpointSpeed(here.Curvature) * here.Tangent;
    const Vector3 wanted = this->Setpoint + (here.Point - x) / 1.0;
    const Vector3 u = this->Model.BloodVelocity(this->Flow.At(t), here, x);
    const Vector3 force = -this->Model.Drag(u - wanted, here.Radius) - this->Model.Weight();
    const Vector3& limit = this->Model.Options().MaxGradient;
    return (force / this->Model.Moment()).cwiseMax(-limit).cwiseMin(limit);
  }

private:
  const NavigationPath& Path;
  const PeriodicFlow& Flow;
  const NavigationModel& Model;
  std::size_t Hint = 0;
};
} // namespace

const std::vector<Geometry>& AllGeometries()
{
  static const std::vector<Geometry> all = { Geometry::SBend, Geometry::NonPlanarBend, Geometry::UTurn,
    Geometry::Helix, Geometry::Stenosis, Geometry::Branch };
  return all;
}

const char* GeometryName(Geometry g)
{
  switch (g)
  {
    case Geometry::SBend:
      return "S-bend";
    case Geometry::NonPlanarBend:
      return "non-planar bend";
    case Geometry::UTurn:
      return "U-turn";
    case Geometry::Helix:
      return "helix";
    case Geometry::Stenosis:
      return "stenosis";
    case Geometry::Branch:
      return "branch";
    default:
      return "random tube";
  }
}

const char* ControllerName(SuiteController c)
{
  switch (c)
  {
    case SuiteController::Predictive:
      return "Predictive";
    case SuiteController::SeedPID:
      return "SeedPID";
    case SuiteController::Oracle:
      return "Oracle";
    default:
      return "Feedforward";
  }
}

NavigationPath SuitePath::Path() const
{
  return NavigationPath(
    this->Points.data(), this->Radius.data(), this->Curvature.data(), this->Radius.size());
}

SuitePath MakePath(Geometry geometry, unsigned seed)
{
  Drawn d(seed * 8u + static_cast<unsigned>(geometry));
  const double lumen = d.Uniform(2.0, 2.5);
  std::vector<Vector3> points;
  std::vector<double> radius;
  auto add = [&](const Vector3& p, double r)
  {
    points.push_back(p);
    radius.push_back(r);
  };
  switch (geometry)
  {
    case Geometry::SBend:
    {
      const double amplitude = d.Uniform(5.0, 10.0), wavelength = d.Uniform(50.0, 70.0);
      for (double s = 0.0; s <= wavelength * 1.25; s += 0.5)
      {
        add(Vector3(s, 0.0, amplitude * std::sin(2.0 * Pi * s / wavelength)), lumen);
      }
      break;
    }
    case Geometry::NonPlanarBend:
    {
      const double a = d.Uniform(4.0, 8.0), b = d.Uniform(4.0, 8.0);
      const double l1 = d.Uniform(50.0, 70.0), l2 = d.Uniform(70.0, 90.0);
      for (double s = 0.0; s <= 70.0; s += 0.5)
      {
        add(Vector3(s, a * std::sin(2.0 * Pi * s / l1), b * (1.0 - std::cos(2.0 * Pi * s / l2))), lumen);
      }
      break;
    }
    case Geometry::UTurn:
    {
      const double turn = d.Uniform(6.0, 10.0);
      for (double s = 0.0; s < 15.0; s += 0.5)
      {
        add(Vector3(s, 0.0, 0.0), lumen);
      }
      for (double a = 0.0; a < Pi; a += 0.5 / turn)
      {
        add(Vector3(15.0 + turn * std::sin(a), turn * (1.0 - std::cos(a)), 0.0), lumen);
      }
      for (double s = 15.0; s >= 0.0; s -= 0.5)
      {
        add(Vector3(s, 2.0 * turn, 0.0), lumen);
      }
      break;
    }
    case Geometry::Helix:
    {
      const double r = d.Uniform(5.0, 8.0), pitch = d.Uniform(10.0, 20.0);
      for (double a = 0.0; a <= 3.0 * Pi; a += 0.5 / r)
      {
        add(Vector3(r * std::cos(a), r * std::sin(a), pitch * a / (2.0 * Pi)), lumen);
      }
      break;
    }
    case Geometry::Stenosis:
    {
      const double narrowing = d.Uniform(0.3, 0.5), width = d.Uniform(3.0, 6.0),
                   bend = d.Uniform(60.0, 120.0);
      for (double s = 0.0; s <= 60.0; s += 0.5)
      {
        const double a = s / bend;
        const double r = lumen * (1.0 - narrowing * std::exp(-std::pow((s - 30.0) / width, 2)));
        add(Vector3(bend * std::sin(a), bend * (1.0 - std::cos(a)), 0.0), r);
      }
      break;
    }
    case Geometry::Branch:
    {
      const double angle = d.Uniform(30.0, 60.0) * Pi / 180.0, turn = d.Uniform(8.0, 12.0);
      const double daughter = d.Uniform(0.7, 0.8) * lumen;
      for (double s = 0.0; s < 20.0; s += 0.5)
      {
        add(Vector3(s, 0.0, 0.0), lumen);
      }
      for (double a = 0.0; a < angle; a += 0.5 / turn)
      {
        add(Vector3(20.0 + turn * std::sin(a), turn * (1.0 - std::cos(a)), 0.0),
          lumen + (daughter - lumen) * a / angle);
      }
      const Vector3 end(20.0 + turn * std::sin(angle), turn * (1.0 - std::cos(angle)), 0.0);
      const Vector3 direction(std::cos(angle), std::sin(angle), 0.0);
      for (double s = 0.0; s <= 25.0; s += 0.5)
      {
        add(end + s * direction, daughter);
      }
      break;
    }
    case Geometry::RandomTube:
    {
      const double length = d.Uniform(40.0, 80.0);
      double amplitude[2][3], wavelength[2][3], phase[2][3];
      for (int axis = 0; axis < 2; ++axis)
      {
        for (int k = 0; k < 3; ++k)
        {
          amplitude[axis][k] = d.Uniform(0.0, 6.0) / (k + 1);
          wavelength[axis][k] = d.Uniform(20.0, 80.0);
          phase[axis][k] = d.Uniform(0.0, 2.0 * Pi);
        }
      }
      const double swell = d.Uniform(-0.2, 0.2), swellLength = d.Uniform(20.0, 60.0);
      for (double s = 0.0; s <= length; s += 0.5)
      {
        double across[2] = { 0.0, 0.0 };
        for (int axis = 0; axis < 2; ++axis)
        {
          for (int k = 0; k < 3; ++k)
          {
            across[axis] +=
              amplitude[axis][k] * std::sin(2.0 * Pi * s / wavelength[axis][k] + phase[axis][k]);
          }
        }
        add(Vector3(s, across[0], across[1]), lumen * (1.0 + swell * std::sin(2.0 * Pi * s / swellLength)));
      }
      break;
    }
  }
  // Any orientation in the scanner: a random rotation (uniform on the sphere of quaternions).
  Eigen::Quaterniond q(d.Uniform(-1, 1), d.Uniform(-1, 1), d.Uniform(-1, 1), d.Uniform(-1, 1));
  q.normalize();
  std::vector<double> xyz;
  for (const Vector3& p : points)
  {
    const Vector3 turned = q * p;
    xyz.insert(xyz.end(), { turned.x(), turned.y(), turned.z() });
  }
  const CenterlineResampler line(xyz.data(), radius.data(), radius.size(), ResampleOptions{});
  SuitePath path;
  const std::size_t n = line.NumberOfSamples();
  path.Points.resize(3 * n);
  path.Radius.resize(n);
  path.Curvature.resize(n);
  ResampleOutput out;
  out.Points = path.Points.data();
  out.Radius = path.Radius.data();
  out.Curvature = path.Curvature.data();
  line.Evaluate(out);
  return path;
}

std::vector<SuiteCase> MakeCases(const std::vector<Geometry>& geometries, const std::vector<unsigned>& seeds,
  const std::vector<FlowPreset>& flows, const std::vector<double>& trackingPeriods,
  const std::vector<double>& noises)
{
  std::vector<SuiteCase> cases;
  for (Geometry g : geometries)
    for (unsigned seed : seeds)
      for (FlowPreset flow : flows)
        for (double tp : trackingPeriods)
          for (double noise : noises)
          {
            SuiteCase c;
            c.Shape = g;
            c.Seed = seed;
            c.Flow = flow;
            c.MeanFlow = Drawn(seed * 31u + static_cast<unsigned>(flow)).Uniform(0.3, 1.0);
            c.TrackingPeriod = tp;
            c.TrackingNoise = noise;
            cases.push_back(c);
          }
  return cases;
}

PeriodicFlow CaseFlow(const SuiteCase& c)
{
  const double heartRate = EffectiveHeartRate(c.Flow, 0.0); // the preset's own
  return c.Flow == FlowPreset::Steady ? PeriodicFlow(c.MeanFlow)
                                      : PeriodicFlow(MakeFlowWaveform(c.Flow, heartRate, c.MeanFlow,
                                          PresetPeriod(c.Flow, heartRate, 1.0), 0.005));
}

NavigationOptions CaseOptions(const SuiteCase& c, SuiteController controller)
{
  NavigationOptions o; // the seed's sphere and scanner, gravity off as in the seed
  o.Gravity = Vector3::Zero();
  if (c.SupineOnInsert)
  {
    o.Gravity = Vector3(0.0, 9.81, 0.0);
    ApplyScannerProfile(ScannerProfile::HighGradientInsert, o);
  }
  o.TrackingPeriod = c.TrackingPeriod;
  o.TrackingNoise = c.TrackingNoise;
  o.NoiseSeed = c.Seed;
  o.MaxTime = 60.0;
  o.OutputEvery = 1000;
  o.Controller =
    controller == SuiteController::SeedPID ? ControllerMode::SeedPID : ControllerMode::Predictive;
  if (controller == SuiteController::Oracle)
  {
    o.TrackingPeriod = o.GradientUpdatePeriod;
    o.TrackingNoise = 0.0;
    o.TrackingLatency = 0.0;
    o.PlanIterations = 20;
  }
  return o;
}

SuiteRun Run(const SuiteCase& c, SuiteController controller)
{
  const SuitePath geometry = MakePath(c.Shape, c.Seed);
  const NavigationPath path = geometry.Path();
  const PeriodicFlow flow = CaseFlow(c);
  const NavigationOptions o = CaseOptions(c, controller);
  NavigationResult r;
  if (controller == SuiteController::Feedforward)
  {
    r = SimulateNavigation(path, flow, o,
      [&](const PeriodicFlow& scaled, const NavigationModel& model, double, double)
      { return std::make_unique<FeedforwardController>(path, scaled, model); });
  }
  else
  {
    r = SimulateNavigation(path, flow, o);
  }
  SuiteRun run;
  run.Case = c;
  run.Controller = controller;
  run.Reached = r.Reached;
  run.WallContacts = r.WallContacts;
  run.Violations = static_cast<int>(r.Violations.size());
  run.Clean = r.Reached && r.WallContacts == 0 && r.Violations.empty();
  run.RMSError = r.RMSError;
  run.MaxError = r.MaxError;
  run.TimeToTarget = r.TimeToTarget;
  run.PeakGradient = r.PeakGradient;
  run.PeakDbDt = AnalyzeGradientWaveform(r).PeakDbDt;
  return run;
}

std::vector<unsigned> SeedsFromArguments(int argc, char** argv, int first, std::vector<unsigned> fallback)
{
  std::vector<unsigned> seeds;
  for (int i = first; i < argc; ++i)
  {
    seeds.push_back(static_cast<unsigned>(std::strtoul(argv[i], nullptr, 10)));
  }
  return seeds.empty() ? fallback : seeds;
}

void ForEachOnEveryCore(std::size_t count, const std::function<void(std::size_t)>& work)
{
  std::atomic<std::size_t> next{ 0 };
  auto take = [&]()
  {
    for (std::size_t k = next++; k < count; k = next++)
    {
      work(k);
    }
  };
  std::vector<std::thread> helpers;
  for (unsigned t = 1; t < std::max(1u, std::thread::hardware_concurrency()); ++t)
  {
    helpers.emplace_back(take);
  }
  take();
  for (std::thread& helper : helpers)
  {
    helper.join();
  }
}

} // namespace mrnav::suite

// The Navigation Predictor's training set: seeded path families under seeded conditions, each
// simulated by the default controller, written as one CSV row of features and outcomes.
//
//   MRNavTrainingSet OUT.csv FIRST_SEED LAST_SEED DRAWS [FAMILY ...]
//
// For every family (default: the controller suite's six and the random tubes), seed and draw:
// the path of MakePath(family, seed) with its lumen scaled, half the time a window of it, and
// conditions drawn from the seed and the draw within the ranges below (the CSV's first line; the
// training script writes them in the data card). Two worker threads; the rows come out in the
// same order, and with the same values, whatever the threads do.
#include "ControllerSuite.h"
#include "NavigationFeatures.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace
{
using namespace mrnav;
using namespace mrnav::suite;

struct Row
{
  std::vector<double> Features;
  bool Clean = false, Reached = false;
  double Time = -1.0, RMS = 0.0, Max = 0.0;
};

struct Draw
{
  Geometry Family;
  unsigned Seed, Index;
};

// The drawn conditions' ranges, in the features' units (the seed's sphere size class; from the
// clinical gradient class to the steering inserts'; the slew rate at its default, 200 T/m/s, and
// the ramps planned in any IEC mode at the default 0.5 m).
struct Range
{
  const char* Feature;
  double Low, High;
};
constexpr Range MeanFlow{ "MeanFlowMlPerS", 0.1, 1.2 }, TrackingPeriod{ "TrackingPeriodS", 0.05, 0.3 },
  TrackingNoise{ "TrackingNoiseMm", 0.0, 0.3 }, MaxGradient{ "MaxGradientMTPerM", 20.0, 450.0 },
  SphereRadius{ "SphereRadiusMm", 0.2, 0.4 }, SlewRate{ "MaxSlewRateTPerMPerS", 200.0, 200.0 },
  GravityAcross{ "GravityAcrossMPerS2", 0.0, 9.81 };
constexpr Range LumenScale{ "", 0.3, 2.5 }; // of the families' lumen: geometry, not a condition

Row Simulate(const Draw& draw)
{
  std::mt19937 random(draw.Seed * 104729u + draw.Index * 7907u + static_cast<unsigned>(draw.Family) * 31u);
  auto uniform = [&](const Range& r)
  { return std::uniform_real_distribution<double>(r.Low, r.High)(random); };
  const FlowPreset preset = static_cast<FlowPreset>(std::uniform_int_distribution<int>(0, 2)(random));
  const double meanFlow = uniform(MeanFlow);
  NavigationOptions o;
  // Half the runs supine (gravity along the scanner's y axis, the path turned at random in it).
  o.Gravity = std::uniform_int_distribution<int>(0, 1)(random) ? Vector3(0.0, -9.81, 0.0) : Vector3::Zero();
  o.TrackingPeriod = uniform(TrackingPeriod);
  o.TrackingNoise = uniform(TrackingNoise) * 1e-3;
  // Log-uniform: the clinical class (20-80 mT/m) as often as the inserts' (to 450 mT/m).
  o.MaxGradient = Vector3::Constant(
    MaxGradient.Low * std::pow(MaxGradient.High / MaxGradient.Low, uniform({ "", 0.0, 1.0 })) * 1e-3);
  o.Sphere.Radius = uniform(SphereRadius) * 1e-3;
  // Each IEC mode of the ramps (and none) a third of the runs: the study plans them in Normal mode.
  o.RampSafety = static_cast<SafetyMode>(std::uniform_int_distribution<int>(0, 2)(random));
  o.NoiseSeed = draw.Seed * 16u + draw.Index;
  o.MaxTime = 60.0;
  o.OutputEvery = 1 << 30;
  // The family's shape with its lumen scaled (0.6-6 mm for the suite's 2-2.5 mm, from cerebral
  // arteries to the aorta's branches), never so narrow that the sphere lacks 0.25 mm of room.
  SuitePath geometry = MakePath(draw.Family, draw.Seed);
  const double narrowest = *std::min_element(geometry.Radius.begin(), geometry.Radius.end());
  const double scale = std::max(uniform(LumenScale), (o.Sphere.Radius * 1e3 + 0.25) / narrowest);
  for (double& r : geometry.Radius)
  {
    r *= scale;
  }
  // Half the runs on a window of the path (a fifth of it to all of it, anywhere along it): the
  // filter is asked about windows of real centerlines, shorter than the families' 50-90 mm.
  if (uniform({ "", 0.0, 1.0 }) < 0.5)
  {
    const std::size_t n = geometry.Radius.size();
    const std::size_t kept =
      std::max<std::size_t>(20, static_cast<std::size_t>(n * uniform({ "", 0.2, 1.0 })));
    const std::size_t first = std::uniform_int_distribution<std::size_t>(0, n - std::min(kept, n))(random);
    auto window = [&](std::vector<double>& v, std::size_t width)
    {
      if (!v.empty())
      {
        v = std::vector<double>(v.begin() + width * first, v.begin() + width * std::min(first + kept, n));
      }
    };
    window(geometry.Points, 3);
    window(geometry.Radius, 1);
    window(geometry.Curvature, 1);
  }
  const NavigationPath path = geometry.Path();
  const double heartRate = EffectiveHeartRate(preset, 0.0);
  const PeriodicFlow flow = preset == FlowPreset::Steady
    ? PeriodicFlow(meanFlow)
    : PeriodicFlow(
        MakeFlowWaveform(preset, heartRate, meanFlow, PresetPeriod(preset, heartRate, 1.0), 0.005));
  Row row;
  row.Features = NavigationFeatures(path, flow, o);
  const NavigationResult r = SimulateNavigation(path, flow, o);
  row.Reached = r.Reached;
  row.Clean = r.Reached && r.WallContacts == 0 && r.Violations.empty();
  row.Time = r.TimeToTarget;
  row.RMS = r.RMSError * 1e3;
  row.Max = r.MaxError * 1e3;
  return row;
}
} // namespace

int main(int argc, char** argv)
{
  if (argc < 5)
  {
    std::fprintf(stderr,
      "usage: %s OUT.csv FIRST_SEED LAST_SEED DRAWS [FAMILY ...] (families by name, e.g. "
      "helix; default all seven)\n",
      argv[0]);
    return 2;
  }
  const unsigned first = std::strtoul(argv[2], nullptr, 10), last = std::strtoul(argv[3], nullptr, 10);
  const unsigned draws = std::strtoul(argv[4], nullptr, 10);
  std::vector<Geometry> families = AllGeometries();
  families.push_back(Geometry::RandomTube);
  if (argc > 5)
  {
    std::vector<Geometry> chosen;
    for (int a = 5; a < argc; ++a)
    {
      bool known = false;
      for (Geometry g : families)
      {
        if (argv[a] == std::string(GeometryName(g)))
        {
          chosen.push_back(g);
          known = true;
        }
      }
      if (!known)
      {
        std::fprintf(stderr, "unknown family '%s'\n", argv[a]);
        return 2;
      }
    }
    families = chosen;
  }
  if (first > last || draws == 0 || draws > 1000 || last - first > 100000)
  {
    std::fprintf(stderr, "FIRST_SEED <= LAST_SEED and 1 <= DRAWS <= 1000, please\n");
    return 2;
  }
  std::vector<Draw> todo;
  for (Geometry g : families)
    for (unsigned seed = first; seed <= last; ++seed)
      for (unsigned k = 0; k < draws; ++k)
        todo.push_back({ g, seed, k });
  std::vector<Row> rows(todo.size());
  std::atomic<std::size_t> next{ 0 };
  auto work = [&]
  {
    for (std::size_t i = next++; i < todo.size(); i = next++)
    {
      rows[i] = Simulate(todo[i]);
    }
  };
  std::thread helper(work);
  work();
  helper.join();

  FILE* out = std::fopen(argv[1], "w");
  if (!out)
  {
    std::fprintf(stderr, "cannot write %s\n", argv[1]);
    return 1;
  }
  std::fprintf(out, "# condition ranges:");
  for (const Range& r :
    { MeanFlow, TrackingPeriod, TrackingNoise, MaxGradient, SphereRadius, SlewRate, GravityAcross })
  {
    std::fprintf(out, " %s %.17g %.17g;", r.Feature, r.Low, r.High);
  }
  std::fprintf(out, "\nfamily,seed,draw");
  for (const std::string& name : NavigationFeatureNames())
  {
    std::fprintf(out, ",%s", name.c_str());
  }
  std::fprintf(out, ",Clean,Reached,TimeToTargetS,RMSErrorMm,MaxErrorMm\n");
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    std::fprintf(out, "%s,%u,%u", GeometryName(todo[i].Family), todo[i].Seed, todo[i].Index);
    for (double f : rows[i].Features)
    {
      std::fprintf(out, ",%.9g", f);
    }
    std::fprintf(
      out, ",%d,%d,%.6f,%.6f,%.6f\n", rows[i].Clean, rows[i].Reached, rows[i].Time, rows[i].RMS, rows[i].Max);
  }
  std::fclose(out);
  std::printf("%zu runs written to %s\n", rows.size(), argv[1]);
  return 0;
}

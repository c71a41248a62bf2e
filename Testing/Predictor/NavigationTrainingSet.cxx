// SPDX-License-Identifier: BSD-3-Clause
// The Navigation Predictor's training set: seeded path families under seeded conditions, each
// navigated by the default controller as the Ensemble Study navigates a scenario (RunScenario,
// with the dB/dt analysis of its gradient waveform), written as one CSV row of features and
// outcomes.
//
//   MRNavTrainingSet OUT.csv FIRST_SEED LAST_SEED DRAWS [FAMILY ...] [--lines LINES.csv]
//   mpiexec -n P MRNavTrainingSet ...
//
// For every family (default: the controller suite's six and the random tubes), seed and draw:
// the path of MakePath(family, seed) with its lumen scaled, half the time a window of it, and
// conditions drawn from the seed and the draw within the ranges below (the CSV's first line; the
// training script writes them in the data card). With --lines, the family "real" adds the lines
// of LINES.csv (columns line,x,y,z,radius,curvature in mm and 1/mm, as CenterlinePCHIP gives
// them), seed s taking line s modulo their number. Under MPI the runs are split over the
// processes as the Ensemble Study splits its scenarios (every P-th run) and summed on process 0,
// which writes the file; each process runs hardware threads / P workers. The rows come out in
// the same order, and with the same values, whatever the processes and threads.
#include "ControllerSuite.h"
#include "EnsembleStudy.h"
#include "NavigationFeatures.h"

#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace
{
using namespace mrnav;
using namespace mrnav::suite;

// A run's outcomes, after its features in the row.
constexpr const char* Outcomes[] = { "Clean", "Reached", "TimeToTargetS", "RMSErrorMm", "MaxErrorMm",
  "PeakDbDtTPerS", "CompliantNormal" };
constexpr std::size_t OutcomeCount = sizeof(Outcomes) / sizeof(Outcomes[0]);

struct Draw
{
  Geometry Family;
  unsigned Seed, Index;
  const SuitePath* Real = nullptr; ///< the family "real": this line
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

const char* FamilyName(const Draw& draw)
{
  return draw.Real ? "real" : GeometryName(draw.Family);
}

// The features and outcomes of one draw, in the CSV's order.
std::vector<double> Simulate(const Draw& draw)
{
  std::mt19937 random(
    draw.Seed * 104729u + draw.Index * 7907u + (draw.Real ? 997u : static_cast<unsigned>(draw.Family) * 31u));
  auto uniform = [&](const Range& r)
  { return std::uniform_real_distribution<double>(r.Low, r.High)(random); };
  Scenario scenario;
  scenario.Flow = static_cast<FlowPreset>(std::uniform_int_distribution<int>(0, 2)(random));
  const double meanFlow = uniform(MeanFlow);
  NavigationOptions base;
  // Half the runs supine (gravity along the scanner's y axis, the path turned at random in it).
  base.Gravity =
    std::uniform_int_distribution<int>(0, 1)(random) ? Vector3(0.0, -9.81, 0.0) : Vector3::Zero();
  scenario.TrackingPeriod = uniform(TrackingPeriod);
  base.TrackingNoise = uniform(TrackingNoise) * 1e-3;
  // Log-uniform: the clinical class (20-80 mT/m) as often as the inserts' (to 450 mT/m).
  scenario.MaxGradient =
    MaxGradient.Low * std::pow(MaxGradient.High / MaxGradient.Low, uniform({ "", 0.0, 1.0 })) * 1e-3;
  scenario.SphereRadius = uniform(SphereRadius) * 1e-3;
  // Each IEC mode of the ramps (and none) a third of the runs: the study plans them in Normal mode.
  base.RampSafety = static_cast<SafetyMode>(std::uniform_int_distribution<int>(0, 2)(random));
  scenario.NoiseSeed = draw.Seed * 16u + draw.Index;
  base.MaxTime = 60.0;
  // The family's shape with its lumen scaled (0.6-6 mm for the suite's 2-2.5 mm, from cerebral
  // arteries to the aorta's branches), never so narrow that the sphere lacks 0.25 mm of room.
  SuitePath geometry = draw.Real ? *draw.Real : MakePath(draw.Family, draw.Seed);
  const double narrowest = *std::min_element(geometry.Radius.begin(), geometry.Radius.end());
  const double scale = std::max(uniform(LumenScale), (scenario.SphereRadius * 1e3 + 0.25) / narrowest);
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
  // One cardiac cycle of the pulsatile presets, repeated.
  const double cycle = PresetPeriod(scenario.Flow, EffectiveHeartRate(scenario.Flow, 0.0), 1.0);
  const PeriodicFlow none(0.0);
  std::vector<double> row =
    NavigationFeatures(path, ScenarioFlow(scenario, none, meanFlow, cycle), ScenarioOptions(base, scenario));
  const ScenarioOutcome r = RunScenario(path, scenario, base, none, meanFlow, cycle);
  const bool clean = r.Reached && r.WallContacts == 0.0 && r.CorridorViolations == 0.0;
  for (double outcome : { clean ? 1.0 : 0.0, r.Reached ? 1.0 : 0.0, r.TimeToTarget, r.RMSError * 1e3,
         r.MaxError * 1e3, r.PeakDbDt, r.CompliantNormal ? 1.0 : 0.0 })
  {
    row.push_back(outcome);
  }
  return row;
}

// The lines of a CSV written by the training script (line,x,y,z,radius,curvature), in order.
std::vector<SuitePath> ReadLines(const char* file)
{
  std::ifstream in(file);
  std::string text;
  if (!in || !std::getline(in, text) || text != "line,x,y,z,radius,curvature")
  {
    throw std::runtime_error(std::string(file) + ": not a lines file (header line,x,y,z,radius,curvature)");
  }
  std::vector<SuitePath> lines;
  long previous = -1;
  while (std::getline(in, text))
  {
    std::istringstream fields(text);
    long line;
    double v[5];
    char comma;
    if (!(fields >> line >> comma >> v[0] >> comma >> v[1] >> comma >> v[2] >> comma >> v[3] >> comma >>
          v[4]) ||
      line < previous || !std::all_of(v, v + 5, [](double x) { return std::isfinite(x); }) || !(v[3] > 0.0))
    {
      throw std::runtime_error(std::string(file) + ": bad row '" + text +
        "' (give ascending line numbers, finite coordinates and curvature, and a positive radius)");
    }
    if (line != previous)
    {
      lines.emplace_back();
      previous = line;
    }
    lines.back().Points.insert(lines.back().Points.end(), v, v + 3);
    lines.back().Radius.push_back(v[3]);
    lines.back().Curvature.push_back(v[4]);
  }
  for (const SuitePath& l : lines)
  {
    if (l.Radius.size() < 20)
    {
      throw std::runtime_error(std::string(file) + ": a line of fewer than 20 points");
    }
  }
  if (lines.empty())
  {
    throw std::runtime_error(std::string(file) + ": no lines");
  }
  return lines;
}

int Usage(const char* program, const char* problem)
{
  std::fprintf(stderr,
    "%s\nusage: %s OUT.csv FIRST_SEED LAST_SEED DRAWS [FAMILY ...] [--lines LINES.csv] (families by "
    "name, e.g. helix; default all seven, and real with --lines)\n",
    problem, program);
  return 2;
}

int Run(int argc, char** argv, int rank, int processes)
{
  std::vector<char*> args(argv, argv + argc);
  std::vector<SuitePath> real;
  for (std::size_t a = 1; a < args.size(); ++a)
  {
    if (args[a] == std::string("--lines"))
    {
      if (a + 1 == args.size())
      {
        return Usage(argv[0], "--lines needs a file");
      }
      real = ReadLines(args[a + 1]);
      args.erase(args.begin() + a, args.begin() + a + 2);
      break;
    }
  }
  if (args.size() < 5)
  {
    return Usage(argv[0], "too few arguments");
  }
  const unsigned first = std::strtoul(args[2], nullptr, 10), last = std::strtoul(args[3], nullptr, 10);
  const unsigned draws = std::strtoul(args[4], nullptr, 10);
  if (first > last || draws == 0 || draws > 1000 || last - first > 100000)
  {
    return Usage(argv[0], "FIRST_SEED <= LAST_SEED and 1 <= DRAWS <= 1000, please");
  }
  std::vector<Geometry> families = AllGeometries();
  families.push_back(Geometry::RandomTube);
  bool withReal = !real.empty();
  if (args.size() > 5)
  {
    std::vector<Geometry> chosen;
    withReal = false;
    for (std::size_t a = 5; a < args.size(); ++a)
    {
      const std::string name = args[a];
      const auto known =
        std::find_if(families.begin(), families.end(), [&](Geometry g) { return name == GeometryName(g); });
      if (known != families.end())
      {
        chosen.push_back(*known);
      }
      else if (name == "real" && !real.empty())
      {
        withReal = true;
      }
      else
      {
        std::string known = "unknown family '" + name + "': give";
        for (Geometry g : families)
        {
          known += std::string(" '") + GeometryName(g) + "',";
        }
        return Usage(argv[0], (known + " or 'real' with --lines").c_str());
      }
    }
    families = chosen;
  }
  std::vector<Draw> todo;
  for (Geometry g : families)
    for (unsigned seed = first; seed <= last; ++seed)
      for (unsigned k = 0; k < draws; ++k)
        todo.push_back({ g, seed, k });
  if (withReal)
  {
    for (unsigned seed = first; seed <= last; ++seed)
      for (unsigned k = 0; k < draws; ++k)
        todo.push_back({ Geometry::RandomTube, seed, k, &real[seed % real.size()] });
  }

  // This process's share, every processes-th run as the Ensemble Study splits its scenarios,
  // over its workers; the rows (zeros elsewhere) are summed on process 0.
  const std::size_t width = NavigationFeatureNames().size() + OutcomeCount;
  std::vector<double> mine(todo.size() * width, 0.0), all(mine.size(), 0.0);
  std::atomic<std::size_t> next{ static_cast<std::size_t>(rank) };
  std::string failure;
  std::atomic<bool> failed{ false };
  auto work = [&]
  {
    for (std::size_t i = next.fetch_add(processes); i < todo.size(); i = next.fetch_add(processes))
    {
      try
      {
        const std::vector<double> row = Simulate(todo[i]);
        std::copy(row.begin(), row.end(), mine.begin() + i * width);
      }
      catch (const std::exception& e)
      {
        if (!failed.exchange(true))
        {
          failure =
            std::string(FamilyName(todo[i])) + " seed " + std::to_string(todo[i].Seed) + ": " + e.what();
        }
      }
    }
  };
  const unsigned workers =
    std::max(1u, std::thread::hardware_concurrency() / static_cast<unsigned>(processes));
  std::vector<std::thread> helpers;
  for (unsigned w = 1; w < workers; ++w)
  {
    helpers.emplace_back(work);
  }
  work();
  for (std::thread& h : helpers)
  {
    h.join();
  }
  int anyFailed = 0, local = failed ? 1 : 0;
  MPI_Allreduce(&local, &anyFailed, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  if (anyFailed)
  {
    if (failed)
    {
      std::fprintf(stderr, "process %d: %s\n", rank, failure.c_str());
    }
    return 1;
  }
  MPI_Reduce(mine.data(), all.data(), static_cast<int>(all.size()), MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  if (rank != 0)
  {
    return 0;
  }

  FILE* out = std::fopen(args[1], "w");
  if (!out)
  {
    std::fprintf(stderr, "cannot write %s\n", args[1]);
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
  for (const char* name : Outcomes)
  {
    std::fprintf(out, ",%s", name);
  }
  std::fprintf(out, "\n");
  for (std::size_t i = 0; i < todo.size(); ++i)
  {
    std::fprintf(out, "%s,%u,%u", FamilyName(todo[i]), todo[i].Seed, todo[i].Index);
    const double* row = &all[i * width];
    for (std::size_t f = 0; f < width - OutcomeCount; ++f)
    {
      std::fprintf(out, ",%.9g", row[f]);
    }
    const double* o = row + width - OutcomeCount;
    std::fprintf(
      out, ",%d,%d,%.6f,%.6f,%.6f,%.6g,%d\n", int(o[0]), int(o[1]), o[2], o[3], o[4], o[5], int(o[6]));
  }
  std::fclose(out);
  std::printf("%zu runs written to %s by %d process(es)\n", todo.size(), args[1], processes);
  return 0;
}
} // namespace

int main(int argc, char** argv)
{
  MPI_Init(&argc, &argv);
  int rank = 0, processes = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &processes);
  int status;
  try
  {
    status = Run(argc, argv, rank, processes);
  }
  catch (const std::exception& e)
  {
    std::fprintf(stderr, "%s\n", e.what());
    status = 2;
  }
  MPI_Finalize();
  return status;
}

// SPDX-License-Identifier: BSD-3-Clause
// Throughput of the Navigation Predictor against the simulator it stands in for, in the same run:
// paths per second of (a) the bundled model on precomputed features (a batch of 10^4 rows;
// with and without the contributions), (b) features plus model, and (c) the simulation itself, over the
// controller suite's paths under the conditions of the predictor's training. Prints "name value" lines for
// run_benchmarks.py.
#include "ControllerSuite.h"
#include "NavigationFeatures.h"
#include "NavigationPredictor.h"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
  using namespace mrnav;
  using namespace mrnav::suite;
  using Clock = std::chrono::steady_clock;
  if (argc < 2)
  {
    std::fprintf(stderr, "usage: %s MODEL_DIRECTORY\n", argv[0]);
    return 2;
  }
  const NavigationPredictor predictor(argv[1]);
  NavigationOptions o;
  o.Gravity = Vector3::Zero();
  o.OutputEvery = 1 << 30;
  o.MaxTime = 60.0;
  std::vector<SuitePath> geometries;
  for (Geometry g : AllGeometries())
  {
    for (unsigned seed = 1; seed <= 4; ++seed)
    {
      geometries.push_back(MakePath(g, seed));
    }
  }
  const PeriodicFlow flow(0.6);
  auto seconds = [](Clock::time_point start)
  { return std::chrono::duration<double>(Clock::now() - start).count(); };

  auto start = Clock::now();
  std::vector<std::vector<double>> rows;
  for (const SuitePath& g : geometries)
  {
    rows.push_back(NavigationFeatures(g.Path(), flow, o));
  }
  const double featureSeconds = seconds(start) / geometries.size();

  std::vector<std::vector<double>> batch;
  for (std::size_t i = 0; i < 10000; ++i)
  {
    batch.push_back(rows[i % rows.size()]);
  }
  auto perPath = [&](bool contributions)
  {
    double best = 1e300;
    for (int repeat = 0; repeat < 3; ++repeat)
    {
      const auto begin = Clock::now();
      predictor.Predict(batch, contributions);
      best = std::min(best, seconds(begin));
    }
    return best / batch.size();
  };
  const double modelSeconds = perPath(false), explainedSeconds = perPath(true);

  start = Clock::now();
  for (const SuitePath& g : geometries)
  {
    SimulateNavigation(g.Path(), flow, o);
  }
  const double simulationSeconds = seconds(start) / geometries.size();
  std::printf("model_paths_per_second %.6g\n", 1.0 / modelSeconds);
  std::printf("model_with_contributions_paths_per_second %.6g\n", 1.0 / explainedSeconds);
  std::printf("features_and_model_paths_per_second %.6g\n", 1.0 / (featureSeconds + modelSeconds));
  std::printf("simulation_paths_per_second %.6g\n", 1.0 / simulationSeconds);
  return 0;
}

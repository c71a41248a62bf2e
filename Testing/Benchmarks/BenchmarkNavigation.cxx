// SPDX-License-Identifier: BSD-3-Clause
// Throughput of the navigation simulator: integration steps per second on one core.
// Prints "name value" lines for run_benchmarks.py, which times NumPy in the same run.
#include "NavigationSimulator.h"

#include <chrono>
#include <cstdio>
#include <vector>

int main()
{
  using namespace mrnav;
  // A straight vessel of 1.2 m (radius 5 mm): 100 s of open-loop navigation against a 1 ml/s
  // plug flow at 2 mT/m moves the sphere about 1 m, so the run lasts the full 100 s.
  std::vector<double> xyz, radius;
  for (int i = 0; i <= 1200; ++i)
  {
    xyz.insert(xyz.end(), { double(i), 0.0, 0.0 });
    radius.push_back(5.0);
  }
  const NavigationPath path(xyz.data(), radius.data(), nullptr, radius.size());
  NavigationOptions o;
  o.Controller = ControllerMode::OpenLoop;
  o.ConstantGradient = Vector3(0.002, 0.0, 0.0);
  o.Gravity = Vector3::Zero();
  o.Profile = FlowProfile::Plug;
  o.FlowDirection = -1.0;
  o.MaxTime = 100.0;

  for (ControllerMode mode :
    { ControllerMode::OpenLoop, ControllerMode::SeedPID, ControllerMode::Predictive })
  {
    o.Controller = mode;
    double best = 1e300;
    NavigationResult result;
    for (int repeat = 0; repeat < 3; ++repeat)
    {
      const auto start = std::chrono::steady_clock::now();
      result = SimulateNavigation(path, PeriodicFlow(1.0), o);
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    const char* name = mode == ControllerMode::OpenLoop ? "open_loop"
      : mode == ControllerMode::SeedPID                 ? "seed_pid"
                                                        : "predictive";
    const double simulated = result.Samples.back().Time;
    std::printf("%s_steps_per_second %.6g\n", name, result.Steps / best);
    std::printf("%s_real_time_factor %.6g\n", name, simulated / best);
    std::printf("%s_simulated_seconds %.6g\n", name, simulated);
    std::printf("%s_recorded_samples %zu\n", name, result.Samples.size());
    if (mode == ControllerMode::OpenLoop)
    {
      std::printf("open_loop_final_velocity %.9g\n", result.Samples.back().Velocity.x());
    }
  }
  return 0;
}

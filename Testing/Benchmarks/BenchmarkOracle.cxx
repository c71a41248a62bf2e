// SPDX-License-Identifier: BSD-3-Clause
// How good could the controller be? The controller suite's oracle (ControllerSuite.h: the
// Predictive plan with the sphere tracked at every update without latency or noise, iterated to
// convergence) beside the default Predictive controller, per family and tracking period, for the
// main cases and the supine ones on the high-gradient insert. The oracle does not depend on the
// tracking period or its noise, so it runs once per geometry, seed and flow; the default runs the
// suite's grid (Tp 0.05-0.3 s, noise 0, 0.1 and 0.3 mm). Where the oracle fails too, the case is
// beyond what the plan allows. With a horizon of a whole cardiac cycle the oracle held fewer runs
// than the default (1212 against 1255 of 1296 on seeds 1001-1003): the plan's cost over a long
// horizon trades the axis now for the path later.
//
//     BenchmarkOracle [seed...]   (seeds 1001 1002 1003 unless given)
#include "ControllerSuite.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <tuple>

int main(int argc, char** argv)
{
  using namespace mrnav;
  using namespace mrnav::suite;
  const std::vector<unsigned> seeds = SeedsFromArguments(argc, argv, 1, { 1001, 1002, 1003 });
  const std::vector<FlowPreset> flows = { FlowPreset::Steady, FlowPreset::Normal, FlowPreset::Tachycardia };
  std::vector<SuiteCase> oracleCases = MakeCases(AllGeometries(), seeds, flows, { 0.1 }, { 0.0 });
  std::vector<SuiteCase> cases =
    MakeCases(AllGeometries(), seeds, flows, { 0.05, 0.1, 0.2, 0.3 }, { 0.0, 0.1e-3, 0.3e-3 });
  for (auto* list : { &oracleCases, &cases }) // and the supine family on the insert, reported apart
  {
    for (SuiteCase c : std::vector<SuiteCase>(*list))
    {
      c.SupineOnInsert = true;
      list->push_back(c);
    }
  }
  std::vector<SuiteRun> oracle(oracleCases.size()), predictive(cases.size());
  ForEachOnEveryCore(oracle.size() + predictive.size(),
    [&](std::size_t k)
    {
      if (k < oracle.size())
      {
        oracle[k] = Run(oracleCases[k], SuiteController::Oracle);
      }
      else
      {
        predictive[k - oracle.size()] = Run(cases[k - oracle.size()], SuiteController::Predictive);
      }
    });
  // The oracle's outcome per (supine, geometry, seed, flow); the tallies per (supine, geometry,
  // Tp ms): the oracle's clean runs, the default's, the default's losses where the oracle held,
  // and the cases either one holds (the best known).
  auto where = [](const SuiteCase& c)
  { return std::make_tuple(int(c.SupineOnInsert), int(c.Shape), c.Seed, int(c.Flow)); };
  std::map<std::tuple<int, int, unsigned, int>, bool> oracleClean;
  for (const SuiteRun& r : oracle)
  {
    oracleClean[where(r.Case)] = r.Clean;
  }
  std::map<std::tuple<int, int, int>, std::array<int, 5>> tally; // oracle, default, runs, lost, best
  for (const SuiteRun& r : predictive)
  {
    const bool held = oracleClean[where(r.Case)];
    auto& t =
      tally[{ int(r.Case.SupineOnInsert), int(r.Case.Shape), int(r.Case.TrackingPeriod * 1000 + 0.5) }];
    t[0] += held;
    t[1] += r.Clean;
    ++t[2];
    t[3] += held && !r.Clean;
    t[4] += held || r.Clean;
  }
  std::printf("%-7s %-16s %4s | %12s %13s %6s | %s | %s\n", "", "family", "Tp", "oracle clean",
    "default clean", "gap", "default lost where the oracle held", "oracle lost where the default held");
  for (const auto& [key, t] : tally)
  {
    const auto [supine, shape, tp] = key;
    std::printf("%-7s %-16s %4d | %5d of %3d %6d of %3d %5.0f%% | %33d | %d\n", supine ? "supine" : "main",
      GeometryName(static_cast<Geometry>(shape)), tp, t[0], t[2], t[1], t[2], 100.0 * (t[0] - t[1]) / t[2],
      t[3], t[4] - t[0]);
  }
  int clean = 0;
  for (const SuiteRun& r : oracle)
  {
    clean += r.Clean;
  }
  std::printf("oracle_clean_share %.3f\n", static_cast<double>(clean) / oracle.size());
  return 0;
}

// SPDX-License-Identifier: BSD-3-Clause
// The controller benchmark suite (Testing/Support/ControllerSuite.h): every case per controller,
// a summary per geometry and tracking period, and a CSV of every run for run_benchmarks.py's
// figure. Prints "name value" lines for run_benchmarks.py after the table.
//
//     BenchmarkControllers [runs.csv [seed...]]   (seeds 1 2 3 unless given)
#include "ControllerSuite.h"

#include <cstdio>
#include <cstdlib>
#include <map>

int main(int argc, char** argv)
{
  using namespace mrnav;
  using namespace mrnav::suite;
  const std::vector<SuiteController> controllers = { SuiteController::Predictive, SuiteController::SeedPID,
    SuiteController::Feedforward };
  const std::vector<FlowPreset> flows = { FlowPreset::Steady, FlowPreset::Normal, FlowPreset::Tachycardia };
  std::vector<unsigned> seeds;
  for (int i = 2; i < argc; ++i)
  {
    seeds.push_back(static_cast<unsigned>(std::strtoul(argv[i], nullptr, 10)));
  }
  if (seeds.empty())
  {
    seeds = { 1, 2, 3 };
  }
  std::vector<SuiteCase> cases =
    MakeCases(AllGeometries(), seeds, flows, { 0.05, 0.1, 0.2, 0.3 }, { 0.0, 0.1e-3, 0.3e-3 });
  const std::size_t main = cases.size();
  // The supine family on the high-gradient insert, reported on its own.
  for (SuiteCase c : MakeCases(AllGeometries(), seeds, flows, { 0.1, 0.2 }, { 0.0, 0.1e-3 }))
  {
    c.SupineOnInsert = true;
    cases.push_back(c);
  }
  std::FILE* csv = argc > 1 ? std::fopen(argv[1], "w") : nullptr;
  if (csv)
  {
    std::fprintf(csv,
      "controller,geometry,seed,flow,mean_flow,tracking_period,noise_mm,clean,reached,"
      "wall_contacts,violations,rms_mm,max_mm,time_s,peak_gradient_mTm,peak_dbdt_Ts,family\n");
  }
  struct Tally
  {
    int Runs = 0, Clean = 0;
    double Rms = 0.0, Max = 0.0, Time = 0.0, Gradient = 0.0, DbDt = 0.0;
    int Reached = 0;
  };
  std::map<std::pair<int, int>, Tally> overall;          // (controller, -1) and (controller, tp ms)
  std::map<std::tuple<int, int, int>, Tally> byGeometry; // (controller, geometry, tp ms)
  std::map<int, int> cleanAtSteadyCurved02, steadyCurved02;
  std::map<int, int> baselineCleanMissed; // Feedforward clean but this controller not
  std::map<int, int> cleanSupine, supine, baselineCleanMissedSupine;
  for (const SuiteCase& c : cases)
  {
    bool baselineClean = false;
    std::vector<SuiteRun> runs;
    for (SuiteController k : controllers)
    {
      runs.push_back(Run(c, k));
      if (k == SuiteController::Feedforward)
      {
        baselineClean = runs.back().Clean;
      }
    }
    for (const SuiteRun& r : runs)
    {
      if (csv)
      {
        std::fprintf(csv, "%s,%s,%u,%d,%.3f,%.3f,%.2f,%d,%d,%d,%d,%.4f,%.4f,%.3f,%.2f,%.2f,%s\n",
          ControllerName(r.Controller), GeometryName(c.Shape), c.Seed, static_cast<int>(c.Flow), c.MeanFlow,
          c.TrackingPeriod, c.TrackingNoise * 1e3, r.Clean, r.Reached, r.WallContacts, r.Violations,
          r.RMSError * 1e3, r.MaxError * 1e3, r.TimeToTarget, r.PeakGradient * 1e3, r.PeakDbDt,
          c.SupineOnInsert ? "supine-insert" : "main");
      }
      if (c.SupineOnInsert)
      {
        const int k = static_cast<int>(r.Controller);
        ++supine[k];
        cleanSupine[k] += r.Clean;
        baselineCleanMissedSupine[k] += baselineClean && !r.Clean;
        continue;
      }
      const int k = static_cast<int>(r.Controller),
                tp = static_cast<int>(std::lround(c.TrackingPeriod * 1e3));
      for (Tally* t :
        { &overall[{ k, -1 }], &overall[{ k, tp }], &byGeometry[{ k, static_cast<int>(c.Shape), tp }] })
      {
        ++t->Runs;
        t->Clean += r.Clean;
        t->Reached += r.Reached;
        t->Rms += r.RMSError;
        t->Max = std::max(t->Max, r.MaxError);
        t->Time += r.Reached ? r.TimeToTarget : 0.0;
        t->Gradient = std::max(t->Gradient, r.PeakGradient);
        t->DbDt = std::max(t->DbDt, r.PeakDbDt);
      }
      if (c.Flow == FlowPreset::Steady && std::abs(c.TrackingPeriod - 0.2) < 1e-9 &&
        c.Shape != Geometry::Stenosis)
      {
        ++steadyCurved02[k];
        cleanAtSteadyCurved02[k] += r.Clean;
      }
      baselineCleanMissed[k] += baselineClean && !r.Clean;
    }
  }
  if (csv)
  {
    std::fclose(csv);
  }
  std::printf(
    "# %zu cases x %zu controllers (6 geometries x %zu seeds x 3 flows x 4 tracking periods x 3 noises); "
    "and %zu supine on the insert (Tp 0.1, 0.2 s; noise 0, 0.1 mm)\n",
    main, controllers.size(), seeds.size(), cases.size() - main);
  std::printf("# %-12s %-16s %6s %8s %9s %8s %8s %10s %10s\n", "controller", "geometry", "Tp", "clean",
    "RMS mm", "max mm", "time s", "peak mT/m", "dB/dt T/s");
  for (const auto& [key, t] : byGeometry)
  {
    const auto [k, g, tp] = key;
    std::printf("# %-12s %-16s %6.2f %7.0f%% %9.3f %8.3f %8.1f %10.1f %10.1f\n",
      ControllerName(static_cast<SuiteController>(k)), GeometryName(static_cast<Geometry>(g)), tp * 1e-3,
      100.0 * t.Clean / t.Runs, 1e3 * t.Rms / t.Runs, 1e3 * t.Max, t.Reached ? t.Time / t.Reached : 0.0,
      1e3 * t.Gradient, t.DbDt);
  }
  for (SuiteController controller : controllers)
  {
    const int k = static_cast<int>(controller);
    const char* name = controller == SuiteController::Predictive ? "predictive"
      : controller == SuiteController::SeedPID                   ? "seed_pid"
                                                                 : "feedforward";
    const Tally& t = overall[{ k, -1 }];
    std::printf("%s_clean_share %.6g\n", name, double(t.Clean) / t.Runs);
    for (int tp : { 50, 100, 200, 300 })
    {
      std::printf(
        "%s_clean_share_tp%d %.6g\n", name, tp, double(overall[{ k, tp }].Clean) / overall[{ k, tp }].Runs);
    }
    std::printf("%s_clean_share_steady_curved_tp200 %.6g\n", name,
      double(cleanAtSteadyCurved02[k]) / steadyCurved02[k]);
    std::printf("%s_rms_mm %.6g\n", name, 1e3 * t.Rms / t.Runs);
    std::printf("%s_max_mm %.6g\n", name, 1e3 * t.Max);
    std::printf("%s_mean_time_s %.6g\n", name, t.Reached ? t.Time / t.Reached : 0.0);
    std::printf("%s_peak_dbdt %.6g\n", name, t.DbDt);
    std::printf("%s_baseline_clean_missed %d\n", name, baselineCleanMissed[k]);
    std::printf("%s_clean_share_supine_insert %.6g\n", name, double(cleanSupine[k]) / supine[k]);
    std::printf("%s_baseline_clean_missed_supine_insert %d\n", name, baselineCleanMissedSupine[k]);
  }
  return 0;
}

// SPDX-License-Identifier: BSD-3-Clause
// Does the Navigability Map agree with the simulator? On the controller suite (reserved seeds,
// the default Predictive controller), each case's map verdict (the per-axis gradient it requires
// within 90 % of the scanner's limit) against its clean-arrival probability over the procedure's
// uncertainty (40 draws of ProcedureUncertainty's defaults, the lumen +-0.1 mm, doubled up to 320
// while the interval straddles its answer, as the study runs it): navigable when the Wilson 95 %
// lower bound is at least 0.9. Prints the confusion table per
// family and tracking period, then in all, for the main cases (gravity off, the seed's scanner)
// and the supine ones on the high-gradient insert, 0.2 mm of tracking noise in both; and how many
// cases keep their answer at 0.99 and 1.01 of the mean flow (the study's --flow-scale check).
// The map is judged twice: at the lumen as given, and at the narrowest lumen the draws allow (0.1 mm
// narrower here; the study narrows it by its own lumen uncertainty).
//
//     BenchmarkVerdict [seed...]   (seeds 1001 1002 unless given)
#include "ControllerSuite.h"
#include "EnsembleStudy.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <map>
#include <string>
#include <tuple>

int main(int argc, char** argv)
{
  using namespace mrnav;
  using namespace mrnav::suite;
  const std::vector<unsigned> seeds = SeedsFromArguments(argc, argv, 1, { 1001, 1002 });
  std::vector<SuiteCase> cases = MakeCases(AllGeometries(), seeds,
    { FlowPreset::Steady, FlowPreset::Normal, FlowPreset::Tachycardia }, { 0.1, 0.2 }, { 0.2e-3 });
  const std::size_t main = cases.size();
  for (SuiteCase c : std::vector<SuiteCase>(cases)) // the supine family on the insert, reported apart
  {
    c.SupineOnInsert = true;
    cases.push_back(c);
  }
  constexpr std::size_t draws = 40, mostDraws = 320;
  constexpr double margin = 0.9, level = 0.9;
  ProcedureUncertainty uncertainty;
  uncertainty.LumenRadius = 0.1e-3;
  struct Answer
  {
    std::array<bool, 2> MapFeasible{ false, false }; // at the lumen as given, at the narrowest
    Proportion Clean;
    int Answer = 0, AtLess = 0,
        AtMore = 0; // 1 navigable, -1 not, 0 undecided: at 1, 0.99 and 1.01 of the flow
  };
  std::vector<Answer> answers(cases.size());
  ForEachOnEveryCore(cases.size(),
    [&](std::size_t k)
    {
      const SuiteCase& c = cases[k];
      const NavigationPath path = MakePath(c.Shape, c.Seed).Path();
      const PeriodicFlow flow = CaseFlow(c);
      const NavigationOptions o = CaseOptions(c, SuiteController::Predictive);
      for (int narrowest : { 0, 1 })
      {
        const NavigationPath lumen = narrowest ? path.Widened(-uncertainty.LumenRadius) : path;
        answers[k].MapFeasible[narrowest] =
          AssessRequirements(lumen, flow, o).RequiredMaxGradient <= margin * o.MaxGradient.minCoeff();
      }
      Scenario nominal;
      nominal.Flow = c.Flow;
      nominal.TrackingPeriod = c.TrackingPeriod;
      // As the study decides: the draws doubled while the interval straddles its answer.
      auto decide = [&](double flowScale, Proportion& p)
      {
        std::size_t clean = 0, runs = 0;
        for (std::size_t more = draws; more > 0; more = std::min(runs, mostDraws - runs))
        {
          for (const Scenario& s : UncertaintyEnsemble({ nominal }, uncertainty, more, c.Seed, runs))
          {
            clean += RunScenario(path, s, o, flow, flowScale * c.MeanFlow, 1.0).Clean();
          }
          runs += more;
          p = WilsonInterval(clean, runs);
          if (p.Low >= level || p.High < 0.5)
          {
            break;
          }
        }
        return p.Low >= level ? 1 : p.High < 0.5 ? -1 : 0;
      };
      Proportion less, more;
      answers[k].Answer = decide(1.0, answers[k].Clean);
      answers[k].AtLess = decide(0.99, less);
      answers[k].AtMore = decide(1.01, more);
    });
  // (map at the narrowest lumen, supine, family, Tp ms) -> {map feasible and navigable, feasible
  // not navigable, infeasible navigable, infeasible not navigable, sum of the probabilities}; -1:
  // all of them
  std::map<std::tuple<int, int, int, int>, std::array<double, 5>> table;
  for (std::size_t k = 0; k < cases.size(); ++k)
  {
    const bool navigable = answers[k].Clean.Low >= level;
    const int supine = k >= main;
    for (int narrowest : { 0, 1 })
    {
      const int cell = answers[k].MapFeasible[narrowest] ? (navigable ? 0 : 1) : (navigable ? 2 : 3);
      for (const auto key : { std::make_tuple(narrowest, supine, static_cast<int>(cases[k].Shape),
                                static_cast<int>(cases[k].TrackingPeriod * 1000 + 0.5)),
             std::make_tuple(narrowest, supine, -1, -1) })
      {
        table[key][cell] += 1.0;
        table[key][4] += answers[k].Clean.Estimate;
      }
    }
  }
  std::printf(
    "%d draws per case (doubled up to %d until decided), map feasible within %.0f %% of the limit, navigable "
    "at a lower bound >= %.1f\n",
    static_cast<int>(draws), static_cast<int>(mostDraws), 100 * margin, level);
  std::printf("%-9s %-7s %-15s %4s %6s | %15s %14s %14s %13s | %s\n", "lumen", "", "family", "Tp", "cases",
    "map yes sim yes", "map yes sim no", "map no sim yes", "map no sim no", "mean p");
  for (const auto& [key, t] : table)
  {
    const auto [narrowest, supine, shape, tp] = key;
    const double n = t[0] + t[1] + t[2] + t[3];
    std::printf("%-9s %-7s %-15s %4s %6.0f | %15.0f %14.0f %14.0f %13.0f | %.3f\n",
      narrowest ? "narrowest" : "as given", supine ? "supine" : "main",
      shape < 0 ? "all" : GeometryName(static_cast<Geometry>(shape)),
      tp < 0 ? "all" : std::to_string(tp).c_str(), n, t[0], t[1], t[2], t[3], t[4] / n);
  }
  // The verdict's stability: the same answer at 0.99, 1 and 1.01 of the mean flow.
  std::array<int, 2> same{ 0, 0 }, undecided{ 0, 0 };
  for (std::size_t k = 0; k < cases.size(); ++k)
  {
    same[k >= main] += answers[k].AtLess == answers[k].Answer && answers[k].AtMore == answers[k].Answer;
    undecided[k >= main] += answers[k].Answer == 0;
  }
  for (int supine : { 0, 1 })
  {
    std::printf("verdict_same_at_flow_0.99_1_1.01_%s %d of %d (%d undecided at 1)\n",
      supine ? "supine" : "main", same[supine], static_cast<int>(supine ? cases.size() - main : main),
      undecided[supine]);
  }
  for (int narrowest : { 0, 1 })
  {
    for (int supine : { 0, 1 })
    {
      const auto& all = table[{ narrowest, supine, -1, -1 }];
      std::printf("verdict_map_agreement_%s%s %.3f\n", supine ? "supine" : "main",
        narrowest ? "_narrowest_lumen" : "", (all[0] + all[3]) / (all[0] + all[1] + all[2] + all[3]));
    }
  }
  return 0;
}

// SPDX-License-Identifier: BSD-3-Clause
// The uncertainty ensemble's draws (within their ranges, the same draw for every scenario,
// reproducible, refused when a range is bad or the budget too small) and the Wilson interval
// against published values.
#include "EnsembleStudy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using namespace mrnav;

// Wilson (1927) score intervals at 95 %, as tabulated by Newcombe (Stat. Med. 17 (1998) 857,
// Table II, method 3): 81 of 263 -> 0.2553-0.3662, 15 of 148 -> 0.0624-0.1605, 0 of 20 -> 0-0.1611,
// 1 of 29 -> 0.0061-0.1718; and all of n: the lower bound n / (n + z^2) in closed form.
TEST(WilsonInterval, MatchesPublishedIntervals)
{
  struct Case
  {
    std::size_t Successes, Runs;
    double Low, High;
  };
  for (const Case c : { Case{ 81, 263, 0.2553, 0.3662 }, Case{ 15, 148, 0.0624, 0.1605 },
         Case{ 0, 20, 0.0, 0.1611 }, Case{ 1, 29, 0.0061, 0.1718 } })
  {
    const Proportion p = WilsonInterval(c.Successes, c.Runs);
    EXPECT_NEAR(p.Estimate, double(c.Successes) / c.Runs, 1e-15);
    EXPECT_NEAR(p.Low, c.Low, 5e-5) << c.Successes << " of " << c.Runs;
    EXPECT_NEAR(p.High, c.High, 5e-5) << c.Successes << " of " << c.Runs;
  }
  const double z = 1.959963984540054;
  for (std::size_t n : { 10u, 35u, 40u })
  {
    const Proportion all = WilsonInterval(n, n);
    EXPECT_NEAR(all.Low, n / (n + z * z), 1e-12);
    EXPECT_DOUBLE_EQ(all.High, 1.0);
  }
  EXPECT_LT(WilsonInterval(34, 34).Low, 0.9); // the study's 0.9 needs 35 clean runs of 35
  EXPECT_GT(WilsonInterval(35, 35).Low, 0.9);
  EXPECT_THROW(WilsonInterval(0, 0), std::invalid_argument);
  EXPECT_THROW(WilsonInterval(3, 2), std::invalid_argument);
}

TEST(UncertaintyEnsemble, DrawsWithinTheRangesTheSameForEveryScenarioAndReproducibly)
{
  Scenario steady, normal;
  normal.Flow = FlowPreset::Normal;
  normal.TrackingPeriod = 0.2;
  ProcedureUncertainty u;
  u.LumenRadius = 0.2e-3;
  const std::vector<Scenario> drawn = UncertaintyEnsemble({ steady, normal }, u, 50, 3);
  ASSERT_EQ(drawn.size(), 100u);
  double lowest = 2.0, highest = 0.0;
  for (std::size_t j = 0; j < 50; ++j)
  {
    const Scenario &a = drawn[j], &b = drawn[50 + j];
    EXPECT_EQ(a.Nominal, 0u);
    EXPECT_EQ(b.Nominal, 1u);
    EXPECT_EQ(b.TrackingPeriod, 0.2);
    EXPECT_EQ(a.MeanFlowScale, b.MeanFlowScale); // common random numbers
    EXPECT_EQ(a.NoiseSeed, b.NoiseSeed);
    EXPECT_EQ(a.ReleasePhase, b.ReleasePhase);
    EXPECT_LE(std::abs(a.MeanFlowScale - 1.0), 0.15);
    EXPECT_LE(std::abs(a.MagnetizationScale - 1.0), 0.05);
    EXPECT_LE(std::abs(a.RadiusOffset), 0.2e-3);
    EXPECT_GE(a.ReleasePhase, 0.0);
    EXPECT_LT(a.ReleasePhase, 1.0);
    EXPECT_EQ(a.HeartRate, 0.0); // steady flow has no heart rate to vary
    EXPECT_LE(std::abs(b.HeartRate / 70.0 - 1.0), 0.10);
    lowest = std::min(lowest, a.MeanFlowScale);
    highest = std::max(highest, a.MeanFlowScale);
  }
  EXPECT_LT(lowest, 0.95); // the draws spread over the range
  EXPECT_GT(highest, 1.05);
  const std::vector<Scenario> again = UncertaintyEnsemble({ steady, normal }, u, 50, 3);
  const std::vector<Scenario> other = UncertaintyEnsemble({ steady, normal }, u, 50, 4);
  EXPECT_EQ(again[17].MeanFlowScale, drawn[17].MeanFlowScale);
  EXPECT_EQ(again[17].NoiseSeed, drawn[17].NoiseSeed);
  EXPECT_NE(other[17].MeanFlowScale, drawn[17].MeanFlowScale);
  // Extended: draws 30-49 alone are the last 20 of the 50.
  const std::vector<Scenario> later = UncertaintyEnsemble({ steady, normal }, u, 20, 3, 30);
  ASSERT_EQ(later.size(), 40u);
  for (std::size_t j = 0; j < 20; ++j)
  {
    EXPECT_EQ(later[j].MeanFlowScale, drawn[30 + j].MeanFlowScale);
    EXPECT_EQ(later[20 + j].NoiseSeed, drawn[80 + j].NoiseSeed);
    EXPECT_EQ(later[20 + j].Nominal, 1u);
  }
  ProcedureUncertainty none{ 0.0, 0.0, 0.0, 0.0, false };
  for (const Scenario& s : UncertaintyEnsemble({ normal }, none, 5, 1))
  {
    EXPECT_EQ(s.MeanFlowScale, 1.0);
    EXPECT_EQ(s.MagnetizationScale, 1.0);
    EXPECT_EQ(s.HeartRate, 70.0);
    EXPECT_LT(s.ReleasePhase, 0.0); // the base's release phase
  }
}

TEST(UncertaintyEnsemble, BadRangesAndBudgetsAreRefusedWithAReason)
{
  const Scenario s;
  auto refused =
    [&](ProcedureUncertainty u, std::size_t draws, std::size_t scenarios, const std::string& fragment)
  {
    try
    {
      UncertaintyEnsemble(std::vector<Scenario>(scenarios, s), u, draws, 1);
      ADD_FAILURE() << "accepted: " << fragment;
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  ProcedureUncertainty u;
  u.MeanFlow = -0.1;
  refused(u, 10, 1, "MeanFlowUncertainty");
  u = {};
  u.MeanFlow = 1.0; // a draw's flow would reach zero
  refused(u, 10, 1, "zero or negative");
  u = {};
  u.HeartRate = std::nan("");
  refused(u, 10, 1, "HeartRateUncertainty");
  u = {};
  u.Magnetization = 1.5;
  refused(u, 10, 1, "MagnetizationUncertainty");
  u = {};
  u.LumenRadius = -1e-4;
  refused(u, 10, 1, "LumenRadiusUncertainty");
  refused({}, 0, 1, "at least one draw");
  refused({}, 1000, MaximumEnsembleRuns / 1000 + 1, "budget");
}
} // namespace

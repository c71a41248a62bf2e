// SPDX-License-Identifier: BSD-3-Clause
// The controller benchmark suite in small (the full table is BenchmarkControllers): on seeded
// paths and conditions no controller was tuned on, the Predictive default against the seed's
// PID and the plain feedforward baseline. The controllers' constants were chosen on the suite's
// seeds 1-18 (Testing/README.md); the tests draw from the reserved seeds, 1000 and above.
#include "ControllerSuite.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

namespace
{
using namespace mrnav;
using namespace mrnav::suite;

TEST(ControllerSuite, PredictiveArrivesCleanlyWhereTheBaselineDoesAndWhereThePIDDoesNot)
{
  const std::vector<SuiteCase> cases = MakeCases(AllGeometries(), { 1001, 1002, 1003 },
    { FlowPreset::Steady, FlowPreset::Normal }, { 0.1, 0.2 }, { 0.0, 0.1e-3 });
  int predictive = 0, pid = 0, baseline = 0, missed = 0, steadyCurved = 0, steadyCurvedClean = 0;
  for (const SuiteCase& c : cases)
  {
    const SuiteRun p = suite::Run(c, SuiteController::Predictive);
    const SuiteRun s = suite::Run(c, SuiteController::SeedPID);
    const SuiteRun f = suite::Run(c, SuiteController::Feedforward);
    predictive += p.Clean;
    pid += s.Clean;
    baseline += f.Clean;
    missed += f.Clean && !p.Clean;
    if (c.Flow == FlowPreset::Steady && c.TrackingPeriod == 0.2 && c.TrackingNoise == 0.0 &&
      c.Shape != Geometry::Stenosis)
    {
      ++steadyCurved;
      steadyCurvedClean += p.Clean;
    }
    ASSERT_LE(p.PeakGradient, std::sqrt(3.0) * 0.040 + 1e-12);
  }
  const double n = static_cast<double>(cases.size());
  std::cout << "clean: Predictive " << predictive / n << ", SeedPID " << pid / n << ", feedforward "
            << baseline / n << " of " << cases.size() << " cases; baseline-clean cases the Predictive misses "
            << missed << " of " << baseline << "; steady curved at Tp 0.2 s without noise "
            << steadyCurvedClean << " of " << steadyCurved << "\n";
  EXPECT_GE(predictive, baseline + cases.size() / 5) << "the Predictive default is not clearly better";
  EXPECT_GE(predictive, 2 * pid);
  EXPECT_LE(missed, baseline / 20) << "the Predictive misses more than 5 % of what the baseline holds";
  EXPECT_GE(steadyCurvedClean, 0.85 * steadyCurved);
}

TEST(ControllerSuite, TheGeneratorIsSeededAndItsPathsFitTheSphere)
{
  for (Geometry g : AllGeometries())
  {
    const SuitePath a = MakePath(g, 7), b = MakePath(g, 7), c = MakePath(g, 8);
    EXPECT_EQ(a.Points, b.Points) << GeometryName(g);
    EXPECT_NE(a.Points, c.Points) << GeometryName(g);
    const NavigationPath path = a.Path();
    EXPECT_GT(path.Length(), 40e-3) << GeometryName(g);
    EXPECT_GT(path.MinimumRadius(), 0.3e-3 + 0.1e-3) << GeometryName(g) << ": the corridor closes";
  }
}
} // namespace

// A scenario of the scale of Folio & Ferreira (IEEE T-RO 2017, doi 10.1109/TRO.2016.2638446): a
// 750 um steel sphere steered at about 4 mm/s through a planar phantom under +-15 mT/m, where
// they report a tracking error below 800 um. Not from the paper, and said so: the steel's
// magnetisation (mu0 M = 1.6 T, saturated in the bore, typical of a bearing steel), water in the
// channels without flow, a 1.5 mm channel radius, the plane horizontal (the channel floor
// carries the weight, as in a 2-D phantom: gravity off) and the tracking noise.
TEST(ControllerSuite, AFolioAndFerreiraScaleScenarioTracksWithinTheirPublishedError)
{
  for (double noise : { 0.0, 0.1e-3, 0.2e-3 })
  {
    double worst = 0.0, rms = 0.0;
    int runs = 0;
    for (unsigned seed : { 1004, 1005, 1006 })
    {
      SuitePath geometry = MakePath(Geometry::SBend, seed);
      std::fill(geometry.Radius.begin(), geometry.Radius.end(), 1.5);
      const NavigationPath path = geometry.Path();
      NavigationOptions o;
      o.Sphere.Radius = 0.375e-3;
      o.Sphere.Density = 7810.0;
      o.Sphere.Magnetization = 1.6 / (4e-7 * 3.14159265358979323846);
      o.BloodDensity = 1000.0;
      o.BloodViscosity = 1.0e-3;
      o.Gravity = Vector3::Zero();
      o.MaxGradient = Vector3::Constant(0.015);
      o.V0 = 4e-3;
      o.TrackingNoise = noise;
      o.NoiseSeed = seed;
      o.MaxTime = 60.0;
      const NavigationResult r = SimulateNavigation(path, PeriodicFlow(0.0), o);
      EXPECT_TRUE(r.Reached) << r.Explanation;
      EXPECT_EQ(r.WallContacts, 0);
      worst = std::max(worst, r.MaxError);
      rms += r.RMSError;
      ++runs;
    }
    std::cout << "Folio-scale scenario, tracking noise " << noise * 1e3 << " mm: RMS error "
              << rms / runs * 1e3 << " mm, largest " << worst * 1e3
              << " mm (Folio & Ferreira: below 0.8 mm)\n";
    if (noise == 0.0)
    {
      EXPECT_LT(worst, 0.8e-3);
    }
  }
}

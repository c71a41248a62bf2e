// SPDX-License-Identifier: BSD-3-Clause
// The Navigation Predictor's features against their closed forms on a straight tube and a
// quarter circle, and the options the training kept at their defaults.
#include "NavigationFeatures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
using namespace mrnav;
constexpr double Pi = 3.14159265358979323846;

double Feature(const std::vector<double>& f, const char* name)
{
  const auto& names = NavigationFeatureNames();
  const auto it = std::find(names.begin(), names.end(), name);
  EXPECT_NE(it, names.end()) << name;
  return f[it - names.begin()];
}

TEST(NavigationFeatures, AStraightTubeAndAQuarterCircleInClosedForm)
{
  NavigationOptions o;
  o.Gravity = Vector3(0.0, -9.81, 0.0);
  // 60 mm along x, lumen 2 mm with a 1.4 mm neck at 30 mm; still blood: the plan cruises at V0.
  std::vector<double> xyz, radius;
  for (int i = 0; i <= 600; ++i)
  {
    xyz.insert(xyz.end(), { 0.1 * i, 0.0, 0.0 });
    radius.push_back(i == 300 ? 1.4 : 2.0);
  }
  const NavigationPath straight(xyz.data(), radius.data(), nullptr, radius.size());
  const std::vector<double> f = NavigationFeatures(straight, PeriodicFlow(0.0), o);
  ASSERT_EQ(f.size(), NavigationFeatureNames().size());
  EXPECT_NEAR(Feature(f, "LengthMm"), 60.0, 1e-9);
  EXPECT_NEAR(Feature(f, "Tortuosity"), 1.0, 1e-12);
  EXPECT_EQ(Feature(f, "MaxCurvaturePerMm"), 0.0);
  EXPECT_EQ(Feature(f, "TotalTurningRad"), 0.0);
  EXPECT_EQ(Feature(f, "MaxTorsionPerMm"), 0.0) << "a straight path has no osculating plane";
  EXPECT_NEAR(Feature(f, "MinRadiusMm"), 1.4, 1e-12);
  EXPECT_NEAR(Feature(f, "MedianRadiusMm"), 2.0, 1e-12);
  EXPECT_NEAR(Feature(f, "StenosisDepth"), 0.3, 1e-12);
  EXPECT_NEAR(Feature(f, "TightestCorridorMm"), 1.4 - 0.3 - 0.1, 1e-12);
  EXPECT_NEAR(Feature(f, "GravityAcrossMPerS2"), 9.81, 1e-12) << "gravity wholly across a path along x";
  EXPECT_NEAR(Feature(f, "PlannedTimeS"), 0.060 / o.V0, 1e-9) << "the length at the cruising speed";
  EXPECT_EQ(Feature(f, "HeartRateBpm"), 0.0);
  EXPECT_NEAR(Feature(f, "PeakRequiredGradientMTPerM"), NavigationModel(o).LevitationGradient() * 1e3, 0.5)
    << "in still blood: the weight, and the little drag at V0";

  // A quarter circle of radius 10 mm in 1 ml/s pulsing at 75 bpm.
  xyz.clear();
  radius.clear();
  std::vector<double> curvature;
  for (int i = 0; i <= 200; ++i)
  {
    const double a = 0.5 * Pi * i / 200;
    xyz.insert(xyz.end(), { 10.0 * std::sin(a), 10.0 * (1.0 - std::cos(a)), 0.0 });
    radius.push_back(2.0);
    curvature.push_back(0.1);
  }
  const NavigationPath arc(xyz.data(), radius.data(), curvature.data(), radius.size());
  FlowWaveform pulse;
  pulse.Time = { 0.0, 0.2, 0.8 };
  pulse.FlowRate = { 0.5, 1.5, 0.5 };
  o.Gravity = Vector3::Zero();
  const NavigationModel model(o);
  const std::vector<double> g = NavigationFeatures(arc, PeriodicFlow(pulse), o);
  EXPECT_NEAR(Feature(g, "TotalTurningRad"), 0.1 * 200 * 2.0 * 10.0 * std::sin(Pi / 800), 1e-9)
    << "the curvature times the chords' length";
  EXPECT_NEAR(Feature(g, "Tortuosity"), Feature(g, "LengthMm") / (10.0 * std::sqrt(2.0)), 1e-12);
  EXPECT_NEAR(Feature(g, "HeartRateBpm"), 75.0, 1e-9);
  EXPECT_NEAR(Feature(g, "Pulsatility"), 1.5 / 1.0, 1e-12) << "the peak over the mean";
  const double axial = model.AxialVelocity(1.5, 2e-3);
  EXPECT_NEAR(Feature(g, "PeakAxialVelocityMmPerS"), axial * 1e3, 1e-9);
  EXPECT_NEAR(Feature(g, "MaxBrakingTurn"), 100.0 * axial * 0.2, 1e-12)
    << "kappa u D, D = Tp + update period";
  EXPECT_EQ(Feature(g, "GravityAcrossMPerS2"), 0.0);
  // Released a tenth of a cycle after the peak at 0.2 s: the planned time counts the wait, as the
  // time to target does, and then the plan's speeds, which do not depend on it.
  EXPECT_NEAR(ReleaseTime(PeriodicFlow(pulse), o), 0.2 + 0.1 * 0.8, 1e-12);
  NavigationOptions atOnce = o;
  atOnce.Release = ReleaseTiming::AtOnce;
  EXPECT_NEAR(Feature(g, "PlannedTimeS"),
    0.28 + Feature(NavigationFeatures(arc, PeriodicFlow(pulse), atOnce), "PlannedTimeS"), 1e-12);

  // The path's own features, which the predictor checks before the options: the same values,
  // and NaN for every feature of the conditions.
  const std::vector<double> own = NavigationPathFeatures(arc);
  ASSERT_EQ(own.size(), g.size());
  for (std::size_t k = 0; k < own.size(); ++k)
  {
    if (k < PathFeatureCount)
    {
      EXPECT_EQ(own[k], g[k]) << NavigationFeatureNames()[k];
    }
    else
    {
      EXPECT_TRUE(std::isnan(own[k])) << NavigationFeatureNames()[k];
    }
  }
  EXPECT_EQ(NavigationFeatureNames()[PathFeatureCount - 1], "StenosisDepth");
}

TEST(NavigationFeatures, TheTorsionOfAHelixAndOfPlanarBends)
{
  // A helix of radius a = 10 mm and pitch 2 pi c, c = 4 mm: torsion c / (a^2 + c^2) everywhere.
  // An S-bend in a plane: none, its inflection included.
  std::vector<double> helix, sbend, radius;
  for (int i = 0; i <= 1500; ++i)
  {
    const double t = i * 0.1 / std::sqrt(116.0); // arc length 0.1 mm per sample
    helix.insert(helix.end(), { 10.0 * std::cos(t), 10.0 * std::sin(t), 4.0 * t });
    sbend.insert(sbend.end(), { 0.1 * i, 8.0 * std::sin(2.0 * Pi * 0.1 * i / 150.0), 0.0 });
    radius.push_back(2.5);
  }
  const NavigationOptions o;
  const std::vector<double> h = NavigationFeatures(
    NavigationPath(helix.data(), radius.data(), nullptr, radius.size()), PeriodicFlow(0.5), o);
  EXPECT_NEAR(Feature(h, "MaxTorsionPerMm"), 4.0 / 116.0, 0.01 * 4.0 / 116.0);
  // The mean over the length: the ends (1 mm each side, where no span fits) have none.
  EXPECT_NEAR(Feature(h, "MeanTorsionPerMm"), 4.0 / 116.0 * (150.0 - 3.0) / 150.0, 0.01 * 4.0 / 116.0);
  const std::vector<double> s = NavigationFeatures(
    NavigationPath(sbend.data(), radius.data(), nullptr, radius.size()), PeriodicFlow(0.5), o);
  EXPECT_LT(Feature(s, "MaxTorsionPerMm"), 1e-6);
  EXPECT_LT(Feature(s, "MeanTorsionPerMm"), 1e-6);
}

TEST(NavigationFeatures, TheFullScaleRampOfEachSafetyMode)
{
  std::vector<double> xyz, radius;
  for (int i = 0; i <= 100; ++i)
  {
    xyz.insert(xyz.end(), { 0.1 * i, 0.0, 0.0 });
    radius.push_back(2.0);
  }
  const NavigationPath tube(xyz.data(), radius.data(), nullptr, radius.size());
  NavigationOptions o;
  o.MaxGradient = Vector3::Constant(0.443);
  EXPECT_NEAR(Feature(NavigationFeatures(tube, PeriodicFlow(0.5), o), "FullRampMs"), 443.0 / 200.0, 1e-12)
    << "no IEC mode: the slew rate alone";
  // IEC 60601-2-33 at 0.5 m: 0.443 T/m x 0.5 m / t <= 0.8 x 20 T/s (1 + 0.36 ms / t) in Normal mode.
  o.RampSafety = SafetyMode::Normal;
  EXPECT_NEAR(Feature(NavigationFeatures(tube, PeriodicFlow(0.5), o), "FullRampMs"),
    0.443 * 0.5 / 16.0 * 1e3 - 0.36, 1e-9);
  o.RampSafety = SafetyMode::FirstLevel;
  EXPECT_NEAR(Feature(NavigationFeatures(tube, PeriodicFlow(0.5), o), "FullRampMs"),
    0.443 * 0.5 / 20.0 * 1e3 - 0.36, 1e-9);
  EXPECT_EQ(UntrainedOptions(o), "") << "the training drew every safety mode";
}

TEST(NavigationFeatures, TheOptionsTheTrainingKeptAtTheirDefaultsAreNamed)
{
  NavigationOptions o;
  EXPECT_EQ(UntrainedOptions(o), "");
  o.BloodViscosity *= 1.0 + 1e-12; // a unit conversion's rounding is no change
  EXPECT_EQ(UntrainedOptions(o), "");
  o.Controller = ControllerMode::SeedPID;
  o.TrackingLatency = 0.05;
  EXPECT_EQ(UntrainedOptions(o), "the training set kept ControllerMode, TrackingLatency at the default");
}
} // namespace

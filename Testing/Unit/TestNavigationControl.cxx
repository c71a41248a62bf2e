// SPDX-License-Identifier: BSD-3-Clause
// The closed-loop navigation (SeedPID) on a curved vessel, its convergence in the time step,
// and its refusal of bad input.
#include "CenterlineResampler.h"
#include "EnsembleStudy.h"
#include "GradientSafety.h"
#include "NavigationSimulator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using namespace mrnav;

// An S-curve of 132 mm in the x-z plane, lumen radius 2.5 mm, resampled by PCHIP every 0.1 mm
// with its curvature (what CenterlinePCHIP gives the simulator).
struct CurvedVessel
{
  std::vector<double> Points, Radius, Curvature;
  CurvedVessel()
  {
    std::vector<double> xyz, r;
    for (int i = 0; i <= 120; ++i)
    {
      xyz.insert(xyz.end(), { double(i), 0.0, 10.0 * std::sin(i / 15.0) });
      r.push_back(2.5);
    }
    const CenterlineResampler line(xyz.data(), r.data(), r.size(), ResampleOptions{});
    const std::size_t n = line.NumberOfSamples();
    Points.resize(3 * n);
    Radius.resize(n);
    Curvature.resize(n);
    ResampleOutput out;
    out.Points = Points.data();
    out.Radius = Radius.data();
    out.Curvature = Curvature.data();
    line.Evaluate(out);
  }
  NavigationPath Path() const
  {
    return NavigationPath(Points.data(), Radius.data(), Curvature.data(), Radius.size());
  }
};

NavigationOptions SeedScenario(double trackingPeriod)
{
  NavigationOptions o; // the seed's sphere, controller, gains and periods; gravity off as in the seed
  o.Controller = ControllerMode::SeedPID;
  o.Gravity = Vector3::Zero();
  o.TrackingPeriod = trackingPeriod;
  return o;
}

TEST(SeedPID, SteadyFlowReachesTheEndInsideTheCorridor)
{
  const NavigationPath path = CurvedVessel().Path();
  for (double tp : { 0.1, 0.2 })
  {
    const NavigationResult r = SimulateNavigation(path, PeriodicFlow(1.0), SeedScenario(tp));
    EXPECT_TRUE(r.Reached) << "Tp " << tp << ": " << r.Explanation;
    EXPECT_EQ(r.WallContacts, 0) << tp;
    EXPECT_TRUE(r.Violations.empty()) << tp;
    EXPECT_LT(r.MaxError, 2.1e-3) << tp; // corridor radius 2.5 - 0.3 - 0.1 mm
    EXPECT_LE(r.PeakGradient, std::sqrt(3.0) * 0.040 + 1e-12);
    EXPECT_LE(r.PeakSlewRate, 200.0 + 1e-9);
    EXPECT_GT(r.TimeToTarget, 132e-3 / 0.010) << "no faster than V0"; // set-point speed <= V0
    for (const NavigationSample& s : r.Samples)
    {
      ASSERT_TRUE(s.Position.allFinite() && s.Velocity.allFinite() && s.Gradient.allFinite())
        << "at " << s.Time;
    }
  }
}

TEST(SeedPID, HalvingTheTimeStepMovesTheTrajectoryLessThanOnePercentOfTheCorridor)
{
  const NavigationPath path = CurvedVessel().Path();
  NavigationOptions coarse = SeedScenario(0.1);
  coarse.MaxTime = 8.0;
  NavigationOptions fine = coarse;
  fine.TimeStep = coarse.TimeStep / 2;
  fine.OutputEvery = 2 * coarse.OutputEvery;
  const NavigationResult a = SimulateNavigation(path, PeriodicFlow(1.0), coarse);
  const NavigationResult b = SimulateNavigation(path, PeriodicFlow(1.0), fine);
  ASSERT_EQ(a.Samples.size(), b.Samples.size());
  double largest = 0.0;
  for (std::size_t i = 0; i < a.Samples.size(); ++i)
  {
    ASSERT_NEAR(a.Samples[i].Time, b.Samples[i].Time, 1e-9);
    largest = std::max(largest, (a.Samples[i].Position - b.Samples[i].Position).norm());
  }
  const double corridor = 2.5e-3 - 0.3e-3 - 0.1e-3;
  std::cout << "halving the time step moves the trajectory by at most " << largest * 1e6 << " um\n";
  EXPECT_LT(largest, 0.01 * corridor) << "largest difference " << largest * 1e6 << " um";
}

TEST(SeedPID, GravityOnNeedsTheGradientToLevitate)
{
  const NavigationPath path = CurvedVessel().Path();
  NavigationOptions o = SeedScenario(0.1);
  o.Gravity = Vector3(0.0, -9.81, 0.0);
  const NavigationResult held = SimulateNavigation(path, PeriodicFlow(1.0), o);
  EXPECT_TRUE(held.Reached) << held.Explanation; // 40 mT/m holds the 36 mT/m weight
  o.MaxGradient = Vector3::Constant(0.020);
  const NavigationResult fallen = SimulateNavigation(path, PeriodicFlow(1.0), o);
  EXPECT_FALSE(fallen.Reached);
  EXPECT_EQ(fallen.Reason, EndReason::CannotLevitate);
}

TEST(SeedPID, TrackingNoiseIsSeededAndCostsAccuracy)
{
  const NavigationPath path = CurvedVessel().Path();
  NavigationOptions o = SeedScenario(0.1);
  o.MaxTime = 6.0;
  const NavigationResult clean = SimulateNavigation(path, PeriodicFlow(1.0), o);
  o.TrackingNoise = 0.3e-3;
  const NavigationResult a = SimulateNavigation(path, PeriodicFlow(1.0), o);
  const NavigationResult b = SimulateNavigation(path, PeriodicFlow(1.0), o);
  o.NoiseSeed = 2;
  const NavigationResult c = SimulateNavigation(path, PeriodicFlow(1.0), o);
  EXPECT_EQ(a.Samples.back().Position, b.Samples.back().Position) << "the same seed repeats the run";
  EXPECT_NE(a.Samples.back().Position, c.Samples.back().Position) << "another seed differs";
  EXPECT_GT(a.RMSError, clean.RMSError);
  o.TrackingNoise = 0.0;
  o.TrackingLatency = 0.3;
  EXPECT_GT(SimulateNavigation(path, PeriodicFlow(1.0), o).RMSError, clean.RMSError)
    << "latency costs accuracy";
}

TEST(SeedPID, SafeRampsKeepDbDtInsideNormalModeAndStillArrive)
{
  // Imaging half of each period (the gradients drop to zero and come back every 50 ms) and
  // gravity on, on an 80 mT/m research scanner: large, frequent steps of the y gradient.
  const NavigationPath path = CurvedVessel().Path();
  NavigationOptions o = SeedScenario(0.1);
  o.Gravity = Vector3(0.0, -9.81, 0.0);
  o.PropulsionDutyCycle = 0.5;
  o.MaxGradient = Vector3::Constant(0.080);
  const NavigationResult fast = SimulateNavigation(path, PeriodicFlow(1.0), o);
  EXPECT_FALSE(AnalyzeGradientWaveform(fast).CompliantNormal)
    << "200 T/m/s ramps exceed normal mode at 0.5 m";
  o.RampSafety = SafetyMode::Normal;
  const NavigationResult safe = SimulateNavigation(path, PeriodicFlow(1.0), o);
  const DbDtSummary s = AnalyzeGradientWaveform(safe);
  EXPECT_TRUE(s.CompliantNormal) << "worst normal-mode margin " << s.WorstMarginNormal << " T/s";
  EXPECT_GE(s.WorstMarginNormal, 0.0);
  EXPECT_TRUE(safe.Reached) << safe.Explanation;
  EXPECT_GT(safe.GradientWaveform.size(), 10u);
}

void ExpectRefused(const std::function<void()>& run, const std::string& fragment)
{
  try
  {
    run();
    FAIL() << "expected an error with '" << fragment << "'";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(NavigationInput, BadInputIsRefusedWithAReason)
{
  const CurvedVessel vessel;
  const std::size_t n = vessel.Radius.size();
  ExpectRefused([&] { NavigationPath(vessel.Points.data(), nullptr, nullptr, n); }, "no radius array");
  const std::vector<double> still = { 1, 2, 3, 1, 2, 3 }, radius = { 1, 1 };
  ExpectRefused(
    [&] { NavigationPath(still.data(), radius.data(), nullptr, 2); }, "fewer than two distinct points");
  std::vector<double> nan = vessel.Points;
  nan[30] = std::numeric_limits<double>::quiet_NaN();
  ExpectRefused([&] { NavigationPath(nan.data(), vessel.Radius.data(), nullptr, n); }, "point 10 has a NaN");

  const NavigationPath path = vessel.Path();
  const PeriodicFlow flow(1.0);
  auto refuse = [&](void (*change)(NavigationOptions&), const std::string& fragment)
  {
    NavigationOptions o = SeedScenario(0.1);
    change(o);
    ExpectRefused([&] { SimulateNavigation(path, flow, o); }, fragment);
  };
  refuse([](NavigationOptions& o) { o.Sphere.Radius = 3e-3; }, "larger than the lumen");
  refuse([](NavigationOptions& o) { o.TrackingPeriod = 0.0; }, "must be > 0 s");
  refuse([](NavigationOptions& o) { o.GradientUpdatePeriod = -0.1; }, "must be > 0 s");
  refuse([](NavigationOptions& o) { o.TimeStep = 0.5; }, "TimeStep must not exceed TrackingPeriod");
  refuse([](NavigationOptions& o) { o.TrackingPeriod = 1e300; }, "must not exceed MaxTime");
  refuse(
    [](NavigationOptions& o)
    {
      o.MaxTime = 0.5;
      o.GradientUpdatePeriod = 0.6;
    },
    "must not exceed MaxTime");
  refuse([](NavigationOptions& o) { o.TimeStep = std::numeric_limits<double>::quiet_NaN(); },
    "TimeStep must be > 0");
  refuse([](NavigationOptions& o) { o.PropulsionDutyCycle = 0.0; }, "PropulsionDutyCycle");
  refuse([](NavigationOptions& o) { o.FlowFraction = -0.2; }, "FlowFraction must lie in [0, 1]");
  refuse(
    [](NavigationOptions& o)
    {
      o.Controller = ControllerMode::Predictive;
      o.MaxTime = 1.0;
      o.PredictionHorizon = 1.5;
    },
    "is longer than MaxTime");
  refuse(
    [](NavigationOptions& o) { o.Controller = static_cast<ControllerMode>(7); }, "ControllerMode must be");
  refuse([](NavigationOptions& o) { o.Release = static_cast<ReleaseTiming>(2); }, "Release must be");
  refuse([](NavigationOptions& o) { o.ReleasePhase = 1.0; }, "ReleasePhase must lie in [0, 1)");
  refuse([](NavigationOptions& o) { o.ReleasePhase = std::numeric_limits<double>::quiet_NaN(); },
    "ReleasePhase must lie in [0, 1)");
  for (int iterations : { -1, 101 })
  {
    NavigationOptions o = SeedScenario(0.1);
    o.Controller = ControllerMode::Predictive;
    o.PlanIterations = iterations;
    ExpectRefused([&] { SimulateNavigation(path, flow, o); }, "PlanIterations must be 1 to 100");
  }
  NavigationOptions o = SeedScenario(0.1);
  ExpectRefused([&] { ApplyScannerProfile(static_cast<ScannerProfile>(5), o); }, "ScannerProfile must be");
  ApplyScannerProfile(ScannerProfile::HighGradientInsert, o);
  EXPECT_EQ(o.MaxGradient, Vector3::Constant(0.443));
  ApplyScannerProfile(ScannerProfile::Custom, o);
  EXPECT_EQ(o.MaxGradient, Vector3::Constant(0.443)) << "Custom keeps what is set";
  refuse(
    [](NavigationOptions& o)
    {
      o.MaxTime = 1e5;
      o.OutputEvery = 1;
    },
    "more than 2e6 samples");
}
// A release gated to the cardiac phase is the release at once into the waveform that starts at
// that phase, later by the wait: the sphere waits at the catheter, and the wait is in the time.
TEST(Release, AfterTheSystolicPeakIsAtOnceIntoTheShiftedWaveformLaterByTheWait)
{
  const CurvedVessel vessel;
  const NavigationPath path = vessel.Path();
  FlowWaveform pulse; // one 1 s cycle peaking at 0.3 s, every 10 ms
  for (int i = 0; i <= 100; ++i)
  {
    pulse.Time.push_back(0.01 * i);
    pulse.FlowRate.push_back(0.6 + 0.5 * std::exp(-std::pow((0.01 * i - 0.3) / 0.08, 2)));
  }
  const double wait = 0.3 + 0.15; // the peak, then 0.15 of the cycle
  FlowWaveform shifted = pulse;
  for (std::size_t i = 0; i < pulse.Time.size(); ++i)
  {
    shifted.FlowRate[i] = pulse.FlowRate[(i + 45) % 100];
  }
  NavigationOptions o;
  o.Gravity = Vector3::Zero();
  o.TrackingPeriod = 0.2;
  o.ReleasePhase = 0.15;
  ASSERT_EQ(o.Release, ReleaseTiming::AfterSystolicPeak) << "the default";
  const NavigationResult gated = SimulateNavigation(path, PeriodicFlow(pulse), o);
  o.Release = ReleaseTiming::AtOnce;
  const NavigationResult atOnce = SimulateNavigation(path, PeriodicFlow(shifted), o);
  ASSERT_TRUE(gated.Reached && atOnce.Reached);
  EXPECT_NEAR(gated.TimeToTarget, atOnce.TimeToTarget + wait, 1e-3);
  EXPECT_NEAR(gated.RMSError, atOnce.RMSError, 1e-3 * atOnce.RMSError);
  EXPECT_EQ(gated.WallContacts, atOnce.WallContacts);
  ASSERT_GE(gated.Samples.size(), 2u);
  EXPECT_EQ(gated.Samples[0].Time, 0.0);
  EXPECT_NEAR(gated.Samples[1].Time, wait, 1e-12) << "held at the catheter until the release";
  EXPECT_EQ(gated.Samples[1].Position, path.PointAt(0));
  EXPECT_GE(gated.GradientWaveform.front().first, wait - 1e-9) << "no gradient before the release";
  // Steady flow has no cycle: released at once.
  o.Release = ReleaseTiming::AfterSystolicPeak;
  const NavigationResult steady = SimulateNavigation(path, PeriodicFlow(0.6), o);
  EXPECT_GT(steady.Samples[1].Time, 0.0);
  EXPECT_LT(steady.Samples[1].Time, 0.2);
}

// PlanIterations 0 (the default) takes one Gauss-Newton step per update in steady flow and four in
// pulsatile flow, where the warm start was planned for a flow that has changed since.
TEST(PredictiveController, TheDefaultPlansFourStepsInPulsatileFlowAndOneInSteadyFlow)
{
  const CurvedVessel vessel;
  const NavigationPath path = vessel.Path();
  FlowWaveform pulse; // a 0.8 s cycle from 0.4 to 1.4 ml/s, every 10 ms
  for (int i = 0; i <= 80; ++i)
  {
    pulse.Time.push_back(0.01 * i);
    pulse.FlowRate.push_back(0.9 + 0.5 * std::sin(2.0 * M_PI * i / 80.0));
  }
  NavigationOptions o;
  o.Gravity = Vector3::Zero();
  o.TrackingPeriod = 0.2;
  o.MaxTime = 4.0;
  ASSERT_EQ(o.PlanIterations, 0) << "the default";
  const auto run = [&](const PeriodicFlow& flow, int iterations)
  {
    NavigationOptions with = o;
    with.PlanIterations = iterations;
    return SimulateNavigation(path, flow, with);
  };
  const auto same = [](const NavigationResult& a, const NavigationResult& b)
  {
    return a.Samples.size() == b.Samples.size() &&
      std::equal(a.Samples.begin(), a.Samples.end(), b.Samples.begin(),
        [](const NavigationSample& x, const NavigationSample& y) { return x.Position == y.Position; });
  };
  const PeriodicFlow steady(0.9), pulsatile(pulse);
  EXPECT_TRUE(same(run(steady, 0), run(steady, 1)));
  EXPECT_TRUE(same(run(pulsatile, 0), run(pulsatile, 4)));
  EXPECT_FALSE(same(run(pulsatile, 0), run(pulsatile, 1))) << "four steps plan otherwise than one";
}
} // namespace

// 60 mm along x with a constant lumen radius (mm).
struct StraightLine
{
  std::vector<double> Points, Radius;
  explicit StraightLine(double radius)
  {
    for (int i = 0; i <= 60; ++i)
    {
      Points.insert(Points.end(), { double(i), 0.0, 0.0 });
      Radius.push_back(radius);
    }
  }
  NavigationPath Path() const { return NavigationPath(Points.data(), Radius.data(), nullptr, Radius.size()); }
};

// What it would take, in still blood with gravity across a straight path: the levitation
// closed form (rho_s - rho) g / M, which the simulator confirms on either side of it.
TEST(Requirements, StillBloodWithGravityAcrossThePathNeedsTheLevitationGradient)
{
  const StraightLine line(2.0);
  const NavigationPath path = line.Path();
  const PeriodicFlow still(0.0);
  // Spheres of 0.2-0.5 mm (permendur, and a steel of mu0 M = 1.6 T), gravity along -y and -z.
  struct Sphere
  {
    double Radius, Density, Magnetization;
  };
  for (const Sphere sphere : { Sphere{ 0.2e-3, 8120.0, 1.9496e6 }, Sphere{ 0.3e-3, 8120.0, 1.9496e6 },
         Sphere{ 0.5e-3, 7810.0, 1.6 / (4e-7 * 3.14159265358979323846) } })
  {
    for (const Vector3& gravity : { Vector3(0.0, -9.81, 0.0), Vector3(0.0, 0.0, -9.81) })
    {
      NavigationOptions o = SeedScenario(0.1);
      o.Controller = ControllerMode::Predictive;
      o.Sphere.Radius = sphere.Radius;
      o.Sphere.Density = sphere.Density;
      o.Sphere.Magnetization = sphere.Magnetization;
      o.Gravity = gravity;
      const NavigabilityRequirements needs = AssessRequirements(path, still, o);
      const double levitation = (o.Sphere.Density - o.BloodDensity) * 9.81 / o.Sphere.Magnetization;
      std::cout << "still blood, sphere " << sphere.Radius * 1e3 << " mm, gravity " << gravity.transpose()
                << ": required " << needs.RequiredMaxGradient * 1e3 << " mT/m, levitation "
                << levitation * 1e3 << " mT/m\n";
      EXPECT_NEAR(needs.RequiredMaxGradient / levitation, 1.0, 0.01);
      EXPECT_NEAR(needs.LargestSphereRadius, 2.0e-3 - o.SafetyMargin, 1e-12);
      ASSERT_EQ(needs.PointRequiredMaxGradient.size(), path.NumberOfPoints());
      for (double g : needs.PointRequiredMaxGradient) // every point needs the levitation, to the 5 % scale
      {
        EXPECT_LE(g, needs.RequiredMaxGradient);
        EXPECT_GT(g, needs.RequiredMaxGradient / 1.05 - 1e-12);
      }
      // No cut of a flow helps against gravity: navigable at the full (still) flow when 40 mT/m
      // holds the weight, at no fraction when it does not (the steel's 52 mT/m).
      EXPECT_EQ(needs.RequiredFlowFraction, levitation <= o.MaxGradient.minCoeff() ? 1.0 : 0.0);
      for (double factor : { 1.05, 0.95 })
      {
        o.MaxGradient = Vector3::Constant(factor * levitation);
        const NavigationResult run = SimulateNavigation(path, still, o);
        const bool clean = run.Reached && run.WallContacts == 0;
        EXPECT_EQ(clean, factor > 1.0) << sphere.Radius << " m, " << factor << ": " << run.Explanation;
      }
    }
  }
}

// The same closed form as a probability over a procedure's uncertainty (40 draws, magnetisation
// +-5 %, the rest of ProcedureUncertainty's defaults): a draw holds the sphere when G exceeds
// (rho_s - rho) g / (M m), so the clean share is 1 at 1.10 times the nominal levitation gradient,
// 0 at 0.90, and at 1.00 exactly the share of the draws whose magnetisation scale m exceeds 1
// (those within 1 % of it, where the simulator's 5 % planning scale decides, left out).
TEST(Requirements, TheLevitationClosedFormHoldsAsAProbabilityOverTheUncertainty)
{
  const StraightLine line(2.0);
  const NavigationPath path = line.Path();
  const PeriodicFlow still(0.0);
  NavigationOptions o = SeedScenario(0.1);
  o.Controller = ControllerMode::Predictive;
  o.Gravity = Vector3(0.0, -9.81, 0.0);
  const double levitation = (o.Sphere.Density - o.BloodDensity) * 9.81 / o.Sphere.Magnetization;
  Scenario nominal;
  nominal.Flow = FlowPreset::Table;
  nominal.TrackingPeriod = 0.1;
  const std::vector<Scenario> draws = UncertaintyEnsemble({ nominal }, ProcedureUncertainty{}, 40, 7);
  ASSERT_EQ(draws.size(), 40u);
  for (double factor : { 1.10, 0.90, 1.00 })
  {
    nominal.MaxGradient = factor * levitation;
    std::size_t clean = 0, expected = 0, compared = 0;
    for (Scenario s : draws)
    {
      s.MaxGradient = nominal.MaxGradient;
      const ScenarioOutcome outcome = RunScenario(path, s, o, still, 0.0, 10.0);
      const bool holds = factor * s.MagnetizationScale > 1.0;
      if (std::abs(factor * s.MagnetizationScale - 1.0) < 0.01)
      {
        continue;
      }
      ++compared;
      clean += outcome.Clean();
      expected += holds;
    }
    const Proportion p = WilsonInterval(clean, compared);
    std::cout << "levitation x " << factor << ": clean " << clean << " of " << compared << " (closed form "
              << expected << "), interval " << p.Low << "-" << p.High << "\n";
    EXPECT_EQ(clean, expected);
    if (factor != 1.00)
    {
      EXPECT_EQ(compared, draws.size());
      EXPECT_EQ(clean, factor > 1.0 ? draws.size() : 0u);
    }
  }
}

// What it would take in a straight tube of steady Poiseuille flow without gravity, in closed form:
// the scanner holds the sphere at the planned speed v against the blood on the axis, u = 2 Q /
// (pi R^2), so G = F(u - v) / (M V) with F the drag law in force: Schiller-Naumann, 6 pi mu a w
// (1 + 0.15 Re^0.687), or Stokes, 6 pi mu a w, times Francis's wall factor ((1 - 0.475 k) /
// (1 - k))^4, k = a / R. The seed's plan, eq (3), is V0 on a straight line released at the
// catheter's radius. The Predictive plan's slowest point is where the need is largest, and it
// spends at most 0.8 of each axis's limit along the path (PlanBudget: the rest is kept for
// corrections across it), so it needs the balance / 0.8.
TEST(Requirements, AStraightTubeInSteadyFlowNeedsTheDragBalanceAtThePlannedSpeed)
{
  struct Case
  {
    ControllerMode Controller;
    DragModel Drag;
    bool Wall;
  };
  // Lumens of 1-3 mm and flows of 0.3-3 ml/s: particle Reynolds numbers from about 1 to 300.
  for (const double R : { 1.0e-3, 2.0e-3, 3.0e-3 })
  {
    const StraightLine line(R * 1e3);
    const NavigationPath path = line.Path();
    for (const double Q : { 0.3e-6, 1.0e-6, 3.0e-6 }) // m3/s
    {
      const PeriodicFlow steady(Q * 1e6);
      for (const Case c : { Case{ ControllerMode::SeedPID, DragModel::SchillerNaumann, false },
             Case{ ControllerMode::SeedPID, DragModel::Stokes, true },
             Case{ ControllerMode::Predictive, DragModel::SchillerNaumann, false } })
      {
        NavigationOptions o;
        o.Controller = c.Controller;
        o.Drag = c.Drag;
        o.WallEffect = c.Wall;
        o.Gravity = Vector3::Zero();
        const NavigabilityRequirements needs = AssessRequirements(path, steady, o);
        double v = o.V0;
        if (c.Controller == ControllerMode::Predictive)
        {
          o.MaxGradient = Vector3::Constant(needs.RequiredMaxGradient);
          const auto map = AssessNavigability(path, steady, o);
          v = std::min_element(map.begin(), map.end(),
            [](const NavigabilityPoint& a, const NavigabilityPoint& b) {
              return a.SetpointSpeed < b.SetpointSpeed;
            })->SetpointSpeed;
        }
        const double a = o.Sphere.Radius, mu = o.BloodViscosity, pi = 3.14159265358979323846;
        const double w = 2.0 * Q / (pi * R * R) - v;
        const double reynolds = o.BloodDensity * w * 2.0 * a / mu;
        const double k = a / R;
        const double law = c.Drag == DragModel::Stokes ? 1.0 : 1.0 + 0.15 * std::pow(reynolds, 0.687);
        const double wall = c.Wall ? std::pow((1.0 - 0.475 * k) / (1.0 - k), 4) : 1.0;
        const double force = 6.0 * pi * mu * a * w * law * wall;
        const double moment = 4.0 / 3.0 * pi * a * a * a * o.Sphere.Magnetization;
        const double budget = c.Controller == ControllerMode::Predictive ? 0.8 : 1.0;
        const double closedForm = force / moment / budget;
        std::cout << "straight tube R " << R * 1e3 << " mm, " << Q * 1e6 << " ml/s, "
                  << (c.Controller == ControllerMode::Predictive ? "Predictive" : "SeedPID") << ", drag "
                  << (c.Drag == DragModel::Stokes ? "Stokes" : "Schiller-Naumann")
                  << (c.Wall ? " with the wall" : "") << ": Re " << reynolds << ", planned " << v * 1e3
                  << " mm/s, required " << needs.RequiredMaxGradient * 1e3 << " mT/m, closed form "
                  << closedForm * 1e3 << " mT/m\n";
        EXPECT_GT(v, 0.0);
        EXPECT_NEAR(needs.RequiredMaxGradient / closedForm, 1.0, 0.02) << R << " m, " << Q << " m3/s";
      }
    }
  }
}

// A flow too strong for 40 mT/m: the fraction of it that the scanner can hold the sphere against.
TEST(Requirements, TheFlowFractionThatMakesAPathNavigable)
{
  const StraightLine line(1.0);
  const NavigationPath path = line.Path();
  NavigationOptions o = SeedScenario(0.1);
  o.Controller = ControllerMode::Predictive;
  const PeriodicFlow strong(2.0); // ml/s through a 1 mm lumen: about 1.3 m/s on the axis
  ASSERT_FALSE(AssessRequirements(path, PeriodicFlow(0.0), o).RequiredFlowFraction < 1.0);
  const NavigabilityRequirements needs = AssessRequirements(path, strong, o);
  ASSERT_GT(needs.RequiredFlowFraction, 0.0);
  ASSERT_LT(needs.RequiredFlowFraction, 1.0);
  EXPECT_GT(needs.RequiredMaxGradient, o.MaxGradient.maxCoeff());
  // Navigable at that fraction of the flow, and not at a little more.
  auto navigable = [&](double fraction)
  {
    NavigationOptions occluded = o;
    occluded.FlowFraction = fraction;
    const auto map = AssessNavigability(path, strong, occluded);
    return std::all_of(map.begin(), map.end(), [](const NavigabilityPoint& p) { return p.Navigable; });
  };
  EXPECT_TRUE(navigable(needs.RequiredFlowFraction));
  EXPECT_FALSE(navigable(needs.RequiredFlowFraction + 2e-4));
  // No magnetisation: no gradient is enough and no occlusion helps.
  o.Sphere.Magnetization = 0.0;
  const NavigabilityRequirements none = AssessRequirements(path, strong, o);
  EXPECT_TRUE(std::isinf(none.RequiredMaxGradient));
  EXPECT_EQ(none.RequiredFlowFraction, 0.0);
}

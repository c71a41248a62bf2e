// SPDX-License-Identifier: BSD-3-Clause
// Closed-form checks of the navigation model: terminal velocities for each drag law, the
// Poiseuille centreline, settling under gravity, levitation feasibility, and the waveforms.
#include "BloodFlow.h"
#include "NavigationSimulator.h"
#include "SpherePhysics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace
{
using namespace mrnav;
constexpr double Pi = 3.14159265358979323846;

// A straight vessel of constant radius (mm) along a direction, one point per mm.
NavigationPath StraightPath(const Vector3& direction, double lengthMm, double radiusMm)
{
  std::vector<double> xyz, radius;
  for (int i = 0; i <= static_cast<int>(lengthMm); ++i)
  {
    const Vector3 p = i * direction.normalized();
    xyz.insert(xyz.end(), { p.x(), p.y(), p.z() });
    radius.push_back(radiusMm);
  }
  return NavigationPath(xyz.data(), radius.data(), nullptr, radius.size());
}

NavigationOptions OpenLoop(double gradientTeslaPerMetre)
{
  NavigationOptions o;
  o.Controller = ControllerMode::OpenLoop;
  o.ConstantGradient = Vector3(gradientTeslaPerMetre, 0.0, 0.0);
  o.Gravity = Vector3::Zero();
  o.Profile = FlowProfile::Plug;
  o.MaxTime = 1.0;
  return o;
}

double FinalVelocityX(const NavigationPath& path, double flowMlPerS, const NavigationOptions& o)
{
  const NavigationResult r = SimulateNavigation(path, PeriodicFlow(flowMlPerS), o);
  EXPECT_FALSE(r.Reached) << "the path must outlast the run";
  return r.Samples.back().Velocity.x();
}

struct Case
{
  double Gradient = 0.010; // T/m
  double Flow = 1.0;       // ml/s
  double Radius = 5.0;     // mm
  double Force() const { return SphereProperties{}.Volume() * SphereProperties{}.Magnetization * Gradient; }
  double Mean() const { return Flow * 1e-6 / (Pi * std::pow(Radius * 1e-3, 2)); }
};

TEST(TerminalVelocity, StokesOpenLoopPlugFlow)
{
  const Case c;
  const NavigationPath path = StraightPath(Vector3::UnitX(), 300, c.Radius);
  NavigationOptions o = OpenLoop(c.Gradient);
  o.Drag = DragModel::Stokes;
  const double mobility = 1.0 / (6 * Pi * 3.5e-3 * 0.3e-3);
  for (double direction : { 1.0, -1.0 })
  {
    o.FlowDirection = direction;
    const double expected = direction * c.Mean() + c.Force() * mobility; // v = u + F / (6 pi mu R)
    EXPECT_NEAR(FinalVelocityX(path, c.Flow, o) / expected, 1.0, 0.01) << "flow direction " << direction;
  }
}

TEST(TerminalVelocity, SeedQuadraticDrag)
{
  const Case c;
  const NavigationPath path = StraightPath(Vector3::UnitX(), 300, c.Radius);
  NavigationOptions o = OpenLoop(c.Gradient);
  o.Drag = DragModel::Seed;
  const double area = Pi * 0.3e-3 * 0.3e-3;
  const double slip = std::sqrt(2 * c.Force() / (0.47 * 1025.0 * area)); // |u - v| = sqrt(2F / (Cd rho A))
  EXPECT_NEAR((FinalVelocityX(path, c.Flow, o) - c.Mean()) / slip, 1.0, 0.01);
}

TEST(TerminalVelocity, SchillerNaumann)
{
  const Case c;
  const NavigationPath path = StraightPath(Vector3::UnitX(), 300, c.Radius);
  const NavigationOptions o = OpenLoop(c.Gradient);
  // Solve 1/2 Cd(Re) rho A w^2 = F by bisection, Cd = 24/Re (1 + 0.15 Re^0.687).
  const double rho = 1025.0, mu = 3.5e-3, R = 0.3e-3, area = Pi * R * R;
  double low = 1e-9, high = 10.0;
  for (int i = 0; i < 200; ++i)
  {
    const double w = 0.5 * (low + high), re = rho * w * 2 * R / mu;
    const double cd = 24.0 / re * (1 + 0.15 * std::pow(re, 0.687));
    (0.5 * cd * rho * area * w * w < c.Force() ? low : high) = w;
  }
  EXPECT_NEAR((FinalVelocityX(path, c.Flow, o) - c.Mean()) / low, 1.0, 0.01);
  EXPECT_NEAR(TerminalSlip(DragModel::SchillerNaumann, 0.47, rho, mu, R, c.Force()) / low, 1.0, 1e-9);
}

TEST(TerminalVelocity, PoiseuilleCentrelineIsTwiceTheMean)
{
  const Case c;
  const NavigationPath path = StraightPath(Vector3::UnitX(), 300, c.Radius);
  NavigationOptions o = OpenLoop(c.Gradient);
  o.Profile = FlowProfile::Poiseuille;
  const NavigationResult r = SimulateNavigation(path, PeriodicFlow(c.Flow), o);
  const NavigationSample& last = r.Samples.back();
  EXPECT_LT(last.PositionError, 1e-9); // on the axis
  EXPECT_NEAR(last.FlowVelocity.x() / (2 * c.Mean()), 1.0, 0.01);
}

TEST(TerminalVelocity, ABranchCarriesItsShareOfTheFlow)
{
  // The same vessel as a branch that carries a quarter of the inlet's flow (FlowShare 0.25):
  // the sphere drifts at a quarter of the mean velocity plus the same Stokes push.
  const Case c;
  std::vector<double> xyz, radius, share;
  for (int i = 0; i <= 300; ++i)
  {
    xyz.insert(xyz.end(), { double(i), 0.0, 0.0 });
    radius.push_back(c.Radius);
    share.push_back(0.25);
  }
  const NavigationPath branch(xyz.data(), radius.data(), nullptr, radius.size(), share.data());
  NavigationOptions o = OpenLoop(c.Gradient);
  o.Drag = DragModel::Stokes;
  const double expected = 0.25 * c.Mean() + c.Force() / (6 * Pi * 3.5e-3 * 0.3e-3);
  EXPECT_NEAR(FinalVelocityX(branch, c.Flow, o) / expected, 1.0, 0.01);
  share[7] = 1.5;
  EXPECT_THROW(
    NavigationPath(xyz.data(), radius.data(), nullptr, radius.size(), share.data()), std::invalid_argument);
}

TEST(TerminalVelocity, SettlingUnderGravity)
{
  // A vertical vessel, no flow, no gradient: Stokes settling (rho_s - rho_b) V g / (6 pi mu R).
  const NavigationPath path = StraightPath(-Vector3::UnitY(), 300, 5.0);
  NavigationOptions o = OpenLoop(0.0);
  o.Gravity = Vector3(0.0, -9.81, 0.0);
  o.Drag = DragModel::Stokes;
  o.MaxTime = 0.5;
  const SphereProperties sphere;
  const double expected = (8120.0 - 1025.0) * sphere.Volume() * 9.81 / (6 * Pi * 3.5e-3 * 0.3e-3);
  const NavigationResult r = SimulateNavigation(path, PeriodicFlow(0.0), o);
  EXPECT_NEAR(-r.Samples.back().Velocity.y() / expected, 1.0, 0.01);
}

TEST(TerminalVelocity, WallEffectSlowsByFrancisFactor)
{
  // Stokes drag times Francis's factor: the slip is F / (6 pi mu R f(d/D)).
  const Case c;
  const NavigationPath path = StraightPath(Vector3::UnitX(), 300, c.Radius);
  NavigationOptions o = OpenLoop(c.Gradient);
  o.Drag = DragModel::Stokes;
  o.WallEffect = true;
  const double factor = FrancisWallFactor(0.6 / (2 * c.Radius));
  const double slip = c.Force() / (6 * Pi * 3.5e-3 * 0.3e-3 * factor);
  EXPECT_NEAR((FinalVelocityX(path, c.Flow, o) - c.Mean()) / slip, 1.0, 0.01);
}

TEST(TerminalVelocity, HalfDutyCycleHalvesTheMeanPush)
{
  // Stokes drag is linear: pushing half of each period gives half the mean slip.
  const Case c;
  const NavigationPath path = StraightPath(Vector3::UnitX(), 300, c.Radius);
  NavigationOptions o = OpenLoop(c.Gradient);
  o.Drag = DragModel::Stokes;
  o.PropulsionDutyCycle = 0.5;
  o.MaxTime = 2.0;
  o.OutputEvery = 1;
  const NavigationResult r = SimulateNavigation(path, PeriodicFlow(c.Flow), o);
  double sum = 0.0;
  int count = 0;
  for (const NavigationSample& s : r.Samples)
  {
    if (s.Time > 1.0 && s.Time <= 2.0) // whole periods after the start-up
    {
      sum += s.Velocity.x();
      ++count;
    }
  }
  const double slip = 0.5 * c.Force() / (6 * Pi * 3.5e-3 * 0.3e-3);
  EXPECT_NEAR((sum / count - c.Mean()) / slip, 1.0, 0.01);
}

TEST(Levitation, TwentyMilliteslaPerMetreCannotHoldThePermendurSphere)
{
  // Net weight 7.9 uN needs 36 mT/m (physics notes): 20 mT/m cannot levitate it, 40 can.
  const NavigationPath path = StraightPath(Vector3::UnitX(), 50, 3.0);
  NavigationOptions o;
  o.MaxGradient = Vector3::Constant(0.020);
  const NavigationResult r = SimulateNavigation(path, PeriodicFlow(1.0), o);
  EXPECT_EQ(r.Reason, EndReason::CannotLevitate);
  EXPECT_FALSE(r.Reached);
  EXPECT_NE(r.Explanation.find("cannot be levitated"), std::string::npos) << r.Explanation;
  const SphereProperties s;
  EXPECT_NEAR((8120.0 - 1025.0) * s.Volume() * 9.81 / s.MagneticMoment() * 1e3, 35.7, 0.1);
}

TEST(SpherePhysics, SeedConstantsAndForces)
{
  const SphereProperties s;
  EXPECT_NEAR(s.Volume(), 1.131e-10, 1e-13);                // physics notes
  EXPECT_NEAR(s.MagneticMoment() * 0.040 * 1e6, 8.8, 0.05); // 8.8 uN at 40 mT/m
  // Carreau with Cho & Kensey's (1991) blood parameters: 27 mPa s at 1/s, 4.7 at 100/s.
  EXPECT_NEAR(CarreauViscosity(1.0) * 1e3, 27.0, 0.5);
  EXPECT_NEAR(CarreauViscosity(100.0) * 1e3, 4.7, 0.1);
  // Schiller-Naumann, 24/Re (1 + 0.15 Re^0.687): 3.0 at Re 16, 1.1 at Re 100 (physics notes).
  EXPECT_NEAR(SchillerNaumannCd(16.0), 3.0, 0.1);
  EXPECT_NEAR(SchillerNaumannCd(100.0), 1.1, 0.05);
  EXPECT_DOUBLE_EQ(SchillerNaumannCd(2000.0), 0.44);
  EXPECT_DOUBLE_EQ(FrancisWallFactor(0.0), 1.0);
  EXPECT_GT(FrancisWallFactor(0.11), 1.2);
}

TEST(BloodFlow, PresetsKeepTheirMeanAndShape)
{
  for (double hr : { 70.0, 130.0 })
  {
    const FlowPreset preset = hr < 100 ? FlowPreset::Normal : FlowPreset::Tachycardia;
    const FlowWaveform w = MakeFlowWaveform(preset, hr, 6.5, 60.0 / hr, 1e-4);
    const PeriodicFlow flow(w);
    EXPECT_NEAR(flow.Mean() / 6.5, 1.0, 1e-4) << hr;
    EXPECT_GT(flow.Peak() / 6.5, 1.8) << "systolic peak about twice the mean at " << hr;
    EXPECT_LT(flow.Peak() / 6.5, 2.3) << hr;
  }
  // Tachycardia shortens diastole more than systole (Weissler's ejection time).
  const double systoleRatio = EjectionTime(130) / EjectionTime(70);
  const double diastoleRatio = (60.0 / 130 - EjectionTime(130)) / (60.0 / 70 - EjectionTime(70));
  EXPECT_NEAR(EjectionTime(70), 0.294, 1e-12);
  EXPECT_LT(diastoleRatio, systoleRatio - 0.1);
  const FlowWaveform steady = MakeFlowWaveform(FlowPreset::Steady, 70, 1.0, 2.0, 0.5);
  EXPECT_EQ(steady.Time.size(), 5u);
  EXPECT_DOUBLE_EQ(steady.FlowRate[3], 1.0);
  EXPECT_THROW(MakeFlowWaveform(FlowPreset::Normal, 0.0, 1.0, 1.0, 0.01), std::invalid_argument);
  EXPECT_THROW(MakeFlowWaveform(FlowPreset::Steady, 70, -1.0, 1.0, 0.01), std::invalid_argument);
}

TEST(BloodFlow, PeriodicTableRepeats)
{
  FlowWaveform w;
  w.Time = { 0.0, 0.5, 1.0 };
  w.FlowRate = { 2.0, 4.0, 2.0 };
  const PeriodicFlow flow(w);
  EXPECT_DOUBLE_EQ(flow.At(0.25), 3.0);
  EXPECT_DOUBLE_EQ(flow.At(1.25), 3.0);
  EXPECT_DOUBLE_EQ(flow.At(-0.75), 3.0);
  EXPECT_DOUBLE_EQ(flow.Mean(), 3.0);
  w.Time = { 0.0, 0.5, 0.5 };
  EXPECT_THROW(PeriodicFlow{ w }, std::invalid_argument) << "times must increase";
}

TEST(BloodFlow, TheTimeAfterTheSystolicPeakIsTheFirstAtThatPhase)
{
  FlowWaveform w;
  w.Time = { 0.0, 0.2, 0.6, 0.8 }; // the peak at 0.2 s of a 0.8 s cycle
  w.FlowRate = { 1.0, 3.0, 1.5, 1.0 };
  const PeriodicFlow flow(w);
  EXPECT_DOUBLE_EQ(flow.TimeAfterPeak(0.0), 0.2);
  EXPECT_DOUBLE_EQ(flow.TimeAfterPeak(0.5), 0.6);
  EXPECT_NEAR(flow.TimeAfterPeak(0.9), 0.12, 1e-12) << "past the cycle's end: the next cycle's, from 0";
  EXPECT_NEAR(PeriodicFlow(w, 0.4).TimeAfterPeak(0.75), 0.1, 1e-12) << "a table longer than its period";
  EXPECT_DOUBLE_EQ(PeriodicFlow(2.0).TimeAfterPeak(0.3), 0.0) << "steady flow has no cycle";
  const FlowWaveform steady = MakeFlowWaveform(FlowPreset::Steady, 70.0, 2.0, 120.0, 0.5);
  EXPECT_DOUBLE_EQ(PeriodicFlow(steady).TimeAfterPeak(0.3), 0.0) << "nor has a table of steady flow";
  const double hr = 70.0;
  const PeriodicFlow normal(MakeFlowWaveform(FlowPreset::Normal, hr, 1.0, 60.0 / hr, 1e-3));
  const double peak = normal.TimeAfterPeak(0.0);
  EXPECT_NEAR(peak, EjectionTime(hr) / 3.0, 0.02) << "the preset peaks at a third of ejection";
  EXPECT_DOUBLE_EQ(normal.At(peak), normal.Peak());
}
} // namespace

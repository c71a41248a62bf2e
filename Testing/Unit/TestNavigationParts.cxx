// SPDX-License-Identifier: BSD-3-Clause
// The stepper's parts one by one, each against the rule it implements: a change to a rule fails
// here, not somewhere downstream.
#include "NavigationSimulator.h"
#include "SpeedPlan.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
using namespace mrnav;

NavigationPath Straight(double lengthMm, double radiusMm, double curvaturePerMm = 0.0)
{
  std::vector<double> xyz, radius, curvature;
  for (int i = 0; i <= static_cast<int>(lengthMm); ++i)
  {
    xyz.insert(xyz.end(), { double(i), 0.0, 0.0 });
    radius.push_back(radiusMm);
    curvature.push_back(curvaturePerMm);
  }
  return NavigationPath(xyz.data(), radius.data(), curvature.data(), radius.size());
}

TEST(NavigationModel, TheSeedSetpointSpeedIsEquationThree)
{
  NavigationOptions o;
  o.RGC = 0.1e-3; // (Rs - R_GC) / R0 = 0.2 mm/s
  const NavigationModel model(o);
  EXPECT_DOUBLE_EQ(model.SeedSetpointSpeed(0.0), 0.010 + 0.2e-3);
  EXPECT_DOUBLE_EQ(model.SeedSetpointSpeed(o.K0), 0.005 + 0.2e-3); // kappa = K0 halves V0
  EXPECT_DOUBLE_EQ(model.SeedSetpointSpeed(3.0 * o.K0), 0.0025 + 0.2e-3);
}

TEST(NavigationModel, WeightInertiaCorridorAndLevitationInClosedForm)
{
  const NavigationOptions o; // permendur, 0.3 mm, gravity -y
  const NavigationModel model(o);
  const double volume = 4.0 / 3.0 * 3.14159265358979323846 * std::pow(0.3e-3, 3);
  EXPECT_NEAR(model.Weight().y(), -(8120.0 - 1025.0) * volume * 9.81, 1e-18);
  EXPECT_NEAR(model.Inertia(), (8120.0 + 0.5 * 1025.0) * volume, 1e-18);
  EXPECT_DOUBLE_EQ(model.Corridor(2.0e-3), 2.0e-3 - 0.3e-3 - 0.1e-3);
  const double levitation = (8120.0 - 1025.0) * 9.81 / o.Sphere.Magnetization;
  EXPECT_NEAR(model.LevitationGradient() / levitation, 1.0, 1e-12);
  EXPECT_TRUE(model.CanLevitate(Vector3(0.0, levitation, 0.0)));
  EXPECT_FALSE(model.CanLevitate(Vector3(1.0, 0.999 * levitation, 1.0)));
  // Gravity along a diagonal: the per-axis box gives |g| (|x| + |y|) / sqrt 2 along it.
  NavigationOptions tilted = o;
  tilted.Gravity = Vector3(9.81, -9.81, 0.0) / std::sqrt(2.0);
  const NavigationModel diagonal(tilted);
  EXPECT_TRUE(diagonal.CanLevitate(Vector3::Constant(levitation / std::sqrt(2.0))));
  EXPECT_FALSE(diagonal.CanLevitate(Vector3::Constant(0.99 * levitation / std::sqrt(2.0))));
}

TEST(NavigationModel, TheLumenConstraintProjectsAndDropsOnlyTheOutwardVelocity)
{
  const NavigationPath path = Straight(20.0, 1.0);
  const NavigationOptions o;
  const NavigationModel model(o);
  Vector3 x(10e-3, 1.5e-3, 0.0), v(1e-3, 2e-3, 3e-3);
  NavigationPath::Location here = path.Locate(x, 0);
  const NavigationModel::WallContact c = model.ConstrainToLumen(path, x, v, here);
  EXPECT_TRUE(c.Touching);
  EXPECT_NEAR(c.Offset, 1.5e-3, 1e-15);
  EXPECT_NEAR(x.y(), 1.0e-3 - 0.3e-3, 1e-15);
  EXPECT_EQ(v, Vector3(1e-3, 0.0, 3e-3));
  Vector3 inward(0.0, -2e-3, 0.0);
  model.ConstrainToLumen(path, x, inward, here);
  EXPECT_EQ(inward, Vector3(0.0, -2e-3, 0.0)) << "a velocity away from the wall is kept";
}

TEST(NavigationModel, TheSlowdownOffTheAxisIsTheBloodVelocitysProfile)
{
  // 0.6 mm off the axis of a 2 mm lumen: the axial speed less BloodVelocity there, for both
  // profiles and both flow directions.
  for (FlowProfile profile : { FlowProfile::Poiseuille, FlowProfile::Plug })
    for (double direction : { 1.0, -1.0 })
    {
      NavigationOptions o;
      o.Profile = profile;
      o.FlowDirection = direction;
      const NavigationModel model(o);
      const NavigationPath path = Straight(20.0, 2.0);
      const NavigationPath::Location l = path.Locate(Vector3(0.01, 0.0, 0.0), 0);
      const double u = model.BloodVelocity(0.8, l, l.Point + Vector3(0.0, 0.6e-3, 0.0)).dot(l.Tangent);
      EXPECT_NEAR(model.AxialSlowdown(0.8, 2.0e-3, 0.6e-3), model.AxialVelocity(0.8, 2.0e-3) - u, 1e-12);
    }
}

TEST(NavigationModel, TheBloodTurnsWithTheCurvatureOfThePath)
{
  // A circle of radius 10 mm in the x-y plane, 0.05 mm apart: curvature 0.1 /mm.
  std::vector<double> xyz, radius, curvature;
  for (int i = 0; i <= 600; ++i)
  {
    const double a = i * 0.05 / 10.0;
    xyz.insert(xyz.end(), { 10.0 * std::cos(a), 10.0 * std::sin(a), 0.0 });
    radius.push_back(2.0);
    curvature.push_back(0.1);
  }
  const NavigationPath path(xyz.data(), radius.data(), curvature.data(), radius.size());
  NavigationOptions o;
  o.Profile = FlowProfile::Plug;
  const NavigationModel model(o);
  const double flow = 1.0, speed = flow * 1e-6 / (3.14159265358979323846 * 4e-6); // m/s
  const NavigationPath::Location here = path.At(0.015, 0);
  const Eigen::Matrix3d turn =
    model.BloodVelocityTurn(here, path.NormalAt(here.Segment), model.BloodVelocity(flow, here, here.Point));
  // Closed form: moving along by ds turns the blood by speed * kappa * ds towards the centre.
  const Vector3 along = turn * here.Tangent;
  EXPECT_NEAR(along.norm(), speed * 100.0, 1e-3 * speed * 100.0);
  EXPECT_NEAR(along.normalized().dot(-here.Point.normalized()), 1.0, 1e-3);
  // And the rule itself, by a difference 0.1 mm along the path (its error: half the turn, 0.5 %).
  const NavigationPath::Location ahead = path.At(0.0151, here.Segment);
  const Vector3 change =
    model.BloodVelocity(flow, ahead, ahead.Point) - model.BloodVelocity(flow, here, here.Point);
  EXPECT_NEAR((change / 1e-4 - along).norm(), 0.0, 0.01 * along.norm());
  // Across the lumen the blood does not turn (that part is left out of the rule); a chord of the
  // polyline is square to the radius within half its 0.3 degrees.
  EXPECT_NEAR((turn * here.Point.normalized()).norm(), 0.0, 0.005 * along.norm());
}

TEST(GradientRamp, SlewLimitedAndSafeRampsTakeTheirPlannedTime)
{
  NavigationOptions o;
  const double dt = 1e-5;
  GradientRamp ramp(o, dt);
  const Vector3 target(0.040, 0.0, 0.0);
  int steps = 0;
  while (ramp.Advance(target, steps * dt).x() < 0.040 && steps < 1000)
  {
    ++steps;
  }
  EXPECT_EQ(steps + 1, 20) << "40 mT/m at 200 T/m/s is 0.2 ms";
  EXPECT_NEAR(ramp.PeakSlewRate(), 200.0, 1e-9);
  o.RampSafety = SafetyMode::Normal;
  GradientRamp safe(o, dt);
  const double planned = ShortestSafeRamp(0.040, 200.0, SafetyMode::Normal, 0.5);
  steps = 0;
  while (safe.Advance(target, steps * dt).x() < 0.040 - 1e-15 && steps < 100000)
  {
    ++steps;
  }
  EXPECT_NEAR((steps + 1) * dt, std::ceil(planned / dt - 1e-9) * dt, 1e-12);
  EXPECT_GT(planned, 0.2e-3) << "normal mode stretches the ramp";
  const auto waveform = safe.Waveform((steps + 1) * dt);
  ASSERT_GE(waveform.size(), 2u);
  EXPECT_EQ(waveform.front().second, Vector3::Zero());
  EXPECT_NEAR(waveform.back().second.x(), 0.040, 1e-15);
}

TEST(Tracker, LatencyDelaysTheSampleAndNoiseIsSeeded)
{
  NavigationOptions o;
  o.TrackingLatency = 0.3;
  Tracker tracker(o, 0.1);
  const double dt = 1e-3;
  EXPECT_FALSE(tracker.Advance(true, 0.0, dt, Vector3(1.0, 2.0, 3.0)));
  EXPECT_FALSE(tracker.Latest().Valid);
  EXPECT_FALSE(tracker.Advance(false, 0.299, dt, Vector3::Zero()));
  EXPECT_TRUE(tracker.Advance(false, 0.3, dt, Vector3::Zero()));
  EXPECT_EQ(tracker.Latest().Position, Vector3(1.0, 2.0, 3.0));
  EXPECT_DOUBLE_EQ(tracker.Latest().Time, 0.0);
  tracker.Advance(true, 0.1, dt, Vector3(1.5, 2.0, 3.0));
  EXPECT_TRUE(tracker.Advance(false, 0.4, dt, Vector3::Zero()));
  EXPECT_NEAR(tracker.Latest().Velocity.x(), 5.0, 1e-12) << "finite difference over the period";
  o.TrackingLatency = 0.0;
  o.TrackingNoise = 0.3e-3;
  Tracker a(o, 0.1), b(o, 0.1);
  a.Advance(true, 0.0, dt, Vector3::Zero());
  b.Advance(true, 0.0, dt, Vector3::Zero());
  EXPECT_EQ(a.Latest().Position, b.Latest().Position);
  EXPECT_GT(a.Latest().Position.norm(), 0.0);
}

TEST(SpeedPlan, CruiseCurvatureAndScannerLimits)
{
  NavigationOptions o;
  o.Gravity = Vector3::Zero();
  const NavigationModel model(o);
  // A straight path in still blood: the cruising speed V0 everywhere.
  for (double v : PlanSpeed(Straight(30.0, 2.0), PeriodicFlow(0.0), model).Speed)
  {
    EXPECT_DOUBLE_EQ(v, o.V0);
  }
  // Curvature 0.5 / mm: sqrt(corridor / kappa) / D with D = Tp + latency + update period (Tp 0.1 s).
  const double corridor = 2.0e-3 - 0.3e-3 - 0.1e-3, kappa = 500.0, delay = 0.2;
  for (double v : PlanSpeed(Straight(30.0, 2.0, 0.5), PeriodicFlow(0.0), model).Speed)
  {
    EXPECT_NEAR(v, std::sqrt(corridor / kappa) / delay, 1e-12);
  }
  // Against a flow that 80 % of the gradient cannot hold: never below V0 / 10.
  NavigationOptions against = o;
  against.FlowDirection = -1.0;
  const NavigationModel upstream(against);
  for (double v : PlanSpeed(Straight(30.0, 1.0), PeriodicFlow(2.0), upstream).Speed)
  {
    EXPECT_DOUBLE_EQ(v, 0.1 * o.V0);
  }
  // The seed's controller plans by eq (3).
  NavigationOptions seed = o;
  seed.Controller = ControllerMode::SeedPID;
  const NavigationModel pid(seed);
  EXPECT_DOUBLE_EQ(
    PlanSpeed(Straight(30.0, 2.0, 0.5), PeriodicFlow(0.0), pid).Speed[3], pid.SeedSetpointSpeed(500.0));
}

TEST(SpeedPlan, TheDelayRunsToTheFirstCommandThatSeesANewerSample)
{
  // A sample between two updates waits for the next one, whose command then holds for a period.
  NavigationOptions o;
  o.GradientUpdatePeriod = 0.1;
  o.TrackingPeriod = 0.05;
  EXPECT_DOUBLE_EQ(ControlDelay(o), 0.2);
  o.TrackingPeriod = 0.2;
  EXPECT_DOUBLE_EQ(ControlDelay(o), 0.3);
  // A latency makes a sample taken at an update miss it: at Tp 0.1 s 10 ms of latency delay each
  // sample by a whole update, as 0.1 s of latency do; at Tp 0.2 s with 30 ms it waits 70 ms more.
  o.TrackingPeriod = 0.1;
  o.TrackingLatency = 0.01;
  EXPECT_NEAR(ControlDelay(o), 0.1 + 0.01 + 0.09 + 0.1, 1e-12);
  o.TrackingLatency = 0.1;
  EXPECT_NEAR(ControlDelay(o), 0.1 + 0.1 + 0.0 + 0.1, 1e-12);
  o.TrackingPeriod = 0.2;
  o.TrackingLatency = 0.03;
  EXPECT_NEAR(ControlDelay(o), 0.2 + 0.03 + 0.07 + 0.1, 1e-12);
  // Where neither period divides the other a sample waits for its update: one taken 0.05 s after
  // an update waits 0.05 s, so at Tp 0.15 s a newer sample is seen 0.2 s after the last.
  o.TrackingLatency = 0.0;
  o.TrackingPeriod = 0.15;
  EXPECT_NEAR(ControlDelay(o), 0.15 + 0.05 + 0.1, 1e-12);
  o.TrackingPeriod = 0.105; // 0.005 s after an update, the sample waits 0.095 s
  EXPECT_NEAR(ControlDelay(o), 0.105 + 0.095 + 0.1, 1e-12);
  o.TrackingPeriod = 0.03; // faster than the updates: at 0.01 s after one, it waits 0.09 s
  EXPECT_NEAR(ControlDelay(o), 0.03 + 0.09 + 0.1, 1e-12);
  // So in a bend against the flow a 0.05 s tracker plans as a 0.1 s one, not to a lower floor.
  o.Gravity = Vector3::Zero();
  o.TrackingLatency = 0.0;
  o.TrackingPeriod = 0.05;
  NavigationOptions tenth = o;
  tenth.TrackingPeriod = 0.1;
  const double q = 0.63;
  const SpeedPlan fast = PlanSpeed(Straight(30.0, 2.0, 0.5), PeriodicFlow(q), NavigationModel(o));
  const SpeedPlan plain = PlanSpeed(Straight(30.0, 2.0, 0.5), PeriodicFlow(q), NavigationModel(tenth));
  EXPECT_EQ(fast.Speed, plain.Speed);
  EXPECT_NEAR(fast.Speed[3], NavigationModel(o).AxialVelocity(q, 2.0e-3) - 4.0 / (500.0 * 0.2), 1e-12);
}

TEST(SpeedPlan, InABendTheSphereIsNotBrakedHarderThanTheBoundAgainstTheFlow)
{
  NavigationOptions o;
  o.Gravity = Vector3::Zero();
  const NavigationModel model(o);
  // 0.63 ml/s in a 2 mm lumen: about 0.1 m/s on the axis, which 80 % of 40 mT/m could brake to
  // V0; in a bend of 0.5 / mm the plan keeps kappa (u - v) D at 4 (D = 0.2 s).
  const double q = 0.63, kappa = 500.0, delay = 0.2;
  const double axial = model.AxialVelocity(q, 2.0e-3);
  const SpeedPlan bend = PlanSpeed(Straight(30.0, 2.0, 0.5), PeriodicFlow(q), model);
  for (std::size_t i = 0; i < bend.Speed.size(); ++i)
  {
    EXPECT_NEAR(bend.Speed[i], axial - 4.0 / (kappa * delay), 1e-12);
    EXPECT_FALSE(bend.Swept[i]); // faster by choice, not swept: the scanner could brake to V0
  }
  const SpeedPlan straight = PlanSpeed(Straight(30.0, 2.0), PeriodicFlow(q), model);
  for (std::size_t i = 0; i < straight.Speed.size(); ++i)
  {
    EXPECT_DOUBLE_EQ(straight.Speed[i], o.V0);
    EXPECT_FALSE(straight.Swept[i]);
  }
  // A flow no braking holds is marked as sweeping the sphere along.
  const SpeedPlan flood = PlanSpeed(Straight(30.0, 2.0), PeriodicFlow(5.0), model);
  EXPECT_TRUE(flood.Swept[3]);
  EXPECT_GT(flood.Speed[3], o.V0);
}

TEST(SpeedPlan, WithTrackingNoiseTheSphereIsNotBrakedBelowWhatTheBloodFourDeviationsOffTheAxisCarries)
{
  NavigationOptions o;
  o.Gravity = Vector3::Zero();
  o.TrackingNoise = 0.3e-3;
  const NavigationModel model(o);
  // 0.63 ml/s in a 2 mm lumen, about 0.1 m/s on the axis: braked to V0, a sphere 0.63 mm off
  // the axis would move backwards, within 4 sigma = 1.2 mm; the plan keeps u0 (1.2 / 2)^2.
  const double q = 0.63, axial = model.AxialVelocity(q, 2.0e-3);
  const double floor = axial * std::pow(4.0 * o.TrackingNoise / 2.0e-3, 2);
  ASSERT_GT(floor, o.V0);
  for (double v : PlanSpeed(Straight(30.0, 2.0), PeriodicFlow(q), model).Speed)
  {
    EXPECT_NEAR(v, floor, 1e-12);
  }
  // In a 1.2 mm lumen (the same 0.1 m/s on the axis) the reach is capped at the corridor, 0.8 mm.
  const double slower = q * 0.36;
  const double capped = model.AxialVelocity(slower, 1.2e-3) * std::pow(0.8 / 1.2, 2);
  for (double v : PlanSpeed(Straight(30.0, 1.2), PeriodicFlow(slower), model).Speed)
  {
    EXPECT_NEAR(v, capped, 1e-12);
  }
  // Nothing changes without noise, with a plug profile, or with the flow against the travel.
  NavigationOptions quiet = o, plug = o, against = o;
  quiet.TrackingNoise = 0.0;
  plug.Profile = FlowProfile::Plug;
  against.FlowDirection = -1.0;
  for (const NavigationOptions& other : { quiet, plug })
  {
    EXPECT_DOUBLE_EQ(PlanSpeed(Straight(30.0, 2.0), PeriodicFlow(q), NavigationModel(other)).Speed[3], o.V0);
  }
  EXPECT_LE(PlanSpeed(Straight(30.0, 2.0), PeriodicFlow(q), NavigationModel(against)).Speed[3], o.V0);
}

TEST(SpeedPlan, InSteadyFlowTheSphereIsNotBrakedBelowTheSpeedAtWhichTheFlowAheadSweepsItOn)
{
  NavigationOptions o;
  o.Gravity = Vector3::Zero();
  const NavigationModel model(o);
  // 60 mm along x, a 2 mm lumen narrowing to 1.2 mm at 40 mm: 0.63 ml/s is held to V0 in the
  // wide part and sweeps the sphere on at a floor f in the narrow one.
  std::vector<double> xyz, radius;
  for (int i = 0; i <= 60; ++i)
  {
    xyz.insert(xyz.end(), { double(i), 0.0, 0.0 });
    radius.push_back(i < 40 ? 2.0 : 1.2);
  }
  const NavigationPath path(xyz.data(), radius.data(), nullptr, radius.size());
  const double q = 0.63, delay = 0.2;
  const SpeedPlan steady = PlanSpeed(path, PeriodicFlow(q), model);
  const double floor = steady.Speed[50];
  ASSERT_TRUE(steady.Swept[50]);
  ASSERT_GT(floor, 10.0 * o.V0);
  const double reach = floor * delay * 1e3; // mm before the narrowing
  ASSERT_LT(reach, 39.0);
  for (int i = 0; i < 40; ++i)
  {
    EXPECT_FALSE(steady.Swept[i]) << i;
    EXPECT_DOUBLE_EQ(steady.Speed[i], i >= 40.0 - reach ? floor : o.V0) << i << " mm";
  }
  // A pulsatile flow of that peak has the floor in systole alone: no raise before it.
  FlowWaveform pulse;
  pulse.Time = { 0.0, 0.5, 1.0 };
  pulse.FlowRate = { q, 0.3 * q, q };
  const SpeedPlan pulsatile = PlanSpeed(path, PeriodicFlow(pulse), model);
  EXPECT_DOUBLE_EQ(pulsatile.Speed[50], floor);
  EXPECT_DOUBLE_EQ(pulsatile.Speed[39], o.V0);
}

TEST(SpeedPlan, TheNavigabilityMapHoldsThePlannedSpeed)
{
  const NavigationOptions o;
  const NavigationPath path = Straight(30.0, 2.0, 0.2);
  const PeriodicFlow flow(0.5);
  const std::vector<double> plan = PlanSpeed(path, flow, NavigationModel(o)).Speed;
  const auto map = AssessNavigability(path, flow, o);
  ASSERT_EQ(map.size(), plan.size());
  for (std::size_t i = 0; i < plan.size(); ++i)
  {
    EXPECT_DOUBLE_EQ(map[i].SetpointSpeed, plan[i]);
  }
}
} // namespace

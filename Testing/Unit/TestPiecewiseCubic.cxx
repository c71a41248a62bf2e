// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the VTK-free piecewise cubic interpolants against closed forms and SciPy.
#include "PiecewiseCubic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
using mrnav::MakeNotAKnotSpline;
using mrnav::MakePchip;
using mrnav::PiecewiseCubic;

double At(const PiecewiseCubic& f, double t, int order = 0)
{
  double v[4];
  f.Evaluate(f.FindInterval(t), t, order, v);
  return v[0];
}

TEST(Pchip, HandComputedParabolaSamples)
{
  // x = [1, 2, 3], y = [1, 4, 9]: interior slope 2(3·5)/(3+5)... gives 2.28125 and 6.21875.
  const PiecewiseCubic f = MakePchip({ 1.0, 2.0, 3.0 }, std::vector<double>{ 1, 4, 9 }.data(), 1);
  EXPECT_NEAR(At(f, 1.5), 2.28125, 1e-14);
  EXPECT_NEAR(At(f, 2.5), 6.21875, 1e-14);
}

TEST(Pchip, TwoPointsGiveAStraightLine)
{
  const PiecewiseCubic f = MakePchip({ 0.0, 2.0 }, std::vector<double>{ 1.0, 5.0 }.data(), 1);
  EXPECT_NEAR(At(f, 0.5), 2.0, 1e-15);
  EXPECT_NEAR(At(f, 1.5, 1), 2.0, 1e-15);
  EXPECT_NEAR(At(f, 1.5, 2), 0.0, 1e-15);
}

TEST(Pchip, EndSlopeRulesMatchSciPy)
{
  // SciPy 1.10.1: PchipInterpolator([0, .1, .25, .35], [0, 1, -8, -9.5]). The first end
  // slope is clamped to 3·m0 = 30 (the secants change sign and the estimate exceeds 3|m0|).
  const std::vector<double> x = { 0.0, 0.1, 0.25, 0.35 };
  const PiecewiseCubic f = MakePchip(x, std::vector<double>{ 0.0, 1.0, -8.0, -9.5 }.data(), 1);
  EXPECT_NEAR(At(f, 0.0, 1), 30.0, 1e-12);
  EXPECT_NEAR(At(f, 0.1, 1), 0.0, 1e-12);
  EXPECT_NEAR(At(f, 0.25, 1), -23.076923076923087, 1e-11);
  EXPECT_NEAR(At(f, 0.35, 1), 0.0, 1e-11);
  EXPECT_NEAR(At(f, 0.05), 0.8749999999999999, 1e-13);
  EXPECT_NEAR(At(f, 0.2), -5.153846153846155, 1e-13);
  EXPECT_NEAR(At(f, 0.3), -9.038461538461538, 1e-13);
}

TEST(Pchip, MonotoneDataDoNotOvershoot)
{
  const std::vector<double> x = { 0, 1, 2, 3, 4, 5, 6 };
  const std::vector<double> y = { 0, 0, 0, 1, 1, 1, 5 };
  const PiecewiseCubic f = MakePchip(x, y.data(), 1);
  double previous = At(f, 0.0);
  for (double t = 0.0; t <= 6.0; t += 0.001)
  {
    const double v = At(f, t);
    EXPECT_GE(v, previous - 1e-15) << "at t = " << t;
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 5.0);
    previous = v;
  }
}

TEST(Pchip, ComponentsAreIndependent)
{
  const std::vector<double> x = { 0.0, 1.0, 2.5, 3.0 };
  const std::vector<double> xy = { 0, 5, 1, 4, 0, 9, 2, 9 };
  const PiecewiseCubic both = MakePchip(x, xy.data(), 2);
  const PiecewiseCubic first = MakePchip(x, std::vector<double>{ 0, 1, 0, 2 }.data(), 1);
  const PiecewiseCubic second = MakePchip(x, std::vector<double>{ 5, 4, 9, 9 }.data(), 1);
  for (double t : { 0.3, 1.7, 2.9 })
  {
    double v[2];
    both.Evaluate(both.FindInterval(t), t, 0, v);
    EXPECT_DOUBLE_EQ(v[0], At(first, t));
    EXPECT_DOUBLE_EQ(v[1], At(second, t));
  }
}

TEST(NotAKnotSpline, ReproducesACubicExactly)
{
  // A not-a-knot spline interpolates any cubic exactly, on any knots.
  auto cubic = [](double t) { return 2.0 - t + 0.5 * t * t - 0.25 * t * t * t; };
  const std::vector<double> x = { -1.0, -0.2, 0.0, 0.7, 2.0, 2.1, 4.0 };
  std::vector<double> y;
  for (double t : x)
  {
    y.push_back(cubic(t));
  }
  const PiecewiseCubic f = MakeNotAKnotSpline(x, y.data(), 1);
  for (double t = -1.0; t <= 4.0; t += 0.01)
  {
    EXPECT_NEAR(At(f, t), cubic(t), 1e-12);
    EXPECT_NEAR(At(f, t, 2), 1.0 - 1.5 * t, 1e-10);
    EXPECT_NEAR(At(f, t, 3), -1.5, 1e-9);
  }
}

TEST(NotAKnotSpline, MatchesSciPyCubicSpline)
{
  // SciPy 1.10.1: CubicSpline([0, 1, 2, 3.5, 4, 6], [0, 1, 0, 3, 2, 2]) (not-a-knot).
  const std::vector<double> x = { 0, 1, 2, 3.5, 4, 6 };
  const PiecewiseCubic f = MakeNotAKnotSpline(x, std::vector<double>{ 0, 1, 0, 3, 2, 2 }.data(), 1);
  const double slopes[] = { 4.8, -1.4, 0.8, -0.4, -3.2, 9.6 };
  for (std::size_t k = 0; k < x.size(); ++k)
  {
    EXPECT_NEAR(At(f, x[k], 1), slopes[k], 1e-12);
  }
  EXPECT_NEAR(At(f, 0.5), 1.275, 1e-13);
  EXPECT_NEAR(At(f, 2.7), 1.5792, 1e-13);
  EXPECT_NEAR(At(f, 5.0), -1.2, 1e-13);
}

TEST(NotAKnotSpline, ThreePointsGiveTheParabola)
{
  // SciPy 1.10.1: CubicSpline([0, 1, 2.5], [1, 0, 4]).
  const PiecewiseCubic f = MakeNotAKnotSpline({ 0.0, 1.0, 2.5 }, std::vector<double>{ 1, 0, 4 }.data(), 1);
  EXPECT_NEAR(At(f, 0.0, 1), -2.4666666666666672, 1e-13);
  EXPECT_NEAR(At(f, 2.5, 1), 4.866666666666666, 1e-13);
  EXPECT_NEAR(At(f, 0.5), 0.13333333333333325, 1e-13);
  EXPECT_NEAR(At(f, 2.0), 1.9333333333333333, 1e-13);
}
} // namespace

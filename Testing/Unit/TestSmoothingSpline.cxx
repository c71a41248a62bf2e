// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the penalised smoothing spline: its closed forms (parabolas pass unchanged,
// the residual equals the tolerance asked for), the geometry it recovers from a noisy voxel-
// scale helix through the resampler, cross-validation's noise estimate, and bad input.
#include "CenterlineResampler.h"
#include "SmoothingSpline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
using mrnav::CenterlineResampler;
using mrnav::FitSmoothingSpline;
using mrnav::ResampleOptions;
using mrnav::SmoothingMethod;

// A helix (a cos t, a sin t, b t) sampled every `spacing` mm of arc with Gaussian noise of
// `sigma` mm per coordinate, as a centerline from an image is: curvature a/(a²+b²), torsion
// b/(a²+b²).
struct NoisyHelix
{
  double A = 6.0, B = 3.0;
  std::vector<double> Xyz, Truth;
  NoisyHelix(double length, double spacing, double sigma, unsigned seed)
  {
    std::mt19937 random(seed);
    std::normal_distribution<double> noise(0.0, sigma);
    const double c = std::hypot(A, B);
    for (double s = 0.0; s <= length; s += spacing)
    {
      const double t = s / c;
      const double p[3] = { A * std::cos(t), A * std::sin(t), B * t };
      Truth.insert(Truth.end(), p, p + 3);
      for (double v : p)
      {
        Xyz.push_back(v + noise(random));
      }
    }
  }
  std::size_t Count() const { return Xyz.size() / 3; }
  double Curvature() const { return A / (A * A + B * B); }
  double Torsion() const { return B / (A * A + B * B); }
};

std::vector<double> ChordLength(const std::vector<double>& xyz)
{
  std::vector<double> s(xyz.size() / 3, 0.0);
  for (std::size_t i = 1; i < s.size(); ++i)
  {
    s[i] = s[i - 1] +
      std::hypot(
        xyz[3 * i] - xyz[3 * i - 3], xyz[3 * i + 1] - xyz[3 * i - 2], xyz[3 * i + 2] - xyz[3 * i - 1]);
  }
  return s;
}

double Percentile(std::vector<double> v, double p)
{
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p / 100.0 * (v.size() - 1))];
}

// Median and 95th percentile of |value / truth - 1| over the samples 10 mm away from the ends.
std::pair<double, double> RelativeErrors(
  const std::vector<double>& values, const std::vector<double>& abscissa, double truth)
{
  std::vector<double> errors;
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    if (abscissa[i] > 10.0 && abscissa[i] < abscissa.back() - 10.0)
    {
      errors.push_back(std::abs(values[i] / truth - 1.0));
    }
  }
  return { Percentile(errors, 50), Percentile(errors, 95) };
}
} // namespace

TEST(SmoothingSpline, ParabolaOnUnevenAbscissaePassesUnchanged)
{
  std::vector<double> s, xyz;
  std::mt19937 random(3);
  std::uniform_real_distribution<double> step(0.05, 1.5);
  for (double t = 0.0; t < 40.0; t += step(random))
  {
    s.push_back(t);
    xyz.insert(xyz.end(), { t, 0.02 * t * t - t, 3.0 - 0.5 * t });
  }
  for (double tolerance : { 0.01, 1.0, 100.0 }) // any weight of the penalty: to 0.1 um (rounding)
  {
    const auto fit = FitSmoothingSpline(s, xyz.data(), 3, tolerance);
    for (std::size_t i = 0; i < xyz.size(); ++i)
    {
      ASSERT_NEAR(fit.Points[i], xyz[i], 1e-4) << "tolerance " << tolerance << ", coordinate " << i;
    }
  }
}

TEST(SmoothingSpline, ResidualEqualsTheToleranceAskedFor)
{
  const NoisyHelix helix(120.0, 0.5, 0.1, 7);
  const auto s = ChordLength(helix.Xyz);
  for (double tolerance : { 0.05, 0.15, 0.3 })
  {
    const auto fit = FitSmoothingSpline(s, helix.Xyz.data(), 3, tolerance);
    EXPECT_NEAR(fit.RMSResidual / tolerance, 1.0, 0.01) << tolerance;
    EXPECT_GT(fit.Lambda, 0.0);
  }
}

// The noise of the voxel path (0.5 mm voxels: a third of a voxel) removed without flattening
// the helix: curvature and torsion, and the fit lies nearer the true axis than the points.
TEST(SmoothingSpline, NoisyHelixGeometryThroughTheResampler)
{
  const double sigma = 0.5 / 3.0 / std::sqrt(3.0); // per coordinate: 3-D RMS of a third of 0.5 mm
  const NoisyHelix helix(150.0, 0.5, sigma, 11);
  ResampleOptions options;
  options.StepLength = 0.1;
  options.Smoothing = SmoothingMethod::Spline;
  options.SplineTolerance = 0.5 / 3.0;
  const CenterlineResampler line(helix.Xyz.data(), nullptr, helix.Count(), options);
  const std::size_t n = line.NumberOfSamples();
  std::vector<double> points(3 * n), abscissa(n), curvature(n), torsion(n);
  mrnav::ResampleOutput out;
  out.Points = points.data();
  out.Abscissa = abscissa.data();
  out.Curvature = curvature.data();
  out.Torsion = torsion.data();
  line.Evaluate(out);
  const auto [kappa50, kappa95] = RelativeErrors(curvature, abscissa, helix.Curvature());
  const auto [tau50, tau95] = RelativeErrors(torsion, abscissa, helix.Torsion());
  std::cout << "spline on a noisy helix (0.5 mm points, sigma a third of that): curvature " << 100 * kappa50
            << " % / " << 100 * kappa95 << " % (median / p95), torsion " << 100 * tau50 << " % / "
            << 100 * tau95 << " %\n";
  EXPECT_LT(kappa50, 0.03);
  EXPECT_LT(kappa95, 0.10);
  EXPECT_LT(tau50, 0.10);
  EXPECT_LT(tau95, 0.30);
  EXPECT_NEAR(line.SmoothingTolerance(), 0.5 / 3.0, 1e-12);

  // Without smoothing the same points give a curvature that is mostly noise.
  options.Smoothing = SmoothingMethod::None;
  const CenterlineResampler raw(helix.Xyz.data(), nullptr, helix.Count(), options);
  std::vector<double> rawCurvature(raw.NumberOfSamples()), rawAbscissa(raw.NumberOfSamples());
  out = {};
  out.Curvature = rawCurvature.data();
  out.Abscissa = rawAbscissa.data();
  raw.Evaluate(out);
  EXPECT_GT(RelativeErrors(rawCurvature, rawAbscissa, helix.Curvature()).first, 0.5);

  // The fitted points are nearer the true axis than the noisy ones (distance at each input point).
  const auto fit = FitSmoothingSpline(ChordLength(helix.Xyz), helix.Xyz.data(), 3, 0.5 / 3.0);
  double before = 0.0, after = 0.0;
  for (std::size_t i = 0; i < helix.Xyz.size(); ++i)
  {
    before += std::pow(helix.Xyz[i] - helix.Truth[i], 2);
    after += std::pow(fit.Points[i] - helix.Truth[i], 2);
  }
  std::cout << "squared distance to the true axis: points " << before << ", fit " << after << " mm^2 over "
            << helix.Count() << " points\n";
  EXPECT_LT(after, before);
}

TEST(SmoothingSpline, CrossValidationEstimatesTheNoise)
{
  const double sigma = 0.1; // per coordinate
  const NoisyHelix helix(150.0, 0.5, sigma, 5);
  const auto fit = FitSmoothingSpline(ChordLength(helix.Xyz), helix.Xyz.data(), 3, 0.0);
  const double noise = sigma * std::sqrt(2.0); // across the path (the chord length takes the rest)
  std::cout << "cross-validation: noise " << fit.Tolerance << " mm (RMS residual " << fit.RMSResidual
            << " mm) for a noise of " << noise << " mm\n";
  EXPECT_NEAR(fit.Tolerance / noise, 1.0, 0.1);
  EXPECT_LT(fit.RMSResidual, fit.Tolerance);
}

TEST(SmoothingSpline, BadInputIsRefusedWithAClearMessage)
{
  const NoisyHelix helix(20.0, 0.5, 0.1, 1);
  const auto s = ChordLength(helix.Xyz);
  auto message = [](auto&& call)
  {
    try
    {
      call();
    }
    catch (const std::invalid_argument& e)
    {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  for (double bad : std::vector<double>{ -0.1, std::nan(""), INFINITY })
  {
    EXPECT_NE(
      message([&] { FitSmoothingSpline(s, helix.Xyz.data(), 3, bad); }).find("tolerance"), std::string::npos);
  }
  const std::vector<double> few(s.begin(), s.begin() + 6);
  EXPECT_NE(
    message([&] { FitSmoothingSpline(few, helix.Xyz.data(), 3, 0.0); }).find("too few"), std::string::npos);
  EXPECT_NE(message(
              [&] {
                FitSmoothingSpline({ 0.0, 1.0, 2.0 }, helix.Xyz.data(), 3, 0.1);
              })
              .find("at least 4"),
    std::string::npos);
  std::vector<double> backwards = s;
  backwards[3] = backwards[2];
  EXPECT_NE(message([&] { FitSmoothingSpline(backwards, helix.Xyz.data(), 3, 0.1); }).find("increase"),
    std::string::npos);

  ResampleOptions options;
  options.Smoothing = SmoothingMethod::Spline;
  options.SplineTolerance = -1.0;
  EXPECT_NE(message([&] { CenterlineResampler(helix.Xyz.data(), nullptr, helix.Count(), options); })
              .find("SplineTolerance"),
    std::string::npos);
  options.SplineTolerance = 0.0; // cross-validation on 5 points: too few
  EXPECT_NE(message([&] { CenterlineResampler(helix.Xyz.data(), nullptr, 5, options); }).find("too few"),
    std::string::npos);
  options.Smoothing = SmoothingMethod::Laplacian;
  options.SmoothingIterations = 1000000000; // minutes of passes
  EXPECT_NE(message([&] { CenterlineResampler(helix.Xyz.data(), nullptr, helix.Count(), options); })
              .find("SmoothingIterations"),
    std::string::npos);
}

// At a smoothing scale: parabolas in s pass unchanged whatever the scale, and a wiggle shorter
// than the scale leaves an arc whose curvature it would otherwise swamp.
TEST(SmoothingSplineAtScale, ParabolaPassesAndAShortWiggleLeavesTheArc)
{
  std::vector<double> s, parabola, arc;
  const double radius = 30.0, wiggle = 0.2, wavelength = 3.0;
  for (double t = 0.0; t < 60.0; t += 0.4)
  {
    s.push_back(t);
    parabola.insert(parabola.end(), { t, 0.02 * t * t - t, 3.0 - 0.5 * t });
    const double a = t / radius, w = wiggle * std::sin(2.0 * 3.14159265358979 * t / wavelength);
    arc.insert(arc.end(), { (radius + w) * std::cos(a), (radius + w) * std::sin(a), 0.0 });
  }
  for (double cutoff : { 2.0, 12.0, 100.0 })
  {
    const auto fit =
      mrnav::FitSmoothingSplineAtScale(s, parabola.data(), 3, std::vector<double>(s.size(), cutoff));
    for (std::size_t i = 0; i < parabola.size(); ++i)
    {
      // to 2 um: a 100 mm scale on 0.4 mm knots weighs the penalty 4e9 times the data
      ASSERT_NEAR(fit.Points[i], parabola[i], 2e-3) << "cutoff " << cutoff << ", coordinate " << i;
    }
  }
  // 12 mm: the 3 mm wiggle (curvature 0.2 (2 pi / 3)^2 = 0.88 /mm) is gone, the arc's 1/30 kept.
  const auto fit = mrnav::FitSmoothingSplineAtScale(s, arc.data(), 3, std::vector<double>(s.size(), 12.0));
  double worst = 0.0;
  for (std::size_t i = 20; i + 20 < s.size(); ++i)
  {
    worst = std::max(worst, std::abs(std::hypot(fit.Points[3 * i], fit.Points[3 * i + 1]) - radius));
  }
  EXPECT_LT(worst, 0.02) << "the fit within 0.02 mm of the arc (the wiggle is 0.2 mm)";
  EXPECT_NEAR(fit.Tolerance, wiggle / std::sqrt(2.0), 0.01) << "the residual is the wiggle's RMS";
  EXPECT_THROW(mrnav::FitSmoothingSplineAtScale(s, arc.data(), 3, std::vector<double>(s.size(), 0.0)),
    std::invalid_argument);
  EXPECT_THROW(
    mrnav::FitSmoothingSplineAtScale(s, arc.data(), 3, std::vector<double>(3, 12.0)), std::invalid_argument);
}

// Two lines from one source (a trunk, then branches 60 degrees apart), smoothed at the vessel's
// scale: they keep one trunk up to where their points part, and each radius shrinks where the
// smoothing moved the line beyond a quarter of a voxel, so the corridor stays inside the lumen.
TEST(SmoothingSplineAtScale, LinesThatShareATrunkKeepItShared)
{
  std::vector<std::vector<double>> lines(2), radii(2);
  for (int b = 0; b < 2; ++b)
  {
    const double turn = (b ? 1.0 : -1.0) * 3.14159265358979 / 6.0;
    for (double t = 0.0; t <= 60.0; t += 0.5)
    {
      const double along = t <= 30.0 ? t : 30.0 + (t - 30.0) * std::cos(turn);
      const double across = t <= 30.0 ? 0.0 : (t - 30.0) * std::sin(turn);
      lines[b].insert(lines[b].end(), { along, across + 0.05 * std::sin(1.7 * t), 0.0 });
      radii[b].push_back(2.0);
    }
  }
  const auto shared = mrnav::SharedPoints(lines);
  EXPECT_EQ(shared[0][1], 61u);
  ResampleOptions options;
  options.StepLength = 0.0;
  options.Smoothing = SmoothingMethod::Automatic;
  options.ImageSpacing = 0.5;
  std::vector<std::vector<double>> smoothed, scales;
  for (int b = 0; b < 2; ++b)
  {
    const CenterlineResampler alone(lines[b].data(), radii[b].data(), 121, options);
    smoothed.push_back(alone.Smoothed());
    scales.push_back(alone.SmoothingScale());
  }
  EXPECT_GT(std::abs(smoothed[0][3 * 50 + 1] - smoothed[1][3 * 50 + 1]), 0.05) << "apart they part early";
  const auto trunks = mrnav::SharedTrunks(smoothed, scales, shared);
  std::vector<std::vector<double>> points(2, std::vector<double>(3 * 121)),
    radius(2, std::vector<double>(121));
  for (int b = 0; b < 2; ++b)
  {
    options.Trunk = trunks[b];
    const CenterlineResampler line(lines[b].data(), radii[b].data(), 121, options);
    mrnav::ResampleOutput out;
    out.Points = points[b].data();
    out.Radius = radius[b].data();
    line.Evaluate(out);
    for (std::size_t i = 0; i < 121; ++i)
    {
      const double moved =
        std::hypot(points[b][3 * i] - lines[b][3 * i], points[b][3 * i + 1] - lines[b][3 * i + 1]);
      EXPECT_LE(radius[b][i], 2.0 - std::max(moved - 0.125, 0.0) + 1e-9) << "line " << b << ", point " << i;
    }
  }
  for (std::size_t i = 0; i < 3 * 61; ++i)
  {
    ASSERT_EQ(points[0][i], points[1][i]) << "the trunk, coordinate " << i;
  }
}

// Three lines from one source: one parts from the other two at x = 15 mm (60 degrees to one
// side), and those two part at 30 mm. Where the first parts, the mean of the two left differs from
// the mean of all three by a third of how far the first leans towards its branch: the trunk must
// meet it without a jump (a jump is a spike of curvature on both lines left), and stay one trunk.
TEST(SmoothingSplineAtScale, ATrunkStaysSmoothWhereALinePartsFromIt)
{
  std::vector<std::vector<double>> lines(3);
  // Straight along x to `start`, then `turn` radians off it in the x-y plane.
  auto add = [](std::vector<double>& line, double t, double start, double turn)
  {
    const double past = std::max(t - start, 0.0);
    line.insert(line.end(), { std::min(t, start) + past * std::cos(turn), past * std::sin(turn), 0.0 });
  };
  for (double t = 0.0; t <= 60.0; t += 0.5)
  {
    add(lines[0], t, 15.0, 1.047);
    add(lines[1], t, 30.0, -0.5);
    add(lines[2], t, 30.0, 0.5);
  }
  const std::vector<double> radii(121, 2.0);
  ResampleOptions options;
  options.StepLength = 0.0;
  options.Smoothing = SmoothingMethod::Automatic;
  options.ImageSpacing = 0.5;
  std::vector<std::vector<double>> smoothed, scales;
  for (const auto& line : lines)
  {
    const CenterlineResampler alone(line.data(), radii.data(), 121, options);
    smoothed.push_back(alone.Smoothed());
    scales.push_back(alone.SmoothingScale());
  }
  const auto shared = mrnav::SharedPoints(lines);
  ASSERT_EQ(shared[0][1], 31u);
  ASSERT_EQ(shared[1][2], 61u);
  const auto trunks = mrnav::SharedTrunks(smoothed, scales, shared);
  ASSERT_EQ(trunks[1].size(), 3 * 61u);
  // The trunk's sharpest turn: the largest distance of a point from the middle of its neighbours.
  double sharpest = 0.0;
  for (std::size_t i = 1; i + 1 < 61; ++i)
  {
    double d[3];
    for (int c = 0; c < 3; ++c)
    {
      d[c] = trunks[1][3 * i + c] - 0.5 * (trunks[1][3 * (i - 1) + c] + trunks[1][3 * (i + 1) + c]);
    }
    sharpest = std::max(sharpest, std::hypot(d[0], d[1], d[2]));
  }
  const double lean =
    std::abs(smoothed[0][3 * 30 + 1] - 0.5 * (smoothed[1][3 * 30 + 1] + smoothed[2][3 * 30 + 1]));
  EXPECT_GT(lean, 0.1) << "the first line leans towards its branch where it parts";
  EXPECT_LT(sharpest, 0.1 * lean)
    << "no jump where the first line parts (the mean alone: a third of the lean)";
  for (std::size_t i = 0; i < 3 * 61; ++i)
  {
    ASSERT_EQ(trunks[1][i], trunks[2][i]) << "one trunk for the two lines left, coordinate " << i;
  }
  for (std::size_t i = 0; i < 3 * 31; ++i)
  {
    ASSERT_EQ(trunks[0][i], trunks[1][i]) << "one trunk for all three, coordinate " << i;
  }
}

// A right-angled corner is shape, not scatter: with a bound the fit keeps it within the bound
// (the scale shrinks at the corner), without one a 20 mm scale cuts it by millimetres.
TEST(SmoothingSplineAtScale, ABoundKeepsACorner)
{
  std::vector<double> s, xyz;
  for (double t = 0.0; t <= 40.0; t += 0.5)
  {
    s.push_back(t);
    xyz.insert(xyz.end(), { std::min(t, 20.0), std::max(t - 20.0, 0.0), 0.0 });
  }
  const std::vector<double> scale(s.size(), 20.0), bound(s.size(), 0.3);
  auto worst = [&](const mrnav::SmoothingSplineFit& fit)
  {
    double largest = 0.0;
    for (std::size_t i = 0; i < s.size(); ++i)
    {
      largest =
        std::max(largest, std::hypot(fit.Points[3 * i] - xyz[3 * i], fit.Points[3 * i + 1] - xyz[3 * i + 1]));
    }
    return largest;
  };
  EXPECT_GT(worst(mrnav::FitSmoothingSplineAtScale(s, xyz.data(), 3, scale)), 1.0);
  EXPECT_LE(worst(mrnav::FitSmoothingSplineAtScale(s, xyz.data(), 3, scale, bound)), 0.3 * 1.05);
  EXPECT_THROW(mrnav::FitSmoothingSplineAtScale(s, xyz.data(), 3, scale, std::vector<double>(s.size(), -1.0)),
    std::invalid_argument);
}

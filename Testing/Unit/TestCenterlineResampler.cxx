// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the VTK-free centerline resampler against closed forms.
#include "CenterlineResampler.h"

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
using mrnav::CurvatureMethod;
using mrnav::ResampleOptions;
using mrnav::ResampleOutput;

constexpr double Pi = 3.14159265358979323846;

struct Samples
{
  std::vector<double> Points, Abscissa, Radius, Curvature, Torsion, Tangent, Normal, Binormal;
  explicit Samples(std::size_t n)
    : Points(3 * n)
    , Abscissa(n)
    , Radius(n)
    , Curvature(n)
    , Torsion(n)
    , Tangent(3 * n)
    , Normal(3 * n)
    , Binormal(3 * n)
  {
  }
  ResampleOutput Out()
  {
    return { Points.data(), Abscissa.data(), Radius.data(), Curvature.data(), Torsion.data(), Tangent.data(),
      Normal.data(), Binormal.data() };
  }
};

Samples SampleAll(const CenterlineResampler& line)
{
  Samples s(line.NumberOfSamples());
  line.Evaluate(s.Out());
  return s;
}

// Helix (a cos t, a sin t, b t), sampled at arc lengths with log-uniform spacing in
// [1e-4, 1.2] mm like real centerlines; curvature a/(a²+b²), torsion b/(a²+b²).
struct Helix
{
  double A = 5.0, B = 2.0;
  std::vector<double> Xyz, ArcLength;
  Helix(double length, unsigned seed)
  {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> logSpacing(std::log(1e-4), std::log(1.2));
    const double c = std::hypot(A, B);
    for (double s = 0.0; s < length; s += std::exp(logSpacing(random)))
    {
      const double t = s / c;
      Xyz.insert(Xyz.end(), { A * std::cos(t), A * std::sin(t), B * t });
      ArcLength.push_back(s);
    }
  }
  std::size_t Count() const { return ArcLength.size(); }
  double Curvature() const { return A / (A * A + B * B); }
  double Torsion() const { return B / (A * A + B * B); }
};

double Percentile(std::vector<double> v, double p)
{
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p / 100.0 * (v.size() - 1))];
}

// Relative errors of an array against a constant, away from the ends (margin mm).
std::vector<double> RelativeErrors(
  const Samples& s, const std::vector<double>& values, double exact, double margin)
{
  std::vector<double> errors;
  const double length = s.Abscissa.back();
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    if (s.Abscissa[i] > margin && s.Abscissa[i] < length - margin)
    {
      errors.push_back(std::abs(values[i] / exact - 1.0));
    }
  }
  return errors;
}

TEST(CenterlineResampler, SmoothHelixCurvatureAndTorsion)
{
  for (unsigned seed : { 1u, 2u, 3u })
  {
    const Helix helix(200.0, seed);
    const CenterlineResampler line(helix.Xyz.data(), nullptr, helix.Count(), ResampleOptions{});
    const Samples s = SampleAll(line);
    const auto curvature = RelativeErrors(s, s.Curvature, helix.Curvature(), 5.0);
    const auto torsion = RelativeErrors(s, s.Torsion, helix.Torsion(), 5.0);
    std::cout << "seed " << seed << ": curvature error median " << Percentile(curvature, 50) << ", p99 "
              << Percentile(curvature, 99) << "; torsion median " << Percentile(torsion, 50) << ", p99 "
              << Percentile(torsion, 99) << "\n";
    // Measured: curvature median 0.07-0.08 %, p99 0.7-0.8 %; torsion median 0.17 %, p99 0.9 %.
    // The bounds leave about 10x headroom for the seeds' spread, and sit far below SeedPCHIP's
    // > 10 % median (next test).
    EXPECT_LT(Percentile(curvature, 50), 0.01) << "seed " << seed;
    EXPECT_LT(Percentile(curvature, 99), 0.05) << "seed " << seed;
    EXPECT_LT(Percentile(torsion, 50), 0.03) << "seed " << seed;
    EXPECT_LT(Percentile(torsion, 99), 0.10) << "seed " << seed;
  }
}

TEST(CenterlineResampler, SeedPchipCurvatureIsNoisyOnUnevenPoints)
{
  // What the docs say of SeedPCHIP: eq (1) on PCHIP's discontinuous second derivative.
  const Helix helix(200.0, 1);
  ResampleOptions options;
  options.Method = CurvatureMethod::SeedPCHIP;
  const Samples s = SampleAll(CenterlineResampler(helix.Xyz.data(), nullptr, helix.Count(), options));
  EXPECT_GT(Percentile(RelativeErrors(s, s.Curvature, helix.Curvature(), 5.0), 50), 0.1);
}

TEST(CenterlineResampler, HelixLengthTortuosityAndFrame)
{
  const Helix helix(150.0, 4);
  const CenterlineResampler line(helix.Xyz.data(), nullptr, helix.Count(), ResampleOptions{});
  const double arc = helix.ArcLength.back();
  const double* first = &helix.Xyz[0];
  const double* last = &helix.Xyz[3 * (helix.Count() - 1)];
  const double chord = std::sqrt(
    std::pow(last[0] - first[0], 2) + std::pow(last[1] - first[1], 2) + std::pow(last[2] - first[2], 2));
  EXPECT_NEAR(line.Length() / arc, 1.0, 0.005);
  EXPECT_NEAR(line.Tortuosity() / (arc / chord - 1.0), 1.0, 0.005);

  // The Frenet frame is orthonormal, and the normal of a helix points to its axis.
  const Samples s = SampleAll(line);
  for (std::size_t i = 0; i < line.NumberOfSamples(); i += 97)
  {
    const double* t = &s.Tangent[3 * i];
    const double* n = &s.Normal[3 * i];
    const double* b = &s.Binormal[3 * i];
    EXPECT_NEAR(t[0] * t[0] + t[1] * t[1] + t[2] * t[2], 1.0, 1e-12);
    EXPECT_NEAR(t[0] * n[0] + t[1] * n[1] + t[2] * n[2], 0.0, 1e-12);
    EXPECT_NEAR(b[0] * n[0] + b[1] * n[1] + b[2] * n[2], 0.0, 1e-12);
    const double* p = &s.Points[3 * i];
    const double radial = std::hypot(p[0], p[1]);
    EXPECT_NEAR(n[0], -p[0] / radial, 0.02);
    EXPECT_NEAR(n[1], -p[1] / radial, 0.02);
    EXPECT_NEAR(n[2], 0.0, 0.02);
  }
}

TEST(CenterlineResampler, OutputGridIncludesTheEnd)
{
  const std::vector<double> xyz = { 0, 0, 0, 1, 0, 0, 2.25, 0, 0 };
  ResampleOptions options;
  options.StepLength = 0.5;
  const Samples s = SampleAll(CenterlineResampler(xyz.data(), nullptr, 3, options));
  const std::vector<double> expected = { 0, 0.5, 1.0, 1.5, 2.0, 2.25 };
  ASSERT_EQ(s.Abscissa.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
  {
    EXPECT_NEAR(s.Abscissa[i], expected[i], 1e-15);
    EXPECT_NEAR(s.Points[3 * i], expected[i], 1e-14);
    EXPECT_EQ(s.Curvature[i], 0.0);
  }
  options.StepLength = 0.75; // lands on the end: no extra sample
  EXPECT_EQ(CenterlineResampler(xyz.data(), nullptr, 3, options).NumberOfSamples(), 4u);
  options.StepLength = 0.0; // keeps the input points
  EXPECT_EQ(CenterlineResampler(xyz.data(), nullptr, 3, options).NumberOfSamples(), 3u);
}

TEST(CenterlineResampler, DropsConsecutiveDuplicatesAndInterpolatesRadius)
{
  const std::vector<double> xyz = { 0, 0, 0, 1, 0, 0, 1, 0, 0, 2, 0, 0 };
  const std::vector<double> radius = { 1.0, 2.0, 2.0, 4.0 };
  ResampleOptions options;
  options.StepLength = 0.5;
  const CenterlineResampler line(xyz.data(), radius.data(), 4, options);
  EXPECT_EQ(line.NumberOfKnots(), 3u);
  const Samples s = SampleAll(line);
  EXPECT_NEAR(s.Radius[2], 2.0, 1e-15);
  // PCHIP of (0,1), (1,2), (2,4): slope at the middle 2·1·2/(1+2) = 4/3.
  const double middleSlope = 4.0 / 3.0;
  const double endSlope = ((2 + 1) * 1.0 - 1 * 2.0) / 2.0; // 0.5
  const double h = 1.0, t = 0.5;
  const double hermite = (2 * t * t * t - 3 * t * t + 1) * 1.0 + (t * t * t - 2 * t * t + t) * h * endSlope +
    (-2 * t * t * t + 3 * t * t) * 2.0 + (t * t * t - t * t) * h * middleSlope;
  EXPECT_NEAR(s.Radius[1], hermite, 1e-14);
}

TEST(CenterlineResampler, DiscreteOnAUniformCircle)
{
  // VMTK's finite differences on a circle of radius R with equal steps of angle θ give
  // exactly 1 / (R cos²(θ/2)) (|x′| = cos(θ/2), |x″| = 1/R, x′ ⟂ x″) and zero torsion.
  const double R = 10.0, theta = 2.0 * Pi / 64.0;
  std::vector<double> xyz;
  for (int k = 0; k <= 40; ++k)
  {
    xyz.insert(xyz.end(), { R * std::cos(k * theta), R * std::sin(k * theta), 0.0 });
  }
  ResampleOptions options;
  options.StepLength = 0.0;
  options.Method = CurvatureMethod::Discrete;
  const Samples s = SampleAll(CenterlineResampler(xyz.data(), nullptr, 41, options));
  const double expected = 1.0 / (R * std::pow(std::cos(theta / 2.0), 2));
  EXPECT_EQ(s.Curvature.front(), 0.0);
  EXPECT_EQ(s.Curvature.back(), 0.0);
  for (std::size_t j = 1; j + 1 < 41; ++j)
  {
    EXPECT_NEAR(s.Curvature[j], expected, 1e-12);
    EXPECT_NEAR(s.Torsion[j], 0.0, 1e-12);
    EXPECT_NEAR(s.Binormal[3 * j + 2], 1.0, 1e-12);
  }
  EXPECT_DOUBLE_EQ(s.Tangent[0], s.Tangent[3]); // end frames copied from the neighbours
}

TEST(CenterlineResampler, SmoothingKeepsTheEndsAndShortensAZigzag)
{
  std::vector<double> xyz;
  for (int k = 0; k < 21; ++k)
  {
    xyz.insert(xyz.end(), { double(k), (k % 2) * 0.2, 0.0 });
  }
  ResampleOptions options;
  options.StepLength = 0.0;
  const CenterlineResampler raw(xyz.data(), nullptr, 21, options);
  options.Smoothing = mrnav::SmoothingMethod::Laplacian;
  options.SmoothingIterations = 100;
  const CenterlineResampler smooth(xyz.data(), nullptr, 21, options);
  EXPECT_LT(smooth.Length(), raw.Length());
  EXPECT_NEAR(smooth.Length(), 20.0, 0.01);
  const Samples s = SampleAll(smooth);
  EXPECT_EQ(s.Points[0], 0.0);
  EXPECT_EQ(s.Points[3 * 20], 20.0);
}

TEST(CenterlineResampler, ClosedLineHasZeroTortuosity)
{
  const std::vector<double> xyz = { 0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 0, 0 };
  const CenterlineResampler line(xyz.data(), nullptr, 4, ResampleOptions{});
  EXPECT_TRUE(line.IsClosed());
  EXPECT_EQ(line.Tortuosity(), 0.0);
}

void ExpectError(const std::vector<double>& xyz, const double* radius, const ResampleOptions& options,
  const std::string& fragment)
{
  try
  {
    CenterlineResampler(xyz.data(), radius, xyz.size() / 3, options);
    FAIL() << "expected an error mentioning '" << fragment << "'";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(CenterlineResampler, BadInputIsRefusedWithAClearMessage)
{
  const ResampleOptions defaults;
  ExpectError({}, nullptr, defaults, "no points");
  ExpectError({ 1, 2, 3 }, nullptr, defaults, "single distinct point");
  ExpectError({ 1, 2, 3, 1, 2, 3 }, nullptr, defaults, "single distinct point");
  ExpectError({ 0, 0, 0, NAN, 0, 0 }, nullptr, defaults, "point 1 of the line has a NaN");
  ExpectError({ 0, 0, 0, INFINITY, 0, 0 }, nullptr, defaults, "NaN or infinite");
  const std::vector<double> radius = { 1.0, -1.0 };
  ExpectError({ 0, 0, 0, 1, 0, 0 }, radius.data(), defaults, "radius -1");
  ResampleOptions negative;
  negative.StepLength = -0.1;
  ExpectError({ 0, 0, 0, 1, 0, 0 }, nullptr, negative, "StepLength is -0.1");
  ResampleOptions tiny;
  tiny.StepLength = 1e-9;
  ExpectError({ 0, 0, 0, 100, 0, 0 }, nullptr, tiny, "increase StepLength");
  ResampleOptions badSmoothing;
  badSmoothing.SmoothingFactor = 2.0;
  ExpectError({ 0, 0, 0, 1, 0, 0 }, nullptr, badSmoothing, "SmoothingFactor");
}
} // namespace

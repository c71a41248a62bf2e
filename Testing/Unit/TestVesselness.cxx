// SPDX-License-Identifier: BSD-3-Clause
// The vesselness (Vesselness.h) against ITK's multi-scale objectness filter on a noisy, bright
// and dark cylinder at several scales and Frangi settings, and on a seeded family of cylinders
// (orientation, radius, anisotropic voxels, noise, polarity, scales, Frangi constants); the
// closed-form eigenvalues against their invariants and ITK's symmetric eigen-analysis.
#include "ITKVesselness.h"
#include "Vesselness.h"

#include "itkImageRegionIteratorWithIndex.h"
#include "itkSymmetricEigenAnalysis.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>

namespace
{
using mrnav::FloatImage;

// A cylinder of `radius` mm through the grid's centre along `axis`, bright (1000 on 100) or
// dark, with Gaussian noise of `noise`, on a 32^3 grid of `spacing` mm voxels.
FloatImage::Pointer Cylinder(bool bright, unsigned seed, std::array<double, 3> axis = { 1, 1, 1 },
  double radius = 1.5, const std::array<double, 3>& spacing = { 0.6, 0.6, 0.6 }, double noise = 30.0)
{
  auto image = FloatImage::New();
  FloatImage::RegionType region;
  region.SetSize({ 32, 32, 32 });
  image->SetRegions(region);
  image->SetSpacing(spacing.data());
  image->Allocate();
  const double norm = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  for (double& a : axis)
  {
    a /= norm;
  }
  std::mt19937 random(seed);
  std::normal_distribution<double> gaussian(0.0, noise);
  for (itk::ImageRegionIteratorWithIndex<FloatImage> it(image, region); !it.IsAtEnd(); ++it)
  {
    FloatImage::PointType p;
    image->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    double r[3], along = 0.0, d2 = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      r[c] = p[c] - 15.5 * spacing[c]; // from the grid's centre
      along += r[c] * axis[c];
    }
    for (int c = 0; c < 3; ++c)
    {
      d2 += (r[c] - along * axis[c]) * (r[c] - along * axis[c]);
    }
    const double inside = 1.0 / (1.0 + std::exp((std::sqrt(d2) - radius) / 0.2));
    it.Set(
      static_cast<float>((bright ? 100.0 + 900.0 * inside : 1000.0 - 900.0 * inside) + gaussian(random)));
  }
  return image;
}

// The largest difference of ours from ITK's, relative to ITK's largest value, and the share of
// voxels with some vesselness (so that the comparison is not of two empty images).
void Compare(FloatImage* image, const mrnav::VesselnessOptions& o, double& relative, double& tubular)
{
  auto ours = mrnav::Vesselness(image, o);
  auto theirs = mrnav::ITKVesselness(image, o);
  const auto n = image->GetLargestPossibleRegion().GetNumberOfPixels();
  const float* a = ours->GetBufferPointer();
  const float* b = theirs->GetBufferPointer();
  double largest = 0.0, difference = 0.0;
  std::size_t some = 0;
  for (std::size_t i = 0; i < n; ++i)
  {
    largest = std::max(largest, double(b[i]));
    difference = std::max(difference, std::abs(double(a[i]) - double(b[i])));
    some += b[i] > 0.0f;
  }
  relative = largest > 0.0 ? difference / largest : 1.0;
  tubular = double(some) / n;
  EXPECT_EQ(ours->GetSpacing(), image->GetSpacing());
}

} // namespace

TEST(Vesselness, EqualsITKsMultiScaleObjectness)
{
  struct Case
  {
    bool bright, scale;
    double smin, smax;
    int steps;
    double alpha, beta, gamma;
  };
  for (const Case& c :
    { Case{ true, false, 1.0, 1.0, 1, 0.5, 0.5, 5.0 }, Case{ true, false, 0.6, 2.4, 4, 0.5, 0.5, 50.0 },
      Case{ false, false, 0.8, 2.0, 3, 0.3, 1.0, 20.0 }, Case{ true, true, 0.7, 1.8, 3, 0.5, 0.5, 5.0 } })
  {
    mrnav::VesselnessOptions o;
    o.BrightVessels = c.bright;
    o.ScaleVesselness = c.scale;
    o.SigmaMinimum = c.smin;
    o.SigmaMaximum = c.smax;
    o.NumberOfSigmaSteps = c.steps;
    o.Alpha = c.alpha;
    o.Beta = c.beta;
    o.Gamma = c.gamma;
    double relative = 1.0, tubular = 0.0;
    Compare(Cylinder(c.bright, 7), o, relative, tubular);
    EXPECT_GT(tubular, 0.01);
    EXPECT_LE(relative, 1e-5) << "bright " << c.bright << ", sigmas " << c.smin << "-" << c.smax;
  }
}

// A seeded family: orientation, radius, anisotropic voxels, noise, polarity, scales and the
// Frangi constants all drawn; one row per case is printed.
TEST(Vesselness, EqualsITKOnASeededFamily)
{
  std::printf(
    "seed bright scaled radius_mm spacing_mm noise sigmas_mm steps alpha beta gamma tubular relative\n");
  for (unsigned seed = 101; seed <= 112; ++seed)
  {
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const std::array<double, 3> axis{ u(random) - 0.5, u(random) - 0.5, u(random) - 0.5 };
    const double radius = 0.8 + 2.2 * u(random);
    const std::array<double, 3> spacing{ 0.4 + 0.5 * u(random), 0.4 + 0.5 * u(random),
      0.4 + 0.5 * u(random) };
    const double noise = 5.0 + 75.0 * u(random);
    mrnav::VesselnessOptions o;
    o.BrightVessels = seed % 2 == 1;
    o.ScaleVesselness = seed % 3 == 0;
    o.SigmaMinimum = 0.5 + 0.5 * u(random);
    o.SigmaMaximum = o.SigmaMinimum * (1.0 + 2.0 * u(random));
    o.NumberOfSigmaSteps = 1 + static_cast<int>(4.0 * u(random));
    o.Alpha = 0.2 + 0.8 * u(random);
    o.Beta = 0.2 + 0.8 * u(random);
    o.Gamma = 5.0 + 95.0 * u(random);
    double relative = 1.0, tubular = 0.0;
    Compare(Cylinder(o.BrightVessels, seed, axis, radius, spacing, noise), o, relative, tubular);
    std::printf("%u %d %d %.2f %.2f,%.2f,%.2f %.0f %.2f-%.2f %d %.2f %.2f %.0f %.3f %.1e\n", seed,
      o.BrightVessels, o.ScaleVesselness, radius, spacing[0], spacing[1], spacing[2], noise, o.SigmaMinimum,
      o.SigmaMaximum, o.NumberOfSigmaSteps, o.Alpha, o.Beta, o.Gamma, tubular, relative);
    EXPECT_GT(tubular, 0.005) << "seed " << seed;
    EXPECT_LE(relative, 1e-5) << "seed " << seed;
  }
}

TEST(Vesselness, ClosedFormEigenvalues)
{
  std::mt19937 random(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  using Matrix = itk::Matrix<double, 3, 3>;
  for (int k = 0; k < 2000; ++k)
  {
    // Random matrices, some with repeated eigenvalues (diagonal, scaled identity plus rank one).
    double a = u(random), b = u(random), c = u(random), d = u(random), e = u(random), f = u(random);
    if (k % 10 == 0)
    {
      b = c = e = 0.0;
    }
    if (k % 10 == 1)
    {
      d = f = a;
      b = c = e = 0.0;
    }
    const auto lambda = mrnav::SymmetricEigenvaluesByMagnitude(a, b, c, d, e, f);
    Matrix m;
    m(0, 0) = a, m(0, 1) = m(1, 0) = b, m(0, 2) = m(2, 0) = c, m(1, 1) = d, m(1, 2) = m(2, 1) = e,
         m(2, 2) = f;
    itk::FixedArray<double, 3> reference;
    itk::SymmetricEigenAnalysis<Matrix, itk::FixedArray<double, 3>> analysis(3);
    analysis.SetOrderEigenMagnitudes(true);
    analysis.ComputeEigenValues(m, reference);
    for (int i = 0; i < 3; ++i)
    {
      EXPECT_NEAR(lambda[i], reference[i], 1e-9) << "matrix " << k;
    }
    EXPECT_LE(std::abs(lambda[0]), std::abs(lambda[1]));
    EXPECT_LE(std::abs(lambda[1]), std::abs(lambda[2]));
    EXPECT_NEAR(lambda[0] + lambda[1] + lambda[2], a + d + f, 1e-12);
  }
}

TEST(Vesselness, TheScalesAreITKsLogarithmicSteps)
{
  mrnav::VesselnessOptions o;
  o.SigmaMinimum = 0.5;
  o.SigmaMaximum = 4.0;
  o.NumberOfSigmaSteps = 4;
  const auto s = mrnav::VesselnessScales(o);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_NEAR(s[0], 0.5, 1e-12);
  EXPECT_NEAR(s[1], 1.0, 1e-12);
  EXPECT_NEAR(s[2], 2.0, 1e-12);
  EXPECT_NEAR(s[3], 4.0, 1e-12);
}

// The vesselness (Vesselness.h) against ITK's multi-scale objectness filter on a noisy, bright
// and dark cylinder at several scales and Frangi settings; the closed-form eigenvalues against
// their invariants and ITK's symmetric eigen-analysis.
#include "ITKVesselness.h"
#include "Vesselness.h"

#include "itkImageRegionIteratorWithIndex.h"
#include "itkSymmetricEigenAnalysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
using mrnav::FloatImage;

// A cylinder of radius 1.5 mm along a diagonal of a 32^3 grid of 0.6 mm voxels, bright (1000 on
// 100) or dark, with Gaussian noise.
FloatImage::Pointer Cylinder(bool bright, unsigned seed)
{
  auto image = FloatImage::New();
  FloatImage::RegionType region;
  region.SetSize({ 32, 32, 32 });
  image->SetRegions(region);
  image->SetSpacing(0.6);
  image->Allocate();
  std::mt19937 random(seed);
  std::normal_distribution<double> noise(0.0, 30.0);
  for (itk::ImageRegionIteratorWithIndex<FloatImage> it(image, region); !it.IsAtEnd(); ++it)
  {
    FloatImage::PointType p;
    image->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    const double s = (p[0] + p[1] + p[2]) / 3.0; // the axis through (s, s, s)
    const double d = std::sqrt(std::pow(p[0] - s, 2) + std::pow(p[1] - s, 2) + std::pow(p[2] - s, 2));
    const double inside = 1.0 / (1.0 + std::exp((d - 1.5) / 0.2));
    it.Set(static_cast<float>((bright ? 100.0 + 900.0 * inside : 1000.0 - 900.0 * inside) + noise(random)));
  }
  return image;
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
    auto image = Cylinder(c.bright, 7);
    auto ours = mrnav::Vesselness(image, o);
    auto theirs = mrnav::ITKVesselness(image, o);
    const auto n = image->GetLargestPossibleRegion().GetNumberOfPixels();
    const float* a = ours->GetBufferPointer();
    const float* b = theirs->GetBufferPointer();
    double largest = 0.0, difference = 0.0;
    std::size_t tubular = 0;
    for (std::size_t i = 0; i < n; ++i)
    {
      largest = std::max(largest, double(b[i]));
      difference = std::max(difference, std::abs(double(a[i]) - double(b[i])));
      tubular += b[i] > 0.0f;
    }
    EXPECT_GT(largest, 0.0);
    EXPECT_GT(tubular, n / 100);
    EXPECT_LE(difference, 1e-5 * largest) << "bright " << c.bright << ", sigmas " << c.smin << "-" << c.smax;
    EXPECT_EQ(ours->GetSpacing(), image->GetSpacing());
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

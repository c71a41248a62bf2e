// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the imaging algorithms' lumen wall: on cylinders of known radius in anisotropic,
// rotated grids the wall is found to a fraction of a voxel, an off-centre point is moved onto
// the axis, and a point outside the lumen is told apart.
#include "LumenWall.h"

#include "itkImageRegionIteratorWithIndex.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

namespace
{
using mrnav::LevelImage;
using Vector = std::array<double, 3>;

struct Cylinder
{
  Vector Point{ 10.0, 9.0, 11.0 };
  Vector Axis{ 0.48, 0.6, 0.64 }; // unit, oblique to the grid
  double Radius = 2.0;

  double Distance(const Vector& p) const
  {
    const Vector d{ p[0] - Point[0], p[1] - Point[1], p[2] - Point[2] };
    const double along = d[0] * Axis[0] + d[1] * Axis[1] + d[2] * Axis[2];
    return std::sqrt(std::max(0.0, d[0] * d[0] + d[1] * d[1] + d[2] * d[2] - along * along));
  }
};

// The lumen level of a cylinder on a 20 mm grid of these spacings, rotated by `degrees` about
// z: 1 inside, 0 outside, a one-voxel partial-volume ramp at the wall, Gaussian noise.
LevelImage::Pointer Image(const Cylinder& cylinder, const Vector& spacing, double degrees, double noise)
{
  auto image = LevelImage::New();
  LevelImage::RegionType region;
  for (int c = 0; c < 3; ++c)
  {
    region.SetSize(c, static_cast<itk::SizeValueType>(22.0 / spacing[c]));
  }
  image->SetRegions(region);
  image->SetSpacing(spacing.data());
  const double a = degrees * 3.14159265358979323846 / 180.0;
  LevelImage::DirectionType direction;
  direction.SetIdentity();
  direction(0, 0) = std::cos(a);
  direction(0, 1) = -std::sin(a);
  direction(1, 0) = std::sin(a);
  direction(1, 1) = std::cos(a);
  image->SetDirection(direction);
  // the grid's centre stays at (10, 10, 10) mm whatever the rotation
  LevelImage::PointType origin;
  for (int r = 0; r < 3; ++r)
  {
    origin[r] = 10.0;
    for (int c = 0; c < 3; ++c)
    {
      origin[r] -= direction(r, c) * 11.0;
    }
  }
  image->SetOrigin(origin);
  image->Allocate();
  std::mt19937 random(4);
  std::normal_distribution<float> gauss(0.0f, static_cast<float>(std::max(noise, 1e-12)));
  const double voxel = std::cbrt(spacing[0] * spacing[1] * spacing[2]);
  for (itk::ImageRegionIteratorWithIndex<LevelImage> it(image, region); !it.IsAtEnd(); ++it)
  {
    LevelImage::PointType p;
    image->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    const double level =
      std::clamp(0.5 - (cylinder.Distance({ p[0], p[1], p[2] }) - cylinder.Radius) / voxel, 0.0, 1.0);
    it.Set(static_cast<float>(level) + (noise > 0 ? gauss(random) : 0.0f));
  }
  return image;
}
} // namespace

TEST(LumenWall, RadiusOfACylinderInARotatedAnisotropicGrid)
{
  for (double radius : { 1.0, 2.0, 3.5 })
  {
    Cylinder cylinder;
    cylinder.Radius = radius;
    const auto image = Image(cylinder, { 0.4, 0.5, 0.7 }, 30.0, 0.0);
    const auto profile = mrnav::ProfileWall(image, cylinder.Point, cylinder.Axis, mrnav::WallOptions{});
    ASSERT_TRUE(profile.Found);
    std::cout << "radius " << radius << " mm: inscribed " << profile.Radius << ", mean " << profile.MeanRadius
              << ", centre " << cylinder.Distance(profile.Centre) << " mm off the axis\n";
    // 1 mm is under two voxels of 0.7 mm: the trilinear ramp's bias grows there.
    EXPECT_NEAR(profile.Radius / radius, 1.0, radius < 2.0 ? 0.08 : 0.03) << radius;
    EXPECT_NEAR(profile.MeanRadius / radius, 1.0, radius < 2.0 ? 0.03 : 0.01) << radius;
    EXPECT_LT(cylinder.Distance(profile.Centre), 0.05) << radius;
  }
}

TEST(LumenWall, AnOffCentrePointIsMovedOntoTheAxis)
{
  Cylinder cylinder;
  const auto image = Image(cylinder, { 0.5, 0.5, 0.5 }, 0.0, 0.05);
  // 0.6 mm off the axis, across it
  const Vector off{ cylinder.Point[0] + 0.6 * 0.78125, cylinder.Point[1] - 0.6 * 0.625, cylinder.Point[2] };
  ASSERT_NEAR(cylinder.Distance(off), 0.6, 0.01);
  const auto profile = mrnav::ProfileWall(image, off, cylinder.Axis, mrnav::WallOptions{});
  ASSERT_TRUE(profile.Found);
  EXPECT_LT(cylinder.Distance(profile.Centre), 0.08);
  EXPECT_NEAR(profile.MeanRadius / cylinder.Radius, 1.0, 0.03);
  // the shortest of 32 noisy rays is biased low
  EXPECT_NEAR(profile.Radius / cylinder.Radius, 1.0, 0.08);
  EXPECT_LT(profile.Radius, profile.MeanRadius);
}

TEST(LumenWall, APointOutsideTheLumenIsNotMeasured)
{
  Cylinder cylinder;
  const auto image = Image(cylinder, { 0.5, 0.5, 0.5 }, 0.0, 0.0);
  const Vector outside{ cylinder.Point[0] + 3.0 * 0.8, cylinder.Point[1] - 3.0 * 0.6, cylinder.Point[2] };
  EXPECT_FALSE(mrnav::ProfileWall(image, outside, cylinder.Axis, mrnav::WallOptions{}).Found);
  EXPECT_FALSE(mrnav::ProfileWall(image, { 100.0, 0.0, 0.0 }, cylinder.Axis, mrnav::WallOptions{}).Found);
}

TEST(LumenWall, AnEllipticLumenGivesItsSemiMinorAxis)
{
  // An elliptic cylinder along z, semi-axes 3 and 2 mm: the level from the ellipse's scaled radius.
  auto image = LevelImage::New();
  LevelImage::RegionType region;
  region.SetSize({ 50, 50, 20 });
  image->SetRegions(region);
  image->SetSpacing(0.4);
  image->Allocate();
  for (itk::ImageRegionIteratorWithIndex<LevelImage> it(image, region); !it.IsAtEnd(); ++it)
  {
    LevelImage::PointType p;
    image->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    const double x = p[0] - 10.0, y = p[1] - 10.0;
    const double scaled = std::hypot(x / 3.0, y / 2.0); // 1 on the wall
    const double normal = (scaled - 1.0) * 2.0 / 0.4;   // voxels, near the semi-minor axis
    it.Set(static_cast<float>(std::clamp(0.5 - normal, 0.0, 1.0)));
  }
  const auto profile =
    mrnav::ProfileWall(image, { 10.0, 10.0, 4.0 }, { 0.0, 0.0, 1.0 }, mrnav::WallOptions{});
  ASSERT_TRUE(profile.Found);
  EXPECT_NEAR(profile.Radius, 2.0, 0.1);
  EXPECT_NEAR(profile.MeanRadius, 2.5, 0.15);
}

// The corridor radius and VMTK's tube function by hand.
#include "VirtualFixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
using mrnav::TubeFunction;

TEST(VirtualFixture, CorridorRadius)
{
  EXPECT_DOUBLE_EQ(mrnav::CorridorRadius(2.5, 0.3, 0.1), 2.1);
  EXPECT_LT(mrnav::CorridorRadius(0.35, 0.3, 0.1), 0.0); // the sphere does not fit
}

TEST(VirtualFixture, CylinderIsDistanceSquaredLessRadiusSquared)
{
  const std::vector<double> xyz = { 0, 0, 0, 10, 0, 0, 20, 0, 0 }, radius = { 2, 2, 2 };
  TubeFunction f;
  f.AddLine(xyz.data(), radius.data(), 3);
  for (double d : { 0.0, 1.0, 2.0, 3.5 })
  {
    const double x[3] = { 7.0, d, 0.0 };
    EXPECT_NEAR(f.Evaluate(x), d * d - 4.0, 1e-12);
  }
  const double beyond[3] = { 25.0, 0.0, 0.0 }; // past the end: the end sphere
  EXPECT_NEAR(f.Evaluate(beyond), 25.0 - 4.0, 1e-12);
}

TEST(VirtualFixture, ConeTakesTheSphereOfLeastPowerDistance)
{
  // Radius 1 -> 3 over 10 mm: minimise |x - c(t)|^2 - r(t)^2 over t, here on the axis.
  const std::vector<double> xyz = { 0, 0, 0, 10, 0, 0 }, radius = { 1, 3 };
  TubeFunction f;
  f.AddLine(xyz.data(), radius.data(), 2);
  const double x[3] = { 4.0, 0.0, 0.0 };
  // t* = (e.(x - p0) + dr r0) / (|e|^2 - dr^2) = (40 + 2) / (100 - 4) = 0.4375.
  const double t = 42.0 / 96.0, r = 1.0 + 2.0 * t;
  EXPECT_NEAR(f.Evaluate(x), std::pow(4.0 - 10.0 * t, 2) - r * r, 1e-12);
  // And no t in [0, 1] does better.
  for (double s = 0.0; s <= 1.0; s += 0.01)
  {
    EXPECT_LE(f.Evaluate(x), std::pow(4.0 - 10.0 * s, 2) - std::pow(1.0 + 2.0 * s, 2) + 1e-12);
  }
}

TEST(VirtualFixture, SampleWalksXFastest)
{
  // A tube along z through (0, 0) sampled on x in {0, 1, 2}, y in {0, 1}, z in {5, 6}: f is
  // x^2 + y^2 - 1, so the order of x and y shows in the values, and z (inside the segment) does not.
  const std::vector<double> xyz = { 0, 0, 0, 0, 0, 10 }, radius = { 1, 1 };
  TubeFunction f;
  f.AddLine(xyz.data(), radius.data(), 2);
  const double origin[3] = { 0, 0, 5 }, spacing[3] = { 1, 1, 1 };
  const int dims[3] = { 3, 2, 2 };
  std::vector<double> values(12);
  f.Sample(origin, spacing, dims, values.data());
  const double expected[6] = { -1, 0, 3, 0, 1, 4 }; // (x, y) = (0,0) (1,0) (2,0) (0,1) (1,1) (2,1)
  for (int i = 0; i < 12; ++i)
  {
    EXPECT_NEAR(values[i], expected[i % 6], 1e-12) << "voxel " << i;
  }
}
} // namespace

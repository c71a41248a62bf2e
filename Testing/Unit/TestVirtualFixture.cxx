// SPDX-License-Identifier: BSD-3-Clause
// The corridor radius and VMTK's tube function by hand.
#include "VirtualFixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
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

// The tree's answer is the scan's to the bit, on three random wandering lines of 3000 segments
// with varying radii, over a grid around and beyond them and at random points far away.
TEST(VirtualFixture, TheTreeGivesExactlyTheMinimumOfEverySegment)
{
  std::mt19937 random(3);
  std::uniform_real_distribution<double> step(-1.0, 1.0), size(0.5, 2.5);
  TubeFunction f;
  for (int line = 0; line < 3; ++line)
  {
    std::vector<double> xyz = { 10.0 * line, 0.0, 0.0 }, radius = { size(random) };
    for (int i = 0; i < 1000; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        xyz.push_back(xyz[xyz.size() - 3] + step(random));
      }
      radius.push_back(size(random));
    }
    f.AddLine(xyz.data(), radius.data(), radius.size());
  }
  const double origin[3] = { -20, -20, -20 }, spacing[3] = { 2.0, 2.5, 3.0 };
  const int dims[3] = { 25, 18, 15 };
  std::vector<double> values(dims[0] * dims[1] * dims[2]);
  f.Sample(origin, spacing, dims, values.data());
  std::size_t index = 0;
  for (int k = 0; k < dims[2]; ++k)
    for (int j = 0; j < dims[1]; ++j)
      for (int i = 0; i < dims[0]; ++i, ++index)
      {
        const double x[3] = { origin[0] + i * spacing[0], origin[1] + j * spacing[1],
          origin[2] + k * spacing[2] };
        ASSERT_EQ(values[index], f.EvaluateByScan(x)) << "voxel " << index;
      }
  std::uniform_real_distribution<double> far(-500.0, 500.0);
  for (int n = 0; n < 200; ++n)
  {
    const double x[3] = { far(random), far(random), far(random) };
    ASSERT_EQ(f.Evaluate(x), f.EvaluateByScan(x));
  }
}
} // namespace

// SPDX-License-Identifier: BSD-3-Clause
// The synthetic angiogram (SyntheticAngiogram.h): a part is the whole image's part, voxel for
// voxel (each voxel's noise comes from its own index), the noise is Gaussian of the asked
// deviation, and parts outside the image are refused.
#include "SyntheticAngiogram.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

TEST(SyntheticAngiogram, APartIsTheWholeImagesPart)
{
  mrnav::SyntheticAngiogramOptions o;
  o.Dimensions = { 40, 30, 20 };
  o.Seed = 7;
  const std::vector<float> whole = mrnav::MakeSyntheticAngiogram(o);
  const std::array<int, 6> extent{ 3, 21, 0, 29, 11, 19 };
  const std::vector<float> part = mrnav::MakeSyntheticAngiogram(o, extent);
  ASSERT_EQ(part.size(), std::size_t(19 * 30 * 9));
  std::size_t n = 0, differ = 0;
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i)
      {
        differ += part[n++] != whole[(std::size_t(k) * 30 + j) * 40 + i];
      }
    }
  }
  EXPECT_EQ(differ, 0u);
  o.Seed = 8;
  EXPECT_NE(mrnav::MakeSyntheticAngiogram(o)[0], whole[0]) << "another seed, other noise";
}

TEST(SyntheticAngiogram, TheNoiseIsGaussianOfTheAskedDeviation)
{
  mrnav::SyntheticAngiogramOptions o;
  o.Dimensions = { 64, 64, 64 };
  o.Noise = 50.0;
  const std::vector<float> image = mrnav::MakeSyntheticAngiogram(o);
  o.Noise = 0.0;
  const std::vector<float> clean = mrnav::MakeSyntheticAngiogram(o);
  double n = 0, sum = 0, squares = 0, beyond = 0;
  for (std::size_t i = 0; i < image.size(); ++i)
  {
    const double noise = double(image[i]) - clean[i];
    n += 1;
    sum += noise;
    squares += noise * noise;
    beyond += std::abs(noise) > 100.0; // two deviations: 4.55 % of a normal's draws
  }
  const double mean = sum / n, deviation = std::sqrt(squares / n - mean * mean);
  EXPECT_GT(n, 200000);
  EXPECT_NEAR(mean, 0.0, 0.5);
  EXPECT_NEAR(deviation, 50.0, 0.5);
  EXPECT_NEAR(beyond / n, 0.0455, 0.002);
}

TEST(SyntheticAngiogram, APartOutsideTheImageIsRefused)
{
  mrnav::SyntheticAngiogramOptions o;
  o.Dimensions = { 16, 16, 16 };
  EXPECT_THROW(mrnav::MakeSyntheticAngiogram(o, { 0, 16, 0, 15, 0, 15 }), std::invalid_argument);
  EXPECT_THROW(mrnav::MakeSyntheticAngiogram(o, { -1, 15, 0, 15, 0, 15 }), std::invalid_argument);
  EXPECT_THROW(mrnav::MakeSyntheticAngiogram(o, { 5, 4, 0, 15, 0, 15 }), std::invalid_argument);
}

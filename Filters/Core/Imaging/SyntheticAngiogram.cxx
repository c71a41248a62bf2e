// SPDX-License-Identifier: BSD-3-Clause
#include "SyntheticAngiogram.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

namespace mrnav
{
namespace
{
double SegmentDistance(const std::array<double, 3>& p, const VesselSegment& s)
{
  double ab[3], ap[3], t = 0.0, length2 = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    ab[c] = s.End[c] - s.Start[c];
    ap[c] = p[c] - s.Start[c];
    t += ab[c] * ap[c];
    length2 += ab[c] * ab[c];
  }
  t = std::clamp(t / length2, 0.0, 1.0);
  double d2 = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    d2 += (ap[c] - t * ab[c]) * (ap[c] - t * ab[c]);
  }
  return std::sqrt(d2);
}
} // namespace

std::vector<VesselSegment> SyntheticVesselTree(const SyntheticAngiogramOptions& o)
{
  std::array<double, 3> e;
  for (int c = 0; c < 3; ++c)
  {
    e[c] = (o.Dimensions[c] - 1) * o.Spacing;
  }
  const std::array<double, 3> start{ 0.05 * e[0], 0.5 * e[1], 0.5 * e[2] };
  const std::array<double, 3> fork{ 0.4 * e[0], 0.5 * e[1], 0.5 * e[2] };
  return { { start, fork, 4.0 * o.RadiusScale },
    { fork, { 0.95 * e[0], 0.8 * e[1], 0.7 * e[2] }, 2.5 * o.RadiusScale },
    { fork, { 0.95 * e[0], 0.2 * e[1], 0.3 * e[2] }, 1.5 * o.RadiusScale } };
}

namespace
{
// SplitMix64 (Steele, Lea and Flood, OOPSLA 2014): a counter-based stream, so that a voxel's
// noise depends on its index alone.
std::uint64_t SplitMix64(std::uint64_t x)
{
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A standard normal deviate for voxel `index` (Box-Muller on two of the stream's uniforms).
double Gaussian(unsigned seed, std::uint64_t index)
{
  const std::uint64_t a = SplitMix64((std::uint64_t(seed) << 40) ^ (2 * index));
  const std::uint64_t b = SplitMix64((std::uint64_t(seed) << 40) ^ (2 * index + 1));
  const double u = ((a >> 11) + 0.5) * 0x1.0p-53, v = (b >> 11) * 0x1.0p-53; // u in (0, 1)
  return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * M_PI * v);
}
} // namespace

std::vector<float> MakeSyntheticAngiogram(const SyntheticAngiogramOptions& o)
{
  return MakeSyntheticAngiogram(
    o, { 0, o.Dimensions[0] - 1, 0, o.Dimensions[1] - 1, 0, o.Dimensions[2] - 1 });
}

std::vector<float> MakeSyntheticAngiogram(
  const SyntheticAngiogramOptions& o, const std::array<int, 6>& extent)
{
  double voxels = 1.0;
  for (int n : o.Dimensions)
  {
    if (n < 8)
    {
      throw std::invalid_argument("the angiogram needs at least 8 voxels along each axis.");
    }
    voxels *= n;
  }
  if (voxels > MaximumSyntheticVoxels)
  {
    throw std::invalid_argument("more than 4e8 voxels (1.6 GB): choose smaller Dimensions.");
  }
  if (!(o.Spacing > 0.0 && o.RadiusScale > 0.0 && o.Noise >= 0.0 && std::isfinite(o.Spacing) &&
        std::isfinite(o.RadiusScale) && std::isfinite(o.Noise)))
  {
    throw std::invalid_argument("Spacing and RadiusScale must be finite and > 0, Noise finite and >= 0.");
  }
  std::size_t count = 1;
  for (int c = 0; c < 3; ++c)
  {
    if (extent[2 * c] < 0 || extent[2 * c + 1] >= o.Dimensions[c] || extent[2 * c + 1] < extent[2 * c])
    {
      throw std::invalid_argument("the part asked for is not within the angiogram.");
    }
    count *= std::size_t(extent[2 * c + 1] - extent[2 * c] + 1);
  }
  const auto tree = SyntheticVesselTree(o);
  std::vector<float> image(count);
  float* value = image.data();
  for (int k = extent[4]; k <= extent[5]; ++k)
  {
    for (int j = extent[2]; j <= extent[3]; ++j)
    {
      for (int i = extent[0]; i <= extent[1]; ++i)
      {
        const std::array<double, 3> p{ i * o.Spacing, j * o.Spacing, k * o.Spacing };
        double wall = 1e300; // signed distance to the nearest wall, < 0 in the lumen
        for (const auto& segment : tree)
        {
          wall = std::min(wall, SegmentDistance(p, segment) - segment.Radius);
        }
        const double lumen = std::clamp(0.5 - wall / o.Spacing, 0.0, 1.0);
        const std::uint64_t index = (std::uint64_t(k) * o.Dimensions[1] + j) * o.Dimensions[0] + i;
        *value++ = static_cast<float>(100.0 + 900.0 * lumen + o.Noise * Gaussian(o.Seed, index));
      }
    }
  }
  return image;
}

} // namespace mrnav

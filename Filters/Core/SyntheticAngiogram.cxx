#include "SyntheticAngiogram.h"

#include <algorithm>
#include <cmath>
#include <random>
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

std::vector<float> MakeSyntheticAngiogram(const SyntheticAngiogramOptions& o)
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
  const auto tree = SyntheticVesselTree(o);
  std::vector<float> image(static_cast<std::size_t>(voxels));
  std::mt19937 random(o.Seed);
  // (a normal distribution needs a positive deviation: without noise none is drawn)
  std::normal_distribution<float> noise(0.0f, static_cast<float>(std::max(o.Noise, 1e-30)));
  float* value = image.data();
  for (int k = 0; k < o.Dimensions[2]; ++k)
  {
    for (int j = 0; j < o.Dimensions[1]; ++j)
    {
      for (int i = 0; i < o.Dimensions[0]; ++i)
      {
        const std::array<double, 3> p{ i * o.Spacing, j * o.Spacing, k * o.Spacing };
        double wall = 1e300; // signed distance to the nearest wall, < 0 in the lumen
        for (const auto& segment : tree)
        {
          wall = std::min(wall, SegmentDistance(p, segment) - segment.Radius);
        }
        const double lumen = std::clamp(0.5 - wall / o.Spacing, 0.0, 1.0);
        *value++ = static_cast<float>(100.0 + 900.0 * lumen) + (o.Noise > 0.0 ? noise(random) : 0.0f);
      }
    }
  }
  return image;
}

} // namespace mrnav

// SPDX-License-Identifier: BSD-3-Clause
#include "LumenWall.h"

#include "itkLinearInterpolateImageFunction.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mrnav
{
namespace
{
using Vector = std::array<double, 3>;
using Interpolator = itk::LinearInterpolateImageFunction<LevelImage, double>;

Vector Cross(const Vector& a, const Vector& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

double Norm(const Vector& a)
{
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

// The level at a physical point; below any edge outside the image.
double Level(const LevelImage* image, const Interpolator* interpolate, const Vector& p)
{
  LevelImage::PointType q;
  std::copy(p.begin(), p.end(), q.Begin());
  itk::ContinuousIndex<double, 3> index;
  image->TransformPhysicalPointToContinuousIndex(q, index);
  return interpolate->IsInsideBuffer(index) ? interpolate->EvaluateAtContinuousIndex(index) : -1.0;
}
} // namespace

WallProfile ProfileWall(
  const LevelImage* level, const Vector& point, const Vector& tangent, const WallOptions& options)
{
  auto interpolate = Interpolator::New();
  interpolate->SetInputImage(level);
  const auto& spacing = level->GetSpacing();
  const double step = 0.1 * std::min({ spacing[0], spacing[1], spacing[2] });

  // An orthonormal frame (u, v) of the normal plane.
  Vector t = tangent;
  const double length = Norm(t);
  t = length > 0.0 ? Vector{ t[0] / length, t[1] / length, t[2] / length } : Vector{ 0.0, 0.0, 1.0 };
  const int axis = std::abs(t[0]) < std::abs(t[1]) ? (std::abs(t[0]) < std::abs(t[2]) ? 0 : 2)
                                                   : (std::abs(t[1]) < std::abs(t[2]) ? 1 : 2);
  Vector seed{ 0.0, 0.0, 0.0 };
  seed[axis] = 1.0;
  Vector u = Cross(t, seed);
  const double un = Norm(u);
  u = { u[0] / un, u[1] / un, u[2] / un };
  const Vector v = Cross(t, u);

  WallProfile profile;
  profile.Centre = point;
  const int rays = std::max(options.Rays, 4);
  std::vector<double> lengths(rays);
  for (int pass = 0; pass <= options.CentringPasses; ++pass)
  {
    const Vector& c = profile.Centre;
    if (Level(level, interpolate, c) < options.Edge)
    {
      return profile; // not inside the lumen: nothing to measure (Found stays false)
    }
    double offsetU = 0.0, offsetV = 0.0;
    for (int k = 0; k < rays; ++k)
    {
      const double angle = 2.0 * 3.14159265358979323846 * k / rays;
      const double cu = std::cos(angle), sv = std::sin(angle);
      const Vector d{ cu * u[0] + sv * v[0], cu * u[1] + sv * v[1], cu * u[2] + sv * v[2] };
      double previous = Level(level, interpolate, c), r = 0.0;
      lengths[k] = options.MaximumRadius;
      while (r < options.MaximumRadius)
      {
        r += step;
        const double value = Level(level, interpolate, { c[0] + r * d[0], c[1] + r * d[1], c[2] + r * d[2] });
        if (value < options.Edge)
        {
          lengths[k] = r - step * (options.Edge - value) / (previous - value); // linear between samples
          break;
        }
        previous = value;
      }
    }
    std::vector<double> sorted = lengths;
    std::nth_element(sorted.begin(), sorted.begin() + rays / 2, sorted.end());
    const double median = sorted[rays / 2];
    // The ray lengths' Fourier modes 0-2 (a ray out through a branch's opening clipped, so that it
    // does not pull the centre into the branch): mode 1 is the offset of the centre, mode 2 how
    // far the section is from round.
    double mean = 0.0, cos2 = 0.0, sin2 = 0.0;
    for (int k = 0; k < rays; ++k)
    {
      const double angle = 2.0 * 3.14159265358979323846 * k / rays;
      const double l = std::min(lengths[k], 1.5 * median);
      mean += l / rays;
      offsetU += 2.0 * l * std::cos(angle) / rays;
      offsetV += 2.0 * l * std::sin(angle) / rays;
      cos2 += 2.0 * l * std::cos(2.0 * angle) / rays;
      sin2 += 2.0 * l * std::sin(2.0 * angle) / rays;
    }
    // The inscribed radius of the section: its shortest ray. (The ellipse of modes 0 and 2 would
    // average out the rays' noise, but on real lumens, not ellipses, it let the corridor out.)
    profile.Radius = *std::min_element(lengths.begin(), lengths.end());
    profile.MeanRadius = mean;
    profile.Found = true;
    // Where the section is far from round (where branches merge) its centroid is no vessel's
    // axis: the point stays where it was (on the distance map's ridge, as VMTK's lines are).
    if (pass == options.CentringPasses || std::hypot(cos2, sin2) > options.RoundSection * mean)
    {
      break;
    }
    // at most a voxel per pass
    const double limit = std::max({ spacing[0], spacing[1], spacing[2] });
    const double scale = std::min(1.0, limit / std::max(std::hypot(offsetU, offsetV), 1e-300));
    profile.Centre = { c[0] + scale * (offsetU * u[0] + offsetV * v[0]),
      c[1] + scale * (offsetU * u[1] + offsetV * v[1]), c[2] + scale * (offsetU * u[2] + offsetV * v[2]) };
  }
  return profile;
}

} // namespace mrnav

// SPDX-License-Identifier: BSD-3-Clause
#include "CenterlinePaths.h"
#include "LumenWall.h"

#include "itkDanielssonDistanceMapImageFilter.h"
#include "itkFastMarchingImageFilter.h"
#include "itkImageRegionConstIteratorWithIndex.h"
#include "itkLinearInterpolateImageFunction.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace mrnav
{

// The lumen voxel nearest a physical point (mm).
Index Snap(const FloatImage* distance, const double point[3], const char* what)
{
  FloatImage::PointType p;
  for (int c = 0; c < 3; ++c)
  {
    p[c] = point[c];
  }
  itk::ImageRegionConstIteratorWithIndex<FloatImage> it(distance, distance->GetLargestPossibleRegion());
  double best = std::numeric_limits<double>::max();
  Index nearest;
  for (; !it.IsAtEnd(); ++it)
  {
    if (it.Get() > 0)
    {
      FloatImage::PointType q;
      distance->TransformIndexToPhysicalPoint(it.GetIndex(), q);
      const double d2 = p.SquaredEuclideanDistanceTo(q);
      if (d2 < best)
      {
        best = d2;
        nearest = it.GetIndex();
      }
    }
  }
  if (std::sqrt(best) > 10.0 * distance->GetSpacing().GetVnlVector().max_value())
  {
    std::ostringstream s;
    s << "the " << what << " (" << point[0] << ", " << point[1] << ", " << point[2]
      << ") mm is more than 10 voxels from any lumen voxel; pick a point inside a vessel.";
    throw std::invalid_argument(s.str());
  }
  return nearest;
}

// Arrival times of a front from `source` at speed (D / Dmax)^p inside the lumen.
FloatImage::Pointer March(const FloatImage* speed, const Index& source)
{
  using Marching = itk::FastMarchingImageFilter<FloatImage, FloatImage>;
  auto marching = Marching::New();
  auto seeds = Marching::NodeContainer::New();
  Marching::NodeType node;
  node.SetIndex(source);
  node.SetValue(0.0);
  seeds->InsertElement(0, node);
  marching->SetTrialPoints(seeds);
  marching->SetInput(speed);
  marching->SetOutputSize(speed->GetLargestPossibleRegion().GetSize());
  marching->SetOutputSpacing(speed->GetSpacing());
  marching->SetOutputOrigin(speed->GetOrigin());
  marching->SetOutputDirection(speed->GetDirection());
  marching->Update();
  return marching->GetOutput();
}

// The reached voxel farthest (in arrival time) from the front's source.
Index Farthest(const FloatImage* time, const FloatImage* distance)
{
  itk::ImageRegionConstIteratorWithIndex<FloatImage> it(time, time->GetLargestPossibleRegion());
  double best = -1.0;
  Index far;
  for (; !it.IsAtEnd(); ++it)
  {
    if (distance->GetPixel(it.GetIndex()) > 0 && it.Get() < 1e30 && it.Get() > best)
    {
      best = it.Get();
      far = it.GetIndex();
    }
  }
  return far;
}

namespace
{
// How far beyond its inscribed sphere a line claims the lumen: far enough that the wall beside
// it, and a bulge of the wall, are not taken for an outlet's tip.
constexpr double ClaimFactor = 1.5;
// A branch is longer than it is wide (its largest inscribed diameter, over its own stretch); a
// bulge of the wall, however far it reaches, is not.
constexpr double BranchAspect = 2.0;

// The squared physical distance (mm^2) between two voxels of a grid of this spacing.
double Distance2(const Index& a, const Index& b, const FloatImage::SpacingType& spacing)
{
  double d2 = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    d2 += std::pow((a[c] - b[c]) * spacing[c], 2);
  }
  return d2;
}

// Marks the lumen within ClaimFactor inscribed spheres of each point of `stretch` (at least a
// voxel), painting a sphere only where the last painted one is a quarter radius behind.
void Claim(const FloatImage* distance, const std::vector<Index>& stretch, std::vector<unsigned char>& claimed)
{
  const auto region = distance->GetLargestPossibleRegion();
  const auto& spacing = distance->GetSpacing();
  const double voxel = std::max({ spacing[0], spacing[1], spacing[2] });
  const Index* painted = nullptr;
  double paintedRadius = 0.0;
  for (const Index& centre : stretch)
  {
    const double radius = std::max(ClaimFactor * distance->GetPixel(centre), voxel);
    if (painted && std::sqrt(Distance2(centre, *painted, spacing)) < 0.25 * std::min(radius, paintedRadius))
    {
      continue;
    }
    painted = &centre;
    paintedRadius = radius;
    Index lo, hi;
    for (int c = 0; c < 3; ++c)
    {
      const auto reach = static_cast<Index::IndexValueType>(std::ceil(radius / spacing[c]));
      lo[c] = std::max(centre[c] - reach, region.GetIndex()[c]);
      hi[c] = std::min(centre[c] + reach, region.GetUpperIndex()[c]);
    }
    Index at;
    for (at[2] = lo[2]; at[2] <= hi[2]; ++at[2])
    {
      for (at[1] = lo[1]; at[1] <= hi[1]; ++at[1])
      {
        for (at[0] = lo[0]; at[0] <= hi[0]; ++at[0])
        {
          if (Distance2(at, centre, spacing) <= radius * radius)
          {
            claimed[distance->ComputeOffset(at)] = 1;
          }
        }
      }
    }
  }
}
} // namespace

OutletSearch Outlets(const FloatImage* time, const FloatImage* distance, const OutletOptions& options)
{
  // The reached lumen voxels, farthest first (ties in the order Farthest meets them).
  const std::size_t count = distance->GetLargestPossibleRegion().GetNumberOfPixels();
  const float* d = distance->GetBufferPointer();
  const float* t = time->GetBufferPointer();
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < count; ++i)
  {
    if (d[i] > 0 && t[i] < 1e30)
    {
      order.push_back(i);
    }
  }
  std::stable_sort(order.begin(), order.end(), [t](std::size_t a, std::size_t b) { return t[a] > t[b]; });
  const auto& spacing = distance->GetSpacing();
  std::vector<unsigned char> claimed(count, 0);
  OutletSearch found;
  for (std::size_t k = 0; k < order.size(); ++k)
  {
    if (claimed[order[k]])
    {
      continue;
    }
    if (found.Ends.size() == options.MaximumOutlets)
    {
      found.Truncated = true;
      break;
    }
    const Index end = distance->ComputeIndex(static_cast<itk::OffsetValueType>(order[k]));
    // The branch: the descent until it meets the claimed lumen (the source's own line, for the first).
    std::vector<Index> stretch = Descend(time, end);
    const auto joins = std::find_if(stretch.begin(), stretch.end(),
      [&](const Index& voxel) { return claimed[distance->ComputeOffset(voxel)] != 0; });
    stretch.erase(joins, stretch.end());
    double length = 0.0;
    std::vector<float> depth;
    for (std::size_t i = 0; i < stretch.size(); ++i)
    {
      depth.push_back(distance->GetPixel(stretch[i]));
      length += i > 0 ? std::sqrt(Distance2(stretch[i], stretch[i - 1], spacing)) : 0.0;
    }
    const double widest = 2.0 * *std::max_element(depth.begin(), depth.end());
    std::nth_element(depth.begin(), depth.begin() + depth.size() / 2, depth.end());
    const bool offALine = !found.Ends.empty() || found.Rejected > 0; // the first is the line itself
    if (length >= options.MinimumBranchLength && (!offALine || length >= BranchAspect * widest) &&
      depth[depth.size() / 2] >= options.MinimumBranchRadius)
    {
      found.Ends.push_back(end);
      found.Radii.push_back(0.5 * widest);
    }
    else
    {
      ++found.Rejected;
    }
    Claim(distance, stretch, claimed);
    claimed[order[k]] = 1; // a one-voxel stretch is claimed too
  }
  return found;
}

Index Inlet(
  const FloatImage* speed, const Index& deepest, const FloatImage* distance, const OutletOptions& options)
{
  // Each end is measured where its branch is its own: not as the first end of a front, whose
  // stretch is the whole line back to the front's source. Of the two fronts, from the widest voxel
  // and from the end farthest from it, one measures every end so: the root's branch, cut short
  // when the widest voxel lies in it, is whole in the front from the far end.
  const FloatImage::Pointer fromDeepest = March(speed, deepest);
  const Index far = Farthest(fromDeepest, distance);
  const FloatImage::Pointer fromFar = March(speed, far);
  Index inlet = far;
  double widest = -1.0;
  OutletSearch ends;
  for (const FloatImage* time : { fromDeepest.GetPointer(), fromFar.GetPointer() })
  {
    ends = Outlets(time, distance, options);
    for (std::size_t k = 1; k < ends.Ends.size(); ++k)
    {
      if (ends.Radii[k] > widest)
      {
        widest = ends.Radii[k];
        inlet = ends.Ends[k];
      }
    }
  }
  if (widest < 0.0 && !ends.Ends.empty())
  {
    // One vessel without branches: its wider half's end (a vessel tapers downstream).
    const std::vector<Index> line = Descend(fromFar, ends.Ends[0]); // to `far`
    auto deepestOf = [&](auto begin, auto stop)
    {
      float most = 0.0f;
      for (auto at = begin; at != stop; ++at)
      {
        most = std::max(most, distance->GetPixel(*at));
      }
      return most;
    };
    const auto half = line.begin() + line.size() / 2;
    if (deepestOf(line.begin(), half) > deepestOf(half, line.end()))
    {
      inlet = ends.Ends[0];
    }
  }
  return inlet;
}

// Steepest descent on the arrival time from `target` to the source (time 0), over 26 neighbours.
std::vector<Index> Descend(const FloatImage* time, const Index& target)
{
  const auto region = time->GetLargestPossibleRegion();
  if (!(time->GetPixel(target) < 1e30))
  {
    throw std::invalid_argument("a target is not connected to the source through the lumen.");
  }
  std::vector<Index> path{ target };
  Index here = target;
  while (time->GetPixel(here) > 0.0f)
  {
    Index best = here;
    float lowest = time->GetPixel(here);
    for (int dz = -1; dz <= 1; ++dz)
    {
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          Index next = here;
          next[0] += dx;
          next[1] += dy;
          next[2] += dz;
          if (region.IsInside(next) && time->GetPixel(next) < lowest)
          {
            lowest = time->GetPixel(next);
            best = next;
          }
        }
      }
    }
    if (best == here || path.size() > region.GetNumberOfPixels())
    {
      throw std::invalid_argument(
        "the descent to the source stopped in a local minimum; try another target.");
    }
    here = best;
    path.push_back(here);
  }
  return path;
}

// Automatic endpoints are the lumen's extreme voxels, on the wall of a vessel's tip. Step in
// from such an end while the point lies within a voxel (the largest spacing) of the background
// where the vessel is wider than that, within half the local radius of the wall, or still
// climbing the tip's cap (the distance to the wall rises by more than a voxel within its own
// reach and a voxel ahead). The local radius is the median distance to the wall over the stretch
// from the tip four of its widest distances long, so that a tapering vessel keeps its thin end
// (a whole branch's median would cut it where the branch is half as wide as its middle), and a
// taper rises far less than a voxel over a radius. User-given points are kept.
void TrimAutomaticEnds(std::vector<Index>& path, const FloatImage* distance, bool start, bool end)
{
  if (path.size() < 8 || !(start || end))
  {
    return;
  }
  const auto& spacing = distance->GetSpacing();
  const double voxel = std::max({ spacing[0], spacing[1], spacing[2] });
  // The number of points to drop from the front of [begin, stop) (an end's tip first).
  auto tip = [&](auto begin, auto stop)
  {
    std::vector<float> near;
    double widest = 0.0, walked = 0.0;
    for (auto at = begin; at != stop; ++at)
    {
      walked += at == begin ? 0.0 : std::sqrt(Distance2(*at, *(at - 1), spacing));
      if (near.size() >= 4 && walked > 4.0 * widest)
      {
        break;
      }
      near.push_back(distance->GetPixel(*at));
      widest = std::max(widest, static_cast<double>(near.back()));
    }
    std::nth_element(near.begin(), near.begin() + near.size() / 2, near.end());
    const double local = near[near.size() / 2];
    std::size_t drop = 0;
    for (auto at = begin; at != stop; ++at, ++drop)
    {
      const double d = distance->GetPixel(*at);
      double ahead = d; // the most the distance reaches within its own reach and a voxel ahead
      for (auto next = at + 1; next != stop && Distance2(*next, *at, spacing) <= std::pow(d + voxel, 2);
           ++next)
      {
        ahead = std::max(ahead, static_cast<double>(distance->GetPixel(*next)));
      }
      if (d >= 0.5 * local && (d > 1.01 * voxel || local <= 1.01 * voxel) && ahead - d <= voxel)
      {
        break;
      }
    }
    return drop;
  };
  const std::size_t half = path.size() / 2; // each end trims at most its own half
  const std::size_t first = start ? tip(path.begin(), path.begin() + half) : 0;
  const std::size_t last = path.size() - 1 - (end ? tip(path.rbegin(), path.rbegin() + half) : 0);
  path = std::vector<Index>(path.begin() + first, path.begin() + last + 1);
}

// The distance (mm) from a physical point to the nearest background voxel's centre: the nearest
// of those Danielsson's vector map gives for the eight voxels around the point (exact where the
// point is a voxel centre; the trilinear D would fall short on the ridge, D's maximum).
double BackgroundDistance(const OffsetImage* toBackground, const FloatImage::PointType& point)
{
  itk::ContinuousIndex<double, 3> x;
  toBackground->TransformPhysicalPointToContinuousIndex(point, x);
  const auto region = toBackground->GetLargestPossibleRegion();
  double best = std::numeric_limits<double>::max();
  for (int corner = 0; corner < 8; ++corner)
  {
    Index voxel;
    for (int c = 0; c < 3; ++c)
    {
      voxel[c] = static_cast<Index::IndexValueType>(std::floor(x[c])) + ((corner >> c) & 1);
    }
    if (region.IsInside(voxel))
    {
      FloatImage::PointType background;
      toBackground->TransformIndexToPhysicalPoint(voxel + toBackground->GetPixel(voxel), background);
      best = std::min(best, point.EuclideanDistanceTo(background));
    }
  }
  return best;
}

// A voxel path is up to half a voxel off the lumen's axis, and where the distance map's ridge is
// flat it wanders across it. Each point climbs the trilinear distance map within the plane normal
// to the path (so it moves across the vessel, not along it), by at most one voxel in all.
std::vector<std::array<double, 3>> Centre(const FloatImage* distance, const std::vector<Index>& path)
{
  using Interpolator = itk::LinearInterpolateImageFunction<FloatImage, double>;
  auto interpolate = Interpolator::New();
  interpolate->SetInputImage(distance);
  using Continuous = Interpolator::ContinuousIndexType;
  const auto& spacing = distance->GetSpacing();
  const double voxel = std::min({ spacing[0], spacing[1], spacing[2] });
  const auto n = path.size();
  const auto size = distance->GetLargestPossibleRegion().GetSize();
  std::vector<std::array<double, 3>> centred(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    // The voxel path zig-zags on the scale of the lumen: its direction from about a radius on
    // either side (in mm, along the grid's axes: an isometry of the physical frame).
    const double depth = distance->GetPixel(path[i]);
    const std::size_t reach = std::max<std::size_t>(2, static_cast<std::size_t>(depth / voxel));
    const Index& before = path[i >= reach ? i - reach : 0];
    const Index& after = path[std::min(i + reach, n - 1)];
    double tangent[3], norm = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      tangent[c] = static_cast<double>(after[c] - before[c]) * spacing[c];
      norm += tangent[c] * tangent[c];
    }
    norm = std::sqrt(norm);
    Continuous x, start;
    for (int c = 0; c < 3; ++c)
    {
      tangent[c] = norm > 0 ? tangent[c] / norm : 0.0;
      x[c] = start[c] = static_cast<double>(path[i][c]);
    }
    // Up the distance map within the plane normal to the path, to its ridge (the axis), by at
    // most half the depth (never out of the lumen, nor far into a fork) or a voxel.
    const double limit = std::max(voxel, 0.5 * depth);
    const int steps = 8 + static_cast<int>(4.0 * limit / voxel);
    double here = interpolate->EvaluateAtContinuousIndex(x);
    for (int iteration = 0; iteration < steps; ++iteration)
    {
      double gradient[3], along = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        Continuous plus = x, minus = x;
        plus[c] += 0.5;
        minus[c] -= 0.5;
        if (!interpolate->IsInsideBuffer(plus) || !interpolate->IsInsideBuffer(minus))
        {
          gradient[c] = 0.0;
          continue;
        }
        gradient[c] =
          (interpolate->EvaluateAtContinuousIndex(plus) - interpolate->EvaluateAtContinuousIndex(minus)) /
          spacing[c]; // a slope, 1 at the wall
        along += gradient[c] * tangent[c];
      }
      double moved = 0.0;
      Continuous next = x;
      for (int c = 0; c < 3; ++c)
      {
        // a quarter of a voxel per step at the wall's unit slope, less near the ridge
        next[c] += 0.25 * voxel * (gradient[c] - along * tangent[c]) / spacing[c];
        // a vessel cut by the image's edge: its axis ends on the last voxels, not beyond them
        next[c] = std::clamp(next[c], 0.0, static_cast<double>(size[c] - 1));
        moved += (next[c] - start[c]) * (next[c] - start[c]) * spacing[c] * spacing[c];
      }
      const double there = interpolate->EvaluateAtContinuousIndex(next);
      if (moved > limit * limit || there < here) // on across a flat top (a ridge between voxel centres)
      {
        break;
      }
      x = next;
      here = there;
    }
    FloatImage::PointType q;
    distance->TransformContinuousIndexToPhysicalPoint(x, q);
    centred[i] = { q[0], q[1], q[2] };
  }
  return centred;
}

namespace
{
// The distance (mm) from each voxel to the nearest background voxel: Danielsson's map of the
// background (ITK 5.2's signed Maurer map gave inside distances short by about a voxel here).
itk::DanielssonDistanceMapImageFilter<MaskImage, FloatImage>::Pointer DistanceToWall(
  const MaskImage* lumen, const std::function<bool(double)>& progress)
{
  auto background = MaskImage::New();
  background->CopyInformation(lumen);
  background->SetRegions(lumen->GetLargestPossibleRegion());
  background->Allocate();
  const auto count = lumen->GetLargestPossibleRegion().GetNumberOfPixels();
  std::transform(lumen->GetBufferPointer(), lumen->GetBufferPointer() + count, background->GetBufferPointer(),
    [](unsigned char inside) { return static_cast<unsigned char>(!inside); });
  auto map = itk::DanielssonDistanceMapImageFilter<MaskImage, FloatImage>::New();
  map->SetInput(background);
  map->InputIsBinaryOn();
  map->SetUseImageSpacing(true);
  if (progress)
  {
    itk::ProcessObject* filter = map;
    map->AddObserver(itk::ProgressEvent(),
      [filter, &progress](const itk::EventObject&)
      {
        if (!progress(0.2 * filter->GetProgress()))
        {
          filter->AbortGenerateDataOn(); // ITK stops with ProcessAborted
        }
      });
  }
  map->Update();
  return map;
}

// Speed (D / Dmax)^p inside, 0 outside (the front never leaves the lumen); `deepest` is where
// D is largest.
FloatImage::Pointer FrontSpeed(const FloatImage* distance, double power, Index& deepest)
{
  double largest = 0.0;
  itk::ImageRegionConstIteratorWithIndex<FloatImage> it(distance, distance->GetLargestPossibleRegion());
  for (; !it.IsAtEnd(); ++it)
  {
    if (it.Get() > largest)
    {
      largest = it.Get();
      deepest = it.GetIndex();
    }
  }
  if (!(largest > 0.0))
  {
    throw std::invalid_argument("the label image has no lumen voxel (no value above 0.5).");
  }
  auto speed = FloatImage::New();
  speed->CopyInformation(distance);
  speed->SetRegions(distance->GetLargestPossibleRegion());
  speed->Allocate();
  const auto count = distance->GetLargestPossibleRegion().GetNumberOfPixels();
  const float* d = distance->GetBufferPointer();
  float* v = speed->GetBufferPointer();
  for (std::size_t i = 0; i < count; ++i)
  {
    v[i] = d[i] > 0 ? static_cast<float>(std::max(std::pow(d[i] / largest, power), 1e-6)) : 0.0f;
  }
  return speed;
}
} // namespace

Extraction ExtractCenterlines(const MaskImage* lumen, const FloatImage* level,
  const ExtractionOptions& options, const std::function<bool(double)>& progress)
{
  auto report = [&](double done)
  {
    if (progress && !progress(done))
    {
      throw itk::ProcessAborted(__FILE__, __LINE__); // as ITK's own filters stop
    }
  };
  auto map = DistanceToWall(lumen, progress);
  report(0.2);
  const FloatImage* distance = map->GetOutput();
  Index deepest;
  const FloatImage::Pointer speed = FrontSpeed(distance, options.CostPower, deepest);
  const Index source = options.UseSourcePoint ? Snap(distance, options.SourcePoint.data(), "source point")
                                              : Inlet(speed, deepest, distance, options.Outlets);
  report(0.4);
  const FloatImage::Pointer time = March(speed, source);
  report(0.8);
  Extraction result;
  std::vector<Index> targets;
  for (const auto& p : options.TargetPoints)
  {
    targets.push_back(Snap(distance, p.data(), "target point"));
  }
  if (targets.empty())
  {
    const OutletSearch search = Outlets(time, distance, options.Outlets);
    targets = search.Ends;
    result.OutletsPassedOver = search.Rejected;
    result.Truncated = search.Truncated;
    if (targets.empty())
    {
      std::ostringstream none;
      none << "no branch of the vessel tree reached from the source is at least MinimumBranchLength ("
           << options.Outlets.MinimumBranchLength << " mm) long with a median radius of at least "
           << "MinimumBranchRadius (" << options.Outlets.MinimumBranchRadius
           << " mm): lower them, or give target points.";
      throw std::invalid_argument(none.str());
    }
  }

  const OffsetImage* toBackground = map->GetVectorDistanceMap();
  const auto& spacing = distance->GetSpacing();
  const double wallOffset = 0.5 * std::max({ spacing[0], spacing[1], spacing[2] });
  const double minimumRadius = 0.5 * std::min({ spacing[0], spacing[1], spacing[2] });
  WallOptions wall;
  wall.Edge = options.Edge;
  for (std::size_t k = 0; k < targets.size(); ++k)
  {
    std::vector<Index> path = Descend(time, targets[k]);
    std::reverse(path.begin(), path.end()); // source to target
    TrimAutomaticEnds(path, distance, !options.UseSourcePoint, options.TargetPoints.empty());
    ExtractedLine line;
    line.Points = Centre(distance, path);
    line.Radii.resize(line.Points.size());
    for (std::size_t i = 0; i < line.Points.size(); ++i)
    {
      FloatImage::PointType q;
      std::copy(line.Points[i].begin(), line.Points[i].end(), q.Begin());
      // The lumen's surface lies up to half a voxel nearer than the first background voxel's
      // centre, between it and the last lumen voxel.
      const double voxelRadius = BackgroundDistance(toBackground, q);
      line.Radii[i] = std::max(voxelRadius - wallOffset, minimumRadius);
      if (level)
      {
        // the tangent over a few voxels: the voxel path's own steps zigzag
        const auto& before = line.Points[i >= 3 ? i - 3 : 0];
        const auto& after = line.Points[std::min(i + 3, line.Points.size() - 1)];
        wall.MaximumRadius = 2.0 * voxelRadius + 4.0 * wallOffset;
        const WallProfile profile = ProfileWall(
          level, line.Points[i], { after[0] - before[0], after[1] - before[1], after[2] - before[2] }, wall);
        if (profile.Found)
        {
          // The rays see the cross-section; a wall ahead or behind (a carina, a bend's inner
          // side) can be nearer, and is never beyond the nearest background voxel's centre.
          FloatImage::PointType c;
          std::copy(profile.Centre.begin(), profile.Centre.end(), c.Begin());
          line.Points[i] = profile.Centre;
          line.Radii[i] =
            std::max(std::min(profile.Radius, BackgroundDistance(toBackground, c)), minimumRadius);
        }
      }
    }
    for (std::size_t i = 1; i < line.Points.size(); ++i)
    {
      const auto &a = line.Points[i], &b = line.Points[i - 1];
      line.Length += std::sqrt(
        (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    }
    result.Lines.push_back(std::move(line));
  }
  return result;
}
} // namespace mrnav

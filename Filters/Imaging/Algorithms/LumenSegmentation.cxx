// SPDX-License-Identifier: BSD-3-Clause
#include "LumenSegmentation.h"
#include "VesselScales.h"

#include "itkConnectedComponentImageFilter.h"
#include "itkHistogram.h"
#include "itkOtsuThresholdCalculator.h"
#include "itkSignedMaurerDistanceMapImageFilter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

namespace mrnav
{
Box Spread::Whole() const
{
  Box whole;
  whole.Lo = Slabs.front().Lo;
  whole.Hi = Slabs.back().Hi;
  return whole;
}

Spread SpreadInSlabs(Processes& group, const std::array<long, 3>& size, long ghost)
{
  if (group.Count() > 1 && size[2] < group.Count())
  {
    throw std::invalid_argument("an image of fewer z planes than processes cannot be spread in slabs.");
  }
  Spread spread;
  spread.Group = &group;
  Box whole;
  whole.Hi = size;
  for (int r = 0; r < group.Count(); ++r)
  {
    spread.Slabs.push_back(Slab(whole, 2, r, group.Count()));
    spread.Locals.push_back(Grow(spread.Slabs.back(), 2, ghost, whole));
  }
  return spread;
}

long GhostPlanes(const FloatImage::SpacingType& spacing, const SegmentationOptions& options)
{
  const double z = spacing[2];
  const double largest = std::max({ spacing[0], spacing[1], spacing[2] });
  // The growth reaches MaximumGrowth from the core, the lumen level's shell 4 voxels beyond the
  // label (its blur runs along whole lines, as the vesselness does).
  const double reach = std::max(options.GrowToEdge ? options.MaximumGrowth : 0.0, 4.0 * largest);
  if (!(z > 0.0) || !(reach >= 0.0))
  {
    return 1;
  }
  return static_cast<long>(std::ceil(std::min(reach / z, 1e9))) + 1; // Grow stops at the image anyway
}

namespace
{
template <class T>
using ImageOf = itk::Image<T, 3>;

/// An image of this process's slab from one over its local box (the same when they are equal).
template <class T>
typename ImageOf<T>::Pointer MineOf(const Spread& s, ImageOf<T>* local, const FloatImage* frame)
{
  if (s.Mine() == s.Local())
  {
    return local;
  }
  auto mine = ImageOver<T>(s.Mine(), frame, s.Local());
  CopyRegion(local->GetBufferPointer(), s.Local(), mine->GetBufferPointer(), s.Mine(), s.Mine());
  return mine;
}

/// An image over the local box (slab and ghost planes) from every process's slab.
template <class T>
typename ImageOf<T>::Pointer LocalOf(const Spread& s, ImageOf<T>* mine, const FloatImage* frame)
{
  auto local = ImageOver<T>(s.Local(), frame, s.Local());
  Redistribute(*s.Group, s.Slabs, s.Slabs, mine->GetBufferPointer(), s.Locals, local->GetBufferPointer());
  return local;
}

/// Calls `visit(i, j, k, offset in the local box, offset in the slab)` for each voxel of this
/// process's slab, x fastest.
template <class Visit>
void ForEachVoxel(const Spread& s, Visit visit)
{
  const Box& mine = s.Mine();
  std::size_t m = 0;
  for (long k = mine.Lo[2]; k < mine.Hi[2]; ++k)
  {
    for (long j = mine.Lo[1]; j < mine.Hi[1]; ++j)
    {
      std::size_t o = s.Local().Offset(mine.Lo[0], j, k);
      for (long i = mine.Lo[0]; i < mine.Hi[0]; ++i, ++o, ++m)
      {
        visit(i, j, k, o, m);
      }
    }
  }
}

/// The strided samples of SpreadMedian, gathered from every process.
std::vector<float> SpreadSamples(
  const Spread& s, const float* values, const std::function<bool(std::size_t)>& take)
{
  const Box whole = s.Whole();
  const std::size_t stride = std::max<std::size_t>(1, whole.Count() / 1000000);
  std::vector<float> sample;
  const Box& mine = s.Mine();
  for (long k = mine.Lo[2]; k < mine.Hi[2]; ++k)
  {
    for (long j = mine.Lo[1]; j < mine.Hi[1]; ++j)
    {
      const std::size_t row = whole.Offset(0, j, k); // the index in the whole image of (0, j, k)
      const std::size_t local = s.Local().Offset(0, j, k);
      for (std::size_t i = (stride - row % stride) % stride; i < std::size_t(whole.Size(0)); i += stride)
      {
        if (take(local + i))
        {
          sample.push_back(values[local + i]);
        }
      }
    }
  }
  return GatherAll(*s.Group, sample);
}

double MedianOf(std::vector<float>& sample)
{
  if (sample.empty())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::nth_element(sample.begin(), sample.begin() + sample.size() / 2, sample.end());
  return sample[sample.size() / 2];
}

/// The connected components of a mask over this process's slab, labelled across processes:
/// each process labels its slab (ITK), the labels are numbered on in rank order, and the labels
/// that meet across a slab's bottom plane are joined (union-find, the same on every process).
struct Components
{
  LabelImage::Pointer Labels;      // over the slab: 0 outside, else the global label
  std::vector<std::uint32_t> Root; // of each global label: the smallest label of its component
  std::uint32_t First = 0;         // this process's labels are First + 1 ... First + Count
  std::uint32_t Count = 0;

  /// Per component (indexed by its root): the sum over processes of `mine`, a count per label of
  /// this process.
  std::vector<std::uint64_t> Sum(const Spread& s, const std::vector<std::uint64_t>& mine) const
  {
    const std::vector<std::uint64_t> all = GatherAll(*s.Group, mine);
    std::vector<std::uint64_t> sum(Root.size(), 0);
    for (std::size_t l = 0; l < all.size(); ++l)
    {
      sum[Root[l + 1]] += all[l];
    }
    return sum;
  }
};

Components SpreadComponents(const Spread& s, MaskImage* mask, bool fullyConnected)
{
  auto label = itk::ConnectedComponentImageFilter<MaskImage, LabelImage>::New();
  label->SetInput(mask);
  label->SetFullyConnected(fullyConnected);
  label->Update();
  Components c;
  c.Labels = label->GetOutput();
  c.Count = static_cast<std::uint32_t>(label->GetObjectCount());
  const std::vector<std::uint32_t> counts = GatherAll(*s.Group, std::vector<std::uint32_t>{ c.Count });
  c.First = std::accumulate(counts.begin(), counts.begin() + s.Rank(), std::uint32_t(0));
  const std::uint32_t total = std::accumulate(counts.begin(), counts.end(), std::uint32_t(0));
  std::uint32_t* labels = c.Labels->GetBufferPointer();
  const std::size_t n = s.Mine().Count();
  for (std::size_t i = 0; i < n; ++i)
  {
    labels[i] += labels[i] ? c.First : 0;
  }
  // The plane below each slab, from the process that owns it.
  std::vector<Box> below = s.Slabs;
  for (Box& b : below)
  {
    b.Hi[2] = b.Lo[2];
    b.Lo[2] = std::max(0L, b.Lo[2] - 1);
  }
  std::vector<std::uint32_t> plane(below[s.Rank()].Count());
  Redistribute(*s.Group, s.Slabs, s.Slabs, labels, below, plane.data());
  std::vector<std::uint32_t> pairs;
  const Box& mine = s.Mine();
  const Box& under = below[s.Rank()];
  const long reach = fullyConnected ? 1 : 0;
  for (long j = mine.Lo[1]; !under.Empty() && j < mine.Hi[1]; ++j)
  {
    for (long i = mine.Lo[0]; i < mine.Hi[0]; ++i)
    {
      const std::uint32_t a = labels[mine.Offset(i, j, mine.Lo[2])];
      for (long dj = -reach; a && dj <= reach; ++dj)
      {
        for (long di = -reach; di <= reach; ++di)
        {
          if (i + di < mine.Lo[0] || i + di >= mine.Hi[0] || j + dj < mine.Lo[1] || j + dj >= mine.Hi[1])
          {
            continue;
          }
          const std::uint32_t b = plane[under.Offset(i + di, j + dj, under.Lo[2])];
          if (b)
          {
            pairs.push_back(a);
            pairs.push_back(b);
          }
        }
      }
    }
  }
  const std::vector<std::uint32_t> all = GatherAll(*s.Group, pairs);
  std::vector<std::uint32_t>& root = c.Root;
  root.resize(std::size_t(total) + 1);
  std::iota(root.begin(), root.end(), 0u);
  auto find = [&root](std::uint32_t x)
  {
    while (root[x] != x)
    {
      x = root[x] = root[root[x]];
    }
    return x;
  };
  for (std::size_t p = 0; p + 1 < all.size(); p += 2)
  {
    const std::uint32_t a = find(all[p]), b = find(all[p + 1]);
    root[std::max(a, b)] = std::min(a, b);
  }
  for (std::uint32_t x = 0; x <= total; ++x)
  {
    root[x] = find(x);
  }
  return c;
}

/// A mask over the slab of the voxels of component `keep`.
MaskImage::Pointer ComponentMask(const Spread& s, const Components& c, std::uint32_t keep)
{
  auto mask = MaskImage::New();
  mask->CopyInformation(c.Labels);
  mask->SetRegions(c.Labels->GetLargestPossibleRegion());
  mask->Allocate();
  const std::uint32_t* labels = c.Labels->GetBufferPointer();
  unsigned char* out = mask->GetBufferPointer();
  for (std::size_t i = 0, n = s.Mine().Count(); i < n; ++i)
  {
    out[i] = labels[i] && c.Root[labels[i]] == keep;
  }
  return mask;
}

/// The distance (mm) outside a mask to its nearest voxel (ITK's signed Maurer map, outside
/// positive), over the mask's box. Compared with a bound through `Within`: a distance of a whole
/// number of voxels, computed from another box's origin, differs in its last bits, and a bound of
/// as many voxels (2 mm at 0.5 mm voxels) would then fall on either side of it.

bool Within(float distance, double bound)
{
  return distance <= bound * (1.0 + 1e-5);
}

FloatImage::Pointer DistanceOutside(MaskImage* mask)
{
  auto map = itk::SignedMaurerDistanceMapImageFilter<MaskImage, FloatImage>::New();
  map->SetInput(mask);
  map->SetBackgroundValue(0);
  map->SetInsideIsPositive(false);
  map->SetSquaredDistance(false);
  map->SetUseImageSpacing(true);
  map->Update();
  return map->GetOutput();
}

/// ITK's OtsuThresholdImageFilter of the voxels with some vesselness: 256 bins from their least
/// to their largest value plus a hundredth of a bin, the histogram summed over processes.
double SpreadOtsu(const Spread& s, FloatImage* vesselness)
{
  const float* v = vesselness->GetBufferPointer();
  const std::size_t n = s.Mine().Count();
  const auto some = [](float x) { return x >= 1e-12f; };
  double bounds[2] = { HUGE_VAL, HUGE_VAL }; // the least value and minus the largest
  for (std::size_t i = 0; i < n; ++i)
  {
    if (some(v[i]))
    {
      bounds[0] = std::min(bounds[0], double(v[i]));
      bounds[1] = std::min(bounds[1], -double(v[i]));
    }
  }
  const std::vector<double> all = GatherAll(*s.Group, std::vector<double>(bounds, bounds + 2));
  double low = HUGE_VAL, high = -HUGE_VAL;
  for (std::size_t r = 0; r < all.size(); r += 2)
  {
    low = std::min(low, all[r]);
    high = std::max(high, -all[r + 1]);
  }
  if (!(high >= low))
  {
    return 0.0; // no vesselness anywhere: the caller finds no voxel above it
  }
  using Histogram = itk::Statistics::Histogram<double>;
  constexpr unsigned int bins = 256;
  auto histogram = Histogram::New();
  histogram->SetMeasurementVectorSize(1);
  Histogram::SizeType size(1);
  size.Fill(bins);
  Histogram::MeasurementVectorType lower(1), upper(1);
  lower[0] = low;
  upper[0] = high + (high - low) / bins / 100.0; // ITK's marginal scale
  histogram->Initialize(size, lower, upper);
  std::vector<std::uint64_t> counts(bins, 0);
  Histogram::MeasurementVectorType value(1);
  Histogram::IndexType index(1);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (some(v[i]))
    {
      value[0] = v[i];
      if (histogram->GetIndex(value, index))
      {
        ++counts[index[0]];
      }
    }
  }
  const std::vector<std::uint64_t> every = GatherAll(*s.Group, counts);
  for (std::size_t b = 0; b < every.size(); ++b)
  {
    histogram->IncreaseFrequency(b % bins, static_cast<double>(every[b]));
  }
  auto otsu = itk::OtsuThresholdCalculator<Histogram, double>::New();
  otsu->SetInput(histogram);
  otsu->Update();
  return static_cast<float>(otsu->GetThreshold()); // as ITK's filter gives it, in the image's type
}
} // namespace

double SpreadMedian(const Spread& spread, const float* values, const std::function<bool(std::size_t)>& take)
{
  std::vector<float> sample = SpreadSamples(spread, values, take);
  return MedianOf(sample);
}

MaskImage::Pointer GrowToLumenEdge(const Spread& s, FloatImage* image, MaskImage* core, double fraction,
  double growth, double& lumen, double& background, const FloatImage* vesselness)
{
  const FloatImage::Pointer distanceImage = DistanceOutside(core);
  const float* distance = distanceImage->GetBufferPointer();
  const float* intensity = image->GetBufferPointer();
  const unsigned char* inCore = core->GetBufferPointer();
  // The lumen's intensity: the median over the core's interior (its voxels whose six neighbours
  // are core too), unless that interior is mostly the blur around the vessel. Around a vessel of
  // a few voxels the vesselness spreads past the wall, and an edge half-way to the interior's
  // median lay far out in the blur (a tube 1.8 voxels in radius came out 1.7 times as wide, and
  // noise beside thin grey trees grew into hundreds of spurious lines). The vessels' axes say so:
  // the median along the vesselness's ridge in the interior (no larger vesselness among the 26
  // around). Where the interior lies less than half as far from the background as the ridge, the
  // ridge's is the lumen's. (Measured, interior over ridge contrast: 0.002-0.15 on lone tubes of
  // 1.2-2.4 voxels and thin grey trees; 0.77-1.1 on tubes of 3.6-6 voxels, the helix and bend
  // families and the other trees, where the ridge's, a little brighter, took a few per cent off
  // radii at 0.8 mm voxels.)
  constexpr double BlurredInterior = 0.5;
  const Box whole = s.Whole(), &local = s.Local();
  const std::size_t strides[3] = { 1, std::size_t(local.Size(0)),
    std::size_t(local.Size(0) * local.Size(1)) };
  const float* measure = vesselness ? vesselness->GetBufferPointer() : nullptr;
  auto inside = [&](std::size_t o, bool ridge)
  {
    if (!inCore[o])
    {
      return false;
    }
    const long at[3] = { long(o % strides[1]), long(o / strides[1] % local.Size(1)),
      long(o / strides[2]) + local.Lo[2] };
    for (int axis = 0; axis < 3; ++axis)
    {
      if (at[axis] == 0 || at[axis] + 1 == whole.Hi[axis] || !inCore[o - strides[axis]] ||
        !inCore[o + strides[axis]])
      {
        return false;
      }
    }
    for (long dz = -1; ridge && dz <= 1; ++dz)
    {
      for (long dy = -1; dy <= 1; ++dy)
      {
        for (long dx = -1; dx <= 1; ++dx)
        {
          if (measure[o + dx + dy * long(strides[1]) + dz * long(strides[2])] > measure[o])
          {
            return false;
          }
        }
      }
    }
    return true;
  };
  background = SpreadMedian(s, intensity, [&](std::size_t o) { return inCore[o] == 0; });
  const double interior = SpreadMedian(s, intensity, [&](std::size_t o) { return inside(o, false); });
  const double ridge =
    measure ? SpreadMedian(s, intensity, [&](std::size_t o) { return inside(o, true); }) : std::nan("");
  lumen = std::abs(interior - background) < BlurredInterior * std::abs(ridge - background) ? ridge : interior;
  if (std::isnan(lumen)) // a core one voxel thin, or on the image's faces (NaN compares false)
  {
    lumen = SpreadMedian(s, intensity, [&](std::size_t o) { return inCore[o] != 0; });
  }
  const double edge = background + fraction * (lumen - background);
  const bool bright = lumen >= background;

  auto candidates = ImageOver<unsigned char>(s.Mine(), image, local);
  unsigned char* candidate = candidates->GetBufferPointer();
  ForEachVoxel(s,
    [&](long, long, long, std::size_t o, std::size_t m)
    {
      const bool lumenLike = bright ? intensity[o] >= edge : intensity[o] <= edge;
      candidate[m] = lumenLike && Within(distance[o], growth);
    });
  const Components components = SpreadComponents(s, candidates, true);
  std::vector<std::uint64_t> overlap(components.Count, 0);
  const std::uint32_t* labels = components.Labels->GetBufferPointer();
  ForEachVoxel(s,
    [&](long, long, long, std::size_t o, std::size_t m)
    {
      if (labels[m] && inCore[o])
      {
        ++overlap[labels[m] - components.First - 1];
      }
    });
  const std::vector<std::uint64_t> total = components.Sum(s, overlap);
  std::uint32_t keep = 0;
  for (std::uint32_t r = 1; r < total.size(); ++r)
  {
    keep = total[r] > total[keep] ? r : keep;
  }
  if (keep == 0)
  {
    throw std::invalid_argument(
      "no voxel of the vessel reaches the lumen's edge intensity: lower EdgeFraction or "
      "turn GrowToEdge off.");
  }
  return ComponentMask(s, components, keep);
}

double ContrastToNoise(const Spread& s, FloatImage* image, MaskImage* label)
{
  const float* values = image->GetBufferPointer();
  const unsigned char* inside = label->GetBufferPointer();
  const double in = SpreadMedian(s, values, [&](std::size_t o) { return inside[o] != 0; });
  std::vector<float> rest = SpreadSamples(s, values, [&](std::size_t o) { return inside[o] == 0; });
  if (rest.empty() || !std::isfinite(in))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const double out = MedianOf(rest);
  for (float& v : rest)
  {
    v = std::abs(v - static_cast<float>(out));
  }
  const double spread = 1.4826 * MedianOf(rest);
  return spread > 0.0 ? (in - out) / spread : (in == out ? 0.0 : std::copysign(HUGE_VAL, in - out));
}

void FillHoles(const Spread& s, MaskImage* label)
{
  auto background = ImageOver<unsigned char>(s.Mine(), label, s.Mine());
  unsigned char* out = label->GetBufferPointer();
  unsigned char* back = background->GetBufferPointer();
  const std::size_t n = s.Mine().Count();
  for (std::size_t i = 0; i < n; ++i)
  {
    back[i] = out[i] == 0;
  }
  const Components components = SpreadComponents(s, background, false);
  const std::uint32_t* labels = components.Labels->GetBufferPointer();
  std::vector<std::uint64_t> onBorder(components.Count, 0);
  const Box whole = s.Whole();
  ForEachVoxel(s,
    [&](long i, long j, long k, std::size_t, std::size_t m)
    {
      const bool border =
        i == 0 || j == 0 || k == 0 || i + 1 == whole.Hi[0] || j + 1 == whole.Hi[1] || k + 1 == whole.Hi[2];
      if (labels[m] && border)
      {
        onBorder[labels[m] - components.First - 1] = 1;
      }
    });
  const std::vector<std::uint64_t> reaches = components.Sum(s, onBorder);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (labels[i] && reaches[components.Root[labels[i]]] == 0)
    {
      out[i] = 1;
    }
  }
}

FloatImage::Pointer LumenLevel(
  const Spread& s, FloatImage* image, MaskImage* label, double lumen, double background)
{
  const FloatImage::Pointer outsideImage = DistanceOutside(label);
  const float* outside = outsideImage->GetBufferPointer();
  const auto& spacing = image->GetSpacing();
  const double voxel = std::max({ spacing[0], spacing[1], spacing[2] });
  // Half a voxel of Gaussian blur takes most of the noise out of where the wall is crossed and
  // moves a wall of radius R by sigma^2 / 2R (0.02 mm for 2 mm at 0.5 mm voxels).
  const FloatImage::Pointer blurred = SpreadSmoothing(
    *s.Group, s.Slabs, image, s.Local(), 0.5 * std::min({ spacing[0], spacing[1], spacing[2] }));
  const float* intensity = blurred->GetBufferPointer(); // over the slab
  const double shell = SpreadMedian(s, image->GetBufferPointer(),
    [&](std::size_t o) { return !Within(outside[o], 2.0 * voxel) && Within(outside[o], 4.0 * voxel); });
  if (std::isfinite(shell) && std::abs(lumen - shell) > 0.25 * std::abs(lumen - background))
  {
    background = shell; // else the shell is mostly other vessels: keep the image's background
  }
  auto level = ImageOver<float>(s.Mine(), image, s.Local());
  const Box whole = s.Whole(), &local = s.Local();
  const unsigned char* in = label->GetBufferPointer();
  float* out = level->GetBufferPointer();
  const double scale = 1.0 / (lumen - background);
  ForEachVoxel(s,
    [&](long i, long j, long k, std::size_t o, std::size_t m)
    {
      int inside = 0, neighbours = 0;
      for (long c = std::max(k - 1, 0L); c <= std::min(k + 1, whole.Hi[2] - 1); ++c)
      {
        for (long b = std::max(j - 1, 0L); b <= std::min(j + 1, whole.Hi[1] - 1); ++b)
        {
          for (long a = std::max(i - 1, 0L); a <= std::min(i + 1, whole.Hi[0] - 1); ++a)
          {
            inside += in[local.Offset(a, b, c)] != 0;
            ++neighbours;
          }
        }
      }
      out[m] = inside == 0              ? 0.0f
        : inside == neighbours && in[o] ? 1.0f
                                        : static_cast<float>((intensity[m] - background) * scale);
    });
  return level;
}

namespace
{
// The component of `binary` (this process's slab) holding the seed point, else the largest (the
// first of them in raster order), over the local box.
MaskImage::Pointer KeptComponent(
  const Spread& s, FloatImage* image, MaskImage* binary, const SegmentationOptions& options)
{
  const Components components = SpreadComponents(s, binary, true);
  std::uint32_t keep = 0;
  if (options.UseSeedPoint)
  {
    // The voxel is process 0's rounding (its local box starts at the image's first voxel, so it
    // rounds as one process does), the same on every process.
    FloatImage::PointType point(options.SeedPoint.data());
    FloatImage::IndexType index;
    image->TransformPhysicalPointToIndex(point, index);
    const std::vector<long> first = GatherAll(*s.Group,
      std::vector<long>{
        index[0] + s.Local().Lo[0], index[1] + s.Local().Lo[1], index[2] + s.Local().Lo[2] });
    const std::array<long, 3> at{ first[0], first[1], first[2] };
    std::uint32_t mine = 0;
    if (s.Mine().Contains(at))
    {
      const std::uint32_t l = components.Labels->GetBufferPointer()[s.Mine().Offset(at[0], at[1], at[2])];
      mine = components.Root[l];
    }
    const std::vector<std::uint32_t> found = GatherAll(*s.Group, std::vector<std::uint32_t>{ mine });
    keep = *std::max_element(found.begin(), found.end());
    if (keep == 0)
    {
      std::ostringstream message;
      message << "SeedPoint (" << point[0] << ", " << point[1] << ", " << point[2] << ") mm is "
              << (s.Whole().Contains(at) ? "not in a vessel" : "outside the image")
              << "; pick a point inside the lumen.";
      throw std::invalid_argument(message.str());
    }
  }
  else
  {
    std::vector<std::uint64_t> counts(components.Count, 0);
    const std::uint32_t* labels = components.Labels->GetBufferPointer();
    for (std::size_t i = 0, n = s.Mine().Count(); i < n; ++i)
    {
      if (labels[i])
      {
        ++counts[labels[i] - components.First - 1];
      }
    }
    const std::vector<std::uint64_t> size = components.Sum(s, counts);
    for (std::uint32_t r = 1; r < size.size(); ++r)
    {
      keep = size[r] > size[keep] ? r : keep;
    }
  }
  return LocalOf<unsigned char>(s, ComponentMask(s, components, keep), image);
}

// The label's holes filled and, with the edge growth, its sub-voxel wall (LumenLevel).
void FinishLabel(const Spread& s, FloatImage* image, const SegmentationOptions& options, double lumen,
  double background, Segmentation& result)
{
  if (options.FillHoles)
  {
    FillHoles(s, result.Label);
  }
  if (options.GrowToEdge)
  {
    const MaskImage::Pointer label = LocalOf<unsigned char>(s, result.Label, image);
    result.Level = LumenLevel(s, image, label, lumen, background);
  }
}

// An image that is already a label (two values): its lumen is the component of the vessels'
// value, its wall the label blurred by half a voxel (LumenLevel), and no vesselness is measured
// (the Vesselness output is the label).
Segmentation SegmentLabel(
  const Spread& s, FloatImage* image, const SegmentationOptions& options, const TwoValues& two)
{
  Segmentation result;
  const float lumen = static_cast<float>(options.Vesselness.BrightVessels ? two.High : two.Low);
  const float background = static_cast<float>(options.Vesselness.BrightVessels ? two.Low : two.High);
  auto binary = ImageOver<unsigned char>(s.Mine(), image, s.Local());
  result.Vesselness = ImageOver<float>(s.Mine(), image, s.Local());
  ForEachVoxel(s,
    [&](long, long, long, std::size_t local, std::size_t m)
    {
      binary->GetBufferPointer()[m] = image->GetBufferPointer()[local] == lumen;
      result.Vesselness->GetBufferPointer()[m] = binary->GetBufferPointer()[m];
    });
  const MaskImage::Pointer core = KeptComponent(s, image, binary, options);
  result.FromLabel = true;
  result.Threshold = 0.5;
  result.VesselnessMinimum = 0.0;
  result.VesselnessMaximum = 1.0;
  result.ContrastToNoise = HUGE_VAL; // a label has no noise
  result.Label = MineOf<unsigned char>(s, core, image);
  FinishLabel(s, image, options, lumen, background, result);
  const unsigned char* label = result.Label->GetBufferPointer();
  const std::vector<std::uint64_t> counts = GatherAll(
    *s.Group, std::vector<std::uint64_t>{ std::uint64_t(std::count(label, label + s.Mine().Count(), 1)) });
  result.LabelVoxels = std::accumulate(counts.begin(), counts.end(), std::uint64_t(0));
  return result;
}
} // namespace

Segmentation SegmentVessel(const Spread& s, FloatImage* image, const SegmentationOptions& options,
  const std::function<bool(double)>& progress)
{
  const TwoValues two = SpreadTwoValues(s, image);
  if (two.IsLabel)
  {
    return SegmentLabel(s, image, options, two);
  }
  Segmentation result;
  result.Scales = options.Vesselness;
  if (options.AutomaticScales)
  {
    const VesselScaleEstimate estimate = EstimateVesselScales(s, image, options);
    result.Scales.SigmaMinimum = estimate.SigmaMinimum;
    result.Scales.SigmaMaximum = estimate.SigmaMaximum;
    result.Scales.NumberOfSigmaSteps = estimate.NumberOfSigmaSteps;
  }
  result.Vesselness = Vesselness(*s.Group, s.Slabs, image, s.Local(), result.Scales,
    [&progress](double done) { return !progress || progress(0.8 * done); });
  const float* v = result.Vesselness->GetBufferPointer();
  const std::size_t n = s.Mine().Count();
  const auto extremes = std::minmax_element(v, v + n);
  const std::vector<float> all = GatherAll(*s.Group, std::vector<float>{ *extremes.first, *extremes.second });
  result.VesselnessMinimum = *std::min_element(all.begin(), all.end());
  result.VesselnessMaximum = *std::max_element(all.begin(), all.end());

  // The threshold: Otsu's on the voxels with some vesselness, or the given value.
  result.Threshold = options.OtsuThreshold ? SpreadOtsu(s, result.Vesselness) : options.ThresholdValue;
  if (!(result.VesselnessMaximum > result.Threshold))
  {
    std::ostringstream message;
    message << "no voxel's vesselness exceeds the threshold " << result.Threshold
            << ": check BrightVessels and the sigmas against the vessels' size, or lower ThresholdValue.";
    throw std::invalid_argument(message.str());
  }
  auto binary = ImageOver<unsigned char>(s.Mine(), result.Vesselness.GetPointer(), s.Mine());
  unsigned char* b = binary->GetBufferPointer();
  const float threshold = static_cast<float>(result.Threshold);
  for (std::size_t i = 0; i < n; ++i)
  {
    b[i] = v[i] >= threshold;
  }

  const MaskImage::Pointer core = KeptComponent(s, image, binary, options);
  binary = nullptr;
  result.ContrastToNoise = (options.Vesselness.BrightVessels ? 1.0 : -1.0) * ContrastToNoise(s, image, core);
  if (progress)
  {
    progress(0.85);
  }

  double lumen = 1.0, background = 0.0;
  result.Label = options.GrowToEdge
    ? GrowToLumenEdge(s, image, core, options.EdgeFraction, options.MaximumGrowth, lumen, background,
        s.Mine() == s.Local() ? result.Vesselness : LocalOf<float>(s, result.Vesselness, image))
    : MineOf<unsigned char>(s, core, image);
  if (progress)
  {
    progress(0.9);
  }
  FinishLabel(s, image, options, lumen, background, result);
  return result;
}

namespace
{
/// One process holding the whole image.
Spread WholeImage(Processes& one, FloatImage* image)
{
  const auto size = image->GetLargestPossibleRegion().GetSize();
  return SpreadInSlabs(one, { long(size[0]), long(size[1]), long(size[2]) }, 0);
}
} // namespace

MaskImage::Pointer GrowToLumenEdge(FloatImage* image, MaskImage* core, double fraction, double growth,
  double& lumen, double& background, const FloatImage* vesselness)
{
  Processes one;
  return GrowToLumenEdge(
    WholeImage(one, image), image, core, fraction, growth, lumen, background, vesselness);
}

FloatImage::Pointer LumenLevel(FloatImage* image, MaskImage* label, double lumen, double background)
{
  Processes one;
  return LumenLevel(WholeImage(one, image), image, label, lumen, background);
}
} // namespace mrnav

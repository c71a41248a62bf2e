// SPDX-License-Identifier: BSD-3-Clause
#include "VesselScales.h"

#include "itkConnectedComponentImageFilter.h"
#include "itkDanielssonDistanceMapImageFilter.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mrnav
{
TwoValues SpreadTwoValues(const Spread& s, const FloatImage* image)
{
  // Up to three distinct values per slab: a third anywhere means a grey image.
  std::vector<float> seen;
  const float* values = image->GetBufferPointer();
  const Box& mine = s.Mine();
  for (long k = mine.Lo[2]; k < mine.Hi[2] && seen.size() < 3; ++k)
  {
    for (long j = mine.Lo[1]; j < mine.Hi[1] && seen.size() < 3; ++j)
    {
      const float* row = values + s.Local().Offset(mine.Lo[0], j, k);
      for (long i = 0; i < mine.Size(0) && seen.size() < 3; ++i)
      {
        if (std::find(seen.begin(), seen.end(), row[i]) == seen.end())
        {
          seen.push_back(row[i]);
        }
      }
    }
  }
  std::vector<float> all = GatherAll(*s.Group, seen);
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  TwoValues result;
  if (all.size() == 2)
  {
    result = { true, all[0], all[1] };
  }
  return result;
}

namespace
{
using LabelFilter = itk::ConnectedComponentImageFilter<MaskImage, LabelImage>;

// The image decimated by `stride` along each axis (the voxels whose whole-image index is a
// multiple of it), the same on every process: each slab's share, gathered in rank (z) order.
FloatImage::Pointer Decimated(const Spread& s, FloatImage* image, long stride)
{
  const Box whole = s.Whole(), &mine = s.Mine();
  std::vector<float> part;
  const float* values = image->GetBufferPointer();
  auto first = [stride](long lo) { return (lo + stride - 1) / stride * stride; };
  for (long k = first(mine.Lo[2]); k < mine.Hi[2]; k += stride)
  {
    for (long j = first(mine.Lo[1]); j < mine.Hi[1]; j += stride)
    {
      for (long i = first(mine.Lo[0]); i < mine.Hi[0]; i += stride)
      {
        part.push_back(values[s.Local().Offset(i, j, k)]);
      }
    }
  }
  const std::vector<float> all = GatherAll(*s.Group, part);
  Box small;
  for (int c = 0; c < 3; ++c)
  {
    small.Hi[c] = (whole.Size(c) + stride - 1) / stride;
  }
  auto copy = ImageOver<float>(whole, image, s.Local()); // the whole image's origin and frame
  FloatImage::RegionType region;
  for (int c = 0; c < 3; ++c)
  {
    region.SetSize(c, static_cast<itk::SizeValueType>(small.Size(c)));
  }
  auto spacing = image->GetSpacing();
  for (int c = 0; c < 3; ++c)
  {
    spacing[c] *= double(stride);
  }
  auto result = FloatImage::New();
  result->SetRegions(region);
  result->SetSpacing(spacing);
  result->SetOrigin(copy->GetOrigin());
  result->SetDirection(copy->GetDirection());
  result->Allocate();
  if (all.size() != small.Count())
  {
    throw std::logic_error("the decimated slabs do not make up the decimated image");
  }
  std::copy(all.begin(), all.end(), result->GetBufferPointer());
  return result;
}

double Quantile(std::vector<float> values, double q)
{
  const std::size_t at = std::min(values.size() - 1, static_cast<std::size_t>(q * double(values.size())));
  std::nth_element(values.begin(), values.begin() + at, values.end());
  return values[at];
}
} // namespace

VesselScaleEstimate EstimateVesselScales(
  const Spread& s, FloatImage* image, const SegmentationOptions& options)
{
  const Box whole = s.Whole();
  const long stride =
    std::max(1L, long(std::ceil(std::cbrt(double(whole.Count()) / double(ScaleEstimateVoxels)) - 1e-9)));
  const FloatImage::Pointer small = Decimated(s, image, stride);
  const std::size_t n = small->GetLargestPossibleRegion().GetNumberOfPixels();
  const float* v = small->GetBufferPointer();
  const double sign = options.Vesselness.BrightVessels ? 1.0 : -1.0; // dark vessels mirrored
  std::vector<float> values(v, v + n);
  const double background = Quantile(values, 0.5);

  // The vessel's own intensity: the seed's neighbourhood, else the brightest structures.
  double vessel = Quantile(values, options.Vesselness.BrightVessels ? 0.999 : 0.001);
  FloatImage::IndexType seed;
  bool seeded = false;
  if (options.UseSeedPoint)
  {
    FloatImage::PointType point(options.SeedPoint.data());
    seeded = small->TransformPhysicalPointToIndex(point, seed);
  }
  if (seeded)
  {
    std::vector<float> around;
    const auto size = small->GetLargestPossibleRegion().GetSize();
    for (long dz = -1; dz <= 1; ++dz)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dx = -1; dx <= 1; ++dx)
        {
          const long i = seed[0] + dx, j = seed[1] + dy, k = seed[2] + dz;
          if (i >= 0 && j >= 0 && k >= 0 && i < long(size[0]) && j < long(size[1]) && k < long(size[2]))
          {
            around.push_back(v[(std::size_t(k) * size[1] + std::size_t(j)) * size[0] + std::size_t(i)]);
          }
        }
    const double there = Quantile(around, 0.5);
    seeded = sign * (there - background) > 0.0; // a seed in the background says nothing here
    vessel = seeded ? there : vessel;
  }
  if (!(sign * (vessel - background) > 0.0))
  {
    throw std::invalid_argument("nothing in the image stands out from its background (its median): check "
                                "BrightVessels, or set the scales by hand (AutomaticScales off).");
  }
  const double level = background + options.EdgeFraction * (vessel - background);
  auto mask = MaskImage::New();
  mask->CopyInformation(small);
  mask->SetRegions(small->GetLargestPossibleRegion());
  mask->Allocate();
  unsigned char* m = mask->GetBufferPointer();
  for (std::size_t i = 0; i < n; ++i)
  {
    m[i] = sign * (v[i] - level) > 0.0;
  }
  auto components = LabelFilter::New();
  components->SetInput(mask);
  components->FullyConnectedOn();
  components->Update();
  const std::uint32_t* labels = components->GetOutput()->GetBufferPointer();
  std::uint32_t keep = seeded ? components->GetOutput()->GetPixel(seed) : 0;
  if (keep == 0)
  {
    std::vector<std::size_t> count(components->GetObjectCount() + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
    {
      ++count[labels[i]];
    }
    keep =
      count.size() > 1 ? std::uint32_t(std::max_element(count.begin() + 1, count.end()) - count.begin()) : 0;
  }
  if (keep == 0)
  {
    throw std::invalid_argument(
      "no voxel of the image is beyond half-way from its background to its brightest "
      "structures: set the scales by hand (AutomaticScales off).");
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    m[i] = labels[i] != keep; // the background, whose nearest voxel gives each lumen voxel's depth
  }
  auto distance = itk::DanielssonDistanceMapImageFilter<MaskImage, FloatImage>::New();
  distance->SetInput(mask);
  distance->InputIsBinaryOn();
  distance->SetUseImageSpacing(true);
  distance->Update();
  const float* d = distance->GetOutput()->GetBufferPointer();
  const auto& spacing = image->GetSpacing();
  const double voxel = std::min({ spacing[0], spacing[1], spacing[2] });
  // The distance runs to the nearest background voxel's centre: the wall lies half a voxel of the
  // copy nearer.
  const double deepest = *std::max_element(d, d + n) - 0.5 * double(stride) * voxel;

  // A vessel fits in the image with room around it: a bright structure as wide as the field of
  // view is the background's, not a lumen's.
  double extent = HUGE_VAL;
  for (int c = 0; c < 3; ++c)
  {
    extent = std::min(extent, double(whole.Size(c)) * spacing[c]);
  }
  VesselScaleEstimate estimate;
  estimate.LargestRadius = std::clamp(deepest, 0.5 * voxel, std::max(0.25 * extent, 0.5 * voxel));
  // The fixed default's range, widened to what the image holds: finer scales for fine voxels,
  // larger ones for wide vessels.
  estimate.SigmaMinimum = std::min(SmallestScaleInVoxels * voxel, FixedScales[0]);
  estimate.SigmaMaximum = std::max(LargestScaleFraction * estimate.LargestRadius, FixedScales[1]);
  const double octaves = std::log2(estimate.SigmaMaximum / estimate.SigmaMinimum);
  estimate.NumberOfSigmaSteps = std::min(MostAutomaticScales, 1 + int(std::ceil(octaves - 1e-9)));
  return estimate;
}
} // namespace mrnav

#include "LumenSegmentation.h"

#include "itkBinaryThresholdImageFilter.h"
#include "itkConnectedComponentImageFilter.h"
#include "itkSignedMaurerDistanceMapImageFilter.h"
#include "itkSmoothingRecursiveGaussianImageFilter.h"

#include <cmath>
#include <stdexcept>

namespace mrnav
{

MaskImage::Pointer SelectComponent(LabelImage* components, unsigned int keep)
{
  auto select = itk::BinaryThresholdImageFilter<LabelImage, MaskImage>::New();
  select->SetInput(components);
  select->SetLowerThreshold(keep);
  select->SetUpperThreshold(keep);
  select->SetInsideValue(1);
  select->SetOutsideValue(0);
  select->Update();
  return select->GetOutput();
}

MaskImage::Pointer GrowToLumenEdge(
  FloatImage* image, MaskImage* core, double fraction, double growth, double& lumen, double& background)
{
  // Outside the core: the distance (mm) to its nearest voxel.
  auto map = itk::SignedMaurerDistanceMapImageFilter<MaskImage, FloatImage>::New();
  map->SetInput(core);
  map->SetBackgroundValue(0);
  map->SetInsideIsPositive(false);
  map->SetSquaredDistance(false);
  map->SetUseImageSpacing(true);
  map->Update();
  const float* distance = map->GetOutput()->GetBufferPointer();
  const float* intensity = image->GetBufferPointer();
  const unsigned char* inCore = core->GetBufferPointer();
  const auto size = image->GetLargestPossibleRegion().GetSize();
  const std::size_t count = size[0] * size[1] * size[2];
  // The core's interior (its voxels whose six neighbours are core too) gives the lumen's level
  // unblurred by the wall.
  const std::size_t strides[3] = { 1, size[0], size[0] * size[1] };
  auto interior = [&](std::size_t i)
  {
    if (!inCore[i])
    {
      return false;
    }
    std::size_t rest = i;
    for (int axis = 0; axis < 3; ++axis)
    {
      const std::size_t k = rest % size[axis];
      rest /= size[axis];
      if (k == 0 || k + 1 == size[axis] || !inCore[i - strides[axis]] || !inCore[i + strides[axis]])
      {
        return false;
      }
    }
    return true;
  };
  lumen = StridedMedian(intensity, count, interior);
  if (std::isnan(lumen)) // a core one voxel thin has no interior
  {
    lumen = StridedMedian(intensity, count, [&](std::size_t i) { return inCore[i] != 0; });
  }
  background = StridedMedian(intensity, count, [&](std::size_t i) { return inCore[i] == 0; });
  const double edge = background + fraction * (lumen - background);
  const bool bright = lumen >= background;

  auto candidates = MaskImage::New();
  candidates->CopyInformation(core);
  candidates->SetRegions(core->GetLargestPossibleRegion());
  candidates->Allocate();
  unsigned char* candidate = candidates->GetBufferPointer();
  for (std::size_t i = 0; i < count; ++i)
  {
    const bool lumenLike = bright ? intensity[i] >= edge : intensity[i] <= edge;
    candidate[i] = lumenLike && distance[i] <= growth;
  }
  auto components = itk::ConnectedComponentImageFilter<MaskImage, LabelImage>::New();
  components->SetInput(candidates);
  components->FullyConnectedOn();
  components->Update();
  const unsigned int* component = components->GetOutput()->GetBufferPointer();
  std::vector<std::size_t> overlap(components->GetObjectCount() + 1, 0);
  for (std::size_t i = 0; i < count; ++i)
  {
    overlap[component[i]] += inCore[i] != 0;
  }
  overlap[0] = 0;
  const auto keep =
    static_cast<unsigned int>(std::max_element(overlap.begin(), overlap.end()) - overlap.begin());
  if (keep == 0)
  {
    throw std::invalid_argument(
      "no voxel of the vessel reaches the lumen's edge intensity: lower EdgeFraction or "
      "turn GrowToEdge off.");
  }
  return SelectComponent(components->GetOutput(), keep);
}

double ContrastToNoise(FloatImage* image, MaskImage* label)
{
  const float* values = image->GetBufferPointer();
  const unsigned char* inside = label->GetBufferPointer();
  const std::size_t count = image->GetBufferedRegion().GetNumberOfPixels();
  const double in = StridedMedian(values, count, [&](std::size_t i) { return inside[i] != 0; });
  std::vector<float> rest;
  const std::size_t stride = std::max<std::size_t>(1, count / 1000000);
  for (std::size_t i = 0; i < count; i += stride)
  {
    if (!inside[i])
    {
      rest.push_back(values[i]);
    }
  }
  if (rest.empty() || !std::isfinite(in))
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const auto middle = rest.begin() + rest.size() / 2;
  std::nth_element(rest.begin(), middle, rest.end());
  const double out = *middle;
  for (float& v : rest)
  {
    v = std::abs(v - static_cast<float>(out));
  }
  std::nth_element(rest.begin(), middle, rest.end());
  const double spread = 1.4826 * *middle;
  return spread > 0.0 ? (in - out) / spread : (in == out ? 0.0 : std::copysign(HUGE_VAL, in - out));
}

FloatImage::Pointer LumenLevel(FloatImage* image, MaskImage* label, double lumen, double background)
{
  auto map = itk::SignedMaurerDistanceMapImageFilter<MaskImage, FloatImage>::New();
  map->SetInput(label);
  map->SetBackgroundValue(0);
  map->SetInsideIsPositive(false);
  map->SetSquaredDistance(false);
  map->SetUseImageSpacing(true);
  map->Update();
  const auto& spacing = image->GetSpacing();
  const double voxel = std::max({ spacing[0], spacing[1], spacing[2] });
  const float* outside = map->GetOutput()->GetBufferPointer();
  const std::size_t voxels = image->GetLargestPossibleRegion().GetNumberOfPixels();
  // Half a voxel of Gaussian blur takes most of the noise out of where the wall is crossed and
  // moves a wall of radius R by sigma^2 / 2R (0.02 mm for 2 mm at 0.5 mm voxels).
  auto blur = itk::SmoothingRecursiveGaussianImageFilter<FloatImage, FloatImage>::New();
  blur->SetInput(image);
  blur->SetSigma(0.5 * std::min({ spacing[0], spacing[1], spacing[2] }));
  blur->Update();
  const float* intensity = blur->GetOutput()->GetBufferPointer();
  const double shell = StridedMedian(image->GetBufferPointer(), voxels,
    [&](std::size_t i) { return outside[i] > 2.0 * voxel && outside[i] <= 4.0 * voxel; });
  if (std::isfinite(shell) && std::abs(lumen - shell) > 0.25 * std::abs(lumen - background))
  {
    background = shell; // else the shell is mostly other vessels: keep the image's background
  }
  auto level = FloatImage::New();
  level->CopyInformation(image);
  level->SetRegions(image->GetLargestPossibleRegion());
  level->Allocate();
  const auto size = image->GetLargestPossibleRegion().GetSize();
  const long nx = size[0], ny = size[1], nz = size[2];
  const unsigned char* in = label->GetBufferPointer();
  float* out = level->GetBufferPointer();
  const double scale = 1.0 / (lumen - background);
  for (long k = 0; k < nz; ++k)
  {
    for (long j = 0; j < ny; ++j)
    {
      for (long i = 0; i < nx; ++i)
      {
        int inside = 0, neighbours = 0;
        for (long c = std::max(k - 1, 0L); c <= std::min(k + 1, nz - 1); ++c)
        {
          for (long b = std::max(j - 1, 0L); b <= std::min(j + 1, ny - 1); ++b)
          {
            for (long a = std::max(i - 1, 0L); a <= std::min(i + 1, nx - 1); ++a)
            {
              inside += in[(c * ny + b) * nx + a] != 0;
              ++neighbours;
            }
          }
        }
        const std::size_t v = static_cast<std::size_t>((k * ny + j) * nx + i);
        out[v] = inside == 0              ? 0.0f
          : inside == neighbours && in[v] ? 1.0f
                                          : static_cast<float>((intensity[v] - background) * scale);
      }
    }
  }
  return level;
}
} // namespace mrnav

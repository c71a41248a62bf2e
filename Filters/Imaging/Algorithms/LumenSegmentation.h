// MRNav imaging algorithms (ITK only, no VTK; outside the numerical core, which has neither):
// the lumen as Vessel Segmentation takes it from the vesselness core — grown to the
// half-maximum edge, and the lumen level that places the wall to a fraction of a voxel.
#pragma once

#include "itkImage.h"

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace mrnav
{
using FloatImage = itk::Image<float, 3>;
using MaskImage = itk::Image<unsigned char, 3>;
using LabelImage = itk::Image<unsigned int, 3>;

/// The median of `values[i]` over the i where `take(i)`, from at most about 10^6 evenly strided
/// samples (a median of tens of millions of voxels needs no more); NaN when none is taken.
template <class Take>
double StridedMedian(const float* values, std::size_t count, Take take)
{
  std::vector<float> sample;
  const std::size_t stride = std::max<std::size_t>(1, count / 1000000);
  for (std::size_t i = 0; i < count; i += stride)
  {
    if (take(i))
    {
      sample.push_back(values[i]);
    }
  }
  if (sample.empty())
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  std::nth_element(sample.begin(), sample.begin() + sample.size() / 2, sample.end());
  return sample[sample.size() / 2];
}

/// The mask (1 inside) of component `keep` of a labelled image.
MaskImage::Pointer SelectComponent(LabelImage* components, unsigned int keep);

/// The thresholded vesselness says which structure is the vessel but not where its wall is: the
/// Hessian's response falls off inside a wide lumen and spreads beyond a narrow one. The lumen is
/// taken as the voxels within `growth` mm of that core whose intensity is brighter (darker) than
/// the level `fraction` of the way from the background's median to the core interior's (0.5:
/// the half-maximum edge), and of those the connected component that overlaps the core most.
/// Sets the lumen's and the background's medians; throws std::invalid_argument when no voxel
/// reaches the edge.
MaskImage::Pointer GrowToLumenEdge(
  FloatImage* image, MaskImage* core, double fraction, double growth, double& lumen, double& background);

/// How far the voxels of `label` stand out from the rest of the image: the difference of the two
/// medians over the rest's robust standard deviation (1.4826 times its median absolute
/// deviation), from strided samples; positive when the label is brighter. A vessel in an
/// angiogram stands out by several; a "vessel" found in noise by about one.
double ContrastToNoise(FloatImage* image, MaskImage* label);

/// The lumen level for a sub-voxel wall: the intensity, blurred by half a voxel, scaled to 0 at
/// the background around the vessel (a shell 2-4 voxels outside the label, else `background`)
/// and 1 at `lumen`, in the label's boundary band; 1 deeper inside, 0 beyond.
FloatImage::Pointer LumenLevel(FloatImage* image, MaskImage* label, double lumen, double background);

} // namespace mrnav

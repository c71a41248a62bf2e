// SPDX-License-Identifier: BSD-3-Clause
// MRNav imaging algorithms: the multi-scale Hessian vesselness (the generalised Frangi measure
// of ITK's HessianToObjectnessMeasureImageFilter for tubes, ObjectDimension 1, inside
// MultiScaleHessianBasedMeasureImageFilter), with the symmetric 3 x 3 eigenvalues in closed form
// and the voxels whose Hessian cannot describe a tube skipped.
#pragma once

#include "Distribution.h"

#include "itkImage.h"

#include <array>
#include <functional>
#include <vector>

namespace mrnav
{
using FloatImage = itk::Image<float, 3>;

struct VesselnessOptions
{
  double SigmaMinimum = 1.0;  // mm
  double SigmaMaximum = 1.0;  // mm
  int NumberOfSigmaSteps = 1; // logarithmic steps, as ITK's SetSigmaStepMethodToLogarithmic
  double Alpha = 0.5;         // plate against line
  double Beta = 0.5;          // blob against line
  double Gamma = 5.0;         // structureness against noise, in intensity units
  bool BrightVessels = true;
  bool ScaleVesselness = false; // times the largest eigenvalue's magnitude (ITK's option)
};

/// An image (allocated, not filled) over `box` in the frame of `like`, which lies over `likeBox`.
template <class T, class Frame>
typename itk::Image<T, 3>::Pointer ImageOver(const Box& box, const Frame* like, const Box& likeBox)
{
  auto image = itk::Image<T, 3>::New();
  typename itk::Image<T, 3>::RegionType region;
  typename Frame::IndexType first;
  for (int c = 0; c < 3; ++c)
  {
    region.SetSize(c, static_cast<itk::SizeValueType>(box.Size(c)));
    first[c] = box.Lo[c] - likeBox.Lo[c];
  }
  typename Frame::PointType origin;
  like->TransformIndexToPhysicalPoint(first, origin);
  image->SetRegions(region);
  image->SetSpacing(like->GetSpacing());
  image->SetDirection(like->GetDirection());
  image->SetOrigin(origin);
  image->Allocate();
  return image;
}

/// The scales the measure is taken at: ITK's logarithmic steps from SigmaMinimum to SigmaMaximum.
std::vector<double> VesselnessScales(const VesselnessOptions& options);

/// The eigenvalues of the symmetric matrix [a b c; b d e; c e f], in closed form (trigonometric,
/// no iteration), sorted by magnitude, smallest first.
std::array<double, 3> SymmetricEigenvaluesByMagnitude(
  double a, double b, double c, double d, double e, double f);

/// The tube measure of one Hessian's eigenvalues sorted by magnitude (ITK's formula).
double TubeMeasure(const std::array<double, 3>& lambda, const VesselnessOptions& options);

/// The vesselness of `image` (spacing in mm): the largest measure over the scales of Hessians of
/// scale-normalised Gaussian derivatives. `progress` (0..1), when set, is told after each scale
/// and returns false to stop (ITK's ProcessAborted is then thrown).
FloatImage::Pointer Vesselness(
  FloatImage* image, const VesselnessOptions& options, const std::function<bool(double)>& progress = nullptr);

/// The same of an image spread over processes in slabs along z: process r owns the voxels of
/// `slabs[r]` (slabs of whole x-y planes, in rank order, together the whole image; as
/// SpreadInSlabs cuts them), held in `image` over the box `held` around its slab (e.g. with ghost
/// planes), and gets their vesselness, over its slab. Each recursive Gaussian pass runs along
/// whole lines of the image — the z passes on slabs along y, which the image is redistributed to,
/// the y and x passes on the z slabs — so the result is the one-process result, voxel for voxel,
/// at any number of processes. A stop asked for on any process stops all of them.
FloatImage::Pointer Vesselness(Processes& processes, const std::vector<Box>& slabs, FloatImage* image,
  const Box& held, const VesselnessOptions& options, const std::function<bool(double)>& progress = nullptr);

/// The Gaussian smoothing of `sigma` mm (ITK's recursive passes along x, y and z) of an image
/// spread as for the vesselness, the same at any number of processes.
FloatImage::Pointer SpreadSmoothing(
  Processes& processes, const std::vector<Box>& slabs, FloatImage* image, const Box& held, double sigma);
} // namespace mrnav

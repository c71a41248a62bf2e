// SPDX-License-Identifier: BSD-3-Clause
// MRNav imaging algorithms (ITK only, no VTK; outside the numerical core, which has neither):
// the Vessel Segmentation from the vesselness to the lumen — the threshold, the vessel's
// component, its growth to the half-maximum edge, the filled holes and the lumen level that
// places the wall to a fraction of a voxel — on an image spread over processes in slabs along z.
// Every global quantity (Otsu's histogram, the medians, the components) is reduced exactly, so
// the label is the one-process label, voxel for voxel, at any number of processes.
#pragma once

#include "Distribution.h"
#include "Vesselness.h"

#include "itkImage.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace mrnav
{
using FloatImage = itk::Image<float, 3>;
using MaskImage = itk::Image<unsigned char, 3>;
using LabelImage = itk::Image<std::uint32_t, 3>;

/// How an image is spread: process r owns the voxels of `Slabs[r]` (slabs along z, disjoint,
/// together the whole image) and holds its images over `Locals[r]`, its slab and the ghost planes
/// that the steps need around it.
struct Spread
{
  Processes* Group = nullptr;
  std::vector<Box> Slabs;
  std::vector<Box> Locals;

  int Rank() const { return Group->Rank(); }
  const Box& Mine() const { return Slabs[Group->Rank()]; }
  const Box& Local() const { return Locals[Group->Rank()]; }
  Box Whole() const;
};

/// The group's slabs of an image of `size` voxels, with `ghost` planes around each; throws
/// std::invalid_argument (on every process alike) when there are fewer z planes than processes.
Spread SpreadInSlabs(Processes& group, const std::array<long, 3>& size, long ghost);

struct SegmentationOptions
{
  VesselnessOptions Vesselness;
  /// The vesselness scales from the image (VesselScales.h) instead of Vesselness's sigmas.
  bool AutomaticScales = false;
  bool OtsuThreshold = true;
  double ThresholdValue = 0.0; // used when OtsuThreshold is off
  bool UseSeedPoint = false;
  std::array<double, 3> SeedPoint{ 0.0, 0.0, 0.0 }; // mm, in the image's physical frame
  bool GrowToEdge = true;
  double EdgeFraction = 0.5;  // of the way from the background's median to the lumen's
  double MaximumGrowth = 2.0; // mm beyond the vesselness core
  bool FillHoles = true;
};

/// The ghost planes along z that the steps after the vesselness need (the growth and the lumen
/// level's shell); the vesselness and the lumen level's blur need none (Vesselness.h).
long GhostPlanes(const FloatImage::SpacingType& spacing, const SegmentationOptions& options);

/// This process's part of the segmentation, over its slab.
struct Segmentation
{
  MaskImage::Pointer Label;
  FloatImage::Pointer Vesselness;
  FloatImage::Pointer Level; // null without GrowToEdge
  double Threshold = 0.0;
  double VesselnessMinimum = 0.0, VesselnessMaximum = 0.0;
  double ContrastToNoise = 0.0;  // of the label against the rest, signed as the vessels' polarity
  VesselnessOptions Scales;      // the vesselness as measured (the automatic scales when chosen)
  bool FromLabel = false;        // the image was a label already (two values): no vesselness measured
  std::uint64_t LabelVoxels = 0; // FromLabel: the lumen voxels kept, over every process
};

/// The segmentation of an image spread as `spread` says; `image` holds this process's local box.
/// An image of two values is taken as a label (see FromLabel).
/// Throws std::invalid_argument, on every process alike, when no vessel is found (a sentence that
/// names the fix); `progress` (0..1) returns false to stop (ITK's ProcessAborted).
Segmentation SegmentVessel(const Spread& spread, FloatImage* image, const SegmentationOptions& options,
  const std::function<bool(double)>& progress = nullptr);

/// The median of `values` (over the local box) at the voxels of this process's slab where
/// `take(offset in the local box)`, over all processes: from the voxels whose index in the whole
/// image is a multiple of a stride that keeps about 10^6 of them (a median of tens of millions of
/// voxels needs no more); NaN when none is taken.
double SpreadMedian(const Spread& spread, const float* values, const std::function<bool(std::size_t)>& take);

/// The thresholded vesselness says which structure is the vessel but not where its wall is: the
/// Hessian's response falls off inside a wide lumen and spreads beyond a narrow one. The lumen is
/// taken as the voxels within `growth` mm of that core whose intensity is brighter (darker) than
/// the level `fraction` of the way from the background's median to the lumen's (0.5: the
/// half-maximum edge), and of those the connected component that overlaps the core most. The
/// lumen's intensity: the median over the core's interior, or along the `vesselness`'s ridge in it
/// (the vessels' axes; when given) where the interior's contrast is under half the ridge's. `core` and
/// `vesselness` cover the local box, the result this process's slab. Sets the lumen's and the
/// background's levels; throws std::invalid_argument when no voxel reaches the edge.
MaskImage::Pointer GrowToLumenEdge(const Spread& spread, FloatImage* image, MaskImage* core, double fraction,
  double growth, double& lumen, double& background, const FloatImage* vesselness = nullptr);

/// The lumen level for a sub-voxel wall: the intensity, blurred by half a voxel, scaled to 0 at
/// the background around the vessel (a shell 2-4 voxels outside the label, else `background`)
/// and 1 at `lumen`, in the label's boundary band; 1 deeper inside, 0 beyond. `label` covers the
/// local box, the result this process's slab.
FloatImage::Pointer LumenLevel(
  const Spread& spread, FloatImage* image, MaskImage* label, double lumen, double background);

/// How far the voxels of `label` (over the local box) stand out from the rest of the image: the
/// difference of the two medians over the rest's robust standard deviation (1.4826 times its
/// median absolute deviation), from strided samples; positive when the label is brighter. A
/// vessel in an angiogram stands out by several; a "vessel" found in noise by about one.
double ContrastToNoise(const Spread& spread, FloatImage* image, MaskImage* label);

/// Binary holes filled: the background voxels (of `label`, over this process's slab) that no
/// face-connected path of background joins to the image's border (ITK's BinaryFillhole).
void FillHoles(const Spread& spread, MaskImage* label);

/// The one-process forms, on a whole image.
MaskImage::Pointer GrowToLumenEdge(FloatImage* image, MaskImage* core, double fraction, double growth,
  double& lumen, double& background, const FloatImage* vesselness = nullptr);
FloatImage::Pointer LumenLevel(FloatImage* image, MaskImage* label, double lumen, double background);
} // namespace mrnav

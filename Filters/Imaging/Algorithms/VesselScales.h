// SPDX-License-Identifier: BSD-3-Clause
// MRNav imaging algorithms (ITK only, no VTK): what the Vessel Segmentation reads off an image
// before it measures anything — whether the image is already a label (two values: a binary
// segmentation, e.g. a TOF-MRA's vessel label), and, for a grey angiogram, the vesselness scales
// that cover the vessels present, so that neither has to be told by hand.
#pragma once

#include "LumenSegmentation.h"

#include <cstddef>

namespace mrnav
{
/// The two values of an image that holds exactly two (a label), from every process's slab.
struct TwoValues
{
  bool IsLabel = false;
  double Low = 0.0, High = 0.0;
};
TwoValues SpreadTwoValues(const Spread& spread, const FloatImage* image);

/// The automatic scales stay within these: the smallest 1.5 voxels (a narrower vessel has no
/// Hessian to speak of), steps at most a factor of two apart, and at most this many of them (each
/// is a Hessian of the whole image: the cost bound).
constexpr double SmallestScaleInVoxels = 1.5;
constexpr int MostAutomaticScales = 6;
/// The largest scale is this fraction of the largest lumen radius found: the vesselness of a
/// wide lumen needs no scale near its radius (the growth to the edge finds the wall), and larger
/// scales merge it with bright neighbours (on aorta.mha the lumen's radius grows by 12 % at a half
/// and by 18 % at the whole radius; 2 % at a third, measured against VMTK's lines).
constexpr double LargestScaleFraction = 1.0 / 3.0;
/// The automatic range always holds the fixed default's (mm, the filter's SigmaMinimum and
/// SigmaMaximum): it only widens it where the image asks for it. On the helix and bend families a
/// largest scale under 1.6 radii loses a few per cent of a 2.5-voxel radius, which the fixed
/// default's 3 mm keeps.
constexpr double FixedScales[2] = { 1.0, 3.0 };
/// The estimate works on a copy of the image decimated to at most this many voxels (the largest
/// radius is read to within the copy's voxel, which a scale a factor of two wide does not miss).
constexpr std::size_t ScaleEstimateVoxels = 2000000;

/// What the estimate found: the largest lumen radius (mm) of the vessel holding the seed point
/// (else of the largest bright structure), and the scales chosen from it.
struct VesselScaleEstimate
{
  double LargestRadius = 0.0;
  double SigmaMinimum = 0.0, SigmaMaximum = 0.0;
  int NumberOfSigmaSteps = 1;
};

/// Estimates the lumen radii present: the image decimated to ScaleEstimateVoxels and gathered on
/// every process alike; the voxels beyond the level EdgeFraction of the way from the image's
/// median to the seed's neighbourhood (without a seed: to its 99.9th percentile, the brightest
/// structures), their component holding the seed (else the largest); a LargestScaleFraction of
/// its largest inscribed radius is the largest scale, SmallestScaleInVoxels voxels the smallest,
/// the fixed default's FixedScales always within; the radius is read at most a quarter of the image's
/// narrowest extent. Throws
/// std::invalid_argument when nothing stands out of the image.
VesselScaleEstimate EstimateVesselScales(
  const Spread& spread, FloatImage* image, const SegmentationOptions& options);
} // namespace mrnav

// SPDX-License-Identifier: BSD-3-Clause
// MRNav imaging algorithms (ITK only, no VTK; outside the numerical core, which has neither):
// the lumen wall around a centerline point, to a fraction of a voxel.
//
// The lumen level is the image's intensity scaled so that the background's median is 0 and
// the lumen's is 1 (Vessel Segmentation writes it as LumenLevel); the wall is where it crosses
// the edge fraction (0.5: the half-maximum edge). From a point on the centerline, rays in the
// plane normal to the tangent find that crossing by trilinear interpolation. The point is moved
// to the centre of the crossings (the first Fourier mode of the ray lengths is the offset of a
// circle's centre), and the radius is the shortest ray from there: the inscribed radius of the
// cross-section, not a voxel centre's distance (biased low by the noise of 32 rays: 1-3 % at a
// contrast-to-noise of 9, 5-8 % on 0.8 mm voxels at 4.5).
#pragma once

#include "itkImage.h"

#include <array>

namespace mrnav
{
using LevelImage = itk::Image<float, 3>;

struct WallOptions
{
  double Edge = 0.5;         ///< the level of the wall
  int Rays = 32;             ///< in the normal plane, evenly spread
  int CentringPasses = 3;    ///< moves to the centre of the crossings
  double MaximumRadius = 20; ///< mm: a ray that finds no wall within this stops here
  double RoundSection = 0.2; ///< centred only where the rays' |a2| / a0 stays below this
};

struct WallProfile
{
  std::array<double, 3> Centre; ///< mm, physical
  double Radius = 0.0;          ///< mm, the inscribed radius: the shortest ray
  double MeanRadius = 0.0;      ///< mm, the mean ray
  bool Found = false;           ///< false: the point is not inside a lumen (level below the edge)
};

/// The wall around `point` (mm) on the plane normal to `tangent` (any length).
WallProfile ProfileWall(const LevelImage* level, const std::array<double, 3>& point,
  const std::array<double, 3>& tangent, const WallOptions& options);

} // namespace mrnav

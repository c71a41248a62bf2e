// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: a synthetic angiogram of known geometry (VTK-free).
//
// A vessel tree of straight segments in a box: a trunk along x through the middle (radius 4 mm
// at the default size), forking at 40 % into two branches towards opposite corners (2.5 and
// 1.5 mm), drawn as a bright lumen (1000) on a dark background (100) with a one-voxel
// partial-volume ramp at the wall and Gaussian noise — the image half of the chain can be tried
// and timed on it without data.
#pragma once

#include <array>
#include <vector>

namespace mrnav
{

struct SyntheticAngiogramOptions
{
  std::array<int, 3> Dimensions{ 128, 96, 64 };
  double Spacing = 0.4;     ///< mm, isotropic
  double RadiusScale = 1.0; ///< multiplies the radii 4, 2.5 and 1.5 mm
  double Noise = 50.0;      ///< standard deviation of the added Gaussian noise
  unsigned Seed = 1;
};

struct VesselSegment
{
  std::array<double, 3> Start, End; ///< mm, from the origin (0, 0, 0) at the first voxel
  double Radius;                    ///< mm
};

/// The tree's segments for these options: trunk, first branch, second branch.
std::vector<VesselSegment> SyntheticVesselTree(const SyntheticAngiogramOptions& options);

/// The intensities, x fastest. Throws std::invalid_argument for fewer than 8 voxels along an
/// axis, more than MaximumSyntheticVoxels, a spacing or radius scale that is not finite and
/// positive, or a negative or infinite noise.
std::vector<float> MakeSyntheticAngiogram(const SyntheticAngiogramOptions& options);

/// The part `extent` (first and last voxel along x, y, z, within the image) of the same image:
/// each voxel's noise is drawn from its own index and the seed, so a part is the whole image's.
std::vector<float> MakeSyntheticAngiogram(
  const SyntheticAngiogramOptions& options, const std::array<int, 6>& extent);

constexpr double MaximumSyntheticVoxels = 4e8;

} // namespace mrnav

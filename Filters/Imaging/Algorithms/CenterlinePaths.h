// SPDX-License-Identifier: BSD-3-Clause
// MRNav imaging algorithms (ITK only, no VTK; outside the numerical core, which has neither):
// the centerline of a lumen label as Centerline Extraction computes it — a fast-marching front
// from the source at a speed that grows with the distance to the wall, steepest descent from
// each target back to it, automatic ends moved in from the vessels' tips, and each voxel-path
// point centred across the vessel.
#pragma once

#include "itkDanielssonDistanceMapImageFilter.h"
#include "itkImage.h"

#include <array>
#include <functional>
#include <vector>

namespace mrnav
{
using FloatImage = itk::Image<float, 3>;
using MaskImage = itk::Image<unsigned char, 3>;
using Index = FloatImage::IndexType;
/// Danielsson's vector map: per voxel, the offset to the nearest background voxel.
using OffsetImage = itk::DanielssonDistanceMapImageFilter<MaskImage, FloatImage>::VectorImageType;

/// The lumen voxel (distance > 0) nearest a physical point (mm); throws std::invalid_argument,
/// naming `what`, when it is more than 10 voxels away.
Index Snap(const FloatImage* distance, const double point[3], const char* what);

/// Arrival times of a front from `source` at the given speed (0: never reached).
FloatImage::Pointer March(const FloatImage* speed, const Index& source);

/// The reached lumen voxel farthest (in arrival time) from the front's source.
Index Farthest(const FloatImage* time, const FloatImage* distance);

/// What makes an end of the tree an outlet (Outlets).
struct OutletOptions
{
  double MinimumBranchLength = 5.0; ///< mm of the branch beyond the lumen the other lines claim
  double MinimumBranchRadius = 0.0; ///< mm: the branch's median distance to the wall
  std::size_t MaximumOutlets = 1000;
};

/// What Outlets found: the ends, farthest first (the first, when long and wide enough, is
/// Farthest's), and how many ends it passed over as too short or too narrow.
struct OutletSearch
{
  std::vector<Index> Ends;
  /// mm: the largest distance to the wall along each end's own branch (its descent until it meets
  /// the lumen the lines found before claim; the first end's runs back to the source)
  std::vector<double> Radii;
  std::size_t Rejected = 0;
  bool Truncated = false; ///< MaximumOutlets reached with ends left
};

/// Every end of the tree the front from the source reached, as VMTK's network extraction finds
/// them: the farthest reached voxel (in arrival time) first; then, again and again, the farthest
/// voxel outside the lumen the lines so far claim — each line point's inscribed sphere enlarged
/// by ClaimFactor, so the wall and the bulges beside a line are its own. An end is kept when its
/// descent runs at least MinimumBranchLength outside the claimed lumen with a median distance to
/// the wall of at least MinimumBranchRadius, and, off a line already found, is twice as long as it
/// is wide (BranchAspect: a bulge of the wall is not a branch); a kept or a passed-over branch is
/// claimed alike.
OutletSearch Outlets(const FloatImage* time, const FloatImage* distance, const OutletOptions& options);

/// The tree's inlet, where the lines start without a source point: the end whose own branch is
/// the widest (Outlets' Radii), since an artery is wider than each of its daughters and a
/// catheter enters the root; of the outlets of the fronts (at `speed`) from the widest voxel and
/// from the end farthest from it. A vessel without branches starts at the end of its wider half.
Index Inlet(
  const FloatImage* speed, const Index& deepest, const FloatImage* distance, const OutletOptions& options);

/// Steepest descent on the arrival time from `target` to the source (time 0), over 26
/// neighbours; throws std::invalid_argument when the target is not reached or the descent stops.
std::vector<Index> Descend(const FloatImage* time, const Index& target);

/// Automatic ends (`start`, `end`) step in from a vessel's tip past the points within a voxel of
/// the background, within half the local radius (over four radii from the tip) of the wall, or
/// still climbing the tip's cap.
void TrimAutomaticEnds(std::vector<Index>& path, const FloatImage* distance, bool start, bool end);

/// The distance (mm) from a physical point to the nearest background voxel's centre.
double BackgroundDistance(const OffsetImage* toBackground, const FloatImage::PointType& point);

/// Each voxel-path point moved up the trilinear distance map within the plane normal to the
/// path, by at most one voxel: physical points (mm).
std::vector<std::array<double, 3>> Centre(const FloatImage* distance, const std::vector<Index>& path);

/// What Centerline Extraction's properties choose.
struct ExtractionOptions
{
  double CostPower = 2.0;      ///< the front's speed is (D / Dmax)^CostPower inside the lumen
  bool UseSourcePoint = false; ///< else the source is the tree's Inlet
  std::array<double, 3> SourcePoint{ 0.0, 0.0, 0.0 };
  std::vector<std::array<double, 3>> TargetPoints; ///< none: every outlet (Outlets)
  OutletOptions Outlets;
  double Edge = 0.5; ///< the lumen level's edge fraction, when a level is given
};

/// One centerline, source to target: physical points (mm), the lumen radius at each, its length.
struct ExtractedLine
{
  std::vector<std::array<double, 3>> Points;
  std::vector<double> Radii;
  double Length = 0.0;
};

struct Extraction
{
  std::vector<ExtractedLine> Lines;
  std::size_t OutletsPassedOver = 0; ///< ends Outlets found too short or too narrow
  bool Truncated = false;            ///< more outlets than Outlets.MaximumOutlets
};

/// The centerlines of a lumen label (1 lumen, 0 background, with the image's geometry): the
/// distance to the wall, the front from the source, a descent from each target or outlet,
/// trimmed and centred, with the radius to the nearest background voxel's centre less half a
/// voxel — or, given the segmentation's lumen level (null: none), to the wall found on it to a
/// fraction of a voxel (LumenWall.h). `progress` gets the fraction done; returning false stops
/// the extraction with itk::ProcessAborted. Bad points and a tree without an outlet throw
/// std::invalid_argument with the sentence to show.
Extraction ExtractCenterlines(const MaskImage* lumen, const FloatImage* level,
  const ExtractionOptions& options, const std::function<bool(double)>& progress = {});

} // namespace mrnav

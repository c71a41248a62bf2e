// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: centerlines split into branches at their bifurcations, as VMTK's
// vmtkbranchextractor does (VTK-free).
//
// Lines from one source to several targets share the trunk. Along each line, the part within
// SharedTolerance of another line is shared with it; from where it leaves the other line
// (divergence) to where it leaves the other's lumen (its distance to the other line exceeds its
// own radius) is the bifurcation, blanked as VMTK blanks it; beyond is the line's own branch.
// Each line is cut into tracts at these points. Tracts share a group when the same lines run
// through them (in a tree the set of lines through a segment names it): the shared trunk is one
// group, each bifurcation one blanked group, each branch one group.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace mrnav
{

struct BranchLine
{
  const double* Points = nullptr; ///< x, y, z triples (mm)
  const double* Radius = nullptr; ///< per point (mm); null: the bifurcation ends at the divergence
  std::size_t Count = 0;
};

struct Tract
{
  std::size_t Line = 0;            ///< the input line (VMTK's CenterlineIds)
  std::size_t First = 0, Last = 0; ///< its points, inclusive (consecutive tracts share one)
  int TractId = 0;                 ///< index along the line
  int GroupId = 0;                 ///< the same for the tracts of every line through a segment
  bool Blanked = false;            ///< a bifurcation (VMTK's Blanking)
};

struct Bifurcation
{
  std::array<double, 3> Point; ///< where it begins (mm)
  int GroupId = 0;             ///< its blanked group
};

struct BranchSplit
{
  std::vector<Tract> Tracts;             ///< line by line, in order along each
  std::vector<Bifurcation> Bifurcations; ///< one per blanked group
};

/// Throws std::invalid_argument for a line of fewer than two points or a tolerance that is not
/// finite and >= 0.
BranchSplit SplitBranches(const std::vector<BranchLine>& lines, double sharedTolerance);

/// The share of the inlet's flow at every point of every line of a tree whose lines leave one
/// source (Murray, Proc. Natl Acad. Sci. 12 (1926) 207: where a vessel divides, its flow divides
/// as the cubes of the daughters' radii). Each branch group carries one share, from its median
/// radius; the trunk carries 1; across a bifurcation the share runs linearly from the parent's
/// to the daughter's. Within a branch the flow is conserved, so a stenosis speeds it up. Lines
/// line by line, point by point. Throws as SplitBranches does, and for a line without radii.
std::vector<std::vector<double>> MurrayFlowShares(
  const std::vector<BranchLine>& lines, double sharedTolerance);

} // namespace mrnav

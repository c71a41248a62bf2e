// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: the virtual-fixture corridor around a centerline (VTK-free, mm).
//
// The corridor radius at a point is lumen radius - sphere radius - safety margin: where it is
// below zero the sphere cannot pass. As an implicit function the corridor is VMTK's
// vtkvmtkPolyBallLine: the least "power distance" |x - c|^2 - r^2 over the spheres swept along
// each segment (centre and radius interpolated together, the minimising sphere chosen by the
// projection in (x, y, z, r) with the metric +,+,+,-), negative inside, in mm^2.
#pragma once

#include <array>
#include <cstddef>
#include <vector>

namespace mrnav
{

/// How far from the axis the sphere's centre may go (in the radii's unit): the lumen radius less
/// the sphere's, where the sphere touches the wall.
inline double LumenLimit(double lumenRadius, double sphereRadius)
{
  return lumenRadius - sphereRadius;
}

/// Corridor radius (mm) for a lumen radius; negative where the sphere does not fit.
inline double CorridorRadius(double lumenRadius, double sphereRadius, double safetyMargin)
{
  return LumenLimit(lumenRadius, sphereRadius) - safetyMargin;
}

/// The tube function of polylines (each a list of points with a radius), VMTK's PolyBallLine.
/// The segments are kept in a bounding-volume tree: a box of the segments' points and their
/// largest radius R bound every power distance of its segments from below by
/// dist(x, box)^2 - R^2, so Evaluate visits the few segments near x, and its value is exactly the
/// minimum over all of them (the same as the scan VMTK does).
class TubeFunction
{
public:
  /// Adds one polyline: xyz (3 n values, mm) and radius (n values, mm).
  void AddLine(const double* xyz, const double* radius, std::size_t n);
  /// f(x) = min over segments of |x - c(t)|^2 - r(t)^2 (mm^2); negative inside the tube.
  double Evaluate(const double* x) const;
  /// The same by visiting every segment (the reference the tree is tested against).
  double EvaluateByScan(const double* x) const;
  /// Samples f on a grid (x fastest), writing dims[0] dims[1] dims[2] values.
  void Sample(const double origin[3], const double spacing[3], const int dims[3], double* values) const;
  bool Empty() const { return this->Segments.empty(); }

private:
  struct Segment
  {
    std::array<double, 3> P0, Edge;
    double R0, DeltaR, Denominator; ///< |edge|^2 - DeltaR^2
  };
  struct Node
  {
    std::array<double, 3> Low, High; ///< the box of its segments' points
    double LargestRadius = 0.0;
    std::size_t Begin = 0, End = 0;  ///< its segments (a leaf), or
    std::size_t Left = 0, Right = 0; ///< its children (Left > 0)
  };
  double PowerDistance(const Segment& s, const double* x) const;
  /// Builds the tree over Segments[begin, end); returns its node.
  std::size_t Build(std::size_t begin, std::size_t end);
  double Evaluate(const double* x, double best) const;
  std::vector<Segment> Segments;
  std::vector<Node> Tree; ///< node 0 the root
};

} // namespace mrnav

// SPDX-License-Identifier: BSD-3-Clause
#include "VirtualFixture.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrnav
{
namespace
{
constexpr double Tolerance = 1e-12; // as VMTK's VTK_VMTK_DOUBLE_TOL
}

void TubeFunction::AddLine(const double* xyz, const double* radius, std::size_t n)
{
  for (std::size_t i = 0; i + 1 < n; ++i)
  {
    Segment s;
    double edge2 = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      s.P0[c] = xyz[3 * i + c];
      s.Edge[c] = xyz[3 * (i + 1) + c] - xyz[3 * i + c];
      edge2 += s.Edge[c] * s.Edge[c];
    }
    s.R0 = radius[i];
    s.DeltaR = radius[i + 1] - radius[i];
    s.Denominator = edge2 - s.DeltaR * s.DeltaR;
    if (std::abs(s.Denominator) >= Tolerance) // degenerate segments are skipped, as in VMTK
    {
      this->Segments.push_back(s);
    }
  }
  this->Tree.clear();
  if (!this->Segments.empty())
  {
    this->Build(0, this->Segments.size());
  }
}

double TubeFunction::PowerDistance(const Segment& s, const double* x) const
{
  const double d[3] = { x[0] - s.P0[0], x[1] - s.P0[1], x[2] - s.P0[2] };
  // The sphere of the segment with the least power distance to x.
  double t = (s.Edge[0] * d[0] + s.Edge[1] * d[1] + s.Edge[2] * d[2] + s.DeltaR * s.R0) / s.Denominator;
  t = t < Tolerance ? 0.0 : (1.0 - t < Tolerance ? 1.0 : t);
  const double r = s.R0 + t * s.DeltaR;
  double distance2 = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    const double e = d[c] - t * s.Edge[c];
    distance2 += e * e;
  }
  return distance2 - r * r;
}

double TubeFunction::EvaluateByScan(const double* x) const
{
  double best = std::numeric_limits<double>::max();
  for (const Segment& s : this->Segments)
  {
    best = std::min(best, this->PowerDistance(s, x));
  }
  return best;
}

std::size_t TubeFunction::Build(std::size_t begin, std::size_t end)
{
  const std::size_t index = this->Tree.size();
  this->Tree.emplace_back();
  Node node;
  node.Low.fill(std::numeric_limits<double>::max());
  node.High.fill(-std::numeric_limits<double>::max());
  for (std::size_t i = begin; i < end; ++i)
  {
    const Segment& s = this->Segments[i];
    for (int c = 0; c < 3; ++c)
    {
      node.Low[c] = std::min({ node.Low[c], s.P0[c], s.P0[c] + s.Edge[c] });
      node.High[c] = std::max({ node.High[c], s.P0[c], s.P0[c] + s.Edge[c] });
    }
    node.LargestRadius = std::max({ node.LargestRadius, std::abs(s.R0), std::abs(s.R0 + s.DeltaR) });
  }
  node.Begin = begin;
  node.End = end;
  if (end - begin > 8)
  {
    // Split at the median of the segments' midpoints along the box's longest side.
    int axis = 0;
    for (int c = 1; c < 3; ++c)
    {
      axis = node.High[c] - node.Low[c] > node.High[axis] - node.Low[axis] ? c : axis;
    }
    const std::size_t middle = begin + (end - begin) / 2;
    std::nth_element(this->Segments.begin() + begin, this->Segments.begin() + middle,
      this->Segments.begin() + end,
      [axis](const Segment& a, const Segment& b)
      { return 2.0 * a.P0[axis] + a.Edge[axis] < 2.0 * b.P0[axis] + b.Edge[axis]; });
    node.Left = this->Build(begin, middle);
    node.Right = this->Build(middle, end);
  }
  this->Tree[index] = node;
  return index;
}

double TubeFunction::Evaluate(const double* x, double best) const
{
  // Depth first, nearer child first, skipping every box whose bound cannot beat the best.
  auto bound = [&](const Node& n)
  {
    double d2 = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      const double e = std::max({ n.Low[c] - x[c], 0.0, x[c] - n.High[c] });
      d2 += e * e;
    }
    return d2 - n.LargestRadius * n.LargestRadius;
  };
  std::size_t stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& n = this->Tree[stack[--top]];
    if (!(bound(n) < best))
    {
      continue;
    }
    if (n.Left == 0)
    {
      for (std::size_t i = n.Begin; i < n.End; ++i)
      {
        best = std::min(best, this->PowerDistance(this->Segments[i], x));
      }
      continue;
    }
    const bool leftFirst = bound(this->Tree[n.Left]) < bound(this->Tree[n.Right]);
    stack[top++] = leftFirst ? n.Right : n.Left;
    stack[top++] = leftFirst ? n.Left : n.Right;
  }
  return best;
}

double TubeFunction::Evaluate(const double* x) const
{
  return this->Tree.empty() ? std::numeric_limits<double>::max()
                            : this->Evaluate(x, std::numeric_limits<double>::max());
}

void TubeFunction::Sample(
  const double origin[3], const double spacing[3], const int dims[3], double* values) const
{
  std::size_t index = 0;
  for (int k = 0; k < dims[2]; ++k)
  {
    for (int j = 0; j < dims[1]; ++j)
    {
      for (int i = 0; i < dims[0]; ++i, ++index)
      {
        const double x[3] = { origin[0] + i * spacing[0], origin[1] + j * spacing[1],
          origin[2] + k * spacing[2] };
        values[index] = this->Evaluate(x);
      }
    }
  }
}

} // namespace mrnav

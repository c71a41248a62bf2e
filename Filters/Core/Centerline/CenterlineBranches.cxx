// SPDX-License-Identifier: BSD-3-Clause
#include "CenterlineBranches.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

namespace mrnav
{
namespace
{
// Distance (mm) from p to the polyline.
double DistanceToLine(const double* p, const BranchLine& line)
{
  double best = 1e300;
  for (std::size_t k = 0; k + 1 < line.Count; ++k)
  {
    const double* a = line.Points + 3 * k;
    const double* b = a + 3;
    double ab[3], ap[3], t = 0.0, length2 = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      ab[c] = b[c] - a[c];
      ap[c] = p[c] - a[c];
      t += ab[c] * ap[c];
      length2 += ab[c] * ab[c];
    }
    t = length2 > 0.0 ? std::clamp(t / length2, 0.0, 1.0) : 0.0;
    double d2 = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      d2 += (ap[c] - t * ab[c]) * (ap[c] - t * ab[c]);
    }
    best = std::min(best, d2);
  }
  return std::sqrt(best);
}

// Along `line`, relative to `other`: the end of the shared part (exclusive: the first point
// that is not shared, 0 when the lines do not start together) and of the bifurcation.
std::pair<std::size_t, std::size_t> Divergence(
  const BranchLine& line, const BranchLine& other, double tolerance)
{
  std::size_t k = 0;
  while (k < line.Count && DistanceToLine(line.Points + 3 * k, other) <= tolerance)
  {
    ++k;
  }
  if (k == 0 || k == line.Count)
  {
    return { k, k }; // nothing shared, or all of it (a line that ends on another)
  }
  std::size_t exit = k;
  while (
    line.Radius && exit < line.Count && DistanceToLine(line.Points + 3 * exit, other) <= line.Radius[exit])
  {
    ++exit;
  }
  return { k, exit };
}
} // namespace

BranchSplit SplitBranches(const std::vector<BranchLine>& lines, double sharedTolerance)
{
  if (!(sharedTolerance >= 0.0) || !std::isfinite(sharedTolerance))
  {
    throw std::invalid_argument("SharedTolerance must be a finite distance >= 0 mm.");
  }
  for (std::size_t i = 0; i < lines.size(); ++i)
  {
    if (lines[i].Count < 2)
    {
      throw std::invalid_argument(
        "line " + std::to_string(i) + " has fewer than two points; give polylines.");
    }
  }
  const std::size_t n = lines.size();
  // shared[i][j], exit[i][j]: along line i, the ends of its shared part with j and of their bifurcation.
  std::vector<std::vector<std::size_t>> shared(n, std::vector<std::size_t>(n, 0)), exits = shared;
  for (std::size_t i = 0; i < n; ++i)
  {
    for (std::size_t j = 0; j < n; ++j)
    {
      if (i != j)
      {
        std::tie(shared[i][j], exits[i][j]) = Divergence(lines[i], lines[j], sharedTolerance);
      }
    }
  }

  BranchSplit split;
  std::map<std::pair<std::vector<std::size_t>, bool>, int> groups;
  for (std::size_t i = 0; i < n; ++i)
  {
    const std::size_t last = lines[i].Count - 1;
    std::vector<std::size_t> cuts{ 0, last };
    for (std::size_t j = 0; j < n; ++j)
    {
      for (std::size_t cut : { shared[i][j], exits[i][j] })
      {
        if (i != j && cut > 0 && cut < last)
        {
          cuts.push_back(cut - (cut == shared[i][j] ? 1 : 0)); // the last shared point ends the trunk
        }
      }
    }
    std::sort(cuts.begin(), cuts.end());
    cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
    for (std::size_t t = 0; t + 1 < cuts.size(); ++t)
    {
      Tract tract;
      tract.Line = i;
      tract.First = cuts[t];
      tract.Last = cuts[t + 1];
      tract.TractId = static_cast<int>(t);
      // The lines through this tract: those it is shared with, or in bifurcation with.
      const std::size_t middle = tract.First + 1; // every point after First lies in the tract
      std::vector<std::size_t> through{ i };
      for (std::size_t j = 0; j < n; ++j)
      {
        if (j != i && middle < exits[i][j])
        {
          through.push_back(j);
          tract.Blanked = tract.Blanked || middle >= shared[i][j];
        }
      }
      std::sort(through.begin(), through.end());
      const auto key = std::make_pair(through, tract.Blanked);
      const auto found = groups.find(key);
      if (found == groups.end())
      {
        tract.GroupId = static_cast<int>(groups.size());
        groups.emplace(key, tract.GroupId);
        if (tract.Blanked)
        {
          const double* p = lines[i].Points + 3 * tract.First;
          split.Bifurcations.push_back({ { p[0], p[1], p[2] }, tract.GroupId });
        }
      }
      else
      {
        tract.GroupId = found->second;
      }
      split.Tracts.push_back(tract);
    }
  }
  return split;
}

} // namespace mrnav

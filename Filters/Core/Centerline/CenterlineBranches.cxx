// SPDX-License-Identifier: BSD-3-Clause
#include "CenterlineBranches.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>

namespace mrnav
{
namespace
{
// Squared distance (mm^2) from p to segment k of the polyline.
double SegmentDistance2(const double* p, const BranchLine& line, std::size_t k)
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
  return d2;
}

// Whether p lies within `limit` (mm) of the polyline. The segments are tried outwards from
// `hint`, the last one found near, which is updated: consecutive points of a shared course find
// theirs at once, and only a point that is not near scans every segment.
bool Near(const double* p, const BranchLine& line, double limit, std::size_t& hint)
{
  const std::size_t segments = line.Count - 1;
  hint = std::min(hint, segments - 1);
  auto near = [&](std::size_t k)
  {
    const bool found = std::sqrt(SegmentDistance2(p, line, k)) <= limit;
    hint = found ? k : hint;
    return found;
  };
  if (near(hint))
  {
    return true;
  }
  for (std::size_t step = 1; hint + step < segments || step <= hint; ++step)
  {
    if ((hint + step < segments && near(hint + step)) || (step <= hint && near(hint - step)))
    {
      return true;
    }
  }
  return false;
}

// Along `line`, relative to `other`: the end of the shared part (exclusive: the first point
// that is not shared, 0 when the lines do not start together) and of the bifurcation.
std::pair<std::size_t, std::size_t> Divergence(
  const BranchLine& line, const BranchLine& other, double tolerance)
{
  std::size_t k = 0, hint = 0;
  while (k < line.Count && Near(line.Points + 3 * k, other, tolerance, hint))
  {
    ++k;
  }
  if (k == 0 || k == line.Count)
  {
    return { k, k }; // nothing shared, or all of it (a line that ends on another)
  }
  std::size_t exit = k;
  while (line.Radius && exit < line.Count && Near(line.Points + 3 * exit, other, line.Radius[exit], hint))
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

std::vector<std::vector<double>> MurrayFlowShares(
  const std::vector<BranchLine>& lines, double sharedTolerance)
{
  for (std::size_t i = 0; i < lines.size(); ++i)
  {
    if (!lines[i].Radius)
    {
      throw std::invalid_argument("line " + std::to_string(i) +
        " has no radius: the flow divides as the cubes of the branches' radii, so give the lumen radius.");
    }
  }
  const BranchSplit split = SplitBranches(lines, sharedTolerance);
  // Each branch group's radius, the median along its first tract; each line's groups in order.
  std::map<int, double> cube;
  std::vector<std::vector<const Tract*>> along(lines.size());
  for (const Tract& t : split.Tracts)
  {
    along[t.Line].push_back(&t);
    if (!t.Blanked && !cube.count(t.GroupId))
    {
      std::vector<double> r(lines[t.Line].Radius + t.First, lines[t.Line].Radius + t.Last + 1);
      std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
      cube[t.GroupId] = std::pow(r[r.size() / 2], 3);
    }
  }
  // A branch's daughters: the branches that follow it, past a bifurcation, on any line through it.
  std::map<int, std::set<int>> daughters;
  for (const auto& tracts : along)
  {
    int parent = -1;
    for (const Tract* t : tracts)
    {
      if (!t->Blanked)
      {
        if (parent >= 0 && parent != t->GroupId)
        {
          daughters[parent].insert(t->GroupId);
        }
        parent = t->GroupId;
      }
    }
  }
  std::vector<std::vector<double>> shares(lines.size());
  for (std::size_t i = 0; i < lines.size(); ++i)
  {
    std::vector<double>& share = shares[i];
    share.assign(lines[i].Count, 1.0);
    double parentShare = 1.0;
    int parent = -1;
    std::size_t rampFrom = 0; // the first point of a bifurcation since the parent branch
    bool inBifurcation = false;
    for (const Tract* t : along[i])
    {
      if (t->Blanked)
      {
        rampFrom = inBifurcation ? rampFrom : t->First;
        inBifurcation = true;
        std::fill(share.begin() + t->First, share.begin() + t->Last + 1, parentShare);
        continue;
      }
      double own = parentShare;
      if (parent >= 0 && parent != t->GroupId)
      {
        double sum = 0.0;
        for (int d : daughters[parent])
        {
          sum += cube[d];
        }
        own = sum > 0.0 ? parentShare * cube[t->GroupId] / sum : parentShare;
      }
      if (inBifurcation) // from the parent's share to the daughter's across the bifurcation
      {
        const std::size_t span = std::max<std::size_t>(1, t->First - rampFrom);
        for (std::size_t k = rampFrom; k <= t->First; ++k)
        {
          share[k] = parentShare + (own - parentShare) * double(k - rampFrom) / double(span);
        }
      }
      std::fill(share.begin() + t->First, share.begin() + t->Last + 1, own);
      parentShare = own;
      parent = t->GroupId;
      inBifurcation = false;
    }
  }
  return shares;
}

} // namespace mrnav

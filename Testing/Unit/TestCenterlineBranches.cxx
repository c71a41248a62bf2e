// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the branch split: lines sharing a trunk are cut where they part, into VMTK's
// groups (one trunk, one blanked bifurcation, a branch each), also for nested bifurcations.
#include "CenterlineBranches.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

namespace
{
// Along x from 0 to `fork` (0.5 mm steps), then 10 mm off at 45 degrees towards +y (sign 1) or
// -y (sign -1), radius 1 mm.
struct Line
{
  std::vector<double> Points, Radius;
  Line(double fork, double sign, double end = 20.0)
  {
    for (double x = 0.0; x <= fork + 1e-9; x += 0.5)
    {
      Points.insert(Points.end(), { x, 0.0, 0.0 });
    }
    for (double t = 0.5; t <= end - fork; t += 0.5)
    {
      Points.insert(Points.end(), { fork + t * std::sqrt(0.5), sign * t * std::sqrt(0.5), 0.0 });
    }
    Radius.assign(Points.size() / 3, 1.0);
  }
  mrnav::BranchLine View() const { return { Points.data(), Radius.data(), Radius.size() }; }
};

std::vector<const mrnav::Tract*> Of(const mrnav::BranchSplit& split, std::size_t line)
{
  std::vector<const mrnav::Tract*> tracts;
  for (const auto& t : split.Tracts)
  {
    if (t.Line == line)
    {
      tracts.push_back(&t);
    }
  }
  return tracts;
}
} // namespace

TEST(CenterlineBranches, OneBifurcation)
{
  const Line up(10.0, 1.0), down(10.0, -1.0);
  const auto split = mrnav::SplitBranches({ up.View(), down.View() }, 0.01);
  const auto a = Of(split, 0), b = Of(split, 1);
  ASSERT_EQ(a.size(), 3u);
  ASSERT_EQ(b.size(), 3u);
  // trunk, bifurcation, branch; the trunk ends at the fork (x = 10, point 20)
  EXPECT_EQ(a[0]->First, 0u);
  EXPECT_EQ(a[0]->Last, 20u);
  EXPECT_FALSE(a[0]->Blanked);
  EXPECT_TRUE(a[1]->Blanked);
  EXPECT_FALSE(a[2]->Blanked);
  EXPECT_EQ(a[0]->GroupId, b[0]->GroupId);
  EXPECT_EQ(a[1]->GroupId, b[1]->GroupId);
  EXPECT_NE(a[2]->GroupId, b[2]->GroupId);
  for (std::size_t t = 0; t < 3; ++t)
  {
    EXPECT_EQ(a[t]->TractId, static_cast<int>(t));
  }
  // The bifurcation ends where the branches are a radius (1 mm) apart from each other: each is
  // then 1 mm from the other's axis, 1/sin(90 deg)... at t with t sqrt(2) >= 1, t = 1 mm.
  EXPECT_EQ(a[1]->Last - a[1]->First, 2u);
  ASSERT_EQ(split.Bifurcations.size(), 1u);
  EXPECT_NEAR(split.Bifurcations[0].Point[0], 10.0, 1e-12);
  EXPECT_EQ(split.Bifurcations[0].GroupId, a[1]->GroupId);
  std::set<int> groups;
  for (const auto& t : split.Tracts)
  {
    groups.insert(t.GroupId);
  }
  EXPECT_EQ(groups.size(), 4u); // trunk, bifurcation, two branches
}

TEST(CenterlineBranches, NestedBifurcationsAndASingleLine)
{
  // a and b part at x = 12; c leaves both at x = 6
  const Line a(12.0, 1.0), b(12.0, -1.0), c(6.0, -1.0);
  const auto split = mrnav::SplitBranches({ a.View(), b.View(), c.View() }, 0.01);
  std::set<int> groups, blanked;
  for (const auto& t : split.Tracts)
  {
    groups.insert(t.GroupId);
    if (t.Blanked)
    {
      blanked.insert(t.GroupId);
    }
  }
  // trunk (abc), bifurcation (abc), the segment a and b share, bifurcation (ab), three branches
  EXPECT_EQ(groups.size(), 7u);
  EXPECT_EQ(blanked.size(), 2u);
  EXPECT_EQ(split.Bifurcations.size(), 2u);
  EXPECT_EQ(Of(split, 0).size(), 5u);
  EXPECT_EQ(Of(split, 2).size(), 3u);
  EXPECT_EQ(Of(split, 0)[0]->GroupId, Of(split, 2)[0]->GroupId);
  EXPECT_EQ(Of(split, 0)[2]->GroupId, Of(split, 1)[2]->GroupId); // the a-b segment

  const auto alone = mrnav::SplitBranches({ a.View() }, 0.01);
  ASSERT_EQ(alone.Tracts.size(), 1u);
  EXPECT_EQ(alone.Tracts[0].Last, a.Radius.size() - 1);
  EXPECT_TRUE(alone.Bifurcations.empty());
}

TEST(CenterlineBranches, BadInput)
{
  const Line a(10.0, 1.0);
  const double point[3] = { 0, 0, 0 };
  EXPECT_THROW(mrnav::SplitBranches({ a.View(), { point, nullptr, 1 } }, 0.01), std::invalid_argument);
  EXPECT_THROW(mrnav::SplitBranches({ a.View() }, -1.0), std::invalid_argument);
  EXPECT_THROW(mrnav::SplitBranches({ a.View() }, NAN), std::invalid_argument);
}

TEST(CenterlineBranches, MurrayFlowShares)
{
  // A trunk of radius 2 parts at x = 10 into daughters of radius 1 (towards +y) and 1.5 (-y):
  // the flow divides as 1 : 3.375 (Murray), ramping across the bifurcation.
  Line up(10.0, 1.0), down(10.0, -1.0);
  for (Line* line : { &up, &down })
  {
    for (std::size_t k = 0; k < line->Radius.size(); ++k)
    {
      line->Radius[k] = k <= 20 ? 2.0 : (line == &up ? 1.0 : 1.5);
    }
  }
  const auto shares = mrnav::MurrayFlowShares({ up.View(), down.View() }, 0.01);
  ASSERT_EQ(shares.size(), 2u);
  const double small = 1.0 / (1.0 + 3.375), large = 3.375 / (1.0 + 3.375);
  EXPECT_DOUBLE_EQ(shares[0][0], 1.0);
  EXPECT_DOUBLE_EQ(shares[0][20], 1.0); // the fork
  EXPECT_DOUBLE_EQ(shares[0].back(), small);
  EXPECT_DOUBLE_EQ(shares[1].back(), large);
  for (std::size_t k = 0; k + 1 < shares[0].size(); ++k) // down from the trunk's to the daughter's
  {
    EXPECT_GE(shares[0][k], shares[0][k + 1]);
  }

  // Nested: a and b part at 12, c leaves both at 6, all of radius 1 but c of 0.5: c takes
  // 1/9 of the trunk's flow, a and b half each of the rest.
  Line a(12.0, 1.0), b(12.0, -1.0), c(6.0, -1.0);
  for (std::size_t k = 13; k < c.Radius.size(); ++k)
  {
    c.Radius[k] = 0.5;
  }
  const auto nested = mrnav::MurrayFlowShares({ a.View(), b.View(), c.View() }, 0.01);
  EXPECT_NEAR(nested[2].back(), 0.125 / 1.125, 1e-12);
  EXPECT_NEAR(nested[0].back(), 0.5 / 1.125, 1e-12);
  EXPECT_NEAR(nested[1].back(), 0.5 / 1.125, 1e-12);

  // One vessel carries all of it, a stenosis too; a line without radii is refused.
  Line alone(12.0, 1.0);
  alone.Radius[10] = 0.3;
  const auto single = mrnav::MurrayFlowShares({ alone.View() }, 0.01);
  for (double share : single[0])
  {
    EXPECT_EQ(share, 1.0);
  }
  EXPECT_THROW(
    mrnav::MurrayFlowShares({ { a.Points.data(), nullptr, a.Radius.size() } }, 0.01), std::invalid_argument);
}

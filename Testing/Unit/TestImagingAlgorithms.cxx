// SPDX-License-Identifier: BSD-3-Clause
// Unit tests of the imaging algorithms' path and segmentation steps on small synthetic images of a
// cylinder (radius 2 mm along x, 0.5 mm voxels): the front, the descent, the centring, the
// distance to the background, the growth to the half-maximum edge and the lumen level.
#include "CenterlinePaths.h"
#include "LumenSegmentation.h"

#include "itkDanielssonDistanceMapImageFilter.h"
#include "itkImageRegionIteratorWithIndex.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace
{
using mrnav::FloatImage;
using mrnav::MaskImage;

constexpr double Radius = 2.0, Spacing = 0.5;

double AxisDistance(const FloatImage::PointType& p)
{
  return std::hypot(p[1] - 6.0, p[2] - 6.0); // the axis: y = z = 6 mm
}

template <class ImageT>
typename ImageT::Pointer Grid()
{
  auto image = ImageT::New();
  typename ImageT::RegionType region;
  region.SetSize({ 60, 25, 25 });
  image->SetRegions(region);
  image->SetSpacing(Spacing);
  image->Allocate();
  return image;
}

// The angiogram: 1000 in the lumen, 100 outside, a one-voxel partial-volume ramp at the wall.
FloatImage::Pointer Angiogram(double radius = Radius)
{
  auto image = Grid<FloatImage>();
  for (itk::ImageRegionIteratorWithIndex<FloatImage> it(image, image->GetLargestPossibleRegion());
       !it.IsAtEnd(); ++it)
  {
    FloatImage::PointType p;
    image->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    const double lumen = std::clamp(0.5 - (AxisDistance(p) - radius) / Spacing, 0.0, 1.0);
    it.Set(static_cast<float>(100.0 + 900.0 * lumen));
  }
  return image;
}

// The voxels whose centre (mm) `inside` holds.
template <class Inside>
MaskImage::Pointer LabelWhere(const Inside& inside)
{
  auto label = Grid<MaskImage>();
  for (itk::ImageRegionIteratorWithIndex<MaskImage> it(label, label->GetLargestPossibleRegion());
       !it.IsAtEnd(); ++it)
  {
    MaskImage::PointType p;
    label->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    it.Set(inside(p));
  }
  return label;
}

// Voxels within `radius` of the axis, between x = 1 and 28 mm.
MaskImage::Pointer Label(double radius)
{
  return LabelWhere([radius](const MaskImage::PointType& p)
    { return AxisDistance(p) < radius && p[0] > 1.0 && p[0] < 28.0; });
}

// A label's voxels over those of the cylinder of `radius` between x = 1 and 28 mm.
double LumenVoxels(const MaskImage* label, double radius)
{
  std::size_t voxels = 0;
  for (itk::ImageRegionConstIteratorWithIndex<MaskImage> it(label, label->GetLargestPossibleRegion());
       !it.IsAtEnd(); ++it)
  {
    voxels += it.Get();
  }
  return voxels / (3.14159265358979 * radius * radius * 27.0 / (Spacing * Spacing * Spacing));
}

using DistanceFilter = itk::DanielssonDistanceMapImageFilter<MaskImage, FloatImage>;

// Danielsson's map of the background marked 1 (as Centerline Extraction marks it).
DistanceFilter::Pointer DistanceMap(const MaskImage* label)
{
  auto background = MaskImage::New();
  background->CopyInformation(label);
  background->SetRegions(label->GetLargestPossibleRegion());
  background->Allocate();
  for (itk::ImageRegionIteratorWithIndex<MaskImage> it(background, background->GetLargestPossibleRegion());
       !it.IsAtEnd(); ++it)
  {
    it.Set(label->GetPixel(it.GetIndex()) == 0);
  }
  auto map = DistanceFilter::New();
  map->SetInput(background);
  map->InputIsBinaryOn();
  map->SetUseImageSpacing(true);
  map->Update();
  return map;
}

// The front's speed D / 2 mm inside the lumen, 0 outside.
FloatImage::Pointer Speed(const FloatImage* distance)
{
  auto speed = FloatImage::New();
  speed->CopyInformation(distance);
  speed->SetRegions(distance->GetLargestPossibleRegion());
  speed->Allocate();
  for (itk::ImageRegionIteratorWithIndex<FloatImage> it(speed, speed->GetLargestPossibleRegion());
       !it.IsAtEnd(); ++it)
  {
    it.Set(distance->GetPixel(it.GetIndex()) > 0 ? std::max(distance->GetPixel(it.GetIndex()) / 2.0f, 1e-6f)
                                                 : 0.0f);
  }
  return speed;
}
} // namespace

TEST(ImagingAlgorithms, FrontDescentAndCentringAlongACylinder)
{
  auto label = Label(Radius);
  auto map = DistanceMap(label);
  const FloatImage* distance = map->GetOutput();
  auto speed = Speed(distance);

  const double start[3] = { 3.0, 6.3, 5.8 }, end[3] = { 26.0, 5.6, 6.4 };
  const auto source = mrnav::Snap(distance, start, "source point");
  const auto target = mrnav::Snap(distance, end, "target point");
  const auto time = mrnav::March(speed, source);
  auto path = mrnav::Descend(time, target);
  ASSERT_GT(path.size(), 40u);
  EXPECT_EQ(path.front(), target);
  EXPECT_EQ(path.back(), source);
  for (const auto& voxel : path)
  {
    ASSERT_GT(distance->GetPixel(voxel), 0.0f); // never leaves the lumen
  }
  // Centred across the vessel: on the axis to a fraction of a voxel (the ends, in the taper of
  // the distance map towards the label's caps, excepted).
  const auto centred = mrnav::Centre(distance, path);
  for (std::size_t i = 0; i < centred.size(); ++i)
  {
    FloatImage::PointType p;
    std::copy(centred[i].begin(), centred[i].end(), p.Begin());
    if (p[0] > 5.0 && p[0] < 24.0)
    {
      EXPECT_LT(AxisDistance(p), 0.3) << i;
    }
  }
  // The nearest background voxel's centre from the axis: beyond the wall, within a voxel.
  FloatImage::PointType axis;
  axis[0] = 14.0;
  axis[1] = axis[2] = 6.0;
  const double wall = mrnav::BackgroundDistance(map->GetVectorDistanceMap(), axis);
  EXPECT_GE(wall, Radius - 1e-9);
  EXPECT_LT(wall, Radius + Spacing);

  // The farthest voxel from the source is at the other cap.
  const auto far = mrnav::Farthest(time, distance);
  FloatImage::PointType q;
  time->TransformIndexToPhysicalPoint(far, q);
  EXPECT_GT(q[0], 26.0);
  // Automatic ends step in from the tips: a path along the axis from cap to cap loses its ends
  // until the distance to the wall is half the path's median.
  std::vector<mrnav::Index> across;
  for (long i = 0; i < 60; ++i)
  {
    const mrnav::Index voxel{ { i, 12, 12 } };
    if (distance->GetPixel(voxel) > 0)
    {
      across.push_back(voxel);
    }
  }
  const std::size_t before = across.size();
  mrnav::TrimAutomaticEnds(across, distance, true, true);
  ASSERT_LT(across.size(), before);
  std::vector<float> d;
  for (const auto& voxel : across)
  {
    d.push_back(distance->GetPixel(voxel));
  }
  EXPECT_GE(std::min(d.front(), d.back()), 0.5f * *std::max_element(d.begin(), d.end()) - 0.5f);
  EXPECT_GT(distance->GetPixel(across.front()), Spacing * 1.01f); // the voxels at the caps are gone
  EXPECT_GT(distance->GetPixel(across.back()), Spacing * 1.01f);
}

// A vessel the image cuts lengthwise, its axis half a millimetre outside the y = 0 face: the
// distance map climbs towards the face, and the centred line stays on the image's voxels.
TEST(ImagingAlgorithms, ACentredLineStaysInsideTheImage)
{
  auto label = LabelWhere([](const MaskImage::PointType& p)
    { return std::hypot(p[1] + 0.5, p[2] - 6.0) < Radius && p[0] > 1.0 && p[0] < 28.0; });
  auto map = DistanceMap(label);
  const FloatImage* distance = map->GetOutput();
  const double start[3] = { 3.0, 0.0, 6.0 }, end[3] = { 26.0, 0.0, 6.0 };
  const auto time = mrnav::March(Speed(distance), mrnav::Snap(distance, start, "source point"));
  const auto centred =
    mrnav::Centre(distance, mrnav::Descend(time, mrnav::Snap(distance, end, "target point")));
  ASSERT_GT(centred.size(), 40u);
  const auto size = label->GetLargestPossibleRegion().GetSize();
  for (const auto& p : centred)
  {
    for (int c = 0; c < 3; ++c)
    {
      EXPECT_GE(p[c], 0.0) << c;
      EXPECT_LE(p[c], (size[c] - 1) * Spacing) << c;
    }
  }
}

// The tree's outlets: the cylinder along x (radius 2 mm, x 1-28 mm) with a branch of radius 1 mm
// up y from its middle to y = 16 mm (8 mm beyond the wall) and a bulge of 0.75 mm down y, 1.5 mm
// beyond the wall. From a source at one end: the far end and the branch's tip (the farthest in
// arrival time first, whichever it is), the bulge passed over; a longer minimum length or a wider
// minimum radius keeps none.
TEST(ImagingAlgorithms, EveryOutletOfATreeAndNoBulge)
{
  auto label = MaskImage::New();
  MaskImage::RegionType region;
  region.SetSize({ 60, 40, 25 });
  label->SetRegions(region);
  label->SetSpacing(Spacing);
  label->Allocate();
  for (itk::ImageRegionIteratorWithIndex<MaskImage> it(label, region); !it.IsAtEnd(); ++it)
  {
    MaskImage::PointType p;
    label->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    const bool trunk = AxisDistance(p) < Radius && p[0] > 1.0 && p[0] < 28.0;
    const double across = std::hypot(p[0] - 14.0, p[2] - 6.0);
    const bool branch = across < 1.0 && p[1] > 6.0 && p[1] < 16.0;
    const bool bulge = across < 0.75 && p[1] < 6.0 && p[1] > 2.5;
    it.Set(trunk || branch || bulge);
  }
  auto map = DistanceMap(label);
  const FloatImage* distance = map->GetOutput();
  const double start[3] = { 1.5, 6.0, 6.0 };
  const auto time = mrnav::March(Speed(distance), mrnav::Snap(distance, start, "source point"));
  const mrnav::OutletSearch tree = mrnav::Outlets(time, distance, {});
  ASSERT_EQ(tree.Ends.size(), 2u);
  EXPECT_EQ(tree.Ends[0], mrnav::Farthest(time, distance)) << "the longest line first";
  FloatImage::PointType a, b;
  time->TransformIndexToPhysicalPoint(tree.Ends[0], a);
  time->TransformIndexToPhysicalPoint(tree.Ends[1], b);
  const bool trunkFirst = a[0] > b[0];
  const auto& far = trunkFirst ? a : b;
  const auto& tip = trunkFirst ? b : a;
  EXPECT_GT(far[0], 26.0) << "the trunk's far end";
  EXPECT_GT(tip[1], 14.5) << "the branch's tip";
  EXPECT_NEAR(tip[0], 14.0, 1.0);
  EXPECT_GE(tree.Rejected, 1u) << "the bulge";
  EXPECT_FALSE(tree.Truncated);
  mrnav::OutletOptions longer;
  longer.MinimumBranchLength = 50.0;
  EXPECT_TRUE(mrnav::Outlets(time, distance, longer).Ends.empty());
  mrnav::OutletOptions wider;
  wider.MinimumBranchRadius = 2.5;
  EXPECT_TRUE(mrnav::Outlets(time, distance, wider).Ends.empty());
  mrnav::OutletOptions few;
  few.MaximumOutlets = 1;
  EXPECT_TRUE(mrnav::Outlets(time, distance, few).Truncated);
}

// The automatic end of a tapering vessel (radius 4.5 mm at x = 1 to 0.5 mm, a voxel, at its flat
// tip, x = 28 mm) steps in past the tip only: it keeps the taper to where the vessel is three
// voxels across (x = 26.3 mm), not to where it is half its median radius (x = 24.6 mm). A vessel
// the image's face cuts (x up to the last voxel) keeps its line to within a radius of the face
// (its end, the farthest voxel, is on the face's rim). Either end is on the axis.
TEST(ImagingAlgorithms, AnAutomaticEndStepsInPastTheTipOnly)
{
  for (const bool cut : { false, true })
  {
    auto label = LabelWhere(
      [cut](const MaskImage::PointType& p)
      {
        const double radius = cut ? Radius : 4.5 - 4.0 * (p[0] - 1.0) / 27.0;
        return AxisDistance(p) < radius && p[0] > 1.0 && (cut || p[0] < 28.0);
      });
    auto map = DistanceMap(label);
    const FloatImage* distance = map->GetOutput();
    const double start[3] = { 1.5, 6.0, 6.0 };
    const auto time = mrnav::March(Speed(distance), mrnav::Snap(distance, start, "source point"));
    const mrnav::OutletSearch tree = mrnav::Outlets(time, distance, {});
    ASSERT_EQ(tree.Ends.size(), 1u);
    std::vector<mrnav::Index> path = mrnav::Descend(time, tree.Ends[0]);
    std::reverse(path.begin(), path.end());
    mrnav::TrimAutomaticEnds(path, distance, false, true);
    FloatImage::PointType end;
    distance->TransformIndexToPhysicalPoint(path.back(), end);
    const double face = (label->GetLargestPossibleRegion().GetSize()[0] - 1) * Spacing;
    const double taper = 4.0 / 27.0, threeVoxelsAcross = 28.0 - (1.5 * Spacing - 0.5) / taper;
    EXPECT_GT(end[0], cut ? face - Radius - Spacing : threeVoxelsAcross)
      << (cut ? "the face" : "the tapering tip");
    EXPECT_LE(AxisDistance(end), 1.01 * Spacing) << "on the axis (to a voxel), not on the wall";
  }
}

// A short wide vessel (10 mm long, 8 mm across) is still its own line: the aspect rule is for
// branches off a line.
TEST(ImagingAlgorithms, AStubbyVesselWithoutTargetsIsOneLine)
{
  auto label = LabelWhere(
    [](const MaskImage::PointType& p) { return AxisDistance(p) < 4.0 && p[0] > 1.0 && p[0] < 11.0; });
  auto map = DistanceMap(label);
  const FloatImage* distance = map->GetOutput();
  const double start[3] = { 1.5, 6.0, 6.0 };
  const auto time = mrnav::March(Speed(distance), mrnav::Snap(distance, start, "source point"));
  EXPECT_EQ(mrnav::Outlets(time, distance, {}).Ends.size(), 1u);
}

// Without a source point the lines start at the tree's inlet, the end whose branch is the widest:
// a trunk (radius 2 mm, x 1-12 mm) forking into daughters of 1.2 and 1 mm towards y = 10.5 and
// 1.5 mm at x = 27 mm gives two lines from the trunk's end, one to each daughter's tip (the rule
// before started at the thinner daughter's tip, the end farthest from the widest voxel); a
// vessel that tapers from 4.5 to 0.5 mm starts at its wide end, whichever way it points.
TEST(ImagingAlgorithms, WithoutASourceTheLinesStartAtTheWidestEnd)
{
  auto segment = [](const MaskImage::PointType& p, double x1, double y1, double x2, double y2)
  {
    const double dx = x2 - x1, dy = y2 - y1;
    const double t = std::clamp(((p[0] - x1) * dx + (p[1] - y1) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
    return std::hypot(p[0] - x1 - t * dx, p[1] - y1 - t * dy, p[2] - 6.0);
  };
  auto fork = LabelWhere(
    [&](const MaskImage::PointType& p)
    {
      return (AxisDistance(p) < 2.0 && p[0] > 1.0 && p[0] < 12.0) ||
        segment(p, 12.0, 6.0, 27.0, 10.5) < 1.2 || segment(p, 12.0, 6.0, 27.0, 1.5) < 1.0;
    });
  const mrnav::Extraction tree = mrnav::ExtractCenterlines(fork, nullptr, {});
  ASSERT_EQ(tree.Lines.size(), 2u);
  std::vector<double> ends;
  for (const mrnav::ExtractedLine& line : tree.Lines)
  {
    EXPECT_LT(line.Points.front()[0], 4.0) << "from the trunk's end";
    EXPECT_GT(line.Points.back()[0], 24.0) << "to a daughter's tip";
    ends.push_back(line.Points.back()[1]);
  }
  std::sort(ends.begin(), ends.end());
  EXPECT_LT(ends[0], 3.0);
  EXPECT_GT(ends[1], 9.0);

  for (const bool wideFirst : { true, false }) // either way along x
  {
    auto taper = LabelWhere(
      [wideFirst](const MaskImage::PointType& p)
      {
        const double along = wideFirst ? p[0] - 1.0 : 28.0 - p[0];
        return AxisDistance(p) < 4.5 - 4.0 * along / 27.0 && p[0] > 1.0 && p[0] < 28.0;
      });
    const mrnav::Extraction tapering = mrnav::ExtractCenterlines(taper, nullptr, {});
    ASSERT_EQ(tapering.Lines.size(), 1u);
    const auto& line = tapering.Lines[0].Points;
    EXPECT_EQ(line.front()[0] < line.back()[0], wideFirst) << "from the wide end";
  }
}

TEST(ImagingAlgorithms, BadPathsAreRefused)
{
  auto label = Label(Radius);
  auto distance = Grid<FloatImage>();
  for (itk::ImageRegionIteratorWithIndex<FloatImage> it(distance, distance->GetLargestPossibleRegion());
       !it.IsAtEnd(); ++it)
  {
    it.Set(label->GetPixel(it.GetIndex()) ? 1.0f : 0.0f);
  }
  const double faraway[3] = { 14.0, 6.0, 60.0 };
  EXPECT_THROW(mrnav::Snap(distance, faraway, "target point"), std::invalid_argument);
  // A target the front never reached (no speed there).
  auto speed = Grid<FloatImage>();
  speed->FillBuffer(0.0f);
  FloatImage::IndexType source{ { 10, 12, 12 } }, target{ { 40, 12, 12 } };
  speed->SetPixel(source, 1.0f);
  const auto time = mrnav::March(speed, source);
  EXPECT_THROW(mrnav::Descend(time, target), std::invalid_argument);
}

TEST(ImagingAlgorithms, GrowthToTheHalfMaximumEdgeAndTheLumenLevel)
{
  auto image = Angiogram();
  // A thin core, as vesselness gives inside a wide lumen: grown to the wall.
  double lumen = 0.0, background = 0.0;
  const auto grown = mrnav::GrowToLumenEdge(image, Label(1.0), 0.5, 2.0, lumen, background);
  EXPECT_NEAR(lumen, 1000.0, 1e-3);
  EXPECT_NEAR(background, 100.0, 1e-3);
  EXPECT_NEAR(LumenVoxels(grown, Radius), 1.0, 0.1);
  // Grown no further than MaximumGrowth: 0.5 mm from a 1 mm core stays inside 1.5 mm.
  const auto held = mrnav::GrowToLumenEdge(image, Label(1.0), 0.5, 0.5, lumen, background);
  for (itk::ImageRegionIteratorWithIndex<MaskImage> it(held, held->GetLargestPossibleRegion()); !it.IsAtEnd();
       ++it)
  {
    FloatImage::PointType p;
    held->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    if (it.Get())
    {
      ASSERT_LT(AxisDistance(p), 1.0 + 0.5 + 1e-6);
    }
  }

  const auto level = mrnav::LumenLevel(image, grown, lumen, background);
  FloatImage::IndexType onAxis{ { 28, 12, 12 } }, farOut{ { 28, 1, 1 } };
  EXPECT_EQ(level->GetPixel(onAxis), 1.0f);
  EXPECT_EQ(level->GetPixel(farOut), 0.0f);
  // Across the wall the level falls through one half between R - voxel and R + voxel.
  for (itk::ImageRegionIteratorWithIndex<FloatImage> it(level, level->GetLargestPossibleRegion());
       !it.IsAtEnd(); ++it)
  {
    FloatImage::PointType p;
    level->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    if (p[0] > 5.0 && p[0] < 24.0)
    {
      const double r = AxisDistance(p);
      if (r < Radius - Spacing)
      {
        ASSERT_GT(it.Get(), 0.5f) << r;
      }
      else if (r > Radius + Spacing)
      {
        ASSERT_LT(it.Get(), 0.5f) << r;
      }
    }
  }
  EXPECT_THROW(mrnav::GrowToLumenEdge(image, Label(0.0), 0.5, 2.0, lumen, background), std::invalid_argument);
}

// A vessel under two voxels in radius inside a core three times as wide, as vesselness taken at
// scales above its radius gives: the core's interior is mostly background, and an edge half-way
// to its median took in the whole partial-volume ramp and more (31 times the lumen's voxels).
// With the vesselness, whose ridge is the axis, the lumen's level is the axis's, and the vessel
// is grown to its own wall.
TEST(ImagingAlgorithms, AThinVesselInAWideCoreIsGrownToItsOwnWall)
{
  const double radius = 0.9;
  auto spread = Grid<FloatImage>(); // a vesselness falling off over 1.5 mm from the axis
  for (itk::ImageRegionIteratorWithIndex<FloatImage> it(spread, spread->GetLargestPossibleRegion());
       !it.IsAtEnd(); ++it)
  {
    FloatImage::PointType p;
    spread->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    it.Set(static_cast<float>(std::exp(-0.5 * std::pow(AxisDistance(p) / 1.5, 2))));
  }
  double lumen = 0.0, background = 0.0;
  const auto grown =
    mrnav::GrowToLumenEdge(Angiogram(radius), Label(3.0), 0.5, 2.0, lumen, background, spread);
  EXPECT_NEAR(lumen, 1000.0, 1e-3);
  EXPECT_NEAR(LumenVoxels(grown, radius), 1.0, 0.15);
}

// The whole extraction from a label: along the cylinder from a source to a target point, on the
// axis with the radius to the wall and the length between the points; progress to 0.8 in order,
// and an abort stops it; without targets its one outlet (the wall's short stubs passed over); an
// outlet longer than the vessel can hold is refused with its setting named.
TEST(ImagingAlgorithms, ExtractCenterlinesAlongACylinder)
{
  auto label = Label(Radius);
  mrnav::ExtractionOptions options;
  options.UseSourcePoint = true;
  options.SourcePoint = { 3.0, 6.3, 5.8 };
  options.TargetPoints = { { 26.0, 5.6, 6.4 } };
  std::vector<double> reported;
  const mrnav::Extraction result = mrnav::ExtractCenterlines(label, nullptr, options,
    [&](double done)
    {
      reported.push_back(done);
      return true;
    });
  ASSERT_EQ(result.Lines.size(), 1u);
  const mrnav::ExtractedLine& line = result.Lines[0];
  ASSERT_EQ(line.Points.size(), line.Radii.size());
  for (std::size_t i = 0; i < line.Points.size(); ++i)
  {
    FloatImage::PointType p;
    std::copy(line.Points[i].begin(), line.Points[i].end(), p.Begin());
    if (p[0] > 5.0 && p[0] < 24.0)
    {
      EXPECT_LT(AxisDistance(p), 0.3) << i;
      // the nearest background voxel's centre, less half a voxel: the wall within half a voxel
      EXPECT_NEAR(line.Radii[i], Radius - 0.25 * Spacing, 0.25 * Spacing + 1e-9) << i;
    }
  }
  EXPECT_NEAR(line.Length, 23.0, 1.5);
  ASSERT_FALSE(reported.empty());
  EXPECT_TRUE(std::is_sorted(reported.begin(), reported.end()));
  EXPECT_DOUBLE_EQ(reported.back(), 0.8);
  EXPECT_THROW(
    mrnav::ExtractCenterlines(label, nullptr, options, [](double) { return false; }), itk::ProcessAborted);

  mrnav::ExtractionOptions outlets;
  const mrnav::Extraction tree = mrnav::ExtractCenterlines(label, nullptr, outlets);
  ASSERT_EQ(tree.Lines.size(), 1u);
  EXPECT_FALSE(tree.Truncated);
  EXPECT_GT(tree.Lines[0].Length, 15.0);
  outlets.Outlets.MinimumBranchLength = 40.0;
  try
  {
    mrnav::ExtractCenterlines(label, nullptr, outlets);
    ADD_FAILURE() << "an outlet longer than the vessel was accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("MinimumBranchLength (40 mm)"), std::string::npos) << e.what();
  }
}

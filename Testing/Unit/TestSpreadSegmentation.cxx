// SPDX-License-Identifier: BSD-3-Clause
// The segmentation spread over processes (LumenSegmentation.h, Distribution.h), with threads as
// the processes: on a seeded family of synthetic angiograms (size, voxel size and shape, noise,
// the tree's orientation, sigmas, growth, holes) the label and the vesselness at 2, 3 and 4
// processes equal one process's, voxel for voxel; one process equals ITK's own filters (Otsu's
// threshold, the largest component, the hole filling); the exchanges move what they should.
#include "LumenSegmentation.h"
#include "SyntheticAngiogram.h"
#include "ThreadProcesses.h"
#include "VesselScales.h"

#include "itkBinaryFillholeImageFilter.h"
#include "itkBinaryThresholdImageFilter.h"
#include "itkConnectedComponentImageFilter.h"
#include "itkOtsuThresholdImageFilter.h"
#include "itkRelabelComponentImageFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <random>
#include <stdexcept>
#include <string>

namespace
{
using mrnav::Box;
using mrnav::FloatImage;
using mrnav::MaskImage;

struct Case
{
  std::array<long, 3> Size;
  std::array<double, 3> Spacing;
  mrnav::SegmentationOptions Options;
  FloatImage::Pointer Image;
};

// A synthetic angiogram with its axes permuted (the trunk along x, y or z), on voxels of the
// drawn spacing (so anisotropic voxels squash the tree), with drawn noise and options.
Case Draw(unsigned seed)
{
  std::mt19937 random(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  mrnav::SyntheticAngiogramOptions o;
  o.Dimensions = { 40 + int(24 * u(random)), 24 + int(16 * u(random)), 20 + int(16 * u(random)) };
  o.Spacing = 0.5;
  o.RadiusScale = 0.5 + 0.3 * u(random);
  o.Noise = 20.0 + 130.0 * u(random);
  o.Seed = seed;
  const std::vector<float> voxels = mrnav::MakeSyntheticAngiogram(o);
  int axes[3] = { 0, 1, 2 }; // image axis c is the generator's axis axes[c]
  std::shuffle(axes, axes + 3, random);
  Case c;
  for (int a = 0; a < 3; ++a)
  {
    c.Size[a] = o.Dimensions[axes[a]];
    c.Spacing[a] = 0.4 + 0.4 * u(random);
  }
  c.Image = FloatImage::New();
  FloatImage::RegionType region;
  region.SetSize(
    { itk::SizeValueType(c.Size[0]), itk::SizeValueType(c.Size[1]), itk::SizeValueType(c.Size[2]) });
  c.Image->SetRegions(region);
  c.Image->SetSpacing(c.Spacing.data());
  c.Image->Allocate();
  float* out = c.Image->GetBufferPointer();
  long at[3];
  for (at[2] = 0; at[2] < c.Size[2]; ++at[2])
  {
    for (at[1] = 0; at[1] < c.Size[1]; ++at[1])
    {
      for (at[0] = 0; at[0] < c.Size[0]; ++at[0])
      {
        long g[3];
        for (int a = 0; a < 3; ++a)
        {
          g[axes[a]] = at[a];
        }
        *out++ = voxels[(std::size_t(g[2]) * o.Dimensions[1] + g[1]) * o.Dimensions[0] + g[0]];
      }
    }
  }
  mrnav::SegmentationOptions& s = c.Options;
  s.Vesselness.SigmaMinimum = 0.6 + 0.4 * u(random);
  s.Vesselness.SigmaMaximum = s.Vesselness.SigmaMinimum * (1.0 + u(random));
  s.Vesselness.NumberOfSigmaSteps = 1 + int(3 * u(random));
  s.GrowToEdge = u(random) < 0.8;
  s.MaximumGrowth = 0.5 + 2.0 * u(random);
  s.FillHoles = u(random) < 0.7;
  return c;
}

// This process's local box of the whole image.
FloatImage::Pointer LocalPart(const mrnav::Spread& spread, FloatImage* whole)
{
  const Box& local = spread.Local();
  auto part = FloatImage::New();
  FloatImage::RegionType region;
  FloatImage::IndexType first;
  for (int c = 0; c < 3; ++c)
  {
    region.SetSize(c, itk::SizeValueType(local.Size(c)));
    first[c] = local.Lo[c];
  }
  FloatImage::PointType origin;
  whole->TransformIndexToPhysicalPoint(first, origin);
  part->SetRegions(region);
  part->SetSpacing(whole->GetSpacing());
  part->SetOrigin(origin);
  part->Allocate();
  mrnav::CopyRegion(whole->GetBufferPointer(), spread.Whole(), part->GetBufferPointer(), local, local);
  return part;
}

struct Whole
{
  std::vector<unsigned char> Label;
  std::vector<float> Vesselness, Level;
  double Threshold = 0.0;
};

// `compute(spread, part)` on each of `count` processes, spread as the filter spreads `c`; then,
// one process at a time, `keep(spread, its result)`.
template <class Compute, class Keep>
void OnSlabs(const Case& c, int count, Compute compute, Keep keep)
{
  std::mutex lock;
  mrnav::RunOnProcesses(count,
    [&](mrnav::Processes& group)
    {
      const mrnav::Spread spread =
        mrnav::SpreadInSlabs(group, c.Size, mrnav::GhostPlanes(c.Image->GetSpacing(), c.Options));
      const FloatImage::Pointer part = LocalPart(spread, c.Image);
      const auto result = compute(spread, part);
      std::lock_guard<std::mutex> guard(lock);
      keep(spread, result);
    });
}

// The segmentation of `c` on `count` processes, put together from their slabs.
Whole Segment(const Case& c, int count)
{
  Whole whole;
  const std::size_t n = std::size_t(c.Size[0] * c.Size[1] * c.Size[2]);
  whole.Label.assign(n, 255);
  whole.Vesselness.assign(n, -1.0f);
  whole.Level.assign(n, -1.0f);
  OnSlabs(
    c, count,
    [&](const mrnav::Spread& spread, FloatImage* part)
    { return mrnav::SegmentVessel(spread, part, c.Options); },
    [&](const mrnav::Spread& spread, const mrnav::Segmentation& s)
    {
      const Box all = spread.Whole(), &mine = spread.Mine();
      mrnav::CopyRegion(s.Label->GetBufferPointer(), mine, whole.Label.data(), all, mine);
      mrnav::CopyRegion(s.Vesselness->GetBufferPointer(), mine, whole.Vesselness.data(), all, mine);
      if (s.Level)
      {
        mrnav::CopyRegion(s.Level->GetBufferPointer(), mine, whole.Level.data(), all, mine);
      }
      whole.Threshold = s.Threshold;
    });
  return whole;
}
} // namespace

TEST(SpreadSegmentation, SlabsGhostsAndExchangesCoverTheImage)
{
  Box whole;
  whole.Hi = { 5, 4, 7 };
  std::vector<float> image(whole.Count());
  for (std::size_t i = 0; i < image.size(); ++i)
  {
    image[i] = float(i);
  }
  // Fewer planes than processes: refused alike on every process.
  EXPECT_THROW(
    mrnav::RunOnProcesses(8, [&](mrnav::Processes& group) { mrnav::SpreadInSlabs(group, whole.Hi, 1); }),
    std::invalid_argument);
  for (int count : { 1, 2, 3, 7 })
  {
    mrnav::RunOnProcesses(count,
      [&](mrnav::Processes& group)
      {
        const mrnav::Spread s = mrnav::SpreadInSlabs(group, whole.Hi, 1);
        long planes = 0;
        for (const Box& b : s.Slabs)
        {
          planes += b.Size(2);
        }
        EXPECT_EQ(planes, 7);
        // Slab to local box (with its ghost planes): every voxel is the image's.
        std::vector<float> mine(s.Mine().Count()), local(s.Local().Count(), -1.0f);
        mrnav::CopyRegion(image.data(), whole, mine.data(), s.Mine(), s.Mine());
        mrnav::Redistribute(group, s.Slabs, s.Slabs, mine.data(), s.Locals, local.data());
        for (long k = s.Local().Lo[2]; k < s.Local().Hi[2]; ++k)
        {
          for (long j = 0; j < 4; ++j)
          {
            for (long i = 0; i < 5; ++i)
            {
              EXPECT_EQ(local[s.Local().Offset(i, j, k)], image[whole.Offset(i, j, k)]);
            }
          }
        }
        const std::vector<int> ranks = mrnav::GatherAll(group, std::vector<int>{ group.Rank() });
        EXPECT_EQ(int(ranks.size()), count);
        for (int r = 0; r < count; ++r)
        {
          EXPECT_EQ(ranks[r], r);
        }
      });
  }
}

// One process: the threshold is ITK's Otsu filter's, the component ITK's largest, the holes
// filled as ITK's BinaryFillhole fills them.
TEST(SpreadSegmentation, OneProcessIsITKsThresholdComponentAndHoles)
{
  for (unsigned seed = 1; seed <= 4; ++seed)
  {
    Case c = Draw(seed);
    c.Options.GrowToEdge = false;
    c.Options.FillHoles = false;
    const Whole ours = Segment(c, 1);
    const mrnav::FloatImage::Pointer v = mrnav::Vesselness(c.Image, c.Options.Vesselness);
    auto positive = itk::BinaryThresholdImageFilter<FloatImage, MaskImage>::New();
    positive->SetInput(v);
    positive->SetLowerThreshold(1e-12f);
    positive->SetInsideValue(1);
    positive->SetOutsideValue(0);
    auto otsu = itk::OtsuThresholdImageFilter<FloatImage, MaskImage, MaskImage>::New();
    otsu->SetInput(v);
    otsu->SetMaskImage(positive->GetOutput());
    otsu->SetMaskValue(1);
    otsu->Update();
    EXPECT_EQ(ours.Threshold, otsu->GetThreshold()) << "seed " << seed;
    auto binary = itk::BinaryThresholdImageFilter<FloatImage, MaskImage>::New();
    binary->SetInput(v);
    binary->SetLowerThreshold(static_cast<float>(otsu->GetThreshold()));
    auto components = itk::ConnectedComponentImageFilter<MaskImage, mrnav::LabelImage>::New();
    components->SetInput(binary->GetOutput());
    components->FullyConnectedOn();
    auto relabel = itk::RelabelComponentImageFilter<mrnav::LabelImage, mrnav::LabelImage>::New();
    relabel->SetInput(components->GetOutput());
    relabel->Update();
    const auto* l = relabel->GetOutput()->GetBufferPointer();
    std::size_t differ = 0;
    for (std::size_t i = 0; i < ours.Label.size(); ++i)
    {
      differ += ours.Label[i] != (l[i] == 1);
    }
    EXPECT_EQ(differ, 0u) << "seed " << seed;
  }
  // Holes: a random mask, filled by ours at 1 and 3 processes and by ITK.
  std::mt19937 random(5);
  std::bernoulli_distribution on(0.55);
  Box whole;
  whole.Hi = { 17, 13, 11 };
  auto mask = MaskImage::New();
  MaskImage::RegionType region;
  region.SetSize({ 17, 13, 11 });
  mask->SetRegions(region);
  mask->Allocate();
  for (std::size_t i = 0; i < whole.Count(); ++i)
  {
    mask->GetBufferPointer()[i] = on(random);
  }
  auto fill = itk::BinaryFillholeImageFilter<MaskImage>::New();
  fill->SetInput(mask);
  fill->SetForegroundValue(1);
  fill->Update();
  for (int count : { 1, 3 })
  {
    std::vector<unsigned char> filled(whole.Count());
    std::mutex lock;
    mrnav::RunOnProcesses(count,
      [&](mrnav::Processes& group)
      {
        const mrnav::Spread s = mrnav::SpreadInSlabs(group, whole.Hi, 0);
        auto part = MaskImage::New();
        MaskImage::RegionType r;
        r.SetSize({ 17, 13, itk::SizeValueType(s.Mine().Size(2)) });
        part->SetRegions(r);
        part->Allocate();
        mrnav::CopyRegion(mask->GetBufferPointer(), whole, part->GetBufferPointer(), s.Mine(), s.Mine());
        mrnav::FillHoles(s, part);
        std::lock_guard<std::mutex> guard(lock);
        mrnav::CopyRegion(part->GetBufferPointer(), s.Mine(), filled.data(), whole, s.Mine());
      });
    std::size_t holes = 0, differ = 0;
    for (std::size_t i = 0; i < whole.Count(); ++i)
    {
      holes += filled[i] != mask->GetBufferPointer()[i];
      differ += filled[i] != fill->GetOutput()->GetBufferPointer()[i];
    }
    EXPECT_GT(holes, 0u);
    EXPECT_EQ(differ, 0u) << count << " processes";
  }
}

// The family: at 2, 3 and 4 processes the label and the vesselness equal one process's, voxel
// for voxel, and the lumen level to float precision. One row per case.
TEST(SpreadSegmentation, AnyNumberOfProcessesGivesOneProcesssLabel)
{
  std::printf("seed size spacing_mm sigmas grow fill threshold label_voxels | differing voxels at 2 3 4 "
              "processes (label, vesselness), largest level difference\n");
  for (unsigned seed = 11; seed <= 22; ++seed)
  {
    const Case c = Draw(seed);
    const Whole one = Segment(c, 1);
    const std::size_t voxels = std::count(one.Label.begin(), one.Label.end(), 1);
    std::printf("%u %ldx%ldx%ld %.2f,%.2f,%.2f %.2f-%.2f/%d %d %d %.4f %zu |", seed, c.Size[0], c.Size[1],
      c.Size[2], c.Spacing[0], c.Spacing[1], c.Spacing[2], c.Options.Vesselness.SigmaMinimum,
      c.Options.Vesselness.SigmaMaximum, c.Options.Vesselness.NumberOfSigmaSteps, c.Options.GrowToEdge,
      c.Options.FillHoles, one.Threshold, voxels);
    EXPECT_GT(voxels, 100u) << "seed " << seed;
    for (int count : { 2, 3, 4 })
    {
      const Whole many = Segment(c, count);
      std::size_t labels = 0, measures = 0;
      double level = 0.0;
      for (std::size_t i = 0; i < one.Label.size(); ++i)
      {
        labels += many.Label[i] != one.Label[i];
        measures += many.Vesselness[i] != one.Vesselness[i];
        level = std::max(level, double(std::abs(many.Level[i] - one.Level[i])));
      }
      std::printf(" %zu %zu %.1e", labels, measures, level);

      EXPECT_EQ(labels, 0u) << "seed " << seed << ", " << count << " processes";
      EXPECT_EQ(measures, 0u) << "seed " << seed << ", " << count << " processes";
      EXPECT_LE(level, 1e-6) << "seed " << seed << ", " << count << " processes";
    }
    std::printf("\n");
  }
}

TEST(SpreadSegmentation, NoVesselIsOneErrorOnEveryProcess)
{
  Case c = Draw(3);
  c.Image->FillBuffer(100.0f);
  for (int count : { 1, 3 })
  {
    EXPECT_THROW(Segment(c, count), std::invalid_argument);
  }
}

// What each of three processes threw when process `failing` failed before its second collective
// (`late`: after its last one), under Together.
std::vector<std::string> FailOn(int failing, bool late)
{
  std::vector<std::string> thrown(3);
  EXPECT_ANY_THROW(mrnav::RunOnProcesses(3,
    [&](mrnav::Processes& group)
    {
      try
      {
        mrnav::Together(group,
          [&]
          {
            mrnav::GatherAll(group, std::vector<int>{ group.Rank() });
            if (group.Rank() == failing)
            {
              throw std::runtime_error("no memory here");
            }
            if (!late)
            {
              mrnav::GatherAll(group, std::vector<int>{ group.Rank() });
            }
          });
      }
      catch (const mrnav::PeerFailure& e)
      {
        thrown[group.Rank()] = std::string("peer: ") + e.what();
        throw;
      }
      catch (const std::exception& e)
      {
        thrown[group.Rank()] = e.what(); // a collective that waited in vain says so here
        throw;
      }
    }));
  return thrown;
}

TEST(SpreadSegmentation, AFailureOnOneProcessStopsEveryProcessAtItsNextCollective)
{
  for (bool late : { false, true })
  {
    const std::vector<std::string> thrown = FailOn(1, late);
    EXPECT_EQ(thrown[0], "peer: the process of rank 1 (of 3) failed: no memory here") << "late " << late;
    EXPECT_EQ(thrown[1], "no memory here");
    EXPECT_EQ(thrown[2], "peer: the process of rank 1 (of 3) failed: no memory here");
  }
  // Without a failure the collectives go on as before.
  std::vector<std::vector<int>> seen(3);
  mrnav::RunOnProcesses(3,
    [&](mrnav::Processes& group)
    {
      mrnav::Together(
        group, [&] { seen[group.Rank()] = mrnav::GatherAll(group, std::vector<int>{ 10 * group.Rank() }); });
    });
  for (const std::vector<int>& s : seen)
  {
    EXPECT_EQ(s, (std::vector<int>{ 0, 10, 20 }));
  }
}

namespace
{
// A tube of radius `radius` mm along x through the middle of 64 x 48 x 40 voxels of 0.5 mm: a
// grey angiogram (lumen 1000 on 100, Gaussian noise of `noise`) or, with noise < 0, a label of
// 0 and 1.
Case Tube(double radius, double noise)
{
  Case c;
  c.Size = { 64, 48, 40 };
  c.Spacing = { 0.5, 0.5, 0.5 };
  c.Image = FloatImage::New();
  FloatImage::RegionType region;
  region.SetSize({ 64, 48, 40 });
  c.Image->SetRegions(region);
  c.Image->SetSpacing(c.Spacing.data());
  c.Image->Allocate();
  std::mt19937 random(5);
  std::normal_distribution<double> gauss(0.0, std::max(noise, 0.0));
  float* out = c.Image->GetBufferPointer();
  for (long k = 0; k < 40; ++k)
  {
    for (long j = 0; j < 48; ++j)
    {
      for (long i = 0; i < 64; ++i)
      {
        const bool inside = std::hypot((j - 23.5) * 0.5, (k - 19.5) * 0.5) < radius;
        *out++ = noise < 0.0 ? float(inside) : float((inside ? 1000.0 : 100.0) + gauss(random));
      }
    }
  }
  c.Options.AutomaticScales = true;
  c.Options.UseSeedPoint = true;
  c.Options.SeedPoint = { 16.0, 11.75, 9.75 }; // on the axis
  return c;
}
} // namespace

// The scales cover the tube found around the seed: its radius to within a voxel and a half (the
// deepest voxel lies up to 0.35 voxels off an axis between voxel centres), on any number of processes alike;
// from 1.5 voxels (or the fixed default's 1 mm) to a third of the radius (or the fixed default's 3 mm).
TEST(VesselScales, TheLargestRadiusAroundTheSeedAtAnyNumberOfProcesses)
{
  for (double radius : { 2.0, 3.5, 4.5 }) // within a quarter of the image's 20 mm height
  {
    const Case c = Tube(radius, 50.0);
    std::vector<mrnav::VesselScaleEstimate> found;
    for (int count : { 1, 3 })
    {
      OnSlabs(
        c, count,
        [&](const mrnav::Spread& spread, FloatImage* part)
        { return mrnav::EstimateVesselScales(spread, part, c.Options); },
        [&](const mrnav::Spread&, const mrnav::VesselScaleEstimate& e) { found.push_back(e); });
    }
    for (const auto& e : found)
    {
      EXPECT_EQ(e.LargestRadius, found[0].LargestRadius) << radius;
      EXPECT_NEAR(e.LargestRadius, radius, 0.75) << radius; // the deepest voxel is off the axis
      EXPECT_DOUBLE_EQ(e.SigmaMinimum, 0.75);
      EXPECT_DOUBLE_EQ(e.SigmaMaximum, std::max(e.LargestRadius / 3.0, 3.0));
      EXPECT_EQ(e.NumberOfSigmaSteps, 1 + int(std::ceil(std::log2(e.SigmaMaximum / e.SigmaMinimum) - 1e-9)));
    }
  }
}

// An image of nothing but its background is refused with a sentence that names the way out.
TEST(VesselScales, AnImageWithNothingBrighterIsRefused)
{
  Case c = Tube(2.0, 50.0);
  std::fill(c.Image->GetBufferPointer(), c.Image->GetBufferPointer() + 64 * 48 * 40, 100.0f);
  mrnav::Processes one;
  const mrnav::Spread spread = mrnav::SpreadInSlabs(one, c.Size, 0);
  try
  {
    mrnav::EstimateVesselScales(spread, c.Image, c.Options);
    FAIL() << "no error";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("AutomaticScales off"), std::string::npos) << e.what();
  }
}

// An image of two values is a label: its lumen is the component holding the seed, unchanged,
// with no vesselness measured, and the same at any number of processes.
TEST(VesselScales, ATwoValuedImageIsTakenAsALabel)
{
  const Case c = Tube(3.0, -1.0);
  const std::size_t inside =
    std::count(c.Image->GetBufferPointer(), c.Image->GetBufferPointer() + 64 * 48 * 40, 1.0f);
  for (int count : { 1, 2 })
  {
    const Whole whole = Segment(c, count);
    std::size_t differ = 0;
    for (std::size_t i = 0; i < whole.Label.size(); ++i)
    {
      differ += whole.Label[i] != (c.Image->GetBufferPointer()[i] == 1.0f);
    }
    EXPECT_EQ(differ, 0u) << count << " processes";
    EXPECT_EQ(std::count(whole.Vesselness.begin(), whole.Vesselness.end(), 1.0f), std::ptrdiff_t(inside));
    EXPECT_GT(*std::max_element(whole.Level.begin(), whole.Level.end()), 0.0f) << "a sub-voxel wall";
  }
  mrnav::Processes one;
  const mrnav::Spread spread = mrnav::SpreadInSlabs(one, c.Size, 0);
  const mrnav::Segmentation s = mrnav::SegmentVessel(spread, c.Image, c.Options);
  EXPECT_TRUE(s.FromLabel);
  EXPECT_EQ(s.LabelVoxels, inside);
}

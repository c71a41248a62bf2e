// SPDX-License-Identifier: BSD-3-Clause
// Seconds and peak memory of the image half of the chain on a synthetic angiogram of a given
// size: Vessel Segmentation with its defaults, then Centerline Extraction between the ends of
// the trunk's inlet to both outlets. Usage: BenchmarkImaging NX NY NZ [THREADS [SPACING SCALE]].
// The angiogram: the core's synthetic one (0.4 mm voxels, a trunk of 4 mm radius forking into 2.5
// and 1.5 mm branches, Gaussian noise). With SPACING (mm) and SCALE (of the radii) the angiogram
// of a large vessel: the segmentation with its automatic scales and the extraction of every
// outlet from the inlet (what a user with only a start gets), then, as the baseline in the same
// run, the segmentation at six scales set by hand from 1 mm to the trunk's radius.
#include "vtkMRNavCenterlineExtraction.h"
#include "vtkMRNavVesselSegmentation.h"

#include "PeakMemory.h"

#include "SyntheticAngiogram.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "itkMultiThreaderBase.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

using mrnav::PeakMegabytes;

int main(int argc, char* argv[])
{
  if (argc < 4)
  {
    std::fprintf(stderr, "usage: BenchmarkImaging NX NY NZ [THREADS]\n");
    return 2;
  }
  const int n[3] = { std::atoi(argv[1]), std::atoi(argv[2]), std::atoi(argv[3]) };
  const int threads = argc > 4 ? std::atoi(argv[4]) : 2;
  const bool large = argc > 6;
  itk::MultiThreaderBase::SetGlobalDefaultNumberOfThreads(threads);
  itk::MultiThreaderBase::SetGlobalMaximumNumberOfThreads(threads);
  mrnav::SyntheticAngiogramOptions options;
  options.Dimensions = { n[0], n[1], n[2] };
  if (large)
  {
    options.Spacing = std::atof(argv[5]);
    options.RadiusScale = std::atof(argv[6]);
  }
  const double h = options.Spacing;
  const auto tree = mrnav::SyntheticVesselTree(options);
  const auto& start = tree[0].Start;
  const std::array<double, 3> ends[2] = { tree[1].End, tree[2].End };
  std::vector<float> voxels = mrnav::MakeSyntheticAngiogram(options);
  vtkNew<vtkImageData> image;
  image->SetDimensions(n[0], n[1], n[2]);
  image->SetSpacing(h, h, h);
  vtkNew<vtkFloatArray> intensity;
  intensity->SetName("Intensity");
  intensity->SetNumberOfTuples(static_cast<vtkIdType>(voxels.size()));
  std::copy(voxels.begin(), voxels.end(), intensity->GetPointer(0));
  std::vector<float>().swap(voxels);
  image->GetPointData()->SetScalars(intensity);
  const double inputMegabytes = PeakMegabytes();
  // The inlet, a trunk's radius in from the trunk's start (the segmentation keeps its component).
  const double inlet[3] = { start[0] + tree[0].Radius, start[1], start[2] };

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  vtkNew<vtkMRNavVesselSegmentation> segmentation;
  segmentation->SetInputData(image);
  if (large)
  {
    segmentation->SetUseSeedPoint(true);
    segmentation->SetSeedPoint(inlet[0], inlet[1], inlet[2]);
  }
  segmentation->Update();
  const auto t1 = Clock::now();
  const double segmentationMegabytes = PeakMegabytes();
  vtkNew<vtkMRNavCenterlineExtraction> centerline;
  centerline->SetInputConnection(segmentation->GetOutputPort(0));
  centerline->UseSourcePointOn();
  centerline->SetSourcePoint(inlet[0], inlet[1], inlet[2]);
  if (!large)
  {
    centerline->AddTargetPoint(ends[0][0] - 2.0, ends[0][1], ends[0][2]);
    centerline->AddTargetPoint(ends[1][0] - 2.0, ends[1][1], ends[1][2]);
  }
  centerline->Update();
  const auto t2 = Clock::now();
  std::printf("voxels %lld\n", static_cast<long long>(n[0]) * n[1] * n[2]);
  std::printf("threads %d\n", threads);
  std::printf("segmentation_seconds %.3f\n", std::chrono::duration<double>(t1 - t0).count());
  std::printf("centerline_seconds %.3f\n", std::chrono::duration<double>(t2 - t1).count());
  std::printf("input_megabytes %.0f\n", inputMegabytes);
  std::printf("segmentation_peak_megabytes %.0f\n", segmentationMegabytes);
  std::printf("peak_megabytes %.0f\n", PeakMegabytes());
  const vtkIdType lines = centerline->GetOutput()->GetNumberOfLines();
  std::printf("centerline_lines %lld\n", static_cast<long long>(lines));
  if (large)
  {
    auto used = [&](const char* name)
    { return segmentation->GetOutput()->GetFieldData()->GetArray(name)->GetTuple1(0); };
    std::printf("automatic_sigma_minimum %.3f\nautomatic_sigma_maximum %.3f\nautomatic_sigma_steps %.0f\n",
      used("SigmaMinimumUsed"), used("SigmaMaximumUsed"), used("NumberOfSigmaStepsUsed"));
    vtkNew<vtkMRNavVesselSegmentation> fixed; // the baseline: six scales by hand, 1 mm to the trunk's radius
    fixed->SetInputData(image);
    fixed->SetUseSeedPoint(true);
    fixed->SetSeedPoint(inlet[0], inlet[1], inlet[2]);
    fixed->SetAutomaticScales(false);
    fixed->SetSigmaMinimum(1.0);
    fixed->SetSigmaMaximum(tree[0].Radius);
    fixed->SetNumberOfSigmaSteps(6);
    const auto t3 = Clock::now();
    fixed->Update();
    std::printf(
      "fixed_scales_segmentation_seconds %.3f\n", std::chrono::duration<double>(Clock::now() - t3).count());
  }
  return lines >= 2 ? 0 : 1;
}

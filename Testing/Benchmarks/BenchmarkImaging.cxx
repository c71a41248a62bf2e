// Seconds and peak memory of the image half of the chain on a synthetic angiogram of a given
// size: Vessel Segmentation with its defaults, then Centerline Extraction between the ends of
// the trunk's inlet to both outlets. Usage: BenchmarkImaging NX NY NZ [THREADS]. The angiogram:
// the core's synthetic one (0.4 mm voxels, a trunk of 4 mm radius forking into 2.5 and 1.5 mm
// branches, Gaussian noise).
#include "vtkMRNavCenterlineExtraction.h"
#include "vtkMRNavVesselSegmentation.h"

#include "PeakMemory.h"

#include "SyntheticAngiogram.h"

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
  itk::MultiThreaderBase::SetGlobalDefaultNumberOfThreads(threads);
  itk::MultiThreaderBase::SetGlobalMaximumNumberOfThreads(threads);
  mrnav::SyntheticAngiogramOptions options;
  options.Dimensions = { n[0], n[1], n[2] };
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

  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  vtkNew<vtkMRNavVesselSegmentation> segmentation;
  segmentation->SetInputData(image);
  segmentation->Update();
  const auto t1 = Clock::now();
  const double segmentationMegabytes = PeakMegabytes();
  vtkNew<vtkMRNavCenterlineExtraction> centerline;
  centerline->SetInputConnection(segmentation->GetOutputPort(0));
  centerline->UseSourcePointOn();
  centerline->SetSourcePoint(start[0] + 2.0, start[1], start[2]);
  centerline->AddTargetPoint(ends[0][0] - 2.0, ends[0][1], ends[0][2]);
  centerline->AddTargetPoint(ends[1][0] - 2.0, ends[1][1], ends[1][2]);
  centerline->Update();
  const auto t2 = Clock::now();
  std::printf("voxels %lld\n", static_cast<long long>(n[0]) * n[1] * n[2]);
  std::printf("threads %d\n", threads);
  std::printf("segmentation_seconds %.3f\n", std::chrono::duration<double>(t1 - t0).count());
  std::printf("centerline_seconds %.3f\n", std::chrono::duration<double>(t2 - t1).count());
  std::printf("input_megabytes %.0f\n", inputMegabytes);
  std::printf("segmentation_peak_megabytes %.0f\n", segmentationMegabytes);
  std::printf("peak_megabytes %.0f\n", PeakMegabytes());
  std::printf("centerline_lines %lld\n", static_cast<long long>(centerline->GetOutput()->GetNumberOfLines()));
  return centerline->GetOutput()->GetNumberOfLines() == 2 ? 0 : 1;
}

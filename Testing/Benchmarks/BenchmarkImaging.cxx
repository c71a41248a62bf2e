// Seconds and peak memory of the image half of the chain on a synthetic angiogram of a given
// size: Vessel Segmentation with its defaults, then Centerline Extraction between the ends of
// the longest vessel. Usage: BenchmarkImaging NX NY NZ [THREADS]. The angiogram: 0.4 mm voxels,
// a tree of bright tubes (radius 4 mm trunk, 2.5 and 1.5 mm branches) in Gaussian noise.
#include "vtkMRNavCenterlineExtraction.h"
#include "vtkMRNavVesselSegmentation.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include "itkMultiThreaderBase.h"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

namespace
{
double PeakMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

// The distance (mm) from p to the segment a-b.
double SegmentDistance(const double p[3], const double a[3], const double b[3])
{
  double ab[3], ap[3], t = 0.0, length2 = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    ab[c] = b[c] - a[c];
    ap[c] = p[c] - a[c];
    t += ab[c] * ap[c];
    length2 += ab[c] * ab[c];
  }
  t = std::clamp(t / length2, 0.0, 1.0);
  double d2 = 0.0;
  for (int c = 0; c < 3; ++c)
  {
    d2 += (ap[c] - t * ab[c]) * (ap[c] - t * ab[c]);
  }
  return std::sqrt(d2);
}
} // namespace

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
  const double h = 0.4;
  const double extent[3] = { n[0] * h, n[1] * h, n[2] * h };
  // Trunk along x through the middle, two branches leaving it at 40 % towards the corners.
  const double fork[3] = { 0.4 * extent[0], 0.5 * extent[1], 0.5 * extent[2] };
  const double start[3] = { 0.05 * extent[0], 0.5 * extent[1], 0.5 * extent[2] };
  const double ends[2][3] = { { 0.95 * extent[0], 0.8 * extent[1], 0.7 * extent[2] },
    { 0.95 * extent[0], 0.2 * extent[1], 0.3 * extent[2] } };

  vtkNew<vtkImageData> image;
  image->SetDimensions(n[0], n[1], n[2]);
  image->SetSpacing(h, h, h);
  vtkNew<vtkFloatArray> intensity;
  intensity->SetName("Intensity");
  intensity->SetNumberOfTuples(static_cast<vtkIdType>(n[0]) * n[1] * n[2]);
  std::mt19937 random(1);
  std::normal_distribution<float> noise(0.0f, 50.0f);
  float* value = intensity->GetPointer(0);
  for (int k = 0; k < n[2]; ++k)
  {
    for (int j = 0; j < n[1]; ++j)
    {
      for (int i = 0; i < n[0]; ++i)
      {
        const double p[3] = { i * h, j * h, k * h };
        const double trunk = SegmentDistance(p, start, fork) - 4.0;
        const double first = SegmentDistance(p, fork, ends[0]) - 2.5;
        const double second = SegmentDistance(p, fork, ends[1]) - 1.5;
        const double wall = std::min({ trunk, first, second }); // < 0 in the lumen
        const double lumen = std::clamp(0.5 - wall / h, 0.0, 1.0);
        *value++ = static_cast<float>(100.0 + 900.0 * lumen) + noise(random);
      }
    }
  }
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

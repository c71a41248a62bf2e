// SPDX-License-Identifier: BSD-3-Clause
// The vesselness against ITK's multi-scale objectness filter in the same run, on the same image
// (a noisy bright cylinder on an NX x NY x NZ grid of 0.5 mm voxels, three scales 0.8-2 mm):
// seconds of each, their ratio, and the largest difference relative to ITK's maximum.
#include "ITKVesselness.h"
#include "Vesselness.h"

#include "itkImageRegionIteratorWithIndex.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

int main(int argc, char* argv[])
{
  const unsigned nx = argc > 3 ? std::atoi(argv[1]) : 160, ny = argc > 3 ? std::atoi(argv[2]) : 160,
                 nz = argc > 3 ? std::atoi(argv[3]) : 100;
  auto image = mrnav::FloatImage::New();
  mrnav::FloatImage::RegionType region;
  region.SetSize({ nx, ny, nz });
  image->SetRegions(region);
  image->SetSpacing(0.5);
  image->Allocate();
  std::mt19937 random(1);
  std::normal_distribution<double> noise(0.0, 30.0);
  for (itk::ImageRegionIteratorWithIndex<mrnav::FloatImage> it(image, region); !it.IsAtEnd(); ++it)
  {
    mrnav::FloatImage::PointType p;
    image->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    const double d = std::hypot(p[1] - 0.25 * ny, p[2] - 0.25 * nz); // along x, mm
    it.Set(static_cast<float>(100.0 + 900.0 / (1.0 + std::exp((d - 2.0) / 0.3)) + noise(random)));
  }
  mrnav::VesselnessOptions o;
  o.SigmaMinimum = 0.8;
  o.SigmaMaximum = 2.0;
  o.NumberOfSigmaSteps = 3;

  const auto t0 = std::chrono::steady_clock::now();
  auto theirs = mrnav::ITKVesselness(image, o);
  const auto t1 = std::chrono::steady_clock::now();
  auto ours = mrnav::Vesselness(image, o);
  const auto t2 = std::chrono::steady_clock::now();

  const float* a = ours->GetBufferPointer();
  const float* b = theirs->GetBufferPointer();
  double largest = 0.0, difference = 0.0;
  for (std::size_t i = 0; i < region.GetNumberOfPixels(); ++i)
  {
    largest = std::max(largest, double(b[i]));
    difference = std::max(difference, std::abs(double(a[i]) - double(b[i])));
  }
  const double itkSeconds = std::chrono::duration<double>(t1 - t0).count();
  const double oursSeconds = std::chrono::duration<double>(t2 - t1).count();
  std::printf("voxels %u\n", nx * ny * nz);
  std::printf("itk_seconds %.3f\n", itkSeconds);
  std::printf("mrnav_seconds %.3f\n", oursSeconds);
  std::printf("speedup %.2f\n", itkSeconds / oursSeconds);
  std::printf("relative_difference %.2e\n", difference / largest);
  return 0;
}

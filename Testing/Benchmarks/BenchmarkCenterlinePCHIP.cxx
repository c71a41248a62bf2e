// SPDX-License-Identifier: BSD-3-Clause
// Throughput of PCHIP resampling: a 400-point centerline resampled to 10^6 points.
// Prints one "name points_per_second" line per case (best of several runs), for
// run_benchmarks.py to set beside SciPy measured in the same run.
#include "CenterlineResampler.h"
#include "SmoothingSpline.h"
#include "vtkMRNavCenterlinePCHIP.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include "vtkSMPTools.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <vector>

#include <sys/mman.h>

namespace
{
constexpr std::size_t InputPoints = 400;
constexpr double OutputPoints = 1e6;

double BestSeconds(const std::function<void()>& run, int repeats = 7)
{
  double best = 1e300;
  for (int i = 0; i < repeats; ++i)
  {
    const auto start = std::chrono::steady_clock::now();
    run();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  return best;
}
} // namespace

int main()
{
  // An unevenly sampled tortuous centerline, as from an image, with a radius.
  std::vector<double> xyz, radius;
  double s = 0.0;
  for (std::size_t i = 0; i < InputPoints; ++i)
  {
    s += 0.2 + 0.8 * std::abs(std::sin(1.7 * i));
    xyz.insert(xyz.end(), { 10 * std::cos(s / 13), 10 * std::sin(s / 13), 0.5 * s + std::sin(s) });
    radius.push_back(2.0 + std::sin(s / 20));
  }

  mrnav::ResampleOptions options;
  const double length = mrnav::CenterlineResampler(xyz.data(), nullptr, InputPoints, options).Length();
  options.StepLength = length / (OutputPoints - 1);
  const mrnav::CenterlineResampler line(xyz.data(), radius.data(), InputPoints, options);
  const std::size_t n = line.NumberOfSamples();

  std::vector<double> points(3 * n), scalars(4 * n), vectors(9 * n);
  mrnav::ResampleOutput positions;
  positions.Points = points.data();
  mrnav::ResampleOutput all = positions;
  all.Abscissa = scalars.data();
  all.Radius = scalars.data() + n;
  all.Curvature = scalars.data() + 2 * n;
  all.Torsion = scalars.data() + 3 * n;
  all.Tangent = vectors.data();
  all.Normal = vectors.data() + 3 * n;
  all.Binormal = vectors.data() + 6 * n;

  std::printf("core_positions %.6g\n", n / BestSeconds([&] { line.Evaluate(positions); }));
  std::printf("core_all_arrays %.6g\n", n / BestSeconds([&] { line.Evaluate(all); }));
  std::printf("core_fit_and_positions %.6g\n",
    n /
      BestSeconds(
        [&]
        {
          const mrnav::CenterlineResampler fresh(xyz.data(), nullptr, InputPoints, options);
          fresh.Evaluate(positions);
        }));

  // The smoothing spline on 10^6 noisy points of a helix (0.5 mm apart, 0.05 mm of noise), at a
  // given tolerance as from an image's voxel: input points fitted per second.
  {
    constexpr std::size_t noisy = 1000000;
    std::vector<double> arc(noisy), helix(3 * noisy);
    unsigned state = 1;
    auto jitter = [&] { return ((state = state * 1664525u + 1013904223u) >> 8) / double(1 << 24) - 0.5; };
    for (std::size_t i = 0; i < noisy; ++i)
    {
      const double t = 0.5 * i / 8.94;
      helix[3 * i] = 8 * std::cos(t) + 0.17 * jitter();
      helix[3 * i + 1] = 8 * std::sin(t) + 0.17 * jitter();
      helix[3 * i + 2] = 4 * t + 0.17 * jitter();
      arc[i] = i > 0 ? arc[i - 1] +
          std::sqrt(std::pow(helix[3 * i] - helix[3 * i - 3], 2) +
            std::pow(helix[3 * i + 1] - helix[3 * i - 2], 2) +
            std::pow(helix[3 * i + 2] - helix[3 * i - 1], 2))
                     : 0.0;
    }
    std::printf("spline_fit_points %.6g\n",
      noisy / BestSeconds([&] { mrnav::FitSmoothingSpline(arc, helix.data(), 3, 0.05); }, 3));
  }

  vtkNew<vtkPolyData> input;
  vtkNew<vtkPoints> inputPoints;
  inputPoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkDoubleArray> inputRadius;
  inputRadius->SetName("Radius");
  cells->InsertNextCell(static_cast<vtkIdType>(InputPoints));
  for (std::size_t i = 0; i < InputPoints; ++i)
  {
    cells->InsertCellPoint(inputPoints->InsertNextPoint(&xyz[3 * i]));
    inputRadius->InsertNextValue(radius[i]);
  }
  input->SetPoints(inputPoints);
  input->SetLines(cells);
  input->GetPointData()->AddArray(inputRadius);

  vtkNew<vtkMRNavCenterlinePCHIP> filter;
  filter->SetInputData(input);
  filter->SetStepLength(options.StepLength);
  auto runFilter = [&](bool geometry, const char* name)
  {
    filter->SetComputeGeometry(geometry);
    const double seconds = BestSeconds(
      [&]
      {
        filter->Modified();
        filter->Update();
      });
    std::printf("%s %.6g\n", name, filter->GetOutput()->GetNumberOfPoints() / seconds);
  };
  runFilter(false, "filter_positions_radius");
  runFilter(true, "filter_all_arrays");

  // The floor for any filter that returns fresh arrays: allocating and first touching the
  // same 136 bytes per point (16 doubles and a 64-bit connectivity id), in 2 MiB-aligned
  // blocks advised as huge pages as the filter allocates them.
  std::printf("fresh_output_memory %.6g\n",
    n /
      BestSeconds(
        [&]
        {
          for (std::size_t values : { 3 * n, n, n, n, n, 3 * n, 3 * n, 3 * n, n })
          {
            void* memory = nullptr;
            const std::size_t bytes = values * sizeof(double);
            if (posix_memalign(&memory, std::size_t(2) << 20, bytes) != 0)
            {
              std::abort();
            }
#ifdef MADV_HUGEPAGE
            madvise(memory, bytes / (std::size_t(2) << 20) * (std::size_t(2) << 20), MADV_HUGEPAGE);
#endif
            std::memset(memory, 1, bytes);
            std::free(memory);
          }
        }));

  if (vtkSMPTools::SetBackend("STDThread"))
  {
    vtkSMPTools::Initialize(2);
    runFilter(true, "filter_all_arrays_2_threads");
  }
  std::printf("samples %zu\n", n);
  return 0;
}

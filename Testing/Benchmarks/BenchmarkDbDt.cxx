// SPDX-License-Identifier: BSD-3-Clause
// Throughput of the dB/dt analysis: a 10^7-sample gradient waveform, core and filter.
#include "GradientSafety.h"
#include "vtkMRNavDbDtCalculator.h"

#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkTable.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

int main()
{
  constexpr std::size_t n = 10000000;
  // 1e-4 s steps: every 100 ms a new command reached through a ramp, on each axis.
  std::vector<double> time(n), gradient(3 * n);
  double g[3] = { 0, 0, 0 };
  for (std::size_t i = 0; i < n; ++i)
  {
    time[i] = i * 1e-4;
    for (int a = 0; a < 3; ++a)
    {
      const double target = 0.02 * std::sin(0.7 * (i / 1000) + a);
      g[a] += std::max(-0.02, std::min(0.02, target - g[a]));
      gradient[3 * i + a] = g[a];
    }
  }
  auto seconds = [](auto&& run)
  {
    double best = 1e300;
    for (int r = 0; r < 3; ++r)
    {
      const auto start = std::chrono::steady_clock::now();
      run();
      best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
    return best;
  };
  std::vector<double> dbdt(3 * n), magnitude(n), ramp(n), limit(n);
  std::vector<signed char> ok(n);
  mrnav::DbDtArrays out;
  out.DbDt = dbdt.data();
  out.DbDtMagnitude = magnitude.data();
  out.RampDuration = ramp.data();
  out.LimitNormal = limit.data();
  out.CompliantNormal = ok.data();
  const double core = seconds([&] { mrnav::AnalyzeDbDt(time.data(), gradient.data(), n, {}, out); });
  std::printf("dbdt_core_seconds %.6g\n", core);

  vtkNew<vtkTable> table;
  vtkNew<vtkDoubleArray> t, G;
  t->SetName("Time");
  G->SetName("Gradient");
  G->SetNumberOfComponents(3);
  t->SetArray(time.data(), static_cast<vtkIdType>(n), 1);
  for (double& v : gradient)
  {
    v *= 1e3; // mT/m for the filter
  }
  G->SetArray(gradient.data(), static_cast<vtkIdType>(3 * n), 1);
  table->AddColumn(t);
  table->AddColumn(G);
  vtkNew<vtkMRNavDbDtCalculator> filter;
  filter->SetInputData(table);
  const double wrapped = seconds(
    [&]
    {
      filter->Modified();
      filter->Update();
    });
  std::printf("dbdt_filter_seconds %.6g\n", wrapped);
  std::printf("dbdt_samples %zu\n", n);
  return 0;
}

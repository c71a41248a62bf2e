// SPDX-License-Identifier: BSD-3-Clause
// The peak resident memory of this process so far (MB), for the benchmarks.
#pragma once

#include <sys/resource.h>

namespace mrnav
{
inline double PeakMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}
} // namespace mrnav

// SPDX-License-Identifier: BSD-3-Clause
// libFuzzer target: a flow waveform table through the core's parser, in the unit the first byte
// chooses. Only the parser's own error (std::invalid_argument) may leave it, and what it returns
// must be a waveform: at least two samples, finite, times increasing.
#include "FlowWaveform.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size < 1)
  {
    return 0;
  }
  std::istringstream stream(std::string(reinterpret_cast<const char*>(data) + 1, size - 1));
  try
  {
    const mrnav::FlowWaveform w = mrnav::ReadFlowWaveform(stream, static_cast<mrnav::FlowUnit>(data[0] % 3));
    if (w.Time.size() < 2 || w.Time.size() != w.FlowRate.size())
    {
      std::abort();
    }
    for (std::size_t i = 0; i < w.Time.size(); ++i)
    {
      if (!std::isfinite(w.Time[i]) || !std::isfinite(w.FlowRate[i]) ||
        (i > 0 && !(w.Time[i] > w.Time[i - 1])))
      {
        std::abort();
      }
    }
  }
  catch (const std::invalid_argument&)
  {
  }
  return 0;
}

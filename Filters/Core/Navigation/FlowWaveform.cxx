// SPDX-License-Identifier: BSD-3-Clause
#include "FlowWaveform.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mrnav
{

double MillilitresPerSecondPer(FlowUnit unit)
{
  switch (unit)
  {
    case FlowUnit::CubicMetresPerSecond:
      return 1e6;
    case FlowUnit::LitresPerMinute:
      return 1000.0 / 60.0;
    default:
      return 1.0;
  }
}

std::string FlowRateOutOfBounds(double flowRate)
{
  if (std::isfinite(flowRate) && std::abs(flowRate) <= MaximumFlowRate)
  {
    return "";
  }
  std::ostringstream s;
  s << flowRate << " ml/s, beyond the bound of " << MaximumFlowRate
    << " ml/s (1 m3/s; the aorta peaks near 500 ml/s): check the value and its unit";
  return s.str();
}

FlowWaveform ReadFlowWaveform(std::istream& stream, FlowUnit unit)
{
  const double scale = MillilitresPerSecondPer(unit);
  FlowWaveform waveform;
  std::string line;
  std::size_t number = 0;
  auto fail = [&number](const std::string& what)
  { throw std::invalid_argument("line " + std::to_string(number) + ": " + what); };
  while (std::getline(stream, line))
  {
    ++number;
    for (char& c : line)
    {
      if (c == ',' || c == ';' || c == '\t' || c == '\r')
      {
        c = ' ';
      }
    }
    const std::size_t start = line.find_first_not_of(' ');
    if (start == std::string::npos || line[start] == '#')
    {
      continue;
    }
    std::vector<double> values;
    std::istringstream fields(line);
    std::string field;
    while (fields >> field)
    {
      char* end = nullptr;
      const double v = std::strtod(field.c_str(), &end);
      if (end == field.c_str() || *end != '\0')
      {
        fail("'" + field + "' is not a number; the table must hold two numeric columns, time (s) and flow.");
      }
      values.push_back(v);
    }
    if (values.size() != 2)
    {
      fail(
        "found " + std::to_string(values.size()) + " columns; the table must hold two, time (s) and flow.");
    }
    if (!std::isfinite(values[0]) || !std::isfinite(values[1]))
    {
      fail("NaN or infinite value; every time and flow must be finite.");
    }
    const std::string beyond = FlowRateOutOfBounds(values[1] * scale);
    if (!beyond.empty())
    {
      fail("the flow is " + beyond + " (FlowUnit).");
    }
    if (!waveform.Time.empty() && !(values[0] > waveform.Time.back()))
    {
      fail("time " + std::to_string(values[0]) + " s does not increase; sort the samples by time.");
    }
    if (waveform.Time.size() == MaximumWaveformSamples)
    {
      fail("more than " + std::to_string(MaximumWaveformSamples) + " samples; resample the waveform.");
    }
    waveform.Time.push_back(values[0]);
    waveform.FlowRate.push_back(values[1] * scale);
  }
  if (waveform.Time.size() < 2)
  {
    throw std::invalid_argument("the table holds " + std::to_string(waveform.Time.size()) +
      " sample(s); a waveform needs at least two (time, flow) rows.");
  }
  return waveform;
}

FlowWaveform ReadFlowWaveformFile(const std::string& path, FlowUnit unit)
{
  std::ifstream stream(path, std::ios::binary | std::ios::ate);
  if (path.empty() || !stream)
  {
    throw std::invalid_argument("the waveform file '" + path + "' does not exist; check the path.");
  }
  const long long size = static_cast<long long>(stream.tellg());
  if (size > MaximumWaveformFileSize)
  {
    throw std::invalid_argument("the waveform file " + path + " is " + std::to_string(size) +
      " bytes, too large for a (time, flow) table; is it the right file?");
  }
  stream.seekg(0);
  try
  {
    return ReadFlowWaveform(stream, unit);
  }
  catch (const std::invalid_argument& e)
  {
    throw std::invalid_argument(path + ", " + e.what());
  }
}

} // namespace mrnav

// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: a blood flow waveform read from a two-column text table (VTK-free).
//
// The format openBF writes for its inlets (e.g. Boileau et al. 2015's benchmark): one sample
// per line, time then flow, separated by blanks, a comma or a semicolon; blank lines and lines
// starting with '#' are ignored. Times in seconds, strictly increasing.
#pragma once

#include <cstddef>
#include <istream>
#include <string>
#include <vector>

namespace mrnav
{

enum class FlowUnit
{
  MillilitresPerSecond = 0,
  CubicMetresPerSecond = 1, ///< openBF's .dat inlets
  LitresPerMinute = 2
};

/// Millilitres per second in one unit of `unit`.
double MillilitresPerSecondPer(FlowUnit unit);

struct FlowWaveform
{
  std::vector<double> Time;     ///< s
  std::vector<double> FlowRate; ///< ml/s
};

/// Parses a table; throws std::invalid_argument naming the line and the fix when a line is not
/// two finite numbers, a flow exceeds MaximumFlowRate, times do not increase, fewer than two
/// samples are found, or the table holds more than MaximumWaveformSamples rows.
FlowWaveform ReadFlowWaveform(std::istream& stream, FlowUnit unit);

constexpr std::size_t MaximumWaveformSamples = 10000000;

/// The largest |flow| (ml/s) a waveform or a mean may hold: 1 m3/s, two thousand times the
/// aorta's systolic peak (about 500 ml/s). Anything larger is a wrong unit or a damaged value,
/// and near the double's limit the model's speeds and drag would overflow to inf and NaN.
constexpr double MaximumFlowRate = 1e6;

/// "" when `flowRate` (ml/s) is finite and within MaximumFlowRate; else a phrase naming the value
/// and the bound, for the caller to prefix with where the value came from.
std::string FlowRateOutOfBounds(double flowRate);

/// Reads a table file: throws std::invalid_argument when it is missing, larger than
/// MaximumWaveformFileSize (a waveform table is small), or not a valid table (the message then
/// names the file and the line).
FlowWaveform ReadFlowWaveformFile(const std::string& path, FlowUnit unit);

constexpr long long MaximumWaveformFileSize = 512LL << 20;

} // namespace mrnav

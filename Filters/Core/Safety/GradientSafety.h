// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: dB/dt of gradient waveforms against the IEC 60601-2-33 limits (VTK-free).
//
// The seed's eq (14): dB/dt = slew rate x r, with r the distance from the isocentre (0.5 m in
// the seed). IEC 60601-2-33 limits peripheral nerve stimulation by the effective stimulus
// duration t (ms; for a single ramp, its duration): normal operating mode 0.8 x 20 T/s x
// (1 + 0.36 / t), first level 1.0 x 20 T/s x (1 + 0.36 / t); and cardiac stimulation by
// 20 T/s / (1 - exp(-t / 3)). FDA guidance names no number in T/s; IEC is the operational limit.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace mrnav
{

enum class SafetyMode
{
  None = 0,
  Normal = 1,
  FirstLevel = 2
};

/// IEC 60601-2-33 limits (T/s) for an effective stimulus duration in seconds.
double IecLimitNormal(double duration);
double IecLimitFirstLevel(double duration);
double IecLimitCardiac(double duration);

/// The shortest ramp (s) that changes a gradient by `change` (T/m) without exceeding `maxSlewRate`
/// (T/m/s) nor, at distance `distance` (m), the mode's dB/dt limit.
double ShortestSafeRamp(double change, double maxSlewRate, SafetyMode mode, double distance);

struct DbDtOptions
{
  double Distance = 0.5;          ///< m, the seed's eq (14)
  double PatientRadius = 0.25;    ///< m, a second distance reported alongside
  double GradientScale = 1.0;     ///< turns the gradient values into T/m (1e-3 for mT/m)
  double RampDurationScale = 1.0; ///< unit of the RampDuration output per second (1e3 for ms)
};

/// Where the per-interval results go (n - 1 intervals for n samples); any pointer may be null.
/// Vectors are xyz triples. Interval i is [t_i, t_i+1].
struct DbDtArrays
{
  double* SlewRate = nullptr;      ///< T/m/s per axis
  double* DbDt = nullptr;          ///< T/s per axis at Distance
  double* DbDtMagnitude = nullptr; ///< T/s at Distance
  double* DbDtAtPatient = nullptr; ///< T/s, magnitude at PatientRadius
  double* RampDuration = nullptr; ///< the shortest ramp through the interval (0: none), s x RampDurationScale
  double* LimitNormal = nullptr;  ///< T/s for that ramp
  double* LimitFirstLevel = nullptr;
  double* LimitCardiac = nullptr;
  signed char* CompliantNormal = nullptr; ///< 1 when every axis is within its ramp's limit
  signed char* CompliantFirstLevel = nullptr;
};

struct DbDtSummary
{
  double PeakDbDt = 0.0;          ///< T/s, largest |dB/dt| of one axis at Distance
  double PeakDbDtAtPatient = 0.0; ///< T/s at PatientRadius
  double PeakSlewRate = 0.0;      ///< T/m/s, largest of one axis
  double WorstMarginNormal = 0.0; ///< T/s, least (limit - |dB/dt|) in normal mode
  double WorstMarginFirstLevel = 0.0;
  double WorstTime = 0.0; ///< s, start of the ramp with the least normal-mode margin
  bool CompliantNormal = true, CompliantFirstLevel = true;
  std::size_t Ramps = 0;
};

/// Splits each axis of a gradient waveform (T/m, xyz per sample, at strictly increasing times in
/// s) into ramps — runs of intervals whose slew keeps one sign — and checks every interval
/// against the limits of its ramp's duration. Throws std::invalid_argument for fewer than two
/// samples, times that do not increase, NaN, or a non-positive distance.
DbDtSummary AnalyzeDbDt(const double* time, const double* gradient, std::size_t n, const DbDtOptions& options,
  const DbDtArrays& out);

} // namespace mrnav

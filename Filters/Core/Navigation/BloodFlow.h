// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: blood flow rate waveforms Q(t) (VTK-free; s and ml/s).
//
// Normal and Tachycardia are one arterial cycle drawn through control points (PCHIP, periodic)
// and scaled to the requested mean:
//  - ejection (systole) lasts LVET = 413 - 1.7 HR ms (Weissler, Harris & Schoenfeld, Circulation
//    37 (1968) 149: the regression in healthy men), so a faster heart shortens diastole much
//    more than systole (Chung, Karamanoglu & Kovacs, Am J Physiol Heart 287 (2004) H2003);
//  - shape from the common carotid inlet of Boileau et al. 2015 (the openBF benchmark): systolic
//    peak about twice the mean at a third of ejection, end-diastolic flow about 0.6 of the mean,
//    and a dicrotic notch at the end of ejection followed by the dicrotic wave.
#pragma once

#include "FlowWaveform.h"

#include <cstddef>
#include <vector>

namespace mrnav
{

enum class FlowPreset
{
  Steady = 0,
  Normal = 1,
  Tachycardia = 2,
  Table = 3
};

/// Left-ventricular ejection time (s) at a heart rate (bpm), Weissler 1968, clamped to 0.1 s.
double EjectionTime(double heartRate);

/// The heart rate a preset runs at (bpm): `heartRate` when positive, else the preset's own (70,
/// tachycardia 130); 0 for the steady and table flows, which have none.
double EffectiveHeartRate(FlowPreset preset, double heartRate);

/// The cycle length (s) of a preset at a heart rate: 60 / HR, or `duration` for Steady.
double PresetPeriod(FlowPreset preset, double heartRate, double duration);

/// Samples a preset (not Table) every `interval` s over [0, duration]; throws
/// std::invalid_argument for non-positive heart rate, negative mean, or bad durations.
FlowWaveform MakeFlowWaveform(
  FlowPreset preset, double heartRate, double meanFlowRate, double duration, double interval);

/// Q(t) from a sampled waveform, linear between samples; outside the table it repeats with
/// `period` (default: last - first time, so a table of one cycle describes every cycle).
/// Throws std::invalid_argument for fewer than two samples, NaN, or times that do not increase.
class PeriodicFlow
{
public:
  explicit PeriodicFlow(double constantFlowRate);
  explicit PeriodicFlow(const FlowWaveform& waveform, double period = 0.0);
  double At(double t) const;
  double Mean() const;
  double Peak() const;
  /// Whether the flow is steady: constant, or a table of one value.
  bool Steady() const;
  /// The first time t >= 0 at which the cycle is `phaseAfterPeak` of a period past its peak
  /// (the first largest sample of the first cycle); 0 for a steady flow, which has no cycle.
  double TimeAfterPeak(double phaseAfterPeak) const;
  /// The same waveform times `factor` (>= 0): the flow left by an occlusion upstream.
  PeriodicFlow Scaled(double factor) const;

  double Period() const { return this->CyclePeriod; }

private:
  std::vector<double> Time, Flow;
  double CyclePeriod = 1.0;
  double Largest = 0.0, Smallest = 0.0; ///< of the samples: the planners ask for the peak per point
  bool Constant = false;                ///< steady flow: At() skips the table
};

} // namespace mrnav

// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: the scanner-side parts of the navigation stepper (VTK-free, SI units).
//
//  - Clock: fires every Period steps (a counter: no division in the step loop);
//  - Tracker: the position sampled every TrackingPeriod with Gaussian noise, visible to the
//    controller after TrackingLatency (velocity by finite difference of the samples);
//  - GradientRamp: each axis moves towards its command in ramps limited by MaxSlewRate and, with
//    RampSafety, long enough that dB/dt stays inside that IEC mode, rounded up to whole steps;
//    it keeps the exact waveform's breakpoints and its peaks.
#pragma once

#include "NavigationModel.h"

#include <cmath>
#include <deque>
#include <random>
#include <utility>
#include <vector>

namespace mrnav
{

struct Clock
{
  long long Period, Phase = 0;
  bool Tick()
  {
    const bool fire = this->Phase == 0;
    this->Phase = this->Phase + 1 == this->Period ? 0 : this->Phase + 1;
    return fire;
  }
};

/// A tracked position as the controller sees it.
struct TrackedPosition
{
  Vector3 Position = Vector3::Zero(), Velocity = Vector3::Zero();
  double Time = 0.0; ///< s, when the position was sampled (not when it arrived)
  bool Valid = false;
};

class Tracker
{
public:
  /// `interval`: the tracking period as the step grid realises it (s).
  Tracker(const NavigationOptions& options, double interval);
  /// Samples x at time t when due (`sample`), then delivers what has arrived by t.
  /// Returns true when a new position became visible.
  bool Advance(bool sample, double t, double dt, const Vector3& x);
  const TrackedPosition& Latest() const { return this->Seen; }

private:
  double Noise, Latency, Interval;
  std::mt19937 Random;
  std::normal_distribution<double> Gaussian;
  std::deque<std::pair<double, Vector3>> Pending; ///< (sample time, position)
  TrackedPosition Seen;
};

class GradientRamp
{
public:
  GradientRamp(const NavigationOptions& options, double dt);
  /// One step towards `target` (T/m); returns the gradient after the step.
  const Vector3& Advance(const Vector3& target, double t);
  const Vector3& Gradient() const { return this->G; }
  double PeakGradient() const { return std::sqrt(this->Peak2); }
  double PeakSlewRate() const { return this->PeakSlew; }
  /// The waveform's breakpoints (s, T/m), closed at time t.
  std::vector<std::pair<double, Vector3>> Waveform(double t) const;

private:
  double MaxSlewRate, Distance, Dt;
  SafetyMode Safety;
  Vector3 G = Vector3::Zero(), Target = Vector3::Zero(), Rate, PreviousChange = Vector3::Zero();
  double Peak2 = 0.0, PeakSlew = 0.0; ///< the largest |G|^2, and per-axis rate
  bool First = true;
  std::vector<std::pair<double, Vector3>> Breakpoints;
};

} // namespace mrnav

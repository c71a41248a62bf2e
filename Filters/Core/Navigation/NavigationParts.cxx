// SPDX-License-Identifier: BSD-3-Clause
#include "NavigationParts.h"

#include <algorithm>
#include <cmath>

namespace mrnav
{

Tracker::Tracker(const NavigationOptions& o, double interval)
  : Noise(o.TrackingNoise)
  , Latency(o.TrackingLatency)
  , Interval(interval)
  , Random(o.NoiseSeed)
  , Gaussian(0.0, o.TrackingNoise > 0.0 ? o.TrackingNoise : 1.0)
{
}

bool Tracker::Advance(bool sample, double t, double dt, const Vector3& x)
{
  if (sample)
  {
    Vector3 measured = x;
    if (this->Noise > 0.0)
    {
      measured +=
        Vector3(this->Gaussian(this->Random), this->Gaussian(this->Random), this->Gaussian(this->Random));
    }
    this->Pending.emplace_back(t, measured);
  }
  bool arrived = false;
  while (!this->Pending.empty() && this->Pending.front().first + this->Latency <= t + 0.5 * dt)
  {
    if (this->Seen.Valid)
    {
      this->Seen.Velocity = (this->Pending.front().second - this->Seen.Position) / this->Interval;
    }
    this->Seen.Position = this->Pending.front().second;
    this->Seen.Time = this->Pending.front().first;
    this->Seen.Valid = true;
    this->Pending.pop_front();
    arrived = true;
  }
  return arrived;
}

GradientRamp::GradientRamp(const NavigationOptions& o, double dt)
  : MaxSlewRate(o.MaxSlewRate)
  , Distance(o.SafetyDistance)
  , Dt(dt)
  , Safety(o.RampSafety)
  , Rate(Vector3::Constant(o.MaxSlewRate))
{
}

const Vector3& GradientRamp::Advance(const Vector3& target, double t)
{
  if (target == this->G && !this->First && this->PreviousChange.isZero(0.0))
  {
    this->Target = target; // holding: no slope change, nothing to record
    return this->G;
  }
  if (target != this->Target)
  {
    // Plan the ramp of each axis: slew-limited, and with RampSafety long enough for its dB/dt
    // limit, in whole steps so that the discrete ramp keeps the planned rate throughout.
    this->Target = target;
    for (int axis = 0; axis < 3; ++axis)
    {
      const double delta = std::abs(target[axis] - this->G[axis]);
      const double duration = ShortestSafeRamp(delta, this->MaxSlewRate, this->Safety, this->Distance);
      const double steps = std::max(1.0, std::ceil(duration / this->Dt - 1e-9));
      this->Rate[axis] = delta > 0.0 ? delta / (steps * this->Dt) : this->MaxSlewRate;
    }
  }
  const Vector3 maxChange = this->Rate * this->Dt;
  const Vector3 change = (target - this->G).cwiseMax(-maxChange).cwiseMin(maxChange);
  // The waveform's breakpoints: wherever an axis changes slope.
  if (this->First || (change - this->PreviousChange).cwiseAbs().maxCoeff() > 1e-15)
  {
    this->Breakpoints.emplace_back(t, this->G);
    this->First = false;
  }
  this->PreviousChange = change;
  this->G += change;
  this->PeakSlew = std::max(this->PeakSlew, change.cwiseAbs().maxCoeff() / this->Dt);
  this->Peak2 = std::max(this->Peak2, this->G.squaredNorm());
  return this->G;
}

std::vector<std::pair<double, Vector3>> GradientRamp::Waveform(double t) const
{
  std::vector<std::pair<double, Vector3>> waveform = this->Breakpoints;
  waveform.emplace_back(t, this->G);
  return waveform;
}

} // namespace mrnav

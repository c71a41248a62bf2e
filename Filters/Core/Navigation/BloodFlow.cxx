// SPDX-License-Identifier: BSD-3-Clause
#include "BloodFlow.h"

#include "PiecewiseCubic.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace mrnav
{
namespace
{
// One cycle as (time, relative flow) control points; ejection E and diastole D scale their parts.
// The dicrotic notch and wave sit 0.05 and 0.12 s after ejection at 70 bpm, scaled with ejection.
PiecewiseCubic PulseShape(double heartRate, double& period, double& mean)
{
  period = 60.0 / heartRate;
  const double E = EjectionTime(heartRate);
  const double D = period - E;
  const double s = E / EjectionTime(70.0);
  const double t[] = { 0.0, 0.12 * E, 0.33 * E, 0.62 * E, E, E + 0.05 * s, E + 0.12 * s, E + 0.5 * D,
    period };
  const double q[] = { 0.60, 1.20, 1.98, 1.40, 0.78, 1.02, 0.88, 0.68, 0.60 };
  constexpr std::size_t n = 9;
  // Periodic: the cycle with a copy before and after it, so slopes at its ends match.
  std::vector<double> knots, values;
  for (int copy = -1; copy <= 1; ++copy)
  {
    for (std::size_t k = 0; k + 1 < n; ++k)
    {
      knots.push_back(t[k] + copy * period);
      values.push_back(q[k]);
    }
  }
  knots.push_back(t[n - 1] + period);
  values.push_back(q[n - 1]);
  PiecewiseCubic shape = MakePchip(knots, values.data(), 1);
  // The cycle mean, by Simpson's rule on a fine grid (the shape is smooth between knots).
  constexpr int steps = 4000;
  const double h = period / steps;
  double sum = 0.0;
  for (int i = 0; i <= steps; ++i)
  {
    double v;
    const double ti = i * h;
    shape.Evaluate(shape.FindInterval(ti), ti, 0, &v);
    sum += v * ((i == 0 || i == steps) ? 1.0 : (i % 2 ? 4.0 : 2.0));
  }
  mean = sum * h / 3.0 / period;
  return shape;
}
} // namespace

double EjectionTime(double heartRate)
{
  return std::max(0.1, 0.413 - 0.0017 * heartRate);
}

FlowWaveform MakeFlowWaveform(
  FlowPreset preset, double heartRate, double meanFlowRate, double duration, double interval)
{
  if (!(meanFlowRate >= 0.0) || !std::isfinite(meanFlowRate))
  {
    throw std::invalid_argument("MeanFlowRate must be a finite flow >= 0 ml/s.");
  }
  if (!FlowRateOutOfBounds(meanFlowRate).empty())
  {
    throw std::invalid_argument("MeanFlowRate is " + FlowRateOutOfBounds(meanFlowRate) + ".");
  }
  // An interval longer than the duration would leave one sample (an infinite one, a NaN time).
  if (!(duration > 0.0) || !(interval > 0.0) || !std::isfinite(duration) || !(interval <= duration) ||
    duration / interval > 1e7)
  {
    throw std::invalid_argument("Duration and SampleInterval must be finite and > 0 s, the interval at most "
                                "the duration, with at most 1e7 "
                                "samples.");
  }
  const bool pulsatile = preset == FlowPreset::Normal || preset == FlowPreset::Tachycardia;
  if (pulsatile && !(heartRate >= 20.0 && heartRate <= 250.0))
  {
    throw std::invalid_argument("HeartRate must lie within 20-250 bpm.");
  }
  if (preset == FlowPreset::Table)
  {
    throw std::invalid_argument("the Table preset reads its waveform from a file.");
  }
  FlowWaveform waveform;
  const std::size_t n = static_cast<std::size_t>(std::floor(duration / interval + 1e-9)) + 1;
  double period = 1.0, mean = 1.0;
  const PiecewiseCubic shape = pulsatile ? PulseShape(heartRate, period, mean) : PiecewiseCubic();
  for (std::size_t i = 0; i < n; ++i)
  {
    const double t = std::min(i * interval, duration);
    double q = meanFlowRate;
    if (pulsatile)
    {
      const double phase = t - std::floor(t / period) * period;
      shape.Evaluate(shape.FindInterval(phase), phase, 0, &q);
      q *= meanFlowRate / mean;
    }
    if (!FlowRateOutOfBounds(q).empty())
    {
      throw std::invalid_argument(
        "MeanFlowRate " + std::to_string(meanFlowRate) + " ml/s peaks at " + FlowRateOutOfBounds(q) + ".");
    }
    waveform.Time.push_back(t);
    waveform.FlowRate.push_back(q);
  }
  return waveform;
}

double EffectiveHeartRate(FlowPreset preset, double heartRate)
{
  if (preset != FlowPreset::Normal && preset != FlowPreset::Tachycardia)
  {
    return 0.0;
  }
  return heartRate > 0.0 ? heartRate : (preset == FlowPreset::Tachycardia ? 130.0 : 70.0);
}

double PresetPeriod(FlowPreset preset, double heartRate, double duration)
{
  return preset == FlowPreset::Normal || preset == FlowPreset::Tachycardia ? 60.0 / heartRate : duration;
}

PeriodicFlow::PeriodicFlow(double constantFlowRate)
  : Time{ 0.0, 1.0 }
  , Flow{ constantFlowRate, constantFlowRate }
  , Largest(constantFlowRate)
  , Smallest(constantFlowRate)
  , Constant(true)
{
  if (!(constantFlowRate >= 0.0) || !std::isfinite(constantFlowRate))
  {
    throw std::invalid_argument(
      "MeanFlowRate must be a finite flow >= 0 ml/s (FlowDirection -1 reverses it).");
  }
  if (!FlowRateOutOfBounds(constantFlowRate).empty())
  {
    throw std::invalid_argument("MeanFlowRate is " + FlowRateOutOfBounds(constantFlowRate) + ".");
  }
}

PeriodicFlow::PeriodicFlow(const FlowWaveform& waveform, double period)
  : Time(waveform.Time)
  , Flow(waveform.FlowRate)
{
  if (this->Time.size() < 2 || this->Time.size() != this->Flow.size())
  {
    throw std::invalid_argument("a flow waveform needs at least two (time, flow) samples.");
  }
  for (std::size_t i = 0; i < this->Time.size(); ++i)
  {
    if (!std::isfinite(this->Time[i]) || !std::isfinite(this->Flow[i]) ||
      (i > 0 && !(this->Time[i] > this->Time[i - 1])))
    {
      throw std::invalid_argument("the flow waveform's sample " + std::to_string(i) +
        " has a NaN, or a time that does not increase; sort and clean the table.");
    }
    if (!FlowRateOutOfBounds(this->Flow[i]).empty())
    {
      throw std::invalid_argument("the flow waveform's sample " + std::to_string(i) + " is " +
        FlowRateOutOfBounds(this->Flow[i]) + ".");
    }
  }
  const double span = this->Time.back() - this->Time.front();
  this->CyclePeriod = period > 0.0 && period <= span ? period : span;
  const auto [smallest, largest] = std::minmax_element(this->Flow.begin(), this->Flow.end());
  this->Smallest = *smallest;
  this->Largest = *largest;
}

double PeriodicFlow::At(double t) const
{
  if (this->Constant)
  {
    return this->Flow.front();
  }
  const double t0 = this->Time.front();
  double phase = t;
  if (t < t0 || t > this->Time.back())
  {
    phase = t0 + std::fmod(std::fmod(t - t0, this->CyclePeriod) + this->CyclePeriod, this->CyclePeriod);
  }
  const auto it = std::upper_bound(this->Time.begin(), this->Time.end(), phase);
  const std::size_t k =
    std::min<std::size_t>(std::max<std::ptrdiff_t>(it - this->Time.begin(), 1), this->Time.size() - 1);
  const double w = (phase - this->Time[k - 1]) / (this->Time[k] - this->Time[k - 1]);
  return this->Flow[k - 1] + w * (this->Flow[k] - this->Flow[k - 1]);
}

double PeriodicFlow::Mean() const
{
  double area = 0.0;
  for (std::size_t k = 1; k < this->Time.size(); ++k)
  {
    area += 0.5 * (this->Flow[k] + this->Flow[k - 1]) * (this->Time[k] - this->Time[k - 1]);
  }
  return area / (this->Time.back() - this->Time.front());
}

double PeriodicFlow::Peak() const
{
  return this->Largest;
}

bool PeriodicFlow::Steady() const
{
  return this->Constant || this->Largest == this->Smallest;
}

double PeriodicFlow::TimeAfterPeak(double phaseAfterPeak) const
{
  if (this->Steady())
  {
    return 0.0;
  }
  const auto cycleEnd =
    std::upper_bound(this->Time.begin(), this->Time.end(), this->Time.front() + this->CyclePeriod);
  const std::size_t peak =
    std::max_element(this->Flow.begin(), this->Flow.begin() + (cycleEnd - this->Time.begin())) -
    this->Flow.begin();
  const double t = this->Time[peak] + phaseAfterPeak * this->CyclePeriod;
  const double wrapped = t - std::floor(t / this->CyclePeriod) * this->CyclePeriod;
  return wrapped < this->CyclePeriod ? wrapped : 0.0; // rounding can land on the period itself
}

PeriodicFlow PeriodicFlow::Scaled(double factor) const
{
  if (!(factor >= 0.0) || !std::isfinite(factor))
  {
    throw std::invalid_argument("a flow fraction must be finite and >= 0 (0: no flow, 1: all of it).");
  }
  PeriodicFlow scaled = *this;
  for (double& q : scaled.Flow)
  {
    q *= factor;
  }
  scaled.Largest *= factor;
  scaled.Smallest *= factor;
  return scaled;
}

} // namespace mrnav

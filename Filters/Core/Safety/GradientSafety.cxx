// SPDX-License-Identifier: BSD-3-Clause
#include "GradientSafety.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mrnav
{
namespace
{
constexpr double Rheobase = 20.0;            // T/s
constexpr double Chronaxie = 0.36e-3;        // s
constexpr double CardiacTimeConstant = 3e-3; // s
constexpr double Infinity = std::numeric_limits<double>::infinity();
} // namespace

double IecLimitNormal(double t)
{
  return 0.8 * Rheobase * (1.0 + Chronaxie / t);
}

double IecLimitFirstLevel(double t)
{
  return 1.0 * Rheobase * (1.0 + Chronaxie / t);
}

double IecLimitCardiac(double t)
{
  return Rheobase / (1.0 - std::exp(-t / CardiacTimeConstant));
}

double ShortestSafeRamp(double change, double maxSlewRate, SafetyMode mode, double distance)
{
  const double magnitude = std::abs(change);
  double t = magnitude / maxSlewRate;
  if (mode != SafetyMode::None && magnitude > 0.0)
  {
    // |change| / t * r <= f * 20 (1 + 0.36 ms / t)  <=>  t >= |change| r / (f 20) - 0.36 ms.
    const double factor = mode == SafetyMode::Normal ? 0.8 : 1.0;
    t = std::max(t, magnitude * distance / (factor * Rheobase) - Chronaxie);
  }
  return t;
}

DbDtSummary AnalyzeDbDt(const double* time, const double* gradient, std::size_t n, const DbDtOptions& options,
  const DbDtArrays& out)
{
  if (n < 2)
  {
    throw std::invalid_argument("the waveform has " + std::to_string(n) +
      " sample(s); dB/dt needs at least two (time, gradient) samples.");
  }
  if (!(options.Distance > 0.0) || !(options.PatientRadius > 0.0) || !std::isfinite(options.Distance) ||
    !std::isfinite(options.PatientRadius))
  {
    throw std::invalid_argument(
      "Distance and PatientRadius must be finite distances > 0 m from the isocentre.");
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    const double* g = gradient + 3 * i;
    if (!std::isfinite(time[i]) || !std::isfinite(g[0]) || !std::isfinite(g[1]) || !std::isfinite(g[2]))
    {
      throw std::invalid_argument("sample " + std::to_string(i) + " has a NaN or infinite time or gradient.");
    }
    if (i > 0 && !(time[i] > time[i - 1]))
    {
      throw std::invalid_argument("the time at sample " + std::to_string(i) +
        " does not increase; sort the samples by time and drop duplicates.");
    }
  }

  const std::size_t m = n - 1; // intervals
  const double r = options.Distance, scale = options.GradientScale;
  // Interval arrays the analysis needs whether or not the caller asked for them.
  std::vector<double> ownRamp(out.RampDuration ? 0 : m), ownMagnitude(out.DbDtMagnitude ? 0 : m);
  std::vector<signed char> ownNormal(out.CompliantNormal ? 0 : m), ownFirst(out.CompliantFirstLevel ? 0 : m);
  double* ramp = out.RampDuration ? out.RampDuration : ownRamp.data();
  double* magnitude = out.DbDtMagnitude ? out.DbDtMagnitude : ownMagnitude.data();
  signed char* normal = out.CompliantNormal ? out.CompliantNormal : ownNormal.data();
  signed char* first = out.CompliantFirstLevel ? out.CompliantFirstLevel : ownFirst.data();
  std::fill(ramp, ramp + m, Infinity);
  std::fill(magnitude, magnitude + m, 0.0);
  std::fill(normal, normal + m, 1);
  std::fill(first, first + m, 1);

  DbDtSummary summary;
  summary.WorstMarginNormal = summary.WorstMarginFirstLevel = Infinity;
  auto signOf = [](double v) { return (v > 1e-12) - (v < -1e-12); };
  for (int axis = 0; axis < 3; ++axis)
  {
    // The slew's sign is the change's (times increase): runs are found without dividing.
    auto change = [&](std::size_t k)
    { return (gradient[3 * (k + 1) + axis] - gradient[3 * k + axis]) * scale; };
    std::size_t i = 0;
    while (i < m)
    {
      // The run [i, j) of intervals whose slew keeps one sign: a ramp (or a plateau, sign 0).
      const int sign = signOf(change(i));
      std::size_t j = i + 1;
      while (sign != 0 && j < m && signOf(change(j)) == sign)
      {
        ++j;
      }
      const double duration = sign != 0 ? time[j] - time[i] : Infinity;
      const double limitNormal = IecLimitNormal(duration), limitFirst = IecLimitFirstLevel(duration);
      summary.Ramps += sign != 0;
      double steepest = 0.0;
      for (std::size_t k = i; k < j; ++k)
      {
        const double slew = change(k) / (time[k + 1] - time[k]), dbdt = slew * r;
        if (out.SlewRate)
        {
          out.SlewRate[3 * k + axis] = slew;
        }
        if (out.DbDt)
        {
          out.DbDt[3 * k + axis] = dbdt;
        }
        magnitude[k] += dbdt * dbdt;
        normal[k] = normal[k] && std::abs(dbdt) <= limitNormal;
        first[k] = first[k] && std::abs(dbdt) <= limitFirst;
        ramp[k] = std::min(ramp[k], duration);
        steepest = std::max(steepest, std::abs(dbdt));
      }
      // One ramp, one limit: its margin is set by its steepest interval.
      summary.PeakSlewRate = std::max(summary.PeakSlewRate, steepest / r);
      if (limitNormal - steepest < summary.WorstMarginNormal)
      {
        summary.WorstMarginNormal = limitNormal - steepest;
        summary.WorstTime = time[i];
      }
      summary.WorstMarginFirstLevel = std::min(summary.WorstMarginFirstLevel, limitFirst - steepest);
      i = j;
    }
  }
  summary.PeakDbDt = summary.PeakSlewRate * r;
  summary.PeakDbDtAtPatient = summary.PeakSlewRate * options.PatientRadius;
  for (std::size_t k = 0; k < m; ++k)
  {
    magnitude[k] = std::sqrt(magnitude[k]);
    if (out.DbDtAtPatient)
    {
      out.DbDtAtPatient[k] = magnitude[k] * options.PatientRadius / r;
    }
    // A plateau has no ramp: its limits are those of an endless stimulus (the rheobase).
    if (out.LimitNormal)
    {
      out.LimitNormal[k] = IecLimitNormal(ramp[k]);
    }
    if (out.LimitFirstLevel)
    {
      out.LimitFirstLevel[k] = IecLimitFirstLevel(ramp[k]);
    }
    if (out.LimitCardiac)
    {
      out.LimitCardiac[k] = IecLimitCardiac(ramp[k]);
    }
    ramp[k] = ramp[k] == Infinity ? 0.0 : ramp[k] * options.RampDurationScale;
    summary.CompliantNormal = summary.CompliantNormal && normal[k];
    summary.CompliantFirstLevel = summary.CompliantFirstLevel && first[k];
  }
  return summary;
}

} // namespace mrnav

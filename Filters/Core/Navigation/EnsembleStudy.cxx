// SPDX-License-Identifier: BSD-3-Clause
#include "EnsembleStudy.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

namespace mrnav
{

std::vector<Scenario> ScenarioGrid(const ScenarioAxes& axes)
{
  const std::size_t sizes[] = { axes.Flows.size(), axes.HeartRates.size(), axes.TrackingPeriods.size(),
    axes.NoiseSeeds.size(), axes.SphereRadii.size(), axes.MaxGradients.size() };
  const char* names[] = { "Flows", "HeartRates", "TrackingPeriods", "NoiseSeeds", "SphereRadii",
    "MaxGradients" };
  std::size_t total = 1;
  for (int a = 0; a < 6; ++a)
  {
    if (sizes[a] == 0)
    {
      throw std::invalid_argument(std::string(names[a]) + " is empty: give it at least one value.");
    }
    total *= sizes[a];
    if (total > MaximumScenarios)
    {
      throw std::invalid_argument("the grid has more than " + std::to_string(MaximumScenarios) +
        " scenarios: give fewer values, or sample it at random.");
    }
  }
  std::vector<Scenario> grid;
  grid.reserve(total);
  for (FlowPreset flow : axes.Flows)
    for (double heartRate : axes.HeartRates)
      for (double period : axes.TrackingPeriods)
        for (unsigned seed : axes.NoiseSeeds)
          for (double radius : axes.SphereRadii)
            for (double gradient : axes.MaxGradients)
            {
              grid.push_back({ flow, heartRate, period, seed, radius, gradient });
            }
  return grid;
}

std::vector<Scenario> RandomScenarios(const ScenarioAxes& axes, std::size_t count, unsigned seed)
{
  std::vector<Scenario> grid = ScenarioGrid(axes);
  if (count >= grid.size())
  {
    return grid;
  }
  std::vector<std::size_t> order(grid.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 random(seed);
  for (std::size_t i = 0; i < count; ++i) // a partial Fisher-Yates shuffle: `count` distinct draws
  {
    std::uniform_int_distribution<std::size_t> pick(i, order.size() - 1);
    std::swap(order[i], order[pick(random)]);
  }
  order.resize(count);
  std::sort(order.begin(), order.end());
  std::vector<Scenario> drawn;
  for (std::size_t i : order)
  {
    drawn.push_back(grid[i]);
  }
  return drawn;
}

std::vector<Scenario> UncertaintyEnsemble(const std::vector<Scenario>& nominal,
  const ProcedureUncertainty& uncertainty, std::size_t draws, unsigned seed, std::size_t first)
{
  const std::pair<const char*, double> fractions[] = { { "MeanFlowUncertainty", uncertainty.MeanFlow },
    { "HeartRateUncertainty", uncertainty.HeartRate },
    { "MagnetizationUncertainty", uncertainty.Magnetization } };
  for (const auto& [name, value] : fractions)
  {
    if (!(value >= 0.0 && value < 1.0))
    {
      throw std::invalid_argument(std::string(name) + " is " + std::to_string(value) +
        ": give a fraction from 0 up to (not including) 1; at 1 or more a draw's value would be zero or "
        "negative.");
    }
  }
  if (!(uncertainty.LumenRadius >= 0.0 && std::isfinite(uncertainty.LumenRadius)))
  {
    throw std::invalid_argument("LumenRadiusUncertainty must be finite and >= 0 mm (half a voxel is usual).");
  }
  if (draws < 1)
  {
    throw std::invalid_argument("an uncertainty ensemble needs at least one draw per scenario.");
  }
  if (nominal.size() * draws > MaximumEnsembleRuns)
  {
    throw std::invalid_argument("the ensemble asks for " + std::to_string(nominal.size() * draws) +
      " runs, more than the budget of " + std::to_string(MaximumEnsembleRuns) +
      ": give fewer draws per scenario or fewer scenarios.");
  }
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), phase(0.0, 1.0);
  struct Draw
  {
    double Flow, Rate, Magnetization, Radius, Phase;
    unsigned Noise;
  };
  if (first > MaximumEnsembleRuns)
  {
    throw std::invalid_argument("the ensemble's first draw " + std::to_string(first) +
      " is beyond the budget of " + std::to_string(MaximumEnsembleRuns) + " runs.");
  }
  std::vector<Draw> drawn(first + draws);
  for (Draw& d : drawn) // drawn in a fixed order: the same seed, the same draws
  {
    d.Flow = 1.0 + uncertainty.MeanFlow * unit(random);
    d.Rate = 1.0 + uncertainty.HeartRate * unit(random);
    d.Magnetization = 1.0 + uncertainty.Magnetization * unit(random);
    d.Radius = uncertainty.LumenRadius * unit(random);
    d.Phase = uncertainty.ReleasePhase ? phase(random) : -1.0;
    d.Noise = static_cast<unsigned>(random() >> 33) + 1;
  }
  std::vector<Scenario> ensemble;
  ensemble.reserve(nominal.size() * draws);
  for (std::size_t i = 0; i < nominal.size(); ++i)
  {
    for (std::size_t j = first; j < drawn.size(); ++j)
    {
      const Draw& d = drawn[j];
      Scenario s = nominal[i];
      s.Nominal = i;
      s.MeanFlowScale *= d.Flow;
      s.HeartRate = s.Flow == FlowPreset::Steady || s.Flow == FlowPreset::Table
        ? s.HeartRate
        : EffectiveHeartRate(s.Flow, s.HeartRate) * d.Rate;
      s.MagnetizationScale *= d.Magnetization;
      s.RadiusOffset += d.Radius;
      s.ReleasePhase = d.Phase >= 0.0 ? d.Phase : s.ReleasePhase;
      s.NoiseSeed = d.Noise;
      ensemble.push_back(s);
    }
  }
  return ensemble;
}

Proportion WilsonInterval(std::size_t successes, std::size_t runs, double z)
{
  if (runs == 0 || successes > runs)
  {
    throw std::invalid_argument("a proportion needs at least one run and no more successes than runs.");
  }
  const double n = static_cast<double>(runs), p = static_cast<double>(successes) / n, z2 = z * z;
  const double centre = (p + z2 / (2.0 * n)) / (1.0 + z2 / n);
  const double half = z / (1.0 + z2 / n) * std::sqrt(p * (1.0 - p) / n + z2 / (4.0 * n * n));
  return { p, std::max(0.0, centre - half), std::min(1.0, centre + half) };
}

std::array<double, ScenarioOutcome::Count> ScenarioOutcome::Values() const
{
  return { this->Reached ? 1.0 : 0.0, static_cast<double>(this->Reason), this->TimeToTarget, this->RMSError,
    this->MaxError, this->WallContacts, this->CorridorViolations, this->PeakGradient, this->PeakSlewRate,
    this->PeakDbDt, this->WorstMarginNormal, this->CompliantNormal ? 1.0 : 0.0 };
}

ScenarioOutcome ScenarioOutcome::FromValues(const double* v)
{
  ScenarioOutcome o;
  o.Reached = v[0] != 0.0;
  o.Reason = static_cast<EndReason>(static_cast<int>(v[1]));
  o.TimeToTarget = v[2];
  o.RMSError = v[3];
  o.MaxError = v[4];
  o.WallContacts = v[5];
  o.CorridorViolations = v[6];
  o.PeakGradient = v[7];
  o.PeakSlewRate = v[8];
  o.PeakDbDt = v[9];
  o.WorstMarginNormal = v[10];
  o.CompliantNormal = v[11] != 0.0;
  return o;
}

NavigationOptions ScenarioOptions(const NavigationOptions& base, const Scenario& scenario)
{
  NavigationOptions options = base;
  options.TrackingPeriod = scenario.TrackingPeriod;
  options.NoiseSeed = scenario.NoiseSeed;
  options.Sphere.Magnetization *= scenario.MagnetizationScale;
  if (scenario.ReleasePhase >= 0.0)
  {
    options.ReleasePhase = scenario.ReleasePhase;
  }
  if (scenario.SphereRadius > 0.0)
  {
    options.Sphere.Radius = scenario.SphereRadius;
  }
  if (scenario.MaxGradient > 0.0)
  {
    options.MaxGradient = Vector3::Constant(scenario.MaxGradient);
  }
  return options;
}

PeriodicFlow ScenarioFlow(
  const Scenario& scenario, const PeriodicFlow& flowTable, double meanFlowRate, double flowDuration)
{
  if (scenario.Flow == FlowPreset::Table)
  {
    return flowTable;
  }
  const double mean = meanFlowRate * scenario.MeanFlowScale;
  if (scenario.Flow == FlowPreset::Steady)
  {
    return PeriodicFlow(mean);
  }
  const double heartRate = EffectiveHeartRate(scenario.Flow, scenario.HeartRate);
  return PeriodicFlow(MakeFlowWaveform(scenario.Flow, heartRate, mean, flowDuration, 0.005),
    PresetPeriod(scenario.Flow, heartRate, flowDuration));
}

ScenarioOutcome RunScenario(const NavigationPath& path, const Scenario& scenario,
  const NavigationOptions& base, const PeriodicFlow& flowTable, double meanFlowRate, double flowDuration)
{
  NavigationOptions options = ScenarioOptions(base, scenario);
  options.OutputEvery = 1 << 30; // the summary needs no samples
  ScenarioOutcome outcome;
  const NavigationPath lumen = scenario.RadiusOffset != 0.0 ? path.Widened(scenario.RadiusOffset) : path;
  if (options.Sphere.Radius >= lumen.MinimumRadius())
  {
    outcome.Reason = EndReason::DoesNotFit;
    return outcome;
  }
  const NavigationResult result =
    SimulateNavigation(lumen, ScenarioFlow(scenario, flowTable, meanFlowRate, flowDuration), options);
  outcome.Reached = result.Reached;
  outcome.Reason = result.Reason;
  outcome.TimeToTarget = result.TimeToTarget;
  outcome.RMSError = result.RMSError;
  outcome.MaxError = result.MaxError;
  outcome.WallContacts = result.WallContacts;
  outcome.CorridorViolations = static_cast<double>(result.Violations.size());
  outcome.PeakGradient = result.PeakGradient;
  outcome.PeakSlewRate = result.PeakSlewRate;
  if (result.GradientWaveform.size() >= 2)
  {
    const DbDtSummary safety = AnalyzeGradientWaveform(result);
    outcome.PeakDbDt = safety.PeakDbDt;
    outcome.WorstMarginNormal = safety.WorstMarginNormal;
    outcome.CompliantNormal = safety.CompliantNormal;
  }
  return outcome;
}

} // namespace mrnav

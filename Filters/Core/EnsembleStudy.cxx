#include "EnsembleStudy.h"

#include <algorithm>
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
  if (scenario.Flow == FlowPreset::Steady)
  {
    return PeriodicFlow(meanFlowRate);
  }
  const double heartRate = EffectiveHeartRate(scenario.Flow, scenario.HeartRate);
  return PeriodicFlow(MakeFlowWaveform(scenario.Flow, heartRate, meanFlowRate, flowDuration, 0.005),
    PresetPeriod(scenario.Flow, heartRate, flowDuration));
}

ScenarioOutcome RunScenario(const NavigationPath& path, const Scenario& scenario,
  const NavigationOptions& base, const PeriodicFlow& flowTable, double meanFlowRate, double flowDuration)
{
  NavigationOptions options = ScenarioOptions(base, scenario);
  options.OutputEvery = 1 << 30; // the summary needs no samples
  const NavigationResult result =
    SimulateNavigation(path, ScenarioFlow(scenario, flowTable, meanFlowRate, flowDuration), options);
  ScenarioOutcome outcome;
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

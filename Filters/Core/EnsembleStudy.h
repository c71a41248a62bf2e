// MRNav numerical core: an ensemble of navigation scenarios (VTK-free).
//
// A scenario varies what a planner is unsure of or may choose: the flow (preset and heart rate),
// the tracking period, the tracking noise's seed, the sphere's radius and the scanner's maximum
// gradient. Each one is a full navigation plus the dB/dt analysis of its exact gradient waveform,
// summarised in one row. Scenarios are independent and deterministic, so any split of them over
// processes gives the same rows.
#pragma once

#include "BloodFlow.h"
#include "GradientSafety.h"
#include "NavigationSimulator.h"

#include <array>
#include <cstddef>
#include <vector>

namespace mrnav
{

struct Scenario
{
  FlowPreset Flow = FlowPreset::Steady; ///< Table: the flow given to RunScenario
  double HeartRate = 0.0;               ///< bpm; 0: the preset's own (70, tachycardia 130)
  double TrackingPeriod = 0.1;          ///< s
  unsigned NoiseSeed = 1;
  double SphereRadius = 0.0; ///< m; 0 keeps the base options' sphere
  double MaxGradient = 0.0;  ///< T/m on every axis; 0 keeps the base options' per-axis limits
};

/// The values each axis takes; every axis needs at least one.
struct ScenarioAxes
{
  std::vector<FlowPreset> Flows;
  std::vector<double> HeartRates, TrackingPeriods, SphereRadii, MaxGradients;
  std::vector<unsigned> NoiseSeeds;
};

/// Every combination, flow slowest and maximum gradient fastest. Throws std::invalid_argument
/// for an empty axis or more than MaximumScenarios combinations.
std::vector<Scenario> ScenarioGrid(const ScenarioAxes& axes);

/// `count` distinct combinations of the grid drawn at random (seeded, so reproducible), in grid
/// order; the whole grid when it has no more than `count`.
std::vector<Scenario> RandomScenarios(const ScenarioAxes& axes, std::size_t count, unsigned seed);

constexpr std::size_t MaximumScenarios = 1000000;

/// One scenario's summary. As numbers, in a fixed order (Values), so that processes can sum them.
struct ScenarioOutcome
{
  bool Reached = false;
  EndReason Reason = EndReason::MaxTime;
  double TimeToTarget = -1.0;      ///< s
  double RMSError = 0.0;           ///< m
  double MaxError = 0.0;           ///< m
  double WallContacts = 0.0;       ///< time steps in contact
  double CorridorViolations = 0.0; ///< entries into the wall band
  double PeakGradient = 0.0;       ///< T/m
  double PeakSlewRate = 0.0;       ///< T/m/s
  double PeakDbDt = 0.0;           ///< T/s at 0.5 m
  double WorstMarginNormal = 0.0;  ///< T/s against IEC normal mode
  bool CompliantNormal = true;

  static constexpr std::size_t Count = 12;
  std::array<double, Count> Values() const;
  static ScenarioOutcome FromValues(const double* values);
};

/// `base` with what the scenario varies (its tracking period, noise seed, and the sphere radius and
/// maximum gradient when they are given).
NavigationOptions ScenarioOptions(const NavigationOptions& base, const Scenario& scenario);

/// The flow a scenario is navigated in: `flowTable` for Table scenarios, else the preset at the
/// scenario's heart rate and `meanFlowRate` (ml/s), sampled over `flowDuration` (s) as the Blood
/// Flow Waveform source samples it, so that a run equals the simulator's.
PeriodicFlow ScenarioFlow(
  const Scenario& scenario, const PeriodicFlow& flowTable, double meanFlowRate, double flowDuration);

/// Navigates one scenario: `base` gives everything the scenario does not vary; `flowTable` is the
/// flow of Table scenarios, `meanFlowRate` (ml/s) and `flowDuration` (s) shape the presets.
/// Throws std::invalid_argument for bad options (as SimulateNavigation).
ScenarioOutcome RunScenario(const NavigationPath& path, const Scenario& scenario,
  const NavigationOptions& base, const PeriodicFlow& flowTable, double meanFlowRate, double flowDuration);

} // namespace mrnav

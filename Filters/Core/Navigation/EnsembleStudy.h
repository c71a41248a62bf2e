// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: an ensemble of navigation scenarios (VTK-free).
//
// A scenario varies what a planner is unsure of or may choose: the flow (preset and heart rate),
// the tracking period, the tracking noise's seed, the sphere's radius and the scanner's maximum
// gradient; an uncertainty ensemble repeats each scenario over what a procedure does not control
// (the flow's and heart rate's scatter, the sphere's magnetisation, the lumen's radius, the
// heart's phase at release, the tracking noise), so that an outcome becomes a probability. Each one is a full
// navigation plus the dB/dt analysis of its exact gradient waveform, summarised in one row. Scenarios are
// independent and deterministic, so any split of them over processes gives the same rows.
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
  // What an uncertainty ensemble draws (UncertaintyEnsemble); the defaults change nothing.
  double MeanFlowScale = 1.0;      ///< times the mean flow rate (not a Table flow's)
  double MagnetizationScale = 1.0; ///< times the sphere's magnetisation
  double RadiusOffset = 0.0;       ///< m added to the lumen radius along the whole path
  double ReleasePhase = -1.0;      ///< fraction of a cycle after the systolic peak; < 0 keeps the base's
  std::size_t Nominal = 0;         ///< the scenario of the grid this one is a draw of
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

/// What a procedure does not control, as half-widths of uniform ranges about the nominal value.
/// The defaults are the ranges of a procedure's usual scatter: mean flow +-15 % and heart rate
/// +-10 % (a patient's flow and rate between visits), magnetisation +-5 % (a sphere's tolerance);
/// the lumen radius +-LumenRadius (half a voxel of the image it came from, which only the caller
/// knows); the release phase uniform over the cardiac cycle; and a new tracking-noise sequence
/// in every draw.
struct ProcedureUncertainty
{
  double MeanFlow = 0.15;      ///< fraction of the mean flow rate, [0, 1)
  double HeartRate = 0.10;     ///< fraction of the heart rate, [0, 1)
  double Magnetization = 0.05; ///< fraction of the magnetisation, [0, 1)
  double LumenRadius = 0.0;    ///< m, >= 0
  bool ReleasePhase = true;    ///< the release phase drawn over the whole cycle
};

/// The most runs an uncertainty ensemble may ask for (scenarios times draws): about an hour of
/// navigations at the default step on one core.
constexpr std::size_t MaximumEnsembleRuns = 100000;

/// Each of `nominal` repeated `draws` times over `uncertainty`, drawn with `seed` (draw j is the
/// same for every nominal scenario: common random numbers, so that scenarios compare without the
/// draws' own scatter); the draws of scenario i follow each other, Nominal = i. `first` skips the
/// seed's first draws: these are draws first..first+draws-1 of the same sequence, so that an
/// ensemble is extended by running only its new draws. Throws
/// std::invalid_argument for a range that is negative, not finite, or (as a fraction) 1 or more,
/// which would make a flow, a heart rate or a magnetisation zero or negative, for draws < 1, and
/// for more than MaximumEnsembleRuns runs.
std::vector<Scenario> UncertaintyEnsemble(const std::vector<Scenario>& nominal,
  const ProcedureUncertainty& uncertainty, std::size_t draws, unsigned seed, std::size_t first = 0);

/// A proportion with its Wilson score interval (Wilson 1927), which keeps inside [0, 1] and stays
/// honest at 0 and n successes, where the normal approximation's interval has no width.
struct Proportion
{
  double Estimate = 0.0, Low = 0.0, High = 1.0;
};
/// `successes` of `runs` (runs >= 1) at the two-sided level of the normal quantile z (1.96: 95 %).
Proportion WilsonInterval(std::size_t successes, std::size_t runs, double z = 1.959963984540054);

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

  /// The verdict's clean arrival: reached, and no time step in contact with the wall.
  bool Clean() const { return this->Reached && this->WallContacts == 0.0; }

  static constexpr std::size_t Count = 12;
  std::array<double, Count> Values() const;
  static ScenarioOutcome FromValues(const double* values);
};

/// `base` with what the scenario varies (its tracking period, noise seed, magnetisation scale, and
/// the sphere radius, maximum gradient and release phase when they are given).
NavigationOptions ScenarioOptions(const NavigationOptions& base, const Scenario& scenario);

/// The flow a scenario is navigated in: `flowTable` for Table scenarios, else the preset at the
/// scenario's heart rate and `meanFlowRate` (ml/s), sampled over `flowDuration` (s) as the Blood
/// Flow Waveform source samples it, so that a run equals the simulator's.
PeriodicFlow ScenarioFlow(
  const Scenario& scenario, const PeriodicFlow& flowTable, double meanFlowRate, double flowDuration);

/// Navigates one scenario: `base` gives everything the scenario does not vary; `flowTable` is the
/// flow of Table scenarios, `meanFlowRate` (ml/s) and `flowDuration` (s) shape the presets. A
/// RadiusOffset that leaves the sphere no room in the lumen is not navigated (DoesNotFit).
/// Throws std::invalid_argument for bad options (as SimulateNavigation).
ScenarioOutcome RunScenario(const NavigationPath& path, const Scenario& scenario,
  const NavigationOptions& base, const PeriodicFlow& flowTable, double meanFlowRate, double flowDuration);

} // namespace mrnav

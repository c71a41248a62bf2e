// SPDX-License-Identifier: BSD-3-Clause
// The controller benchmark suite: seeded families of vessel paths and conditions that no
// controller was tuned on, run per controller, with a plain feedforward baseline.
//
// Geometries (lumen 2-2.5 mm, each turned by a random rotation so that the path meets the
// gradient axes at any angle): S-bends, non-planar bends, U-turns, helices, stenoses (the lumen
// narrowing by 30-50 %), and the daughter of a bifurcation (a 30-60 degree turn into a narrower
// branch); besides them, for the Navigation Predictor's training, random smooth tubes (three
// random sinusoids across each of two axes, the lumen varying by up to 20 % along the path). Conditions: the
// seed's sphere, gravity off, mean flow 0.3-1 ml/s with the direction of travel, Steady / Normal /
// Tachycardia waveforms, tracking period and noise as given.
#pragma once

#include "NavigationSimulator.h"

#include <functional>
#include <string>
#include <vector>

namespace mrnav::suite
{

enum class Geometry
{
  SBend,
  NonPlanarBend,
  UTurn,
  Helix,
  Stenosis,
  Branch,
  RandomTube ///< the Navigation Predictor's training family only (not in AllGeometries)
};
/// The suite's six families (RandomTube is not one of them).
const std::vector<Geometry>& AllGeometries();
const char* GeometryName(Geometry g);

/// A path as CenterlinePCHIP gives it (mm, resampled every 0.1 mm, with its curvature).
struct SuitePath
{
  std::vector<double> Points, Radius, Curvature;
  NavigationPath Path() const;
};
SuitePath MakePath(Geometry geometry, unsigned seed);

struct SuiteCase
{
  Geometry Shape = Geometry::SBend;
  unsigned Seed = 1;
  FlowPreset Flow = FlowPreset::Steady;
  double MeanFlow = 0.5;       ///< ml/s
  double TrackingPeriod = 0.1; ///< s
  double TrackingNoise = 0.0;  ///< m
  /// The supine family: gravity (0, 9.81, 0) m/s2 in the scanner frame (the path is turned at
  /// random in it) and the HighGradientInsert profile; else gravity off and the seed's scanner.
  bool SupineOnInsert = false;
};

/// Every combination of the lists, with the mean flow drawn from the seed.
std::vector<SuiteCase> MakeCases(const std::vector<Geometry>& geometries, const std::vector<unsigned>& seeds,
  const std::vector<FlowPreset>& flows, const std::vector<double>& trackingPeriods,
  const std::vector<double>& noises);

enum class SuiteController
{
  Predictive,
  SeedPID,
  Feedforward, ///< the baseline: hold the set-point velocity plus a pull to the axis against the flow
  /// A bound, not a controller: the Predictive plan with the sphere tracked at every update
  /// without latency or noise and Gauss-Newton iterated to convergence (up to 20 steps per
  /// update), at the default horizon (a whole cardiac cycle ahead did worse: BenchmarkOracle).
  Oracle
};
const char* ControllerName(SuiteController c);

struct SuiteRun
{
  SuiteCase Case;
  SuiteController Controller = SuiteController::Predictive;
  bool Reached = false, Clean = false; ///< clean: reached, no wall contact, no corridor violation
  int WallContacts = 0, Violations = 0;
  double RMSError = 0.0, MaxError = 0.0, TimeToTarget = -1.0; ///< m, m, s
  double PeakGradient = 0.0, PeakDbDt = 0.0;                  ///< T/m, T/s at 0.5 m
};

/// A case's flow and the simulator's options for it (what Run navigates with).
PeriodicFlow CaseFlow(const SuiteCase& c);
NavigationOptions CaseOptions(const SuiteCase& c, SuiteController controller);

SuiteRun Run(const SuiteCase& c, SuiteController controller);

/// The benchmarks' seeds: the command line's arguments from `first` on, else `fallback`.
std::vector<unsigned> SeedsFromArguments(int argc, char** argv, int first, std::vector<unsigned> fallback);

/// work(0) ... work(count - 1), spread over every core (the cases are independent).
void ForEachOnEveryCore(std::size_t count, const std::function<void(std::size_t)>& work);

} // namespace mrnav::suite

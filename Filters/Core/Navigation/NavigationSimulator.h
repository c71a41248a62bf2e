// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: a magnetised sphere steered along a vessel path by MRI gradients
// (VTK-free, SI units inside; the path comes in mm as CenterlinePCHIP writes it).
//
// The model of the seed paper (sections III-IV), with its physics repaired where it is wrong
// (NavigationModel.h), stepped by semi-implicit Euler from small parts: the tracker and the
// gradient ramp (NavigationParts.h), a controller (NavigationControllers.h: Predictive, SeedPID,
// OpenLoop), the lumen as a hard constraint, and a recorder of samples, corridor violations and
// the exact gradient waveform.
#pragma once

#include "NavigationControllers.h"

#include <functional>

namespace mrnav
{

enum class EndReason
{
  Reached = 0,
  MaxTime = 1,
  Stalled = 2,
  CannotLevitate = 3,
  DoesNotFit = 4 ///< an ensemble's narrower lumen leaves the sphere no room: not navigated
};
const char* EndReasonName(EndReason reason);

struct NavigationSample
{
  double Time = 0.0, Abscissa = 0.0;
  Vector3 Position = Vector3::Zero(), Velocity = Vector3::Zero(), SetpointVelocity = Vector3::Zero();
  double PositionError = 0.0; ///< m from the planned path
  Vector3 Gradient = Vector3::Zero(), MagneticForce = Vector3::Zero(), DragForce = Vector3::Zero();
  Vector3 FlowVelocity = Vector3::Zero();
  double Reynolds = 0.0, CorridorClearance = 0.0;
  bool WallContact = false;
};

struct CorridorViolation
{
  double Time = 0.0, Abscissa = 0.0; ///< s, m
};

struct NavigationResult
{
  std::vector<NavigationSample> Samples;
  bool Reached = false;
  EndReason Reason = EndReason::MaxTime;
  std::string Explanation;
  double TimeToTarget = -1.0;            ///< s, -1 when not reached
  double RMSError = 0.0, MaxError = 0.0; ///< m
  int WallContacts = 0;
  std::vector<CorridorViolation> Violations;
  double PeakGradient = 0.0; ///< T/m, largest |G|
  double PeakSlewRate = 0.0; ///< T/m/s, largest per-axis rate
  long long Steps = 0;
  /// The gradient waveform exactly: its breakpoints (s, T/m), piecewise linear between them.
  std::vector<std::pair<double, Vector3>> GradientWaveform;
};

/// What the scanner must give at one path point (the seed's "assess the feasibility of
/// navigating pre-set vascular paths", point by point), on the vessel axis at peak flow.
struct NavigabilityPoint
{
  double Abscissa = 0.0;                      ///< m
  double SetpointSpeed = 0.0;                 ///< m/s, the planned speed (PlanSpeed)
  double PeakFlowVelocity = 0.0;              ///< m/s on the axis at the peak of the waveform
  double LevitationGradient = 0.0;            ///< T/m to hold the net weight
  double HoldingGradient = 0.0;               ///< T/m to hold the set-point speed against peak drag
  double CurvatureGradient = 0.0;             ///< T/m for the centripetal force along the curve
  Vector3 RequiredGradient = Vector3::Zero(); ///< T/m, the three together
  double Margin = 0.0;                        ///< T/m, min over axes of MaxGradient - |required|
  bool Navigable = false;
  bool Swept = false;           ///< the flow sweeps the sphere on however hard the scanner brakes
  double CorridorRadius = 0.0;  ///< m: lumen - sphere - safety margin
  double MaxSphereRadius = 0.0; ///< m: lumen - safety margin
};

/// One NavigabilityPoint per path point, for the flow times options.FlowFraction.
std::vector<NavigabilityPoint> AssessNavigability(
  const NavigationPath& path, const PeriodicFlow& flow, const NavigationOptions& options);

/// What it would take to navigate the whole path, by the margins of AssessNavigability.
struct NavigabilityRequirements
{
  /// T/m: the smallest per-axis gradient limit at which every point is navigable (infinite for
  /// a sphere without magnetisation).
  double RequiredMaxGradient = 0.0;
  /// m: the largest sphere that fits the corridor everywhere (the narrowest lumen less the margin).
  double LargestSphereRadius = 0.0;
  /// T/m per path point: the smallest per-axis limit at which that point is navigable, on a
  /// geometric scale of 5 % steps up to RequiredMaxGradient (its largest); infinite without
  /// magnetisation. What the study draws along the path.
  std::vector<double> PointRequiredMaxGradient;
  /// The fraction of the full flow at which the path becomes navigable at MaxGradient — what a balloon
  /// occlusion upstream would have to achieve: 1 when none is needed, 0 when no reduction
  /// suffices; the largest such fraction to 1e-4.
  double RequiredFlowFraction = 0.0;
};
NavigabilityRequirements AssessRequirements(
  const NavigationPath& path, const PeriodicFlow& flow, const NavigationOptions& options);

/// When the catheter lets the sphere go (s from the start of the flow): ReleasePhase of a cycle
/// after the systolic peak, or at once. The wait counts in the time to target.
double ReleaseTime(const PeriodicFlow& flow, const NavigationOptions& o);

/// Runs one navigation in the flow times options.FlowFraction. `progress`, if given, is called
/// with the fraction of MaxTime done.
NavigationResult SimulateNavigation(const NavigationPath& path, const PeriodicFlow& flow,
  const NavigationOptions& options, const std::function<void(double)>& progress = {});

/// dB/dt of a run's exact gradient waveform against the IEC limits (AnalyzeDbDt).
DbDtSummary AnalyzeGradientWaveform(const NavigationResult& result, const DbDtOptions& options = {});

/// Makes a controller for a run: (flow, model, update interval, push interval) as MakeController.
using ControllerFactory = std::function<std::unique_ptr<NavigationController>(
  const PeriodicFlow&, const NavigationModel&, double, double)>;
/// The same with a controller of the caller's (the benchmark's baselines).
NavigationResult SimulateNavigation(const NavigationPath& path, const PeriodicFlow& flow,
  const NavigationOptions& options, const ControllerFactory& makeController,
  const std::function<void(double)>& progress = {});

} // namespace mrnav

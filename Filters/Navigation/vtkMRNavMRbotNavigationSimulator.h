// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMRNavMRbotNavigationSimulator
 * @brief Simulates an MRbot (a magnetised sphere) steered along a vessel path by MRI gradients.
 *
 * Input 0 (Path): polydata whose line (PathIndex) is the planned path in mm, with a lumen radius
 * point array (selected, or Radius / MaximumInscribedSphereRadius) and, if present, Curvature
 * (1/mm) for the velocity set-point. Input 1 (Flow, optional): a table with Time (s) and
 * FlowRate (ml/s), e.g. from BloodFlowWaveform; without it the flow is MeanFlowRate.
 *
 * Output 0: the trajectory as a polyline (mm) with Time, Abscissa, Velocity, SetpointVelocity,
 * PositionError, Gradient, MagneticForce, DragForce, FlowVelocity, Reynolds, CorridorClearance
 * and WallContact, and field data Reached, EndReason, EndExplanation, TimeToTarget, RMSError,
 * MaxError, WallContacts, CorridorViolations (with their times and abscissae), PeakGradient,
 * PeakSlewRate. Output 1: the same series as a table. Output 2: the sphere at the requested
 * time (time-aware), for ParaView's animation. Output 3: the gradient waveform exactly, as its
 * breakpoints (Time s, Gradient mT/m), for the DbDt Calculator. The model is
 * mrnav::SimulateNavigation.
 */
#ifndef vtkMRNavMRbotNavigationSimulator_h
#define vtkMRNavMRbotNavigationSimulator_h

#include "MRNavNavigationModule.h"
#include "vtkMRNavSphereModel.h"

#include <memory>

namespace mrnav
{
struct NavigationResult;
}

class MRNAVNAVIGATION_EXPORT vtkMRNavMRbotNavigationSimulator : public vtkMRNavSphereModel
{
public:
  static vtkMRNavMRbotNavigationSimulator* New();
  vtkTypeMacro(vtkMRNavMRbotNavigationSimulator, vtkMRNavSphereModel);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum SafetyModes
  {
    SAFETY_NONE = 0,
    SAFETY_NORMAL = 1,
    SAFETY_FIRST_LEVEL = 2
  };

  /// Plan each gradient ramp so that its dB/dt at SafetyDistance (m) stays inside this IEC
  /// 60601-2-33 mode (None: ramps limited by MaxSlewRate only).
  vtkSetClampMacro(SafetyMode, int, SAFETY_NONE, SAFETY_FIRST_LEVEL);
  vtkGetMacro(SafetyMode, int);
  vtkSetMacro(SafetyDistance, double);
  vtkGetMacro(SafetyDistance, double);

  enum ControllerModes
  {
    SEED_PID = 0,
    OPEN_LOOP = 1,
    PREDICTIVE = 2
  };

  vtkSetMacro(GradientUpdatePeriod, double);
  vtkGetMacro(GradientUpdatePeriod, double);
  vtkSetMacro(PropulsionDutyCycle, double);
  vtkGetMacro(PropulsionDutyCycle, double);
  vtkSetMacro(TrackingPeriod, double);
  vtkGetMacro(TrackingPeriod, double);
  vtkSetMacro(TrackingNoise, double);
  vtkGetMacro(TrackingNoise, double);
  vtkSetMacro(TrackingLatency, double);
  vtkGetMacro(TrackingLatency, double);
  vtkSetMacro(NoiseSeed, int);
  vtkGetMacro(NoiseSeed, int);
  enum ReleaseTimings
  {
    RELEASE_AT_ONCE = 0,
    RELEASE_AFTER_SYSTOLIC_PEAK = 1
  };
  /// When the guide catheter releases the sphere into a pulsatile flow: at t = 0 (wherever the
  /// waveform starts) or ReleasePhase of a cycle after the systolic peak; the wait counts in the
  /// time to target. Steady flow releases at once.
  vtkSetClampMacro(ReleaseTiming, int, RELEASE_AT_ONCE, RELEASE_AFTER_SYSTOLIC_PEAK);
  vtkGetMacro(ReleaseTiming, int);
  vtkSetMacro(ReleasePhase, double);
  vtkGetMacro(ReleasePhase, double);
  vtkSetClampMacro(ControllerMode, int, 0, 2);
  vtkGetMacro(ControllerMode, int);
  /// (s) Predictive: how far ahead the controller plans, in whole gradient update periods.
  vtkSetMacro(PredictionHorizon, double);
  vtkGetMacro(PredictionHorizon, double);
  vtkSetVector3Macro(ConstantGradient, double);
  vtkGetVector3Macro(ConstantGradient, double);
  vtkSetMacro(Kr, double);
  vtkGetMacro(Kr, double);
  vtkSetMacro(Kp, double);
  vtkGetMacro(Kp, double);
  vtkSetMacro(Ki, double);
  vtkGetMacro(Ki, double);
  vtkSetMacro(Kd, double);
  vtkGetMacro(Kd, double);
  vtkSetMacro(TimeStep, double);
  vtkGetMacro(TimeStep, double);
  vtkSetMacro(MaxTime, double);
  vtkGetMacro(MaxTime, double);
  vtkSetMacro(StallTime, double);
  vtkGetMacro(StallTime, double);
  vtkSetMacro(OutputEvery, int);
  vtkGetMacro(OutputEvery, int);

protected:
  vtkMRNavMRbotNavigationSimulator();
  ~vtkMRNavMRbotNavigationSimulator() override;

  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Every option of the navigation from the properties, in SI.
  void FillNavigationOptions(mrnav::NavigationOptions& o) const;

  double GradientUpdatePeriod = 0.1, PropulsionDutyCycle = 1.0;
  int SafetyMode = SAFETY_NONE;
  double SafetyDistance = 0.5;
  double TrackingPeriod = 0.1, TrackingNoise = 0.0, TrackingLatency = 0.0;
  int NoiseSeed = 1;
  int ReleaseTiming = RELEASE_AFTER_SYSTOLIC_PEAK;
  double ReleasePhase = 0.1;
  int ControllerMode = PREDICTIVE;
  double PredictionHorizon = 0.2;
  double ConstantGradient[3] = { 0.0, 0.0, 0.0 };
  double Kr = 0.7, Kp = 2.0, Ki = 1.0, Kd = 0.01;
  double TimeStep = 1e-4, MaxTime = 120.0, StallTime = 10.0;
  int OutputEvery = 100;

private:
  vtkMRNavMRbotNavigationSimulator(const vtkMRNavMRbotNavigationSimulator&) = delete;
  void operator=(const vtkMRNavMRbotNavigationSimulator&) = delete;

  bool Simulate(vtkInformationVector** inputVector); // fills Result, or reports an error
  std::unique_ptr<mrnav::NavigationResult> Result;
  vtkMTimeType ResultTime = 0;
};

#endif

// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: the navigation's inputs and its physics rules, each written once and
// used by the simulator, its controllers, the Navigability Map and the Ensemble Study alike
// (VTK-free, SI units inside; the path comes in mm as CenterlinePCHIP writes it).
//
//  - blood: mean velocity f(s) Q(t) / (pi R(s)^2) along the local tangent, f the path's share of
//    the inlet's flow Q (1 along one vessel: mass conserved; less in a tree's branches), plug or
//    Poiseuille (2 U (1 - (r/R)^2)) profile, Newtonian or Carreau viscosity;
//  - forces: drag (SpherePhysics.h), gravity with buoyancy (rho_s - rho_b) V g, and the magnetic
//    force V M G (seed eq (13)); the sphere's inertia includes the added mass rho_b V / 2;
//  - the lumen is a hard constraint: the sphere's centre stays within R - Rs of the centerline,
//    outward velocity is removed at contact; the corridor is R - Rs - SafetyMargin.
#pragma once

#include "BloodFlow.h"
#include "GradientSafety.h"
#include "SpherePhysics.h"
#include "VirtualFixture.h"

#include <cstddef>
#include <string>
#include <vector>

namespace mrnav
{

/// The planned path: a polyline in metres with the lumen radius and curvature at its points.
class NavigationPath
{
public:
  /// xyz and radius in mm, curvature in 1/mm (may be null: 0), and the share of the inlet's flow
  /// that passes each point (may be null: all of it, as along one vessel; a tree's branches carry
  /// less, MurrayFlowShares). Throws std::invalid_argument.
  NavigationPath(const double* xyzMillimetres, const double* radiusMillimetres,
    const double* curvaturePerMillimetre, std::size_t numberOfPoints, const double* flowShare = nullptr);

  struct Location
  {
    std::size_t Segment = 0;
    double Abscissa = 0.0; ///< m
    Vector3 Point = Vector3::Zero();
    Vector3 Tangent = Vector3::UnitX();
    double Radius = 0.0;    ///< m
    double Curvature = 0.0; ///< 1/m
    double FlowShare = 1.0; ///< of the inlet's flow
  };

  /// The closest point of the path to x, searched from segment `hint` outwards (a walk of a few
  /// segments per call when x moves little, as it does between steps).
  Location Locate(const Vector3& x, std::size_t hint) const;
  /// The path point at arc length s (clamped to the path), searched from segment `hint`.
  Location At(double abscissa, std::size_t hint) const;
  double Length() const { return this->Abscissa.back(); }
  double MinimumRadius() const;
  std::size_t NumberOfPoints() const { return this->Abscissa.size(); }
  Vector3 PointAt(std::size_t i) const { return this->Points[i]; }
  double RadiusAt(std::size_t i) const { return this->Radius[i]; }
  double CurvatureAt(std::size_t i) const { return this->Curvature[i]; }
  double AbscissaAt(std::size_t i) const { return this->Abscissa[i]; }
  double FlowShareAt(std::size_t i) const { return this->FlowShare[i]; }
  Vector3 TangentAt(std::size_t i) const;
  /// The principal normal at point i from the turn of the tangent (zero on straight parts).
  Vector3 NormalAt(std::size_t i) const;
  /// The offset of x from the axis at its nearest location l: across the tangent inside the
  /// path; from the end point itself beyond its ends, where the lumen closes in a half sphere.
  Vector3 AxisOffset(const Location& l, const Vector3& x) const;
  /// The same path with every lumen radius changed by `offset` (m), kept above zero: the lumen's
  /// uncertainty in an ensemble.
  NavigationPath Widened(double offset) const;

private:
  /// Squared distance from x to segment k, and the segment parameter t in [0, 1] of the foot.
  double Distance2(std::size_t k, const Vector3& x, double& t) const;
  Location Interpolate(std::size_t k, double t) const;
  std::vector<Vector3> Points;
  std::vector<Vector3> Edges;             ///< Points[k + 1] - Points[k]
  std::vector<double> InverseEdgeLength2; ///< 1 / |edge|^2
  std::vector<Vector3> Tangents;          ///< the edges' unit vectors
  std::vector<double> Abscissa, Radius, Curvature, FlowShare;
};

enum class FlowProfile
{
  Plug = 0,
  Poiseuille = 1
};

enum class ControllerMode
{
  SeedPID = 0,
  OpenLoop = 1,
  Predictive = 2
};

/// When the guide catheter releases the sphere into a pulsatile flow.
enum class ReleaseTiming
{
  AtOnce = 0,           ///< at t = 0, wherever the waveform starts
  AfterSystolicPeak = 1 ///< at ReleasePhase of a cycle after the systolic peak (at once in steady flow)
};

struct NavigationOptions
{
  SphereProperties Sphere;
  double BloodDensity = 1025.0;   ///< kg/m3
  double BloodViscosity = 3.5e-3; ///< Pa s (Newtonian)
  bool CarreauBlood = false;      ///< shear-thinning blood, shear rate |u - v| / Rs
  FlowProfile Profile = FlowProfile::Poiseuille;
  double FlowDirection = 1.0; ///< +1 with the direction of travel, -1 against
  double FlowFraction = 1.0;  ///< the share of the flow left by an occlusion upstream, [0, 1]
  DragModel Drag = DragModel::SchillerNaumann;
  double SeedDragCoefficient = 0.47;
  bool WallEffect = false;                        ///< Francis's factor for the local d / D
  Vector3 Gravity = Vector3(0.0, -9.81, 0.0);     ///< m/s2, scanner frame
  Vector3 MaxGradient = Vector3::Constant(0.040); ///< T/m per axis
  double MaxSlewRate = 200.0;                     ///< T/m/s
  SafetyMode RampSafety = SafetyMode::None;       ///< plan each ramp inside this IEC mode's dB/dt limit
  double SafetyDistance = 0.5;                    ///< m from the isocentre where dB/dt is limited (eq (14))
  double GradientUpdatePeriod = 0.1;              ///< s
  double PropulsionDutyCycle = 1.0;               ///< fraction of each update period spent pushing
  double TrackingPeriod = 0.1;                    ///< s
  double TrackingNoise = 0.0;                     ///< m, standard deviation per axis
  double TrackingLatency = 0.0;                   ///< s
  unsigned NoiseSeed = 1;
  ReleaseTiming Release = ReleaseTiming::AfterSystolicPeak;
  double ReleasePhase = 0.1; ///< fraction of a cycle after the systolic peak, [0, 1)
  double V0 = 0.010;         ///< m/s, seed eq (3); the cruising speed of the Predictive plan
  double K0 = 50.0;          ///< 1/m
  double R0 = 1.0;           ///< s: (Rs - R_GC) / R0 is a speed
  double RGC = 0.3e-3;       ///< m: radius of the guide catheter releasing the sphere
  ControllerMode Controller = ControllerMode::Predictive;
  double PredictionHorizon = 0.2; ///< s, Predictive: whole update periods, at least one
  /// Predictive: Gauss-Newton steps on the plan per update, until it moves by under a
  /// micro-tesla per metre. 0 (the default): one in steady flow, four in pulsatile flow, where the
  /// warm start was planned for a flow that has changed since (results.md, "Four plan steps in
  /// pulsatile flow"); the controller benchmark's oracle iterates to convergence (20).
  int PlanIterations = 0;
  Vector3 ConstantGradient = Vector3::Zero(); ///< T/m, OpenLoop
  double Kr = 0.7, Kp = 2.0, Ki = 1.0, Kd = 0.01;
  double TimeStep = 1e-4;       ///< s
  double MaxTime = 120.0;       ///< s (the filters' default too)
  double StallTime = 10.0;      ///< s without 0.1 mm of progress ends the run
  double SafetyMargin = 0.1e-3; ///< m between the corridor and the lumen less the sphere
  int OutputEvery = 100;        ///< steps between recorded samples
};

/// Scanner presets of the gradient limits.
///  - Clinical: a whole-body scanner, 40 mT/m per axis and 200 T/m/s (30-45 mT/m typical; the
///    Siemens Skyra's data sheet: 45 mT/m, 200 T/m/s);
///  - HighGradientInsert: a dedicated steering insert of the kind used for magnetic navigation
///    in arteries, 443 mT/m per axis: the Maxwell pair of Mathieu & Martel (Biomed Microdevices 9
///    (2007) 801, doi 10.1007/s10544-007-9092-0) that steered particles against 0.525 m/s. That
///    coil is one axis and its source gives no slew rate: the preset applies the amplitude to
///    every axis and keeps 200 T/m/s (a full 443 mT/m ramp then takes 2.2 ms);
///  - Custom: MaxGradient and MaxSlewRate as given.
enum class ScannerProfile
{
  Clinical = 0,
  HighGradientInsert = 1,
  Custom = 2
};
const char* ScannerProfileName(ScannerProfile profile);
/// Sets MaxGradient (all axes) and MaxSlewRate of a preset; Custom leaves them as they are.
void ApplyScannerProfile(ScannerProfile profile, NavigationOptions& options);

/// How long a wrong belief of where the sphere is acts before a command corrects it, at worst (s):
/// the tracking period to the next sample, its latency, its wait for the first update after it
/// arrives, and the update period that command holds. Samples arrive on the grid of the two
/// periods' greatest common divisor, offset by the latency; the wait is at worst an update period
/// less that offset (less the divisor where there is none): zero where every sample meets an update.
double ControlDelay(const NavigationOptions& options);

/// Checks the options (throws std::invalid_argument naming the property and the fix).
void ValidateNavigationOptions(const NavigationOptions& options, const NavigationPath& path);

/// The sphere in blood: the physics rules of the model.
class NavigationModel
{
public:
  explicit NavigationModel(const NavigationOptions& options);

  const NavigationOptions& Options() const { return this->O; }
  double SphereRadius() const { return this->Rs; }
  double Moment() const { return this->MagneticMoment; }    ///< A m2, seed eq (9)
  double Inertia() const { return this->Mass; }             ///< kg, with the added mass rho_b V / 2
  const Vector3& Weight() const { return this->NetWeight; } ///< N, gravity less buoyancy

  /// Blood velocity (m/s) at x, near the path location l, for a flow rate in ml/s.
  Vector3 BloodVelocity(double flowRate, const NavigationPath::Location& l, const Vector3& x) const;
  /// How the blood velocity u (BloodVelocity at l) turns as the point moves along the path (1/s):
  /// the blood follows the tangent, which turns at the curvature towards the path's normal
  /// `normal`; a d BloodVelocity / d x with its change across the lumen left out.
  Eigen::Matrix3d BloodVelocityTurn(
    const NavigationPath::Location& l, const Vector3& normal, const Vector3& u) const;
  /// Blood velocity on the axis of a lumen of radius R (m) for a flow rate in ml/s, along +tangent.
  double AxialVelocity(double flowRate, double lumenRadius) const;
  /// How much slower the blood is `offset` (m) off the axis than on it (m/s, signed as
  /// AxialVelocity): AxialVelocity (offset / R)^2 in the Poiseuille profile, 0 in the plug.
  double AxialSlowdown(double flowRate, double lumenRadius, double offset) const;
  /// Drag (N) for the slip w = u - v in a lumen of radius R (m).
  Vector3 Drag(const Vector3& slip, double lumenRadius) const;
  /// The drag coefficient c (kg/s) of F = c w at a slip speed in a lumen of radius R (m).
  double DragCoefficient(double slip, double lumenRadius) const;
  double Viscosity(double slip) const; ///< Pa s at a slip speed (Carreau: shear rate slip / Rs)
  double Reynolds(double slip) const;
  /// Acceleration (m/s2) under drag, gradient and weight.
  Vector3 Acceleration(const Vector3& drag, const Vector3& gradient) const
  {
    return (drag + this->MagneticMoment * gradient + this->NetWeight) * this->InverseMass;
  }
  /// The seed's set-point speed, eq (3): V0 / (1 + kappa / K0) + (Rs - R_GC) / R0 (m/s, >= 0).
  double SeedSetpointSpeed(double curvature) const;
  /// How far from the axis the sphere's centre may go in a lumen of radius R (m): R - Rs.
  double LumenLimit(double lumenRadius) const { return mrnav::LumenLimit(lumenRadius, this->Rs); }
  /// Corridor radius (m) of a lumen radius: R - Rs - SafetyMargin.
  double Corridor(double lumenRadius) const;
  /// The gradient (T/m) that holds the net weight, |W| / m (0 without gravity).
  double LevitationGradient() const;
  /// Whether `maxGradient` can hold the net weight along gravity (always, without gravity).
  bool CanLevitate(const Vector3& maxGradient) const;
  /// One sentence on why it cannot, for the run's explanation.
  std::string LevitationShortfall(const Vector3& maxGradient) const;

  /// The lumen as a hard constraint at x (with its nearest path location `here`, updated):
  /// projects x back inside R - Rs and drops the outward velocity. Returns the radial offset
  /// from the axis before projection and whether the wall was touched.
  struct WallContact
  {
    double Offset = 0.0, Limit = 0.0;
    bool Touching = false;
  };
  WallContact ConstrainToLumen(
    const NavigationPath& path, Vector3& x, Vector3& v, NavigationPath::Location& here) const;

private:
  NavigationOptions O;
  double Rs, MagneticMoment, Mass, InverseMass;
  Vector3 NetWeight;
};

} // namespace mrnav

// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: forces on a magnetised sphere in blood (VTK-free, SI units).
//
// Drag laws, with w = u - v the velocity of the blood relative to the sphere:
//  - Seed: the seed paper's eq (2) with the square it dropped, F = 1/2 Cd rho A |w| w, Cd = 0.47
//    (the high-Reynolds value; at the particle Reynolds numbers met here, 15-100, it
//    underestimates the drag 2-7x);
//  - Stokes: F = 6 pi mu R w, valid for Re < 0.3;
//  - SchillerNaumann (default): Cd = 24/Re (1 + 0.15 Re^0.687) for Re <= 1000, 0.44 above
//    (Schiller & Naumann 1933), i.e. F = 6 pi mu R w (1 + 0.15 Re^0.687), smooth down to w = 0.
// Optional wall effect for a sphere of diameter d on the axis of a tube of diameter D:
// Francis (1933), F / F_unbounded = ((1 - 0.475 k) / (1 - k))^4 with k = d / D, the creeping-flow
// factor that Chhabra, Agarwal & Chaudhary (Powder Technol. 129 (2003) 53) find among the best.
#pragma once

#include <Eigen/Core>

namespace mrnav
{

using Vector3 = Eigen::Vector3d;

enum class DragModel
{
  Seed = 0,
  Stokes = 1,
  SchillerNaumann = 2
};

struct SphereProperties
{
  double Radius = 0.3e-3;          ///< m
  double Density = 8120.0;         ///< kg/m3 (permendur)
  double Magnetization = 1.9496e6; ///< A/m (saturated permendur, mu0 M = 2.45 T)
  double Volume() const;           ///< seed eq (10)
  double MagneticMoment() const;   ///< seed eq (9), A m2
};

/// Carreau viscosity (Pa s) at a shear rate (1/s); Cho & Kensey (Biorheology 28 (1991) 241):
/// mu0 0.056, mu_inf 0.00345 Pa s, lambda 3.313 s, n 0.3568.
double CarreauViscosity(double shearRate);

/// Cd of a sphere at a particle Reynolds number by Schiller-Naumann (0.44 above Re 1000).
double SchillerNaumannCd(double reynolds);

/// Francis's wall factor (>= 1) for diameter ratio k = d / D in [0, 1).
double FrancisWallFactor(double diameterRatio);

/// Particle Reynolds number rho |w| d / mu.
double ParticleReynolds(double density, double viscosity, double radius, double slip);

/// The drag coefficient c (kg/s) of F = c w at a slip speed |w| (m/s).
double DragCoefficient(DragModel model, double seedCd, double density, double viscosity, double radius,
  double slip, double wallFactor = 1.0);

/// Drag force (N) on a sphere of radius R with relative velocity w = u - v (m/s).
Vector3 DragForce(DragModel model, double seedCd, double density, double viscosity, double radius,
  const Vector3& w, double wallFactor = 1.0);

/// The slip |w| at which drag balances a force of magnitude F (N), by bisection for every law
/// (drag grows monotonically with slip); the tests hold it to the Stokes and Seed closed forms.
double TerminalSlip(DragModel model, double seedCd, double density, double viscosity, double radius,
  double force, double wallFactor = 1.0);

} // namespace mrnav

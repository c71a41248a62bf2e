// SPDX-License-Identifier: BSD-3-Clause
#include "SpherePhysics.h"

#include <algorithm>
#include <cmath>

namespace mrnav
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
}

double SphereProperties::Volume() const
{
  return 4.0 / 3.0 * Pi * this->Radius * this->Radius * this->Radius;
}

double SphereProperties::MagneticMoment() const
{
  return this->Magnetization * this->Volume();
}

double CarreauViscosity(double shearRate)
{
  constexpr double mu0 = 0.056, muInf = 0.00345, lambda = 3.313, n = 0.3568;
  return muInf + (mu0 - muInf) * std::pow(1.0 + std::pow(lambda * shearRate, 2), 0.5 * (n - 1.0));
}

double SchillerNaumannCd(double reynolds)
{
  return reynolds > 1000.0 ? 0.44 : 24.0 / reynolds * (1.0 + 0.15 * std::pow(reynolds, 0.687));
}

double FrancisWallFactor(double k)
{
  return std::pow((1.0 - 0.475 * k) / (1.0 - k), 4);
}

double ParticleReynolds(double density, double viscosity, double radius, double slip)
{
  return density * slip * 2.0 * radius / viscosity;
}

double DragCoefficient(DragModel model, double seedCd, double density, double viscosity, double radius,
  double slip, double wallFactor)
{
  const double stokes = 6.0 * Pi * viscosity * radius;
  double coefficient = stokes; // F = coefficient * w
  switch (model)
  {
    case DragModel::Seed:
      coefficient = 0.5 * seedCd * density * Pi * radius * radius * slip;
      break;
    case DragModel::Stokes:
      break;
    case DragModel::SchillerNaumann:
    {
      const double re = ParticleReynolds(density, viscosity, radius, slip);
      // 1/2 Cd rho A |w| = 6 pi mu R (1 + 0.15 Re^0.687) below Re 1000: no 1/Re singularity at rest.
      coefficient = re > 1000.0 ? 0.5 * 0.44 * density * Pi * radius * radius * slip
                                : stokes * (1.0 + 0.15 * std::exp(0.687 * std::log(re)));
      break;
    }
  }
  return coefficient * wallFactor;
}

Vector3 DragForce(DragModel model, double seedCd, double density, double viscosity, double radius,
  const Vector3& w, double wallFactor)
{
  return DragCoefficient(model, seedCd, density, viscosity, radius, w.norm(), wallFactor) * w;
}

double TerminalSlip(DragModel model, double seedCd, double density, double viscosity, double radius,
  double force, double wallFactor)
{
  if (!(force > 0.0))
  {
    return 0.0;
  }
  auto excess = [&](double slip)
  { return DragCoefficient(model, seedCd, density, viscosity, radius, slip, wallFactor) * slip - force; };
  // Drag grows monotonically with slip for every law: bracket, then the Illinois variant of
  // regula falsi (a dozen evaluations where bisection takes fifty). The bracket starts at the
  // Stokes slip, which Schiller-Naumann's drag (Stokes' and more) never lets the sphere reach.
  const double stokesSlip = force / (6.0 * Pi * viscosity * radius * wallFactor);
  double low = 0.0, high = std::isfinite(stokesSlip) && stokesSlip > 0.0 ? stokesSlip : 1e-6;
  double fLow = -force, fHigh = excess(high);
  while (fHigh < 0.0 && high < 1e6)
  {
    low = high;
    fLow = fHigh;
    high *= 2.0;
    fHigh = excess(high);
  }
  int side = 0;
  for (int i = 0; i < 200 && high - low > 1e-14 * high; ++i)
  {
    const double x = (low * fHigh - high * fLow) / (fHigh - fLow);
    const double fx = excess(x);
    if (fx == 0.0)
    {
      return x;
    }
    if (fx < 0.0)
    {
      low = x;
      fLow = fx;
      if (side == -1)
      {
        fHigh *= 0.5; // the same end twice: halve the other's weight
      }
      side = -1;
    }
    else
    {
      high = x;
      fHigh = fx;
      if (side == 1)
      {
        fLow *= 0.5;
      }
      side = 1;
    }
  }
  return 0.5 * (low + high);
}

} // namespace mrnav

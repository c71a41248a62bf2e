// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: piecewise cubic curves in one parameter (VTK-free).
//
// Two interpolants share one representation, so that positions (PCHIP) and smooth
// derivatives (a C2 spline) can be evaluated at the same abscissae with the same code:
//  - MakePchip: Fritsch–Butland interior slopes and the one-sided end rule of
//    SciPy's PchipInterpolator and MATLAB's pchip (Fritsch & Butland 1984,
//    Moler, "Numerical Computing with MATLAB", sec. 3.4). C1 only.
//  - MakeNotAKnotSpline: the C2 cubic spline with not-a-knot ends, as SciPy's
//    CubicSpline(bc_type="not-a-knot") builds it.
#pragma once

#include <cstddef>
#include <vector>

namespace mrnav
{

/// m-component piecewise cubic over strictly increasing knots t[0..n-1].
/// On interval k, with u = t - t[k]: f(t) = ((a u + b) u + c) u + d per component.
class PiecewiseCubic
{
public:
  PiecewiseCubic() = default;

  std::size_t NumberOfKnots() const { return this->Knots.size(); }
  std::size_t NumberOfComponents() const { return this->Components; }
  const std::vector<double>& GetKnots() const { return this->Knots; }

  /// Index of the interval holding t (clamped to the first and last interval).
  std::size_t FindInterval(double t) const;

  /// Derivative of order 0..3 of every component at t, written to out[0..m-1],
  /// using the polynomial of interval k (from FindInterval or a walk over sorted t).
  /// Inline: with a constant order the compiler drops the switch in sampling loops.
  void Evaluate(std::size_t k, double t, int order, double* out) const
  {
    const double u = t - this->Knots[k];
    const double* p = &this->Coefficients[4 * this->Components * k];
    const std::size_t m = this->Components;
    switch (order)
    {
      case 0:
        for (std::size_t c = 0; c < m; ++c, p += 4)
          out[c] = ((p[0] * u + p[1]) * u + p[2]) * u + p[3];
        break;
      case 1:
        for (std::size_t c = 0; c < m; ++c, p += 4)
          out[c] = (3.0 * p[0] * u + 2.0 * p[1]) * u + p[2];
        break;
      case 2:
        for (std::size_t c = 0; c < m; ++c, p += 4)
          out[c] = 6.0 * p[0] * u + 2.0 * p[1];
        break;
      default:
        for (std::size_t c = 0; c < m; ++c, p += 4)
          out[c] = 6.0 * p[0];
        break;
    }
  }

  /// Index of the interval holding t, walking forward from interval k (t non-decreasing).
  std::size_t Advance(std::size_t k, double t) const
  {
    while (k + 2 < this->Knots.size() && t >= this->Knots[k + 1])
    {
      ++k;
    }
    return k;
  }

  /// Knot slopes of one component (n >= 3) from interval widths h and secants m.
  using SlopeRule = std::vector<double> (*)(const std::vector<double>& h, const std::vector<double>& m);

  /// The Hermite cubic through values (n rows of m components, row-major) with the slopes the
  /// rule gives each component (two knots: the straight line). Needs n >= 2 and strictly
  /// increasing knots; callers check that (the resampler does).
  static PiecewiseCubic FromSlopes(
    const std::vector<double>& knots, const double* values, std::size_t components, SlopeRule rule);

private:
  /// Fills the coefficients of every interval from values and slopes at the knots.
  void SetHermite(const double* values, const std::vector<double>& slopes);

  std::vector<double> Knots;
  std::size_t Components = 0;
  std::vector<double> Coefficients; // per interval, per component: a, b, c, d
};

PiecewiseCubic MakePchip(const std::vector<double>& knots, const double* values, std::size_t components);
PiecewiseCubic MakeNotAKnotSpline(
  const std::vector<double>& knots, const double* values, std::size_t components);

} // namespace mrnav

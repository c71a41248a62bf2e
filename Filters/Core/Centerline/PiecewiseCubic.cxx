// SPDX-License-Identifier: BSD-3-Clause
#include "PiecewiseCubic.h"

#include <algorithm>
#include <cmath>

namespace mrnav
{
namespace
{
double Sign(double v)
{
  return (v > 0.0) - (v < 0.0);
}

// SciPy's _edge_case: a one-sided three-point estimate, kept shape-preserving.
double PchipEndSlope(double h0, double h1, double m0, double m1)
{
  const double d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
  if (Sign(d) != Sign(m0))
  {
    return 0.0;
  }
  if (Sign(m0) != Sign(m1) && std::abs(d) > 3.0 * std::abs(m0))
  {
    return 3.0 * m0;
  }
  return d;
}

// Secant slopes m[k] of component c: (y[k+1] - y[k]) / h[k].
std::vector<double> Secants(const std::vector<double>& t, const double* y, std::size_t m, std::size_t c)
{
  const std::size_t n = t.size();
  std::vector<double> secant(n - 1);
  for (std::size_t k = 0; k + 1 < n; ++k)
  {
    secant[k] = (y[(k + 1) * m + c] - y[k * m + c]) / (t[k + 1] - t[k]);
  }
  return secant;
}

// Knot slopes of one component of a PCHIP from the interval widths h and secants m (n >= 3).
std::vector<double> PchipSlopes(const std::vector<double>& h, const std::vector<double>& m)
{
  const std::size_t n = h.size() + 1;
  std::vector<double> slope(n, 0.0);
  for (std::size_t k = 1; k + 1 < n; ++k)
  {
    if (m[k - 1] == 0.0 || m[k] == 0.0 || Sign(m[k - 1]) != Sign(m[k]))
    {
      continue; // a local extremum or flat piece: slope 0 keeps the shape
    }
    const double w1 = 2.0 * h[k] + h[k - 1], w2 = h[k] + 2.0 * h[k - 1];
    slope[k] = (w1 + w2) / (w1 / m[k - 1] + w2 / m[k]);
  }
  slope[0] = PchipEndSlope(h[0], h[1], m[0], m[1]);
  slope[n - 1] = PchipEndSlope(h[n - 2], h[n - 3], m[n - 2], m[n - 3]);
  return slope;
}

// Knot slopes of one component of the not-a-knot C2 spline (n >= 3), as SciPy's CubicSpline.
std::vector<double> NotAKnotSlopes(const std::vector<double>& h, const std::vector<double>& m)
{
  const std::size_t n = h.size() + 1;
  std::vector<double> s(n);
  if (n == 3)
  {
    // Not-a-knot on three points is the parabola through them.
    const double half = (m[1] - m[0]) / (h[0] + h[1]); // f'' / 2
    return { m[0] - half * h[0], m[0] + half * h[0], m[1] + half * h[1] };
  }
  // Tridiagonal system for s[1..n-2] (lower l, diagonal g, upper u, right side r). The
  // not-a-knot rows of s[0] and s[n-1] share a coefficient with the first (last) interior row;
  // subtracting them removes s[0] (s[n-1]) and keeps the system diagonally dominant, so plain
  // forward elimination is stable.
  std::vector<double> l(n), g(n), u(n), r(n);
  for (std::size_t k = 1; k + 1 < n; ++k)
  {
    l[k] = h[k];
    g[k] = 2.0 * (h[k - 1] + h[k]);
    u[k] = h[k - 1];
    r[k] = 3.0 * (h[k] * m[k - 1] + h[k - 1] * m[k]);
  }
  const double dStart = h[0] + h[1];
  const double rStart = ((h[0] + 2.0 * dStart) * h[1] * m[0] + h[0] * h[0] * m[1]) / dStart;
  const double dEnd = h[n - 3] + h[n - 2];
  const double rEnd = (h[n - 2] * h[n - 2] * m[n - 3] + (2.0 * dEnd + h[n - 2]) * h[n - 3] * m[n - 2]) / dEnd;
  g[1] -= dStart; // row 0: h1 s0 + dStart s1 = rStart
  r[1] -= rStart;
  l[1] = 0.0;
  g[n - 2] -= dEnd; // row n-1: dEnd s[n-2] + h[n-3] s[n-1] = rEnd
  r[n - 2] -= rEnd;
  u[n - 2] = 0.0;
  for (std::size_t k = 2; k + 1 < n; ++k)
  {
    const double f = l[k] / g[k - 1];
    g[k] -= f * u[k - 1];
    r[k] -= f * r[k - 1];
  }
  s[n - 2] = r[n - 2] / g[n - 2];
  for (std::size_t k = n - 2; k-- > 1;)
  {
    s[k] = (r[k] - u[k] * s[k + 1]) / g[k];
  }
  s[0] = (rStart - dStart * s[1]) / h[1];
  s[n - 1] = (rEnd - dEnd * s[n - 2]) / h[n - 3];
  return s;
}
} // namespace

std::size_t PiecewiseCubic::FindInterval(double t) const
{
  const auto it = std::upper_bound(this->Knots.begin() + 1, this->Knots.end() - 1, t);
  return static_cast<std::size_t>(it - this->Knots.begin()) - 1;
}

void PiecewiseCubic::SetHermite(const double* values, const std::vector<double>& slopes)
{
  const std::size_t n = this->Knots.size();
  const std::size_t m = this->Components;
  this->Coefficients.assign(4 * m * (n - 1), 0.0);
  for (std::size_t k = 0; k + 1 < n; ++k)
  {
    const double h = this->Knots[k + 1] - this->Knots[k];
    for (std::size_t c = 0; c < m; ++c)
    {
      const double y0 = values[k * m + c], y1 = values[(k + 1) * m + c];
      const double d0 = slopes[k * m + c], d1 = slopes[(k + 1) * m + c];
      const double secant = (y1 - y0) / h;
      const double excess = (d0 + d1 - 2.0 * secant) / h;
      double* p = &this->Coefficients[4 * (m * k + c)];
      p[0] = excess / h;
      p[1] = (secant - d0) / h - excess;
      p[2] = d0;
      p[3] = y0;
    }
  }
}

PiecewiseCubic PiecewiseCubic::FromSlopes(
  const std::vector<double>& knots, const double* values, std::size_t components, SlopeRule rule)
{
  PiecewiseCubic curve;
  curve.Knots = knots;
  curve.Components = components;
  const std::size_t n = knots.size();
  std::vector<double> h(n - 1), slopes(n * components);
  for (std::size_t k = 0; k + 1 < n; ++k)
  {
    h[k] = knots[k + 1] - knots[k];
  }
  for (std::size_t c = 0; c < components; ++c)
  {
    const std::vector<double> secant = Secants(knots, values, components, c);
    // Two points give the straight line for every rule.
    const std::vector<double> slope = n == 2 ? std::vector<double>{ secant[0], secant[0] } : rule(h, secant);
    for (std::size_t k = 0; k < n; ++k)
    {
      slopes[k * components + c] = slope[k];
    }
  }
  curve.SetHermite(values, slopes);
  return curve;
}

PiecewiseCubic MakePchip(const std::vector<double>& knots, const double* values, std::size_t components)
{
  return PiecewiseCubic::FromSlopes(knots, values, components, PchipSlopes);
}

PiecewiseCubic MakeNotAKnotSpline(
  const std::vector<double>& knots, const double* values, std::size_t components)
{
  return PiecewiseCubic::FromSlopes(knots, values, components, NotAKnotSlopes);
}

} // namespace mrnav

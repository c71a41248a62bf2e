// SPDX-License-Identifier: BSD-3-Clause
#include "SmoothingSpline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <sstream>
#include <stdexcept>

namespace mrnav
{
namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr int Band = 3;                       // half-bandwidth of D3'WD: a third difference spans four points
using BandRow = std::array<double, Band + 1>; // [d] holds the entry (i, i - d)

// The band of the penalty D'WD of third differences of m coefficients (rows 1 -3 3 -1), row j
// weighted by weight(j) (m - 3 rows): entry (i, i - d) sums over the rows that hold both columns.
template <class Weight>
std::vector<BandRow> PenaltyBand(std::size_t m, const Weight& weight)
{
  static constexpr double row[4] = { -1.0, 3.0, -3.0, 1.0 };
  std::vector<BandRow> band(m, BandRow{});
  for (std::size_t j = 0; j + 3 < m; ++j)
  {
    const double w = weight(j);
    for (std::size_t a = 0; a < 4; ++a)
    {
      for (std::size_t b = 0; b <= a; ++b)
      {
        band[j + a][a - b] += w * row[a] * row[b];
      }
    }
  }
  return band;
}

// The uniform cubic B-splines at knot coordinate t in [0, K]: the first coefficient index
// and the four weights.
std::size_t CubicBasis(double t, std::size_t intervals, double* w)
{
  const std::size_t k = std::min(static_cast<std::size_t>(std::max(t, 0.0)), intervals - 1);
  const double u = t - static_cast<double>(k), v = 1.0 - u;
  w[0] = v * v * v / 6.0;
  w[1] = (3.0 * u * u * u - 6.0 * u * u + 4.0) / 6.0;
  w[2] = (-3.0 * u * u * u + 3.0 * u * u + 3.0 * u + 1.0) / 6.0;
  w[3] = u * u * u / 6.0;
  return k;
}

// LDL' of G + mu P (symmetric positive definite, banded), and solves with it.
class BandedSystem
{
public:
  explicit BandedSystem(std::size_t size)
    : L(size, BandRow{})
    , D(size)
  {
  }

  void Factor(const std::vector<BandRow>& gram, const std::vector<BandRow>& penalty, double mu)
  {
    const std::size_t n = gram.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::size_t first = i >= Band ? i - Band : 0;
      for (std::size_t j = first; j < i; ++j)
      {
        double value = gram[i][i - j] + mu * penalty[i][i - j];
        for (std::size_t k = first; k < j; ++k)
        {
          value -= this->L[i][i - k] * this->L[j][j - k] * this->D[k];
        }
        this->L[i][i - j] = value / this->D[j];
      }
      double diagonal = gram[i][0] + mu * penalty[i][0];
      for (std::size_t k = first; k < i; ++k)
      {
        diagonal -= this->L[i][i - k] * this->L[i][i - k] * this->D[k];
      }
      this->D[i] = diagonal;
    }
  }

  // Solves in place for the x, y, z columns of b (n triples).
  void Solve(std::vector<double>& b) const
  {
    const std::size_t n = this->D.size();
    for (std::size_t i = 0; i < n; ++i)
    {
      for (std::size_t d = 1; d <= Band && d <= i; ++d)
      {
        for (int c = 0; c < 3; ++c)
        {
          b[3 * i + c] -= this->L[i][d] * b[3 * (i - d) + c];
        }
      }
    }
    for (std::size_t i = n; i-- > 0;)
    {
      for (int c = 0; c < 3; ++c)
      {
        b[3 * i + c] /= this->D[i];
      }
      for (std::size_t d = 1; d <= Band && i + d < n; ++d)
      {
        for (int c = 0; c < 3; ++c)
        {
          b[3 * i + c] -= this->L[i + d][d] * b[3 * (i + d) + c];
        }
      }
    }
  }

  // trace(Z G) for Z the inverse and G banded, from the band of the inverse (Takahashi, Fagan
  // & Chen 1973): Z = D^-1 L^-1 + (I - L') Z, taken from the last row up, needs only Z's band.
  double TraceOfInverseTimes(const std::vector<BandRow>& gram) const
  {
    const std::size_t n = this->D.size();
    std::vector<BandRow> z(n, BandRow{}); // z[i][d] = Z(i, i + d)
    auto entry = [&](std::size_t a, std::size_t b) { return a <= b ? z[a][b - a] : z[b][a - b]; };
    double trace = 0.0;
    for (std::size_t i = n; i-- > 0;)
    {
      for (std::size_t d = Band; d >= 1; --d)
      {
        if (i + d >= n)
        {
          continue;
        }
        double value = 0.0;
        for (std::size_t k = i + 1; k <= i + Band && k < n; ++k)
        {
          value -= this->L[k][k - i] * entry(k, i + d);
        }
        z[i][d] = value;
      }
      double value = 1.0 / this->D[i];
      for (std::size_t k = i + 1; k <= i + Band && k < n; ++k)
      {
        value -= this->L[k][k - i] * z[i][k - i];
      }
      z[i][0] = value;
      trace += value * gram[i][0];
      for (std::size_t d = 1; d <= Band && i + d < n; ++d)
      {
        trace += 2.0 * z[i][d] * gram[i + d][d];
      }
    }
    return trace;
  }

private:
  std::vector<BandRow> L; // unit lower triangle, L[i][d] = L(i, i - d)
  std::vector<double> D;
};

} // namespace

namespace
{
// The penalty whose weight, row by row, gives the fit a half-power wavelength of cutoff(s) mm:
// a third-difference smoother with weight mu passes a wavelength L with the gain
// 1 / (1 + mu (2 sin(pi h / L))^6) on knots h apart (about (Lc / L)^6 for L >> h), so the gain is
// one half at L = cutoff for mu = (2 sin(pi h / cutoff))^-6. Row j spans the coefficients j..j+3,
// centred at knot j - 1/2 from the first point; the cutoff is interpolated there.
std::vector<BandRow> LocalPenalty(
  const std::vector<double>& s, const std::vector<double>& cutoff, double spacing, std::size_t m)
{
  return PenaltyBand(m,
    [&](std::size_t j)
    {
      const double at = s.front() + (static_cast<double>(j) - 0.5) * spacing;
      const std::size_t k = std::min<std::size_t>(
        std::max<std::ptrdiff_t>(std::upper_bound(s.begin(), s.end(), at) - s.begin(), 1), s.size() - 1);
      const double u = std::clamp((at - s[k - 1]) / (s[k] - s[k - 1]), 0.0, 1.0);
      const double length = std::max(cutoff[k - 1] + u * (cutoff[k] - cutoff[k - 1]), 2.0 * spacing);
      return std::pow(2.0 * std::sin(Pi * spacing / length), -6.0);
    });
}

// Rounds of the bound: each shrinks a straying point's scale by up to half.
constexpr int MaximumBoundRounds = 12;

// tolerance > 0: mu for that RMS residual; 0 without `cutoff`: mu by GCV; `cutoff` (per point,
// mm): a penalty weighted along the line for that half-power wavelength, no search, the points
// held within `bound` (per point, mm) when given.
SmoothingSplineFit FitOnce(const std::vector<double>& s, const double* xyz, std::size_t stride,
  double tolerance, const std::vector<double>* cutoff, const std::vector<double>* bound = nullptr)
{
  const std::size_t n = s.size();
  // Cubic B-splines on a uniform grid of the chord length, one interval per mean point spacing:
  // well conditioned however unevenly the points lie (a gap only leans on the penalty).
  const double spacing = (s.back() - s.front()) / static_cast<double>(n - 1);
  const std::size_t intervals = n - 1, m = intervals + 3;
  std::vector<std::size_t> first(n);
  std::vector<std::array<double, 4>> weights(n);
  std::vector<BandRow> gram(m, BandRow{});
  // Fitted about the first point: the fit commutes with a shift, and small coordinates keep
  // the digits that a large penalty weight costs.
  std::vector<double> data(3 * n), projected(3 * m, 0.0);
  for (std::size_t i = 0; i < n; ++i)
  {
    first[i] = CubicBasis((s[i] - s.front()) / spacing, intervals, weights[i].data());
    for (int c = 0; c < 3; ++c)
    {
      data[3 * i + c] = xyz[stride * i + c] - xyz[c];
    }
    for (int a = 0; a < 4; ++a)
    {
      for (int b = 0; b <= a; ++b)
      {
        gram[first[i] + a][a - b] += weights[i][a] * weights[i][b];
      }
      for (int c = 0; c < 3; ++c)
      {
        projected[3 * (first[i] + a) + c] += weights[i][a] * data[3 * i + c];
      }
    }
  }
  // One system, one coefficient and one fit buffer for every trial weight: fresh megabytes per
  // trial cost more in page faults than the solve itself.
  BandedSystem system(m);
  std::vector<double> scale = cutoff ? *cutoff : std::vector<double>();
  std::vector<BandRow> penalty =
    cutoff ? LocalPenalty(s, scale, spacing, m) : PenaltyBand(m, [](std::size_t) { return 1.0; });
  std::vector<double> coefficients(3 * m), fitted(3 * n);
  double fittedLogMu = std::nan("");
  // The fit at weight e^logMu into `fitted`; returns its residual sum of squares.
  auto fit = [&](double logMu, double* trace)
  {
    system.Factor(gram, penalty, std::exp(logMu));
    std::copy(projected.begin(), projected.end(), coefficients.begin());
    system.Solve(coefficients);
    double rss = 0.0;
    for (std::size_t i = 0; i < n; ++i)
    {
      const double* a = &coefficients[3 * first[i]];
      const auto& w = weights[i];
      for (int c = 0; c < 3; ++c)
      {
        const double value = w[0] * a[c] + w[1] * a[3 + c] + w[2] * a[6 + c] + w[3] * a[9 + c];
        fitted[3 * i + c] = value;
        rss += (value - data[3 * i + c]) * (value - data[3 * i + c]);
      }
    }
    if (trace)
    {
      *trace = system.TraceOfInverseTimes(gram);
    }
    fittedLogMu = logMu;
    return rss;
  };
  // mu weighs the squared third differences against the squared residuals: the fit follows
  // the data over about mu^(1/6) intervals. Beyond e^20 (~28 intervals) the unpenalised part
  // loses digits; below e^-14 the fit is the data.
  const double lowest = -14.0, highest = 20.0;
  double chosen = lowest, noise = tolerance;
  if (cutoff)
  {
    // The weights are in the penalty. Where the fit strays beyond a point's bound (a tight bend:
    // shape, not scatter), the scale shrinks there and over half a scale around (a smooth
    // change, no kink), in proportion to the excess, until every point is held.
    chosen = 0.0;
    for (int round = 0; bound && round < MaximumBoundRounds; ++round)
    {
      fit(chosen, nullptr);
      std::vector<double> shrink(n, 1.0);
      bool held = true;
      for (std::size_t i = 0; i < n; ++i)
      {
        double squared = 0.0;
        for (int c = 0; c < 3; ++c)
        {
          squared += (fitted[3 * i + c] - data[3 * i + c]) * (fitted[3 * i + c] - data[3 * i + c]);
        }
        const double excess = std::sqrt(squared) / (*bound)[i];
        if (excess > 1.0 && scale[i] > 2.0 * spacing)
        {
          shrink[i] = std::max(1.0 / excess, 0.5);
          held = false;
        }
      }
      if (held)
      {
        break;
      }
      std::vector<double> next(scale);
      const double reach = 0.5 * *std::max_element(scale.begin(), scale.end());
      for (std::size_t j = 0; j < n; ++j) // a straying point shrinks the scales that reach it
      {
        if (shrink[j] < 1.0)
        {
          const auto first = std::lower_bound(s.begin(), s.end(), s[j] - reach) - s.begin();
          for (std::size_t i = std::size_t(first); i < n && s[i] <= s[j] + reach; ++i)
          {
            if (std::abs(s[j] - s[i]) <= 0.5 * scale[i])
            {
              next[i] = std::min(next[i], scale[i] * shrink[j]);
            }
          }
        }
      }
      scale.swap(next);
      penalty = LocalPenalty(s, scale, spacing, m);
    }
  }
  else if (tolerance > 0.0)
  {
    // The RMS residual grows with mu: regula falsi (Illinois) on log RMS - log tolerance.
    const double goal = std::log(tolerance);
    auto misfit = [&](double rss) { return 0.5 * std::log(rss / n + 1e-300) - goal; };
    double low = lowest, high = highest;
    double fLow = misfit(fit(low, nullptr)), fHigh = misfit(fit(high, nullptr));
    if (fLow >= 0.0 || fHigh <= 0.0)
    {
      chosen = fLow >= 0.0 ? low : high; // tolerance below the finest or above the coarsest fit
    }
    else
    {
      int side = 0;
      for (int iteration = 0; iteration < 100; ++iteration)
      {
        chosen = (low * fHigh - high * fLow) / (fHigh - fLow);
        const double f = misfit(fit(chosen, nullptr));
        if (std::abs(f) < 0.01 || high - low < 1e-6) // the RMS within 1 %
        {
          break;
        }
        if (f < 0.0)
        {
          low = chosen;
          fLow = f;
          fHigh *= side == -1 ? 0.5 : 1.0;
          side = -1;
        }
        else
        {
          high = chosen;
          fHigh = f;
          fLow *= side == 1 ? 0.5 : 1.0;
          side = 1;
        }
      }
    }
  }
  else
  {
    // GCV: a coarse scan of log mu, then golden-section search around the best point.
    auto score = [&](double logMu)
    {
      double trace = 0.0;
      const double rss = fit(logMu, &trace);
      const double free = 1.0 - trace / n;
      return rss / (3.0 * n) / std::max(free * free, 1e-300);
    };
    const double step = 2.0;
    double bestScore = score(lowest);
    for (double logMu = lowest + step; logMu <= highest; logMu += step)
    {
      const double value = score(logMu);
      if (value < bestScore)
      {
        bestScore = value;
        chosen = logMu;
      }
    }
    const double golden = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = std::max(lowest, chosen - step), b = std::min(highest, chosen + step);
    double x1 = b - golden * (b - a), x2 = a + golden * (b - a);
    double f1 = score(x1), f2 = score(x2);
    while (b - a > 0.01)
    {
      if (f1 < f2)
      {
        b = x2;
        x2 = x1;
        f2 = f1;
        x1 = b - golden * (b - a);
        f1 = score(x1);
      }
      else
      {
        a = x1;
        x1 = x2;
        f1 = f2;
        x2 = a + golden * (b - a);
        f2 = score(x2);
      }
    }
    chosen = 0.5 * (a + b);
    double trace = 0.0;
    const double rss = fit(chosen, &trace);
    noise = std::sqrt(rss / (n - trace)); // the residual's degrees of freedom, not n
  }
  if (!(fittedLogMu == chosen))
  {
    fit(chosen, nullptr); // the search ended on another trial
  }

  SmoothingSplineFit result;
  result.Points = std::move(fitted);
  double squares = 0.0;
  for (std::size_t i = 0; i < 3 * n; ++i)
  {
    squares += (result.Points[i] - data[i]) * (result.Points[i] - data[i]);
    result.Points[i] += xyz[i % 3];
  }
  result.Lambda = std::exp(chosen);
  result.RMSResidual = std::sqrt(squares / n);
  result.Tolerance = cutoff ? result.RMSResidual : noise;
  return result;
}

} // namespace

SmoothingSplineFit FitSmoothingSpline(
  const std::vector<double>& s, const double* xyz, std::size_t stride, double tolerance)
{
  const std::size_t n = s.size();
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance))
  {
    std::ostringstream text;
    text << "the spline tolerance is " << tolerance
         << " mm; give the RMS noise of the points, a length > 0 (or 0 for cross-validation).";
    throw std::invalid_argument(text.str());
  }
  if (n < 4)
  {
    throw std::invalid_argument("a smoothing spline needs at least 4 points; the line has " +
      std::to_string(n) + " (use SmoothingMethod None for it).");
  }
  if (tolerance == 0.0 && n < MinimumCrossValidationPoints)
  {
    throw std::invalid_argument("the line has " + std::to_string(n) +
      " points, too few to estimate its noise by " + "cross-validation (at least " +
      std::to_string(MinimumCrossValidationPoints) +
      "); give a SplineTolerance in mm, or an ImageSpacing field array.");
  }
  for (std::size_t i = 1; i < n; ++i)
  {
    if (!(s[i] > s[i - 1]))
    {
      throw std::invalid_argument("the abscissae of a smoothing spline must increase strictly.");
    }
  }
  return FitOnce(s, xyz, stride, tolerance, nullptr);
}

SmoothingSplineFit FitSmoothingSplineAtScale(const std::vector<double>& s, const double* xyz,
  std::size_t stride, const std::vector<double>& cutoff, const std::vector<double>& bound)
{
  const std::size_t n = s.size();
  if (n < 4)
  {
    throw std::invalid_argument("a smoothing spline needs at least 4 points; the line has " +
      std::to_string(n) + " (use SmoothingMethod None for it).");
  }
  auto positive = [n](const std::vector<double>& v)
  {
    return v.size() == n &&
      std::all_of(v.begin(), v.end(), [](double c) { return c > 0.0 && std::isfinite(c); });
  };
  if (!positive(cutoff) || !(bound.empty() || positive(bound)))
  {
    throw std::invalid_argument(
      "a smoothing scale needs one finite, positive length (mm) per point, and a bound one or none.");
  }
  for (std::size_t i = 1; i < n; ++i)
  {
    if (!(s[i] > s[i - 1]))
    {
      throw std::invalid_argument("the abscissae of a smoothing spline must increase strictly.");
    }
  }
  return FitOnce(s, xyz, stride, 0.0, &cutoff, bound.empty() ? nullptr : &bound);
}

} // namespace mrnav

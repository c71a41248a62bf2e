// SPDX-License-Identifier: BSD-3-Clause
#include "CenterlineResampler.h"

#include "SmoothingSpline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace mrnav
{
namespace
{
using Vec = std::array<double, 3>;

Vec Cross(const double* a, const double* b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

double Dot(const double* a, const double* b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double Norm(const double* a)
{
  return std::sqrt(Dot(a, a));
}

double Distance(const double* a, const double* b)
{
  const Vec d = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  return Norm(d.data());
}

// Scales v to unit length; a zero vector stays zero (as vtkMath::Normalize leaves it).
void Normalize(double* v)
{
  const double n = Norm(v);
  if (n > 0.0)
  {
    v[0] /= n;
    v[1] /= n;
    v[2] /= n;
  }
}

void Store(double* array, std::size_t i, const double* v)
{
  if (array)
  {
    std::copy(v, v + 3, array + 3 * i);
  }
}

void Store(double* array, std::size_t i, double v)
{
  if (array)
  {
    array[i] = v;
  }
}

// Curvature, torsion and Frenet frame at sample i from the first three derivatives.
// Where the curve is straight (|x' x x''| vanishes) normal and binormal are undefined:
// they are written as zero, curvature and torsion as 0.
void StoreFrenet(
  const double* d1, const double* d2, const double* d3, std::size_t i, const ResampleOutput& out)
{
  const double speed = Norm(d1);
  const double inverseSpeed = speed > 0.0 ? 1.0 / speed : 0.0;
  const Vec tangent = { d1[0] * inverseSpeed, d1[1] * inverseSpeed, d1[2] * inverseSpeed };
  Vec binormal = Cross(d1, d2);
  const double crossNorm = Norm(binormal.data());
  double curvature = 0.0, torsion = 0.0;
  if (crossNorm > 1e-12 * speed * speed * speed)
  {
    const double inverseCross = 1.0 / crossNorm;
    curvature = crossNorm * inverseSpeed * inverseSpeed * inverseSpeed;
    torsion = Dot(binormal.data(), d3) * inverseCross * inverseCross;
    binormal = { binormal[0] * inverseCross, binormal[1] * inverseCross, binormal[2] * inverseCross };
  }
  else
  {
    binormal = { 0.0, 0.0, 0.0 };
  }
  const Vec normal = Cross(binormal.data(), tangent.data()); // unit: both unit and orthogonal
  Store(out.Tangent, i, tangent.data());
  Store(out.Normal, i, normal.data());
  Store(out.Binormal, i, binormal.data());
  Store(out.Curvature, i, curvature);
  Store(out.Torsion, i, torsion);
}

// VMTK's Laplacian centerline smoothing: p += f * ((p- + p+)/2 - p), ends fixed.
void SmoothPoints(std::vector<double>& values, std::size_t stride, int iterations, double factor)
{
  const std::size_t n = values.size() / stride;
  std::vector<double> previous;
  for (int it = 0; it < iterations; ++it)
  {
    previous = values;
    for (std::size_t j = 1; j + 1 < n; ++j)
    {
      for (std::size_t c = 0; c < 3; ++c)
      {
        const double p = previous[j * stride + c];
        const double mean = 0.5 * (previous[(j - 1) * stride + c] + previous[(j + 1) * stride + c]);
        values[j * stride + c] = p + factor * (mean - p);
      }
    }
  }
}

void DropCoincidentPoints(std::vector<double>& values, std::size_t stride)
{
  std::size_t kept = 1;
  for (std::size_t i = 1; i < values.size() / stride; ++i)
  {
    if (Distance(&values[(kept - 1) * stride], &values[i * stride]) > CenterlineResampler::DuplicateTolerance)
    {
      std::copy_n(&values[i * stride], stride, &values[kept++ * stride]);
    }
  }
  values.resize(kept * stride);
}

std::vector<double> ChordLength(const std::vector<double>& values, std::size_t stride)
{
  const std::size_t n = values.size() / stride;
  std::vector<double> s(n, 0.0);
  for (std::size_t i = 1; i < n; ++i)
  {
    s[i] = s[i - 1] + Distance(&values[(i - 1) * stride], &values[i * stride]);
  }
  return s;
}

std::string Describe(const char* what, double value)
{
  std::ostringstream s;
  s << what << value;
  return s.str();
}
} // namespace

const char* SmoothingMethodName(SmoothingMethod method)
{
  switch (method)
  {
    case SmoothingMethod::None:
      return "None";
    case SmoothingMethod::Laplacian:
      return "Laplacian";
    case SmoothingMethod::Spline:
      return "Spline";
    default:
      return "Automatic";
  }
}

SmoothingMethod EffectiveSmoothing(const ResampleOptions& options)
{
  if (options.Smoothing != SmoothingMethod::Automatic)
  {
    return options.Smoothing;
  }
  return options.ImageSpacing > 0.0 ? SmoothingMethod::Spline : SmoothingMethod::None;
}

namespace
{
// Automatic smoothing at the vessel's scale: a line from an image, with its radius, long enough.
bool AtVesselScale(const ResampleOptions& options, bool hasRadius, std::size_t points)
{
  return options.Smoothing == SmoothingMethod::Automatic && options.ImageSpacing > 0.0 && hasRadius &&
    points >= 4;
}

// The smoothing's half-power wavelength at each point (x, y, z, radius quadruples): so many local
// radii, and at least so many voxels.
std::vector<double> VesselScale(const std::vector<double>& values, double voxel)
{
  std::vector<double> cutoff(values.size() / 4);
  for (std::size_t i = 0; i < cutoff.size(); ++i)
  {
    cutoff[i] = std::max(VesselScaleFactor * values[4 * i + 3], VoxelScaleFactor * voxel);
  }
  return cutoff;
}

// How far the smoothing may move each point (x, y, z, radius quadruples): a fraction of the
// local radius, or of the voxel where that is more (the extracted points' own scatter), so that
// the path does not cut a bend out of the lumen it was extracted from.
std::vector<double> VesselBound(const std::vector<double>& values, double voxel)
{
  std::vector<double> bound(values.size() / 4);
  for (std::size_t i = 0; i < bound.size(); ++i)
  {
    bound[i] = std::max(VesselBoundFraction * values[4 * i + 3], VoxelBoundFraction * voxel);
  }
  return bound;
}

// Adds to rows [from, n) of `points` (x, y, z first in each row of `stride`, at chord lengths s)
// a move that is `move` at s[from - 1] and fades smoothly to nothing over `fade` mm.
void AddFadingMove(double* points, std::size_t stride, const std::vector<double>& s, std::size_t from,
  const double (&move)[3], double fade)
{
  for (std::size_t i = from; i < s.size(); ++i)
  {
    const double t = (s[i] - s[from - 1]) / fade;
    if (t >= 1.0)
    {
      break;
    }
    const double weight = (1.0 - t) * (1.0 - t) * (1.0 + 2.0 * t);
    for (int c = 0; c < 3; ++c)
    {
      points[stride * i + c] += weight * move[c];
    }
  }
}

// The smoothed line (x, y, z, radius quadruples, at chord lengths s) onto the trunk it shares
// with other lines: its first `shared` points become the trunk's, and the rest is moved to meet
// the last of them, the move fading smoothly over `fade` mm.
void JoinTrunk(std::vector<double>& values, const std::vector<double>& s, const std::vector<double>& trunk,
  std::size_t shared, double fade)
{
  const std::size_t last = shared - 1;
  double move[3];
  for (int c = 0; c < 3; ++c)
  {
    move[c] = trunk[3 * last + c] - values[4 * last + c];
  }
  for (std::size_t i = 0; i <= last; ++i)
  {
    std::copy_n(&trunk[3 * i], 3, &values[4 * i]);
  }
  AddFadingMove(values.data(), 4, s, shared, move, fade);
}
} // namespace

double EffectiveSplineTolerance(const ResampleOptions& options)
{
  return options.SplineTolerance > 0.0 ? options.SplineTolerance : VoxelNoiseFraction * options.ImageSpacing;
}

const char* CurvatureMethodName(CurvatureMethod method)
{
  switch (method)
  {
    case CurvatureMethod::Smooth:
      return "Smooth";
    case CurvatureMethod::SeedPCHIP:
      return "SeedPCHIP";
    default:
      return "Discrete";
  }
}

CenterlineResampler::CenterlineResampler(
  const double* xyz, const double* radius, std::size_t numberOfPoints, const ResampleOptions& options)
  : Options(options)
  , HasRadius(radius != nullptr)
{
  if (!(options.StepLength >= 0.0) || !std::isfinite(options.StepLength))
  {
    throw std::invalid_argument(Describe("StepLength is ", options.StepLength) +
      " mm; it must be a finite length >= 0 (0 keeps the input points).");
  }
  if (options.SmoothingIterations < 0 || options.SmoothingIterations > MaximumSmoothingIterations ||
    !(options.SmoothingFactor >= 0.0 && options.SmoothingFactor <= 1.0))
  {
    throw std::invalid_argument("SmoothingIterations must be within [0, " +
      std::to_string(MaximumSmoothingIterations) +
      "] and SmoothingFactor within [0, 1] (for a smoother line use SmoothingMethod Spline).");
  }
  if (!(options.SplineTolerance >= 0.0) || !std::isfinite(options.SplineTolerance))
  {
    throw std::invalid_argument(Describe("SplineTolerance is ", options.SplineTolerance) +
      " mm; give the RMS noise of the points, a length > 0 (or 0: a tenth of the image's voxel, "
      "else estimated by cross-validation).");
  }
  if (!(options.ImageSpacing >= 0.0) || !std::isfinite(options.ImageSpacing))
  {
    throw std::invalid_argument(Describe("the line's ImageSpacing is ", options.ImageSpacing) +
      " mm; it must be the finite, positive voxel size of the image the line came from.");
  }
  const std::size_t stride = this->HasRadius ? 4 : 3;
  for (std::size_t i = 0; i < numberOfPoints; ++i)
  {
    const double* p = xyz + 3 * i;
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      throw std::invalid_argument("point " + std::to_string(i) +
        " of the line has a NaN or infinite coordinate; clean the input (e.g. with Clean to Grid "
        "or by fixing the centerline source).");
    }
    if (this->HasRadius && !(radius[i] >= 0.0 && std::isfinite(radius[i])))
    {
      throw std::invalid_argument("point " + std::to_string(i) + Describe(" has radius ", radius[i]) +
        "; radii must be finite and >= 0.");
    }
    const std::size_t kept = this->Values.size() / stride;
    if (kept > 0 && Distance(&this->Values[(kept - 1) * stride], p) <= DuplicateTolerance)
    {
      continue;
    }
    this->Values.insert(this->Values.end(), p, p + 3);
    if (this->HasRadius)
    {
      this->Values.push_back(radius[i]);
    }
  }
  std::size_t n = this->Values.size() / stride;
  if (n < 2)
  {
    throw std::invalid_argument(std::string("the line has ") +
      (n == 0 ? "no points" : "a single distinct point") +
      "; a centerline needs at least two distinct points.");
  }
  const SmoothingMethod smoothing = EffectiveSmoothing(options);
  const double tolerance = EffectiveSplineTolerance(options);
  if (smoothing == SmoothingMethod::Laplacian)
  {
    SmoothPoints(this->Values, stride, options.SmoothingIterations, options.SmoothingFactor);
  }
  // Up to three points lie on a parabola, which the spline reproduces: nothing to smooth.
  else if (smoothing == SmoothingMethod::Spline && (n >= 4 || tolerance == 0.0))
  {
    const std::vector<double> s = ChordLength(this->Values, stride);
    const bool atVesselScale = AtVesselScale(options, this->HasRadius, n);
    const std::vector<double> cutoff =
      atVesselScale ? VesselScale(this->Values, options.ImageSpacing) : std::vector<double>();
    const SmoothingSplineFit fit = atVesselScale
      ? FitSmoothingSplineAtScale(
          s, this->Values.data(), stride, cutoff, VesselBound(this->Values, options.ImageSpacing))
      : FitSmoothingSpline(s, this->Values.data(), stride, tolerance);
    const std::vector<double> extracted = this->Values;
    for (std::size_t i = 0; i < n; ++i)
    {
      std::copy_n(&fit.Points[3 * i], 3, &this->Values[i * stride]);
    }
    this->Tolerance = fit.Tolerance;
    if (atVesselScale)
    {
      // The third derivative of a line smoothed over tens of mm is read over a part of that scale.
      const double finest = *std::min_element(cutoff.begin(), cutoff.end());
      this->TorsionWindow = std::max(TorsionHalfWindow, TorsionWindowFraction * finest);
      this->SmoothedPoints = fit.Points;
      this->SmoothedScale = cutoff;
      const std::size_t shared = std::min(options.Trunk.size() / 3, n - 1);
      if (shared >= 2)
      {
        JoinTrunk(this->Values, s, options.Trunk, shared, cutoff[shared - 1]);
      }
      // A sphere about a point that the smoothing moved beyond the extracted points' own scatter
      // fits the lumen short by the excess: the radius, and so the corridor, stays inside the wall
      // the extraction measured, but never below the least radius the extraction measures.
      const double scatter = ScatterInVoxels * options.ImageSpacing, least = 0.5 * options.ImageSpacing;
      for (std::size_t i = 0; i < n; ++i)
      {
        const double excess = Distance(&this->Values[4 * i], &extracted[4 * i]) - scatter;
        const double radius = this->Values[4 * i + 3];
        this->Values[4 * i + 3] = std::max(radius - std::max(excess, 0.0), std::min(radius, least));
      }
    }
  }

  if (smoothing != SmoothingMethod::None)
  {
    DropCoincidentPoints(this->Values, stride); // smoothing may pull close points together
    n = this->Values.size() / stride;
  }
  this->Knots = ChordLength(this->Values, stride);
  this->Pchip = MakePchip(this->Knots, this->Values.data(), stride);
  if (options.Method == CurvatureMethod::Smooth)
  {
    std::vector<double> xyzOnly(3 * n);
    for (std::size_t i = 0; i < n; ++i)
    {
      std::copy_n(&this->Values[i * stride], 3, &xyzOnly[3 * i]);
    }
    this->Spline = MakeNotAKnotSpline(this->Knots, xyzOnly.data(), 3);
  }

  const double length = this->Length();
  const double h = options.StepLength;
  if (h == 0.0)
  {
    this->SampleCount = n;
    return;
  }
  const double count = std::floor(length / h);
  if (count + 2 > static_cast<double>(MaximumSamples))
  {
    std::ostringstream s;
    s << "StepLength " << h << " mm on a line of " << length << " mm would give about " << count
      << " samples (at most " << MaximumSamples << " per line); increase StepLength.";
    throw std::invalid_argument(s.str());
  }
  // s = 0, h, ..., and the end itself unless the grid lands on it (within rounding).
  const std::size_t onGrid = static_cast<std::size_t>(count) + 1;
  this->SampleCount = length - count * h > 1e-9 * h ? onGrid + 1 : onGrid;
}

double CenterlineResampler::SampleAbscissa(std::size_t i) const
{
  if (this->Options.StepLength == 0.0)
  {
    return this->Knots[i];
  }
  return i + 1 == this->SampleCount ? this->Length() : std::min(i * this->Options.StepLength, this->Length());
}

bool CenterlineResampler::IsClosed() const
{
  const std::size_t stride = this->HasRadius ? 4 : 3;
  const std::size_t n = this->Knots.size();
  return Distance(&this->Values[0], &this->Values[(n - 1) * stride]) <= DuplicateTolerance;
}

double CenterlineResampler::Tortuosity() const
{
  const std::size_t stride = this->HasRadius ? 4 : 3;
  const std::size_t n = this->Knots.size();
  const double chord = Distance(&this->Values[0], &this->Values[(n - 1) * stride]);
  return chord > DuplicateTolerance ? this->Length() / chord - 1.0 : 0.0;
}

void CenterlineResampler::Evaluate(const ResampleOutput& out, std::size_t first, std::size_t last) const
{
  last = std::min(last, this->SampleCount);
  if (first >= last)
  {
    return;
  }
  const bool geometry = out.Curvature || out.Torsion || out.Tangent || out.Normal || out.Binormal;
  const PiecewiseCubic& pchip = this->Pchip;
  const double length = this->Length();
  const double w = this->TorsionWindow;
  std::size_t k = pchip.FindInterval(this->SampleAbscissa(first));
  std::size_t kBack = pchip.FindInterval(std::max(0.0, this->SampleAbscissa(first) - w));
  std::size_t kAhead = k;
  double value[4], d1[4], d2[4], d3[4], behind[3], ahead[3];
  for (std::size_t i = first; i < last; ++i)
  {
    const double s = this->SampleAbscissa(i);
    k = pchip.Advance(k, s);
    if (out.Points || out.Radius)
    {
      pchip.Evaluate(k, s, 0, value);
      Store(out.Points, i, value);
      if (out.Radius)
      {
        out.Radius[i] = this->HasRadius ? value[3] : 0.0;
      }
    }
    Store(out.Abscissa, i, s);
    if (!geometry || this->Options.Method == CurvatureMethod::Discrete)
    {
      continue;
    }
    if (this->Options.Method == CurvatureMethod::SeedPCHIP)
    {
      pchip.Evaluate(k, s, 1, d1);
      pchip.Evaluate(k, s, 2, d2);
      pchip.Evaluate(k, s, 3, d3);
    }
    else
    {
      this->Spline.Evaluate(k, s, 1, d1);
      this->Spline.Evaluate(k, s, 2, d2);
      // Window-mean third derivative; the window is clipped at the ends of the line.
      const double s0 = std::max(0.0, s - w), s1 = std::min(length, s + w);
      kBack = pchip.Advance(kBack, s0);
      kAhead = pchip.Advance(kAhead, s1);
      this->Spline.Evaluate(kBack, s0, 2, behind);
      this->Spline.Evaluate(kAhead, s1, 2, ahead);
      const double inverseSpan = 1.0 / (s1 - s0);
      for (int c = 0; c < 3; ++c)
      {
        d3[c] = (ahead[c] - behind[c]) * inverseSpan;
      }
    }
    StoreFrenet(d1, d2, d3, i, out);
  }
  if (geometry && this->Options.Method == CurvatureMethod::Discrete)
  {
    this->EvaluateDiscreteGeometry(out, first, last);
  }
}

// vtkvmtkCenterlineGeometry's finite differences, point for point: curvature and the
// Frenet frame at 1..n-2, torsion at 2..n-3, frames at the ends copied from their neighbours,
// zeros where a neighbouring segment is shorter than the tolerance. Sample j needs the output
// points j-2..j+2, evaluated here for the range and its margins.
void CenterlineResampler::EvaluateDiscreteGeometry(
  const ResampleOutput& out, std::size_t first, std::size_t last) const
{
  const std::size_t n = this->SampleCount;
  const std::size_t begin = first >= 2 ? first - 2 : 0;
  const std::size_t end = std::min(n, last + 2);
  std::vector<double> points(3 * (end - begin));
  ResampleOutput positions;
  positions.Points = points.data() - 3 * begin; // indexed by sample number
  this->Evaluate(positions, begin, end);
  auto point = [&](std::size_t j) { return positions.Points + 3 * j; };

  // x' and x'' at sample j; false where j is an end or a neighbouring segment is too short.
  constexpr double tolerance = 1e-12;
  auto derivatives = [&](std::size_t j, double* xp, double* xpp)
  {
    std::fill(xp, xp + 3, 0.0);
    std::fill(xpp, xpp + 3, 0.0);
    if (j == 0 || j + 1 >= n)
    {
      return false;
    }
    const double *p0 = point(j - 1), *p1 = point(j), *p2 = point(j + 1);
    const double n0 = Distance(p0, p1), n1 = Distance(p1, p2);
    if (n0 < tolerance || n1 < tolerance)
    {
      return false;
    }
    for (int c = 0; c < 3; ++c)
    {
      xp[c] = (p2[c] - p0[c]) / (n0 + n1);
      xpp[c] = ((p2[c] - p1[c]) / n1 - (p1[c] - p0[c]) / n0) / ((n0 + n1) / 2.0);
    }
    return true;
  };

  for (std::size_t j = first; j < last; ++j)
  {
    double xp[3], xpp[3];
    const bool valid = derivatives(j, xp, xpp);
    const Vec cross = Cross(xp, xpp);
    const double speed = Norm(xp);
    Store(out.Curvature, j, valid && speed > 0.0 ? Norm(cross.data()) / (speed * speed * speed) : 0.0);

    double torsion = 0.0;
    if (valid && j >= 2 && j + 2 < n)
    {
      double xpBefore[3], xppBefore[3], xpAfter[3], xppAfter[3];
      derivatives(j - 1, xpBefore, xppBefore);
      derivatives(j + 1, xpAfter, xppAfter);
      const double span = Distance(point(j - 1), point(j)) + Distance(point(j), point(j + 1));
      double xppp[3];
      for (int c = 0; c < 3; ++c)
      {
        xppp[c] = (xppAfter[c] - xppBefore[c]) / span;
      }
      const double c2 = Dot(cross.data(), cross.data());
      torsion = c2 > 0.0 ? Dot(cross.data(), xppp) / c2 : 0.0;
    }
    Store(out.Torsion, j, torsion);

    // The frame of an end point is its neighbour's.
    const std::size_t f = n < 3 ? j : (j == 0 ? 1 : (j + 1 == n ? n - 2 : j));
    double fp[3], fpp[3];
    Vec tangent = { 0.0, 0.0, 0.0 }, binormal = tangent, normal = tangent;
    if (derivatives(f, fp, fpp))
    {
      tangent = { fp[0], fp[1], fp[2] };
      Normalize(tangent.data());
      binormal = Cross(fp, fpp);
      Normalize(binormal.data());
      normal = Cross(binormal.data(), tangent.data());
      Normalize(normal.data());
    }
    Store(out.Tangent, j, tangent.data());
    Store(out.Normal, j, normal.data());
    Store(out.Binormal, j, binormal.data());
  }
}

std::vector<std::vector<std::size_t>> SharedPoints(const std::vector<std::vector<double>>& lines)
{
  const std::size_t count = lines.size();
  std::vector<std::vector<std::size_t>> shared(count, std::vector<std::size_t>(count, 0));
  for (std::size_t a = 0; a < count; ++a)
  {
    for (std::size_t b = 0; b < a; ++b)
    {
      const std::size_t most = std::min(lines[a].size(), lines[b].size()) / 3;
      std::size_t same = 0, distinct = 0; // distinct as the resampler keeps them
      while (same < most &&
        Distance(&lines[a][3 * same], &lines[b][3 * same]) <= CenterlineResampler::DuplicateTolerance)
      {
        distinct += same == 0 ||
          Distance(&lines[a][3 * (same - 1)], &lines[a][3 * same]) > CenterlineResampler::DuplicateTolerance;
        ++same;
      }
      shared[a][b] = shared[b][a] = distinct;
    }
  }
  return shared;
}

std::vector<std::vector<double>> SharedTrunks(const std::vector<std::vector<double>>& smoothed,
  const std::vector<std::vector<double>>& scales, const std::vector<std::vector<std::size_t>>& shared)
{
  const std::size_t count = smoothed.size();
  std::vector<std::vector<double>> trunks(count);
  for (std::size_t b = 0; b < count; ++b)
  {
    const std::size_t length = *std::max_element(shared[b].begin(), shared[b].end());
    if (length < 2 || 3 * length >= smoothed[b].size())
    {
      continue; // no trunk, or all of this line is another's
    }
    // The lines through each point: this one and every line that shares it. In a tree they are
    // the same for every line through the point, in the same order, and so is all that follows:
    // the lines that share a point get the same trunk there, to the bit.
    std::vector<std::vector<std::size_t>> through(length, std::vector<std::size_t>{ b });
    for (std::size_t i = 0; i < length; ++i)
    {
      for (std::size_t a = 0; a < count; ++a)
      {
        if (a != b && shared[b][a] > i && 3 * i + 2 < smoothed[a].size())
        {
          through[i].push_back(a);
        }
      }
      std::sort(through[i].begin(), through[i].end());
    }
    auto mean = [&](const std::vector<std::size_t>& lines, std::size_t i, double(&m)[3])
    {
      m[0] = m[1] = m[2] = 0.0;
      for (std::size_t a : lines)
      {
        for (int c = 0; c < 3; ++c)
        {
          m[c] += smoothed[a][3 * i + c] / double(lines.size());
        }
      }
    };
    std::vector<double>& trunk = trunks[b];
    trunk.resize(3 * length);
    std::vector<double> s(length, 0.0);
    for (std::size_t i = 0; i < length; ++i)
    {
      double m[3];
      mean(through[i], i, m);
      std::copy_n(m, 3, &trunk[3 * i]);
      s[i] = i ? s[i - 1] + Distance(&trunk[3 * i], &trunk[3 * (i - 1)]) : 0.0;
    }
    // Where lines part, the mean of those left would jump by a fraction of how far the smoothed
    // lines lean apart there: a spike of curvature on each of them. It meets the trunk before
    // instead, the move fading over their smoothing scale (a later parting's move holds the
    // earlier ones').
    const std::vector<double> means = trunk;
    for (std::size_t k = 1; k < length; ++k)
    {
      if (through[k] == through[k - 1])
      {
        continue;
      }
      double left[3], move[3], fade = 0.0;
      mean(through[k], k - 1, left);
      for (int c = 0; c < 3; ++c)
      {
        move[c] = trunk[3 * (k - 1) + c] - left[c];
      }
      for (std::size_t a : through[k])
      {
        fade += scales[a][k - 1] / double(through[k].size());
      }
      std::copy(means.begin() + 3 * k, means.end(), trunk.begin() + 3 * k);
      AddFadingMove(trunk.data(), 3, s, k, move, fade);
    }
  }
  return trunks;
}

} // namespace mrnav

// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: a penalised smoothing spline for noisy sampled curves (VTK-free).
//
// Centerlines extracted from images carry voxel-scale noise (the staircase of the voxel path)
// that any curvature amplifies. The fit is a P-spline (Eilers & Marx 1996): a cubic B-spline
// z(s) = sum_k B_k(s) a_k on a uniform grid of the chord length s (one interval per mean point
// spacing) whose coefficients minimise
//     sum_i |y_i - z(s_i)|^2  +  mu * sum_k |a_k - 3 a_k+1 + 3 a_k+2 - a_k+3|^2,
// the discrete form of the penalty (integral of |z'''|^2 ds) of the quintic smoothing spline
// (Reinsch 1967). Straight lines and parabolas in s are not penalised, so they are reproduced
// exactly. The normal equations (B'B + mu D'D) a = B'y are banded (7 diagonals) and well
// conditioned however unevenly the points lie: one factorisation serves x, y and z, O(n).
//
// mu follows the data's own noise scale, not a fixed number of passes:
//  - given a tolerance sigma (mm), mu is such that the RMS distance of the fit from the
//    points is sigma (FITPACK's smoothing condition s = n sigma^2, Dierckx 1993);
//  - without one, mu minimises the generalised cross-validation score
//    n RSS / (n - trace H)^2 (Craven & Wahba 1979), trace H = trace((B'B + mu D'D)^-1 B'B)
//    from the band of the inverse; the noise it implies is sqrt(RSS / (n - trace H)).
// On the chord length of the points the noise along the path goes into the parameter: the
// residual, and so the tolerance, is the scatter across the path (sqrt(2/3) of an isotropic
// noise's 3-D RMS), which is what bends the curvature.
#pragma once

#include <cstddef>
#include <vector>

namespace mrnav
{

struct SmoothingSplineFit
{
  std::vector<double> Points; ///< the fitted x, y, z per input point
  double Lambda = 0.0;        ///< the penalty weight mu chosen (dimensionless)
  double RMSResidual = 0.0;   ///< RMS distance (mm) of the fit from the input points
  double Tolerance = 0.0;     ///< the noise: the tolerance given, or GCV's estimate (RMS, mm)
};

/// Smallest number of points for a generalised cross-validation.
constexpr std::size_t MinimumCrossValidationPoints = 10;

/// Fits the n points xyz (x, y, z triples) at abscissae s (strictly increasing). tolerance > 0:
/// the RMS residual sought (mm); tolerance == 0: mu by generalised cross-validation. Throws
/// std::invalid_argument for a negative or non-finite tolerance, fewer than 4 points (or fewer
/// than MinimumCrossValidationPoints for cross-validation), or abscissae that do not increase.
SmoothingSplineFit FitSmoothingSpline(
  const std::vector<double>& s, const double* xyz, std::size_t stride, double tolerance);

/// Fits the points at a smoothing scale that may vary along the line: at each point, wiggles
/// shorter than cutoff (mm, a half-power wavelength, one per point) are taken out and longer
/// bends kept, whatever the wiggles' amplitude (the noise of a centerline from an image is
/// correlated along it, which a residual tolerance or cross-validation mistakes for shape).
/// With a bound (mm, one per point), the fit stays within it of each point: where the smoothing
/// would move a point farther (a tight bend, shape rather than scatter), the scale shrinks there
/// until it does. Lambda is 1 (the weights are in the penalty) and Tolerance the RMS residual.
/// Throws std::invalid_argument as FitSmoothingSpline does, and for a cutoff (or a bound given)
/// that is not finite and positive at every point.
SmoothingSplineFit FitSmoothingSplineAtScale(const std::vector<double>& s, const double* xyz,
  std::size_t stride, const std::vector<double>& cutoff, const std::vector<double>& bound = {});

} // namespace mrnav

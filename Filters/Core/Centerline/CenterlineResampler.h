// SPDX-License-Identifier: BSD-3-Clause
// MRNav numerical core: resampling of one centerline polyline by PCHIP, with its
// differential geometry (VTK-free; lengths in mm, curvature and torsion in 1/mm).
//
// Positions and radius always come from PCHIP on the cumulative chord length s.
// Curvature, torsion and the Frenet frame come from the chosen CurvatureMethod:
//  - Smooth (default): the C2 not-a-knot cubic spline through the same points. PCHIP is
//    only C1, so its second derivative jumps at every knot; the C2 spline's does not.
//    Torsion needs a third derivative, which a cubic spline has only piecewise constant:
//    it is averaged over +-TorsionHalfWindow mm, i.e. (S''(s+w) - S''(s-w)) / 2w.
//  - SeedPCHIP: the seed paper's eq (1) on the PCHIP derivatives. Noisy by design: on
//    unevenly spaced points the curvature jumps at every knot (tens of percent).
//  - Discrete: VMTK's vtkvmtkCenterlineGeometry finite differences on the output points.
#pragma once

#include "PiecewiseCubic.h"

#include <cstddef>
#include <string>
#include <vector>

namespace mrnav
{

enum class CurvatureMethod
{
  Smooth = 0,
  SeedPCHIP = 1,
  Discrete = 2
};

/// How the input points are smoothed before PCHIP and the curvature are fitted to them.
enum class SmoothingMethod
{
  None = 0,      ///< the points as they are
  Laplacian = 1, ///< VMTK's passes (SmoothingIterations, SmoothingFactor)
  Spline = 2,    ///< the penalised smoothing spline of SmoothingSpline.h (SplineTolerance)
  /// For a line extracted from an image (ImageSpacing > 0): the spline at the vessel's own scale
  /// when the line has a radius (VesselScaleFactor), else at a tenth of the voxel; else None.
  Automatic = 3
};

struct ResampleOptions
{
  double StepLength = 0.1; ///< mm between output samples; 0 keeps the input points
  CurvatureMethod Method = CurvatureMethod::Smooth;
  SmoothingMethod Smoothing = SmoothingMethod::None;
  int SmoothingIterations = 0;  ///< Laplacian: passes (at most MaximumSmoothingIterations)
  double SmoothingFactor = 0.1; ///< Laplacian: p += f (mean of neighbours - p), ends fixed
  /// Spline: the RMS noise of the points (mm); 0 takes a tenth of ImageSpacing when it is
  /// known, else estimates it by generalised cross-validation.
  double SplineTolerance = 0.0;
  /// Mean voxel size (mm) of the image the line was extracted from; 0 when unknown.
  double ImageSpacing = 0.0;
  /// Automatic smoothing at the vessel's scale of a line that shares its first points with other
  /// lines: the trunk (x, y, z triples, one per shared distinct point) as SharedTrunks makes it,
  /// the same for every line through it. It replaces the line's own smoothed points there, and
  /// the rest of the line moves to meet it, the move fading over one smoothing scale: smoothed
  /// apart, lines that share a trunk would each lean towards their own branch and part early.
  std::vector<double> Trunk;
};

/// Automatic smoothing of a line from an image with a radius: the spline at the vessel's own
/// scale (FitSmoothingSplineAtScale), wiggles shorter than VesselScaleFactor local radii (and than
/// VoxelScaleFactor voxels) taken out. The extracted centerline scatters about the axis along its
/// whole length, on the scale of the lumen (the centring of a wide lumen) and of the voxel (a
/// binary label's staircase), correlated along it; a real vessel bends over several of its radii.
/// Chosen on the aorta families' tuning seeds 1-12 (Testing/README.md: 4-10 radii and 6-20 voxels
/// tried; fewer radii leave the wiggle, more flatten the bends).
constexpr double VesselScaleFactor = 8.0;
constexpr double VoxelScaleFactor = 12.0;
/// ... but the smoothing moves no point by more than this fraction of its radius (or of the
/// voxel, where that is more: the points' own scatter): beyond, the line bends tighter than the
/// scale, which shrinks there, or the path would cut the bend out of the lumen.
constexpr double VesselBoundFraction = 0.5;
constexpr double VoxelBoundFraction = 1.0;
/// A point moved by more than this many voxels (the extracted points' own scatter) has its radius
/// reduced by the excess. Chosen on aorta.mha's corridor (half a voxel lets it cross the wall) and
/// the TOF-MRA windows (a tenth of a voxel narrows them below the predictor's 0.45 mm).
constexpr double ScatterInVoxels = 0.25;

/// Spline smoothing of a line from an image without a radius, and the tolerance that
/// SplineTolerance 0 stands for there: this fraction of its voxel. Centerline Extraction centres
/// its points on the sub-voxel wall, and on helices and bends (TestGeometryFamilies.py) a tenth
/// of a voxel gives both the axis and the torsion (a third cuts corners by 0.1-0.2 mm).
constexpr double VoxelNoiseFraction = 0.1;

/// The smoothing Automatic stands for, and the spline tolerance 0 stands for (mm; 0 still
/// meaning cross-validation), given these options.
SmoothingMethod EffectiveSmoothing(const ResampleOptions& options);
double EffectiveSplineTolerance(const ResampleOptions& options);

/// Where the samples go; any pointer may be null to skip that array. Vectors are xyz triples.
struct ResampleOutput
{
  double* Points = nullptr;
  double* Abscissa = nullptr;
  double* Radius = nullptr;
  double* Curvature = nullptr;
  double* Torsion = nullptr;
  double* Tangent = nullptr;
  double* Normal = nullptr;
  double* Binormal = nullptr;
};

/// One line: validated, de-duplicated, optionally smoothed and fitted on construction
/// (throws std::invalid_argument with a message that names the problem and the fix),
/// then sampled into caller-owned buffers by Evaluate.
class CenterlineResampler
{
public:
  /// Points closer than this (mm) to the previous kept point are dropped.
  static constexpr double DuplicateTolerance = 1e-9;
  /// Half-width (mm) of the window over which the Smooth method averages the third derivative.
  static constexpr double TorsionHalfWindow = 0.5;
  /// After Automatic smoothing at the vessel's scale the half-width is this fraction of the
  /// finest smoothing scale of the line, if wider: the smoothed points' residual wiggle, which a
  /// third derivative amplifies, is finer than that scale.
  static constexpr double TorsionWindowFraction = 1.0 / 3.0;
  /// Guard against absurd StepLength values: at most this many samples per line.
  static constexpr std::size_t MaximumSamples = 20000000;
  /// Laplacian passes beyond this change nothing a curvature needs and cost minutes.
  static constexpr int MaximumSmoothingIterations = 10000;

  CenterlineResampler(
    const double* xyz, const double* radius, std::size_t numberOfPoints, const ResampleOptions& options);

  std::size_t NumberOfSamples() const { return this->SampleCount; }
  /// Abscissa (mm) of output sample i.
  double SampleAbscissa(std::size_t i) const;
  std::size_t NumberOfKnots() const { return this->Knots.size(); }
  double Length() const { return this->Knots.back(); }
  /// Length / |last - first| - 1 (VMTK's definition); 0 for a closed line, see IsClosed.
  double Tortuosity() const;
  bool IsClosed() const;
  /// Spline smoothing: the RMS residual aimed at (mm; the cross-validated one when estimated),
  /// else 0.
  double SmoothingTolerance() const { return this->Tolerance; }
  /// The distinct points as smoothed at the vessel's scale before any trunk was joined (x, y, z
  /// triples; empty for any other smoothing): what SharedTrunks averages.
  const std::vector<double>& Smoothed() const { return this->SmoothedPoints; }
  /// The smoothing's half-power wavelength (mm) at each of those points (empty likewise).
  const std::vector<double>& SmoothingScale() const { return this->SmoothedScale; }

  /// Writes samples [first, last) (all by default) at their index in each array, so that
  /// disjoint ranges can be evaluated concurrently into the same buffers.
  void Evaluate(const ResampleOutput& out, std::size_t first = 0, std::size_t last = ~std::size_t(0)) const;

private:
  void EvaluateDiscreteGeometry(const ResampleOutput& out, std::size_t first, std::size_t last) const;

  ResampleOptions Options;
  bool HasRadius = false;
  std::vector<double> Knots;                ///< cumulative chord length of the kept points
  std::vector<double> Values;               ///< x, y, z (and radius) per kept point
  std::size_t SampleCount = 0;              ///< output samples: s = i * StepLength, then the end
  double Tolerance = 0.0;                   ///< see SmoothingTolerance
  std::vector<double> SmoothedPoints;       ///< see Smoothed
  std::vector<double> SmoothedScale;        ///< see SmoothingScale
  double TorsionWindow = TorsionHalfWindow; ///< the half-width the Smooth method's torsion uses (mm)
  PiecewiseCubic Pchip;                     ///< x, y, z (, radius)
  PiecewiseCubic Spline;                    ///< x, y, z; Smooth method only
};

/// For each pair of lines (x, y, z triples), how many first points they share (to
/// DuplicateTolerance), as lines extracted from one source share their trunk: distinct points,
/// consecutive duplicates once, as CenterlineResampler keeps them.
std::vector<std::vector<std::size_t>> SharedPoints(const std::vector<std::vector<double>>& lines);

/// Each line's trunk (ResampleOptions::Trunk) from the lines smoothed alone (Smoothed), their
/// SmoothingScale and their SharedPoints: at each shared point, the mean of every line through it,
/// so the lines that share it agree and none leans towards its own branch; where some part, the
/// mean of those left moves to meet the trunk before, the move fading over their smoothing scale
/// (the mean alone would jump there). Empty for a line that shares no point, or whose every point is
/// another's.
std::vector<std::vector<double>> SharedTrunks(const std::vector<std::vector<double>>& smoothed,
  const std::vector<std::vector<double>>& scales, const std::vector<std::vector<std::size_t>>& shared);

const char* CurvatureMethodName(CurvatureMethod method);
const char* SmoothingMethodName(SmoothingMethod method);

} // namespace mrnav

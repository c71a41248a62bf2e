// MRNav imaging algorithms: the multi-scale Hessian vesselness (the generalised Frangi measure
// of ITK's HessianToObjectnessMeasureImageFilter for tubes, ObjectDimension 1, inside
// MultiScaleHessianBasedMeasureImageFilter), with the symmetric 3 x 3 eigenvalues in closed form
// and the voxels whose Hessian cannot describe a tube skipped.
#pragma once

#include "itkImage.h"

#include <array>
#include <functional>
#include <vector>

namespace mrnav
{
using FloatImage = itk::Image<float, 3>;

struct VesselnessOptions
{
  double SigmaMinimum = 1.0;  // mm
  double SigmaMaximum = 1.0;  // mm
  int NumberOfSigmaSteps = 1; // logarithmic steps, as ITK's SetSigmaStepMethodToLogarithmic
  double Alpha = 0.5;         // plate against line
  double Beta = 0.5;          // blob against line
  double Gamma = 5.0;         // structureness against noise, in intensity units
  bool BrightVessels = true;
  bool ScaleVesselness = false; // times the largest eigenvalue's magnitude (ITK's option)
};

/// The scales the measure is taken at: ITK's logarithmic steps from SigmaMinimum to SigmaMaximum.
std::vector<double> VesselnessScales(const VesselnessOptions& options);

/// The eigenvalues of the symmetric matrix [a b c; b d e; c e f], in closed form (trigonometric,
/// no iteration), sorted by magnitude, smallest first.
std::array<double, 3> SymmetricEigenvaluesByMagnitude(
  double a, double b, double c, double d, double e, double f);

/// The tube measure of one Hessian's eigenvalues sorted by magnitude (ITK's formula).
double TubeMeasure(const std::array<double, 3>& lambda, const VesselnessOptions& options);

/// The vesselness of `image` (spacing in mm): the largest measure over the scales of Hessians of
/// scale-normalised Gaussian derivatives. `progress` (0..1), when set, is told after each scale
/// and returns false to stop (the result is then null).
FloatImage::Pointer Vesselness(
  FloatImage* image, const VesselnessOptions& options, const std::function<bool(double)>& progress = nullptr);
} // namespace mrnav

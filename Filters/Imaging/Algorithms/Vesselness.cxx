#include "Vesselness.h"

#include "itkHessianRecursiveGaussianImageFilter.h"
#include "itkMultiThreaderBase.h"
#include "itkProcessObject.h"

#include <algorithm>
#include <cmath>

namespace mrnav
{
std::vector<double> VesselnessScales(const VesselnessOptions& options)
{
  const int n = std::max(1, options.NumberOfSigmaSteps);
  std::vector<double> scales;
  // ITK's logarithmic steps (MultiScaleHessianBasedMeasureImageFilter::ComputeSigmaValue).
  const double step = n > 1
    ? std::max(1e-10, (std::log(options.SigmaMaximum) - std::log(options.SigmaMinimum)) / (n - 1))
    : 0.0;
  for (int k = 0; k < n; ++k)
  {
    scales.push_back(n > 1 ? std::exp(std::log(options.SigmaMinimum) + step * k) : options.SigmaMinimum);
  }
  return scales;
}

std::array<double, 3> SymmetricEigenvaluesByMagnitude(
  double a, double b, double c, double d, double e, double f)
{
  // Smith's trigonometric solution of the characteristic cubic (Comm. ACM 4(4), 1961).
  std::array<double, 3> lambda;
  const double off = b * b + c * c + e * e;
  if (off == 0.0)
  {
    lambda = { a, d, f };
  }
  else
  {
    const double q = (a + d + f) / 3.0;
    const double p = std::sqrt(((a - q) * (a - q) + (d - q) * (d - q) + (f - q) * (f - q) + 2.0 * off) / 6.0);
    // det((A - qI) / p) / 2
    const double ap = (a - q) / p, dp = (d - q) / p, fp = (f - q) / p, bp = b / p, cp = c / p, ep = e / p;
    const double r = 0.5 * (ap * (dp * fp - ep * ep) - bp * (bp * fp - ep * cp) + cp * (bp * ep - dp * cp));
    const double phi = r <= -1.0 ? M_PI / 3.0 : (r >= 1.0 ? 0.0 : std::acos(r) / 3.0);
    const double largest = q + 2.0 * p * std::cos(phi);
    const double smallest = q + 2.0 * p * std::cos(phi + 2.0 * M_PI / 3.0);
    lambda = { largest, 3.0 * q - largest - smallest, smallest };
  }
  std::sort(lambda.begin(), lambda.end(), [](double x, double y) { return std::abs(x) < std::abs(y); });
  return lambda;
}

double TubeMeasure(const std::array<double, 3>& lambda, const VesselnessOptions& options)
{
  // A bright tube has its two large eigenvalues negative (a dark one positive).
  for (int i = 1; i < 3; ++i)
  {
    if (options.BrightVessels ? lambda[i] > 0.0 : lambda[i] < 0.0)
    {
      return 0.0;
    }
  }
  const double l1 = std::abs(lambda[0]), l2 = std::abs(lambda[1]), l3 = std::abs(lambda[2]);
  double measure = 1.0;
  if (l3 > 0.0) // R_A = l2 / l3: plate against line
  {
    if (options.Alpha != 0.0)
    {
      const double ra = l2 / l3;
      measure *= 1.0 - std::exp(-0.5 * ra * ra / (options.Alpha * options.Alpha));
    }
  }
  else
  {
    return 0.0;
  }
  if (l2 * l3 > 0.0 && options.Beta != 0.0) // R_B = l1 / sqrt(l2 l3): blob against line
  {
    const double rb = l1 / std::sqrt(l2 * l3);
    measure *= std::exp(-0.5 * rb * rb / (options.Beta * options.Beta));
  }
  else
  {
    return 0.0;
  }
  if (options.Gamma != 0.0) // S: structureness against noise
  {
    measure *= 1.0 - std::exp(-0.5 * (l1 * l1 + l2 * l2 + l3 * l3) / (options.Gamma * options.Gamma));
  }
  return options.ScaleVesselness ? measure * l3 : measure;
}

FloatImage::Pointer Vesselness(
  FloatImage* image, const VesselnessOptions& options, const std::function<bool(double)>& progress)
{
  using HessianImage = itk::Image<itk::SymmetricSecondRankTensor<float, 3>, 3>;
  auto output = FloatImage::New();
  output->CopyInformation(image);
  output->SetRegions(image->GetLargestPossibleRegion());
  output->Allocate();
  output->FillBuffer(0.0f);
  const std::vector<double> scales = VesselnessScales(options);
  for (std::size_t k = 0; k < scales.size(); ++k)
  {
    auto hessian = itk::HessianRecursiveGaussianImageFilter<FloatImage, HessianImage>::New();
    hessian->SetInput(image);
    hessian->SetSigma(scales[k]);
    hessian->SetNormalizeAcrossScale(true); // as ITK's multi-scale filter: comparable over scales
    hessian->Update();
    const auto* h = hessian->GetOutput()->GetBufferPointer();
    float* v = output->GetBufferPointer();
    const itk::SizeValueType count = image->GetLargestPossibleRegion().GetNumberOfPixels();
    const double sign = options.BrightVessels ? 1.0 : -1.0;
    itk::MultiThreaderBase::New()->ParallelizeArray(
      0, count,
      [&](itk::SizeValueType i)
      {
        const auto& t = h[i]; // xx, xy, xz, yy, yz, zz
        // A bright tube's trace is negative (two large negative eigenvalues): skip the rest.
        if (sign * (t[0] + t[3] + t[5]) >= 0.0)
        {
          return;
        }
        const double measure =
          TubeMeasure(SymmetricEigenvaluesByMagnitude(t[0], t[1], t[2], t[3], t[4], t[5]), options);
        v[i] = std::max(v[i], static_cast<float>(measure));
      },
      nullptr);
    if (progress && !progress(double(k + 1) / scales.size()))
    {
      throw itk::ProcessAborted(__FILE__, __LINE__);
    }
  }
  return output;
}
} // namespace mrnav

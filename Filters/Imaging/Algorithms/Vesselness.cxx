// SPDX-License-Identifier: BSD-3-Clause
#include "Vesselness.h"

#include "itkMultiThreaderBase.h"
#include "itkProcessObject.h"
#include "itkRecursiveGaussianImageFilter.h"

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

namespace
{
using Order = itk::GaussianOrderEnum;

/// An image of `box`'s size with `spacing` (its origin is of no use to the passes).
FloatImage::Pointer MakeImage(const Box& box, const FloatImage::SpacingType& spacing)
{
  auto image = FloatImage::New();
  FloatImage::RegionType region;
  for (int c = 0; c < 3; ++c)
  {
    region.SetSize(c, static_cast<itk::SizeValueType>(box.Size(c)));
  }
  image->SetRegions(region);
  image->SetSpacing(spacing);
  image->Allocate();
  return image;
}

/// One scale-normalised recursive Gaussian pass (ITK's, as in its Hessian filter) along `axis`.
FloatImage::Pointer Pass(FloatImage* image, unsigned int axis, Order order, double sigma)
{
  auto pass = itk::RecursiveGaussianImageFilter<FloatImage, FloatImage>::New();
  pass->SetInput(image);
  pass->SetDirection(axis);
  pass->SetOrder(order);
  pass->SetSigma(sigma);
  pass->SetNormalizeAcrossScale(true);
  pass->Update();
  return pass->GetOutput();
}

/// An image spread in z slabs, and its copy redistributed to slabs along y (whole z lines),
/// where the z passes run. `image` holds `held`, a box around this process's slab.
class ZLines
{
public:
  ZLines(Processes& processes, const std::vector<Box>& slabs, FloatImage* image, const Box& held)
    : Group(processes)
    , Slabs(slabs)
    , Spacing(image->GetSpacing())
  {
    Box whole;
    whole.Lo = slabs.front().Lo;
    whole.Hi = slabs.back().Hi;
    for (int r = 0; r < processes.Count(); ++r)
    {
      this->Lines.push_back(Slab(whole, 1, r, processes.Count()));
    }
    if (processes.Count() == 1 && held == whole)
    {
      this->Input = image; // the whole image is its own z lines
      return;
    }
    std::vector<Box> sources = slabs;
    sources[processes.Rank()] = held;
    this->Input = MakeImage(this->Lines[processes.Rank()], this->Spacing);
    Redistribute(
      processes, slabs, sources, image->GetBufferPointer(), this->Lines, this->Input->GetBufferPointer());
  }

  /// The pass of `order` along z, back on this process's z slab.
  FloatImage::Pointer Pass(Order order, double sigma) const
  {
    const Box& lines = this->Lines[this->Group.Rank()];
    FloatImage::Pointer z = lines.Empty() ? nullptr : mrnav::Pass(this->Input, 2, order, sigma);
    if (this->Group.Count() == 1)
    {
      return z; // one process's lines are its slab
    }
    FloatImage::Pointer mine = MakeImage(this->Slabs[this->Group.Rank()], this->Spacing);
    Redistribute(this->Group, this->Lines, this->Lines, z ? z->GetBufferPointer() : nullptr, this->Slabs,
      mine->GetBufferPointer());
    return mine;
  }

private:
  Processes& Group;
  const std::vector<Box>& Slabs;
  const FloatImage::SpacingType Spacing;
  std::vector<Box> Lines;
  FloatImage::Pointer Input;
};
} // namespace

FloatImage::Pointer Vesselness(
  FloatImage* image, const VesselnessOptions& options, const std::function<bool(double)>& progress)
{
  Processes one;
  Box whole;
  for (int c = 0; c < 3; ++c)
  {
    whole.Hi[c] = static_cast<long>(image->GetLargestPossibleRegion().GetSize(c));
  }
  return Vesselness(one, { whole }, image, whole, options, progress);
}

FloatImage::Pointer SpreadSmoothing(
  Processes& processes, const std::vector<Box>& slabs, FloatImage* image, const Box& held, double sigma)
{
  const ZLines lines(processes, slabs, image, held);
  FloatImage::Pointer z = lines.Pass(Order::ZeroOrder, sigma);
  if (slabs[processes.Rank()].Empty())
  {
    return z;
  }
  FloatImage::Pointer smooth = Pass(Pass(z, 1, Order::ZeroOrder, sigma), 0, Order::ZeroOrder, sigma);
  smooth->CopyInformation(ImageOver<float>(slabs[processes.Rank()], image, held));
  return smooth;
}

FloatImage::Pointer Vesselness(Processes& processes, const std::vector<Box>& slabs, FloatImage* image,
  const Box& held, const VesselnessOptions& options, const std::function<bool(double)>& progress)
{
  const Box& mine = slabs[processes.Rank()];
  const FloatImage::SpacingType spacing = image->GetSpacing();
  const ZLines lines(processes, slabs, image, held);
  FloatImage::Pointer output = ImageOver<float>(mine, image, held);
  output->FillBuffer(0.0f);
  const std::vector<double> scales = VesselnessScales(options);
  const double sign = options.BrightVessels ? 1.0 : -1.0;
  for (std::size_t k = 0; k < scales.size(); ++k)
  {
    const double sigma = scales[k];
    // Along z, on whole z lines, then back to this process's z slab: I, dI/dz, d2I/dz2.
    FloatImage::Pointer along[3];
    for (int order = 0; order < 3; ++order)
    {
      along[order] = lines.Pass(Order(order), sigma);
    }
    // Then along y and x, which need whole x and y lines only, a few z planes at a time (so that
    // the Hessian is never whole): its six second derivatives (xx, xy, xz, yy, yz, zz) and the
    // measure.
    const std::size_t plane = std::size_t(mine.Size(0) * mine.Size(1));
    const long chunk = std::max(1L, long((std::size_t(1) << 21) / std::max<std::size_t>(1, plane)));
    for (long z0 = 0; z0 < mine.Size(2); z0 += chunk)
    {
      Box part;
      part.Hi = { mine.Size(0), mine.Size(1), std::min(chunk, mine.Size(2) - z0) };
      FloatImage::Pointer a[3];
      for (int order = 0; order < 3; ++order)
      {
        a[order] = MakeImage(part, spacing);
        std::copy_n(
          along[order]->GetBufferPointer() + z0 * plane, part.Count(), a[order]->GetBufferPointer());
      }
      FloatImage::Pointer h[6];
      h[0] = Pass(Pass(a[0], 1, Order::ZeroOrder, sigma), 0, Order::SecondOrder, sigma);
      h[1] = Pass(Pass(a[0], 1, Order::FirstOrder, sigma), 0, Order::FirstOrder, sigma);
      h[2] = Pass(Pass(a[1], 1, Order::ZeroOrder, sigma), 0, Order::FirstOrder, sigma);
      h[3] = Pass(Pass(a[0], 1, Order::SecondOrder, sigma), 0, Order::ZeroOrder, sigma);
      h[4] = Pass(Pass(a[1], 1, Order::FirstOrder, sigma), 0, Order::ZeroOrder, sigma);
      h[5] = Pass(Pass(a[2], 1, Order::ZeroOrder, sigma), 0, Order::ZeroOrder, sigma);
      // ITK's passes differentiate per voxel; its Hessian filter divides by the spacings.
      const float* t[6];
      double scale[6];
      const int axes[6][2] = { { 0, 0 }, { 0, 1 }, { 0, 2 }, { 1, 1 }, { 1, 2 }, { 2, 2 } };
      for (int c = 0; c < 6; ++c)
      {
        t[c] = h[c]->GetBufferPointer();
        scale[c] = spacing[axes[c][0]] * spacing[axes[c][1]];
      }
      float* v = output->GetBufferPointer() + z0 * plane;
      itk::MultiThreaderBase::New()->ParallelizeArray(
        0, part.Count(),
        [&](itk::SizeValueType i)
        {
          float e[6];
          for (int c = 0; c < 6; ++c)
          {
            e[c] = static_cast<float>(t[c][i] / scale[c]);
          }
          // A bright tube's trace is negative (two large negative eigenvalues): skip the rest.
          if (sign * (e[0] + e[3] + e[5]) >= 0.0)
          {
            return;
          }
          const double measure =
            TubeMeasure(SymmetricEigenvaluesByMagnitude(e[0], e[1], e[2], e[3], e[4], e[5]), options);
          v[i] = std::max(v[i], static_cast<float>(measure));
        },
        nullptr);
    }
    const char go = !progress || progress(double(k + 1) / scales.size());
    const std::vector<char> all = GatherAll(processes, std::vector<char>{ go });
    if (std::find(all.begin(), all.end(), 0) != all.end())
    {
      throw itk::ProcessAborted(__FILE__, __LINE__);
    }
  }
  return output;
}
} // namespace mrnav

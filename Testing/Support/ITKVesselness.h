// SPDX-License-Identifier: BSD-3-Clause
// The peer of mrnav::Vesselness that its unit tests and benchmark compare with: ITK's
// multi-scale objectness filter with the same options.
#pragma once

#include "Vesselness.h"

#include "itkHessianToObjectnessMeasureImageFilter.h"
#include "itkMultiScaleHessianBasedMeasureImageFilter.h"

namespace mrnav
{
inline FloatImage::Pointer ITKVesselness(FloatImage* image, const VesselnessOptions& o)
{
  using HessianImage = itk::Image<itk::SymmetricSecondRankTensor<float, 3>, 3>;
  auto objectness = itk::HessianToObjectnessMeasureImageFilter<HessianImage, FloatImage>::New();
  objectness->SetObjectDimension(1);
  objectness->SetBrightObject(o.BrightVessels);
  objectness->SetScaleObjectnessMeasure(o.ScaleVesselness);
  objectness->SetAlpha(o.Alpha);
  objectness->SetBeta(o.Beta);
  objectness->SetGamma(o.Gamma);
  auto multi = itk::MultiScaleHessianBasedMeasureImageFilter<FloatImage, HessianImage, FloatImage>::New();
  multi->SetInput(image);
  multi->SetHessianToMeasureFilter(objectness);
  multi->SetSigmaMinimum(o.SigmaMinimum);
  multi->SetSigmaMaximum(o.SigmaMaximum);
  multi->SetNumberOfSigmaSteps(o.NumberOfSigmaSteps);
  multi->SetSigmaStepMethodToLogarithmic();
  multi->Update();
  return multi->GetOutput();
}
} // namespace mrnav

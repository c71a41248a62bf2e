#include "vtkMRNavVesselSegmentation.h"

#include "LumenSegmentation.h"
#include "Vesselness.h"
#include "mrnavFieldData.h"
#include "mrnavITKBridge.h"

#include "itkBinaryFillholeImageFilter.h"
#include "itkBinaryThresholdImageFilter.h"
#include "itkConnectedComponentImageFilter.h"
#include "itkMinimumMaximumImageCalculator.h"
#include "itkOtsuThresholdImageFilter.h"
#include "itkRelabelComponentImageFilter.h"
#include "itkSignedMaurerDistanceMapImageFilter.h"
#include "itkSmoothingRecursiveGaussianImageFilter.h"

#include "vtkFloatArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowedSincPolyDataFilter.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMRNavVesselSegmentation);

namespace
{
using mrnav::FloatImage;
using mrnav::GrowToLumenEdge;
using mrnav::LabelImage;
using mrnav::LumenLevel;
using mrnav::MaskImage;
using mrnav::SelectComponent;
// Below this the structure found is indistinguishable from noise (measured on the synthetic
// families and noise-only images in Python.BadInputCatalogue; a TOF angiogram gives far more).
constexpr double LeastContrastToNoise = 2.0;

} // namespace

vtkMRNavVesselSegmentation::vtkMRNavVesselSegmentation()
{
  this->SetNumberOfOutputPorts(2);
}

int vtkMRNavVesselSegmentation::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

int vtkMRNavVesselSegmentation::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Otsu's threshold, the connected component and the edge's intensities are global: every
  // piece needs the whole image.
  mrnav::RequestWholeInput(inputVector[0]->GetInformationObject(0));
  return 1;
}

int vtkMRNavVesselSegmentation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 1);
  surface->Initialize();
  int piece[6]; // this process's part of the output (the whole image on one process)
  mrnav::RequestedPiece(outputVector->GetInformationObject(0), input->GetExtent(), piece);
  int dims[3];
  input->GetDimensions(dims);
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  if (!scalars)
  {
    scalars = input->GetPointData()->GetNumberOfArrays() ? input->GetPointData()->GetArray(0) : nullptr;
  }
  std::string problem;
  if (!scalars)
  {
    problem = "the image has no point scalars: connect an MR or CT angiogram.";
  }
  else if (dims[0] < 3 || dims[1] < 3 || dims[2] < 3)
  {
    problem = "the image must have at least 3 voxels along each axis (a 3-D volume).";
  }
  else if (!(this->SigmaMinimum > 0.0 && this->SigmaMaximum >= this->SigmaMinimum &&
             std::isfinite(this->SigmaMaximum) && this->NumberOfSigmaSteps >= 1 &&
             this->NumberOfSigmaSteps <= 20))
  {
    // each scale is a Hessian of the whole image: beyond 20 they cost minutes and change nothing
    problem =
      "SigmaMinimum must be > 0 mm, SigmaMaximum finite and >= SigmaMinimum, NumberOfSigmaSteps within 1-20.";
  }
  else if (this->GrowToEdge &&
    !(this->EdgeFraction > 0.0 && this->EdgeFraction < 1.0 && this->MaximumGrowth >= 0.0))
  {
    problem = "EdgeFraction must lie strictly between 0 and 1 and MaximumGrowth must be >= 0 mm.";
  }
  if (problem.empty())
  {
    // What ITK would otherwise answer with "Lower threshold cannot be greater than upper
    // threshold": an image with no contrast, or with voxels that are not numbers.
    vtkIdType invalid = 0;
    double low = std::numeric_limits<double>::infinity(), high = -low;
    const vtkIdType n = scalars->GetNumberOfTuples();
    for (vtkIdType i = 0; i < n; ++i)
    {
      const double value = scalars->GetComponent(i, 0);
      if (!std::isfinite(value))
      {
        ++invalid;
        continue;
      }
      low = std::min(low, value);
      high = std::max(high, value);
    }
    std::ostringstream s;
    if (invalid > 0)
    {
      s << "the image holds " << invalid << " NaN or infinite voxels of " << n
        << ": replace them (e.g. with a Calculator or Threshold) or fix the file they come from.";
    }
    else if (!(high > low))
    {
      s << "the image has no contrast (every voxel is " << low << "): connect an angiogram in which the "
        << "vessels are brighter than their surroundings.";
    }
    problem = s.str();
  }
  if (!problem.empty())
  {
    output->Initialize();
    vtkErrorMacro("VesselSegmentation: " << problem);
    return 1;
  }

  try
  {
    FloatImage::Pointer image = mrnav::ToITK(input, scalars);
    // Vesselness: the generalised Frangi measure over the scales (ITK's, with closed-form
    // eigenvalues; Vesselness.h).
    mrnav::VesselnessOptions options;
    options.SigmaMinimum = this->SigmaMinimum;
    options.SigmaMaximum = this->SigmaMaximum;
    options.NumberOfSigmaSteps = this->NumberOfSigmaSteps;
    options.Alpha = this->Alpha;
    options.Beta = this->Beta;
    options.Gamma = this->Gamma;
    options.BrightVessels = this->BrightVessels;
    options.ScaleVesselness = this->ScaleVesselness;
    FloatImage::Pointer vesselness = mrnav::Vesselness(image, options,
      [this](double done)
      {
        this->UpdateProgress(0.8 * done);
        return !this->GetAbortExecute(); // ParaView's abort: stops after this scale
      });

    // Threshold: Otsu's on the voxels with some vesselness, or the given value.
    double threshold = this->ThresholdValue;
    if (this->ThresholdMode == OTSU)
    {
      auto positive = itk::BinaryThresholdImageFilter<FloatImage, MaskImage>::New();
      positive->SetInput(vesselness);
      positive->SetLowerThreshold(1e-12f);
      positive->SetInsideValue(1);
      positive->SetOutsideValue(0);
      auto otsu = itk::OtsuThresholdImageFilter<FloatImage, MaskImage, MaskImage>::New();
      otsu->SetInput(vesselness);
      otsu->SetMaskImage(positive->GetOutput());
      otsu->SetMaskValue(1);
      otsu->Update();
      threshold = otsu->GetThreshold();
    }
    auto calculator = itk::MinimumMaximumImageCalculator<FloatImage>::New();
    calculator->SetImage(vesselness);
    calculator->Compute();
    if (!(calculator->GetMaximum() > threshold))
    {
      std::ostringstream s;
      s << "no voxel's vesselness exceeds the threshold " << threshold
        << ": check BrightVessels and the sigmas against the vessels' size, or lower ThresholdValue.";
      throw std::invalid_argument(s.str());
    }
    auto binary = itk::BinaryThresholdImageFilter<FloatImage, MaskImage>::New();
    binary->SetInput(vesselness);
    binary->SetLowerThreshold(static_cast<float>(threshold));
    binary->SetUpperThreshold(calculator->GetMaximum());
    binary->SetInsideValue(1);
    binary->SetOutsideValue(0);

    // The component: the one holding the seed, or the largest (label 1 after relabelling by size).
    auto components = itk::ConnectedComponentImageFilter<MaskImage, LabelImage>::New();
    components->SetInput(binary->GetOutput());
    components->FullyConnectedOn();
    auto relabel = itk::RelabelComponentImageFilter<LabelImage, LabelImage>::New();
    relabel->SetInput(components->GetOutput());
    relabel->Update();
    unsigned int keep = 1;
    const std::string ignored =
      this->UseSeedPoint ? "" : mrnav::IgnoredPoint("SeedPoint", this->SeedPoint, "UseSeedPoint");
    if (!ignored.empty())
    {
      vtkWarningMacro("VesselSegmentation: " << ignored);
    }
    if (this->UseSeedPoint)
    {
      FloatImage::PointType point;
      for (int c = 0; c < 3; ++c)
      {
        point[c] = this->SeedPoint[c];
      }
      FloatImage::IndexType index;
      const bool inside = image->TransformPhysicalPointToIndex(point, index);
      keep = inside ? relabel->GetOutput()->GetPixel(index) : 0;
      if (keep == 0)
      {
        std::ostringstream s;
        s << "SeedPoint (" << point[0] << ", " << point[1] << ", " << point[2] << ") mm is "
          << (inside ? "not in a vessel" : "outside the image") << "; pick a point inside the lumen.";
        throw std::invalid_argument(s.str());
      }
    }
    MaskImage::Pointer label = SelectComponent(relabel->GetOutput(), keep);
    // A plausible label from an image without a vessel (noise, a blank scan): the structure
    // found barely stands out from the rest.
    const double contrast = (this->BrightVessels ? 1.0 : -1.0) * mrnav::ContrastToNoise(image, label);
    if (!(contrast >= LeastContrastToNoise))
    {
      vtkWarningMacro("VesselSegmentation: the structure found stands out from the rest of the image by a "
                      "contrast-to-noise ratio of only "
        << contrast << " (vesselness " << calculator->GetMinimum() << " to " << calculator->GetMaximum()
        << ", threshold " << threshold
        << "): the image may hold no vessel, only noise, or a vessel too faint in its noise for a reliable "
           "wall; check the image, BrightVessels and the sigmas against the vessels' size.");
    }
    this->UpdateProgress(0.85);
    double lumen = 1.0, background = 0.0;
    if (this->GrowToEdge)
    {
      label = GrowToLumenEdge(image, label, this->EdgeFraction, this->MaximumGrowth, lumen, background);
    }
    if (this->FillHoles)
    {
      auto fill = itk::BinaryFillholeImageFilter<MaskImage>::New();
      fill->SetInput(label);
      fill->SetForegroundValue(1);
      fill->Update();
      label = fill->GetOutput();
    }
    this->UpdateProgress(0.9);

    // Port 0: Label then Vesselness on the input's grid, this process's piece of it.
    output->CopyStructure(input);
    output->SetExtent(piece);
    vtkNew<vtkUnsignedCharArray> labels;
    labels->SetName("Label");
    mrnav::CopyExtent(label.GetPointer(), input->GetExtent(), piece, labels.GetPointer());
    vtkNew<vtkFloatArray> measure;
    measure->SetName("Vesselness");
    mrnav::CopyExtent(vesselness.GetPointer(), input->GetExtent(), piece, measure.GetPointer());
    output->GetPointData()->Initialize();
    output->GetPointData()->SetScalars(labels);
    output->GetPointData()->AddArray(measure);
    output->GetFieldData()->Initialize();
    if (this->GrowToEdge)
    {
      // The wall to a fraction of a voxel, for the surface below and Centerline Extraction's radii.
      vtkNew<vtkFloatArray> level;
      level->SetName("LumenLevel");
      mrnav::CopyExtent(LumenLevel(image, label, lumen, background).GetPointer(), input->GetExtent(), piece,
        level.GetPointer());
      output->GetPointData()->AddArray(level);
      mrnav::AddFieldValue(output->GetFieldData(), "EdgeFraction", this->EdgeFraction);
    }
  }
  catch (const itk::ExceptionObject& e)
  {
    output->Initialize();
    vtkErrorMacro("VesselSegmentation: " << mrnav::ITKFailure(e));
    return 1;
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro("VesselSegmentation: " << e.what());
    return 1;
  }

  // Port 1: the lumen surface of this piece (pieces share their boundary planes, so their
  // surfaces join), moved into the image's physical frame: where the lumen level crosses the
  // edge (sub-voxel), or at Label 0.5 without the edge growth.
  vtkNew<vtkImageData> grid;
  grid->SetExtent(piece);
  grid->SetOrigin(input->GetOrigin());
  grid->SetSpacing(input->GetSpacing());
  vtkDataArray* level = output->GetPointData()->GetArray("LumenLevel");
  grid->GetPointData()->SetScalars(level ? level : output->GetPointData()->GetArray("Label"));
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(grid);
  contour->SetValue(0, level ? this->EdgeFraction : 0.5);
  contour->ComputeNormalsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkSmartPointer<vtkPolyData> lumen = contour->GetOutput();
  if (this->SurfaceSmoothingIterations > 0)
  {
    vtkNew<vtkWindowedSincPolyDataFilter> smooth;
    smooth->SetInputData(lumen);
    smooth->SetNumberOfIterations(this->SurfaceSmoothingIterations);
    smooth->NormalizeCoordinatesOn();
    smooth->Update();
    lumen = smooth->GetOutput();
  }
  vtkMatrix3x3* direction = input->GetDirectionMatrix();
  const double* origin = input->GetOrigin();
  vtkPoints* points = lumen->GetPoints();
  for (vtkIdType i = 0; points && i < points->GetNumberOfPoints(); ++i)
  {
    double p[3], q[3];
    points->GetPoint(i, p);
    for (int r = 0; r < 3; ++r)
    {
      q[r] = origin[r];
      for (int c = 0; c < 3; ++c)
      {
        q[r] += direction->GetElement(r, c) * (p[c] - origin[c]);
      }
    }
    points->SetPoint(i, q);
  }
  surface->ShallowCopy(lumen);
  return 1;
}

void vtkMRNavVesselSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Sigma: " << this->SigmaMinimum << " - " << this->SigmaMaximum << " mm in "
     << this->NumberOfSigmaSteps << " steps\n"
     << indent << "Alpha, Beta, Gamma: " << this->Alpha << ", " << this->Beta << ", " << this->Gamma << "\n"
     << indent << "ThresholdMode: " << (this->ThresholdMode == OTSU ? "Otsu" : "Value") << "\n"
     << indent << "GrowToEdge: " << this->GrowToEdge << " (EdgeFraction " << this->EdgeFraction
     << ", MaximumGrowth " << this->MaximumGrowth << " mm)\n";
}

// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavVesselSegmentation.h"

#include "LumenSegmentation.h"
#include "mrnavFieldData.h"
#include "mrnavITKBridge.h"
#include "mrnavProcesses.h"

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
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMRNavVesselSegmentation);

namespace
{
using mrnav::Box;
using mrnav::ExtentBox;
using mrnav::FloatImage;
// Below this the structure found is indistinguishable from noise (measured on the synthetic
// families and noise-only images in Python.BadInputCatalogue; a TOF angiogram gives far more).
constexpr double LeastContrastToNoise = 2.0;
// A label's vessel is at least a few voxels across along some length: a 3 x 3 x 3 block.
constexpr std::uint64_t LeastLabelVoxels = 27;

/// The ghost planes the steps after the vesselness need (a growth that is not a length yet, to
/// be refused in RequestData, counts as none).
long GhostPlanes(const double spacing[3], bool growToEdge, double growth)
{
  mrnav::SegmentationOptions options;
  options.GrowToEdge = growToEdge;
  options.MaximumGrowth = std::isfinite(growth) ? std::max(0.0, growth) : 0.0;
  return mrnav::GhostPlanes(FloatImage::SpacingType(spacing), options);
}

/// The largest scale (mm) that fits the whole image: a quarter of its narrowest side.
double FittingScale(vtkImageData* input, const int dims[3])
{
  const double* spacing = input->GetSpacing();
  return 0.25 * std::min({ dims[0] * spacing[0], dims[1] * spacing[1], dims[2] * spacing[2] });
}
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

bool vtkMRNavVesselSegmentation::SpreadExtent(
  vtkInformation* input, vtkInformation* output, int extent[6]) const
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  int whole[6];
  input->Get(Pipeline::WHOLE_EXTENT(), whole);
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  // At least a plane per process (else every process takes the whole image, as one would).
  if (!mrnav::OnePiecePerProcess(output) || whole[5] - whole[4] + 1 < controller->GetNumberOfProcesses() ||
    whole[1] < whole[0] || whole[3] < whole[2] || !input->Has(vtkDataObject::SPACING()))
  {
    return false;
  }
  const long ghost = GhostPlanes(input->Get(vtkDataObject::SPACING()), this->GrowToEdge, this->MaximumGrowth);
  const Box all = ExtentBox(whole, whole);
  const Box local = mrnav::Grow(
    mrnav::Slab(all, 2, controller->GetLocalProcessId(), controller->GetNumberOfProcesses()), 2, ghost, all);
  mrnav::BoxExtent(local, whole, extent);
  return true;
}

int vtkMRNavVesselSegmentation::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* input = inputVector[0]->GetInformationObject(0);
  int extent[6];
  if (this->SpreadExtent(input, outputVector->GetInformationObject(0), extent))
  {
    // An extent, not a piece: else the input's executive makes its own piece of the image.
    mrnav::RequestInputExtent(input, extent);
  }
  else
  {
    mrnav::RequestWholeInput(input);
  }
  return 1;
}

namespace
{
// What the voxels of every process's slab hold, summed so that every process takes the same
// decision: missing scalars, a part not held (what was asked of the input is not what came),
// non-finite voxels, the least and the largest voxel.
struct ImageSurvey
{
  double Missing = 0, Lacking = 0, Invalid = 0, Low = HUGE_VAL, High = -HUGE_VAL;
};

ImageSurvey SurveyImage(mrnav::Processes& group, vtkImageData* input, vtkDataArray* scalars,
  const mrnav::Spread& slabs, const int whole[6], bool spread)
{
  const int* extent = input->GetExtent();
  const vtkIdType plane = vtkIdType(extent[1] - extent[0] + 1) * (extent[3] - extent[2] + 1);
  vtkIdType first = 0, last = scalars ? scalars->GetNumberOfTuples() : 0;
  double tally[5] = { 0.0, 0.0, 0.0, HUGE_VAL, HUGE_VAL }; // the largest as minus the least of -value
  const Box held = ExtentBox(extent, whole);
  if (!scalars)
  {
    tally[0] = 1.0;
  }
  else if (!(mrnav::Intersection(held, slabs.Local()) == slabs.Local() &&
             held.Size(0) == whole[1] - whole[0] + 1 && held.Size(1) == whole[3] - whole[2] + 1))
  {
    tally[1] = 1.0;
  }
  else
  {
    if (spread)
    {
      first = (slabs.Mine().Lo[2] - held.Lo[2]) * plane;
      last = (slabs.Mine().Hi[2] - held.Lo[2]) * plane;
    }
    for (vtkIdType i = first; i < last; ++i)
    {
      const double value = scalars->GetComponent(i, 0);
      if (!std::isfinite(value))
      {
        tally[2] += 1.0;
        continue;
      }
      tally[3] = std::min(tally[3], value);
      tally[4] = std::min(tally[4], -value);
    }
  }
  const std::vector<double> tallies = mrnav::GatherAll(group, std::vector<double>(tally, tally + 5));
  ImageSurvey survey;
  for (std::size_t r = 0; r < tallies.size(); r += 5)
  {
    survey.Missing += tallies[r];
    survey.Lacking += tallies[r + 1];
    survey.Invalid += tallies[r + 2];
    survey.Low = std::min(survey.Low, tallies[r + 3]);
    survey.High = std::max(survey.High, -tallies[r + 4]);
  }
  return survey;
}

// Port 0: Label, Vesselness and (with the edge growth) LumenLevel on the input's grid, this
// process's piece of it, from the slabs that hold it; and what was measured: the scales (chosen
// from the image by default), or none for a label.
void WriteLabel(vtkImageData* output, vtkImageData* input, mrnav::Processes& group,
  const mrnav::Spread& slabs, const mrnav::Segmentation& result, int piece[6], const int whole[6],
  double edgeFraction)
{
  const std::vector<Box> pieces = mrnav::GatherBoxes(group, ExtentBox(piece, whole));
  const Box mine = pieces[group.Rank()];
  auto hand = [&](const char* name, const auto* slab, auto* array)
  {
    array->SetName(name);
    array->SetNumberOfTuples(static_cast<vtkIdType>(mine.Count()));
    mrnav::Redistribute(group, slabs.Slabs, slabs.Slabs, slab, pieces, array->GetPointer(0));
  };
  output->SetExtent(piece);
  output->SetOrigin(input->GetOrigin());
  output->SetSpacing(input->GetSpacing());
  output->SetDirectionMatrix(input->GetDirectionMatrix());
  vtkNew<vtkUnsignedCharArray> labels;
  hand("Label", result.Label->GetBufferPointer(), labels.GetPointer());
  vtkNew<vtkFloatArray> measure;
  hand("Vesselness", result.Vesselness->GetBufferPointer(), measure.GetPointer());
  output->GetPointData()->Initialize();
  output->GetPointData()->SetScalars(labels);
  output->GetPointData()->AddArray(measure);
  output->GetFieldData()->Initialize();
  vtkFieldData* field = output->GetFieldData();
  mrnav::AddFieldValue(field, "InputIsLabel", result.FromLabel ? 1.0 : 0.0);
  mrnav::AddFieldValue(field, "SigmaMinimumUsed", result.FromLabel ? 0.0 : result.Scales.SigmaMinimum);
  mrnav::AddFieldValue(field, "SigmaMaximumUsed", result.FromLabel ? 0.0 : result.Scales.SigmaMaximum);
  mrnav::AddFieldValue(
    field, "NumberOfSigmaStepsUsed", result.FromLabel ? 0.0 : double(result.Scales.NumberOfSigmaSteps));
  if (result.Level)
  {
    // The wall to a fraction of a voxel, for the surface and Centerline Extraction's radii.
    vtkNew<vtkFloatArray> level;
    hand("LumenLevel", result.Level->GetBufferPointer(), level.GetPointer());
    output->GetPointData()->AddArray(level);
    mrnav::AddFieldValue(field, "EdgeFraction", edgeFraction);
  }
}

// Port 1: the lumen surface of this piece (pieces share their boundary planes, so their
// surfaces join), moved into the image's physical frame: where the lumen level crosses the
// edge (sub-voxel), or at Label 0.5 without the edge growth.
vtkSmartPointer<vtkPolyData> LumenSurface(
  vtkImageData* label, vtkImageData* input, double edgeFraction, int smoothingIterations)
{
  vtkNew<vtkImageData> grid;
  grid->SetExtent(label->GetExtent());
  grid->SetOrigin(input->GetOrigin());
  grid->SetSpacing(input->GetSpacing());
  vtkDataArray* level = label->GetPointData()->GetArray("LumenLevel");
  grid->GetPointData()->SetScalars(level ? level : label->GetPointData()->GetArray("Label"));
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(grid);
  contour->SetValue(0, level ? edgeFraction : 0.5);
  contour->ComputeNormalsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkSmartPointer<vtkPolyData> lumen = contour->GetOutput();
  if (smoothingIterations > 0)
  {
    vtkNew<vtkWindowedSincPolyDataFilter> smooth;
    smooth->SetInputData(lumen);
    smooth->SetNumberOfIterations(smoothingIterations);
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
  return lumen;
}
} // namespace

namespace
{
// The sentence refusing the image or a setting, empty when both are good.
std::string ImageProblem(
  const vtkMRNavVesselSegmentation* self, const ImageSurvey& survey, vtkImageData* input, const int dims[3])
{
  auto* filter = const_cast<vtkMRNavVesselSegmentation*>(self); // VTK's getters are not const
  const double voxels = double(dims[0]) * dims[1] * dims[2];
  std::ostringstream s;
  if (survey.Missing > 0.0)
  {
    s << "the image has no point scalars: connect an MR or CT angiogram.";
  }
  else if (survey.Lacking > 0.0)
  {
    s << "the input does not hold the part of the image that this filter asked it for; its source "
         "must produce the extents it is asked for.";
  }
  else if (dims[0] < 3 || dims[1] < 3 || dims[2] < 3)
  {
    s << "the image must have at least 3 voxels along each axis (a 3-D volume).";
  }
  else if (!filter->GetAutomaticScales() &&
    !(filter->GetSigmaMinimum() > 0.0 && filter->GetSigmaMaximum() >= filter->GetSigmaMinimum() &&
      std::isfinite(filter->GetSigmaMaximum()) && filter->GetNumberOfSigmaSteps() >= 1 &&
      filter->GetNumberOfSigmaSteps() <= 20))
  {
    // each scale is a Hessian of the image: beyond 20 they cost minutes and change nothing
    s << "SigmaMinimum must be > 0 mm, SigmaMaximum finite and >= SigmaMinimum, NumberOfSigmaSteps within "
         "1-20 (or turn AutomaticScales on).";
  }
  else if (!filter->GetAutomaticScales() && filter->GetSigmaMaximum() > FittingScale(input, dims))
  {
    // A Hessian at sigma reads about three sigmas around each voxel: a quarter of the image's
    // narrowest side is the most a vessel's scale can be (the automatic scales read no radius
    // larger than that).
    s << "SigmaMaximum (" << filter->GetSigmaMaximum()
      << " mm) cannot fit the image: a scale may be at most a "
      << "quarter of its narrowest side (" << FittingScale(input, dims)
      << " mm); lower the scales or turn AutomaticScales on.";
  }
  else if (filter->GetGrowToEdge() &&
    !(filter->GetEdgeFraction() > 0.0 && filter->GetEdgeFraction() < 1.0 &&
      filter->GetMaximumGrowth() >= 0.0 && std::isfinite(filter->GetMaximumGrowth())))
  {
    s << "EdgeFraction must lie strictly between 0 and 1 and MaximumGrowth must be finite and >= 0 mm.";
  }
  else if (survey.Invalid > 0.0)
  {
    // What ITK would otherwise answer with "Lower threshold cannot be greater than upper
    // threshold": voxels that are not numbers, or an image with no contrast.
    s << "the image holds " << vtkIdType(survey.Invalid) << " NaN or infinite voxels of " << vtkIdType(voxels)
      << ": replace them (e.g. with a Calculator or Threshold) or fix the file they come from.";
  }
  else if (!(survey.High > survey.Low))
  {
    s << "the image has no contrast (every voxel is " << survey.Low << "): connect an angiogram in which the "
      << "vessels are brighter than their surroundings.";
  }
  return s.str();
}
} // namespace

void vtkMRNavVesselSegmentation::ReadSettings(mrnav::SegmentationOptions& options, bool speaks)
{
  options.AutomaticScales = this->AutomaticScales;
  options.Vesselness.SigmaMinimum = this->SigmaMinimum;
  options.Vesselness.SigmaMaximum = this->SigmaMaximum;
  options.Vesselness.NumberOfSigmaSteps = this->NumberOfSigmaSteps;
  options.Vesselness.Alpha = this->Alpha;
  options.Vesselness.Beta = this->Beta;
  options.Vesselness.Gamma = this->Gamma;
  options.Vesselness.BrightVessels = this->BrightVessels;
  options.Vesselness.ScaleVesselness = this->ScaleVesselness;
  options.OtsuThreshold = this->ThresholdMode == OTSU;
  options.ThresholdValue = this->ThresholdValue;
  options.UseSeedPoint = this->UseSeedPoint;
  std::copy(this->SeedPoint, this->SeedPoint + 3, options.SeedPoint.begin());
  options.GrowToEdge = this->GrowToEdge;
  options.EdgeFraction = this->EdgeFraction;
  options.MaximumGrowth = this->MaximumGrowth;
  options.FillHoles = this->FillHoles;
  const std::string ignored =
    this->UseSeedPoint ? "" : mrnav::IgnoredPoint("SeedPoint", this->SeedPoint, "UseSeedPoint");
  if (!ignored.empty() && speaks)
  {
    vtkWarningMacro("VesselSegmentation: " << ignored);
  }
}

void vtkMRNavVesselSegmentation::WarnOfWeakResult(const mrnav::Segmentation& result)
{
  if (result.FromLabel && result.LabelVoxels < LeastLabelVoxels)
  {
    vtkWarningMacro("VesselSegmentation: the image holds two values, so it is taken as a label, and the "
                    "component kept holds only "
      << result.LabelVoxels << " voxels: it may hold no vessel; check the image and the seed point.");
  }
  if (!(result.ContrastToNoise >= LeastContrastToNoise))
  {
    vtkWarningMacro("VesselSegmentation: the structure found stands out from the rest of the image by a "
                    "contrast-to-noise ratio of only "
      << result.ContrastToNoise << " (vesselness " << result.VesselnessMinimum << " to "
      << result.VesselnessMaximum << ", threshold " << result.Threshold
      << "): the image may hold no vessel, only noise, or a vessel too faint in its noise "
         "for a reliable wall; check the image, BrightVessels and the sigmas against the "
         "vessels' size.");
  }
}

int vtkMRNavVesselSegmentation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  vtkInformation* inputInfo = inputVector[0]->GetInformationObject(0);
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 1);
  surface->Initialize();
  int whole[6], asked[6];
  inputInfo->Get(Pipeline::WHOLE_EXTENT(), whole);
  const bool spread = this->SpreadExtent(inputInfo, outputVector->GetInformationObject(0), asked);
  mrnav::ControllerProcesses many(vtkMultiProcessController::GetGlobalController());
  mrnav::Processes one;
  mrnav::Processes& group = spread ? static_cast<mrnav::Processes&>(many) : one;
  int piece[6]; // this process's part of the output (the whole image on one process)
  mrnav::RequestedPiece(outputVector->GetInformationObject(0), whole, piece);
  const int dims[3] = { whole[1] - whole[0] + 1, whole[3] - whole[2] + 1, whole[5] - whole[4] + 1 };
  vtkDataArray* scalars = input->GetPointData()->GetScalars();
  if (!scalars)
  {
    scalars = input->GetPointData()->GetNumberOfArrays() ? input->GetPointData()->GetArray(0) : nullptr;
  }
  const mrnav::Spread slabs = mrnav::SpreadInSlabs(group, { dims[0], dims[1], dims[2] },
    spread ? GhostPlanes(inputInfo->Get(vtkDataObject::SPACING()), this->GrowToEdge, this->MaximumGrowth)
           : 0);
  const ImageSurvey survey = SurveyImage(group, input, scalars, slabs, whole, spread);
  const bool speaks = group.Rank() == 0; // warnings and errors once, not once per process
  const std::string problem = ImageProblem(this, survey, input, dims);
  mrnav::SegmentationOptions options;
  if (problem.empty())
  {
    this->ReadSettings(options, speaks);
  }
  try
  {
    if (!problem.empty())
    {
      throw std::invalid_argument(problem); // every process refuses alike
    }
    // A failure on some of the processes (memory, ITK) stops all of them alike (Together).
    mrnav::Together(group,
      [&]
      {
        // The input may hold more than was asked for (what an earlier request left upstream).
        int localExtent[6];
        mrnav::BoxExtent(slabs.Local(), whole, localExtent);
        FloatImage::Pointer image;
        try
        {
          image = mrnav::ToITK(input, scalars, localExtent);
        }
        catch (const std::bad_alloc&)
        {
          throw std::runtime_error("a process lacks the memory for its part of the image: use more processes "
                                   "(or machines with more memory), or a smaller image.");
        }
        const mrnav::Segmentation result = mrnav::SegmentVessel(slabs, image, options,
          [this](double done)
          {
            this->UpdateProgress(done);
            return !this->GetAbortExecute(); // ParaView's abort: stops after this scale
          });
        if (speaks)
        {
          this->WarnOfWeakResult(result);
        }
        WriteLabel(output, input, group, slabs, result, piece, whole, this->EdgeFraction);
      });
  }
  // Said by process 0: another process's failure reaches it as a PeerFailure naming it.
  catch (const itk::ExceptionObject& e)
  {
    output->Initialize();
    if (speaks)
    {
      vtkErrorMacro("VesselSegmentation: " << mrnav::ITKFailure(e));
    }
    return 1;
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    if (speaks)
    {
      vtkErrorMacro("VesselSegmentation: " << e.what());
    }
    return 1;
  }
  surface->ShallowCopy(LumenSurface(output, input, this->EdgeFraction, this->SurfaceSmoothingIterations));
  return 1;
}

void vtkMRNavVesselSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "AutomaticScales: " << this->AutomaticScales << "\n";
  os << indent << "Sigma: " << this->SigmaMinimum << " - " << this->SigmaMaximum << " mm in "
     << this->NumberOfSigmaSteps << " steps\n"
     << indent << "Alpha, Beta, Gamma: " << this->Alpha << ", " << this->Beta << ", " << this->Gamma << "\n"
     << indent << "ThresholdMode: " << (this->ThresholdMode == OTSU ? "Otsu" : "Value") << "\n"
     << indent << "GrowToEdge: " << this->GrowToEdge << " (EdgeFraction " << this->EdgeFraction
     << ", MaximumGrowth " << this->MaximumGrowth << " mm)\n";
}

// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavCenterlineExtraction.h"

#include "CenterlinePaths.h"
#include "mrnavITKBridge.h"
#include "mrnavProcesses.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkMRNavCenterlineExtraction);

using mrnav::FloatImage;
using mrnav::MaskImage;

vtkMRNavCenterlineExtraction::vtkMRNavCenterlineExtraction() = default;

void vtkMRNavCenterlineExtraction::AddTargetPoint(double x, double y, double z)
{
  this->TargetPoints.push_back({ x, y, z });
  this->Modified();
}

void vtkMRNavCenterlineExtraction::RemoveAllTargetPoints()
{
  this->TargetPoints.clear();
  this->Modified();
}

int vtkMRNavCenterlineExtraction::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  return 1;
}

using mrnav::Box;
using mrnav::ExtentBox;

int vtkMRNavCenterlineExtraction::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  vtkInformation* input = inputVector[0]->GetInformationObject(0);
  vtkInformation* output = outputVector->GetInformationObject(0);
  if (mrnav::OnePiecePerProcess(output))
  {
    // This process's piece of the label, as the segmentation spreads it.
    int whole[6], piece[6];
    input->Get(Pipeline::WHOLE_EXTENT(), whole);
    mrnav::RequestedPiece(output, whole, piece);
    mrnav::RequestInputExtent(input, piece, output->Get(Pipeline::UPDATE_PIECE_NUMBER()),
      output->Get(Pipeline::UPDATE_NUMBER_OF_PIECES()));
  }
  else
  {
    mrnav::RequestWholeInput(input);
  }
  return 1;
}

namespace
{
// This process's piece of the label, every process's box, and over all of them the lumen's
// voxel counts and bounding box.
struct LabelSurvey
{
  vtkDataArray* Labels = nullptr;
  Box Held;
  std::vector<Box> Pieces;
  double Lumen = 0, Background = 0, Invalid = 0, Largest = -HUGE_VAL;
  std::array<double, 3> Low{ HUGE_VAL, HUGE_VAL, HUGE_VAL }, High{ -HUGE_VAL, -HUGE_VAL, -HUGE_VAL };
};

LabelSurvey SurveyLabel(mrnav::Processes& group, vtkImageData* input, const int whole[6])
{
  LabelSurvey survey;
  survey.Labels = input ? input->GetPointData()->GetArray("Label") : nullptr;
  if (!survey.Labels && input)
  {
    survey.Labels = input->GetPointData()->GetScalars();
  }
  survey.Held = input ? ExtentBox(input->GetExtent(), whole) : Box();
  const Box& held = survey.Held;
  survey.Pieces = mrnav::GatherBoxes(group, held);
  // The counts and the lumen's bounding box over this process's piece, then over all; a voxel
  // that a lower process's piece holds too (a shared boundary plane) is that process's to count.
  enum Tally
  {
    Missing,
    Lumen,
    Background,
    Invalid,
    Largest,
    Low,
    High = Low + 3,
    Count = High + 3
  };
  std::vector<double> tally(Count, 0.0);
  std::fill(tally.begin() + Low, tally.begin() + High, HUGE_VAL);
  std::fill(tally.begin() + High, tally.end(), -HUGE_VAL);
  tally[Missing] = survey.Labels ? 0.0 : 1.0;
  const vtkIdType nx = held.Size(0), ny = held.Size(1);
  for (vtkIdType i = 0, n = survey.Labels ? survey.Labels->GetNumberOfTuples() : 0; i < n; ++i)
  {
    const std::array<long, 3> at{ held.Lo[0] + long(i % nx), held.Lo[1] + long(i / nx % ny),
      held.Lo[2] + long(i / (nx * ny)) };
    if (std::any_of(survey.Pieces.begin(), survey.Pieces.begin() + group.Rank(),
          [&](const Box& b) { return b.Contains(at); }))
    {
      continue;
    }
    const double value = survey.Labels->GetComponent(i, 0);
    if (!std::isfinite(value))
    {
      tally[Invalid] += 1.0;
      continue;
    }
    tally[Largest] = std::max(tally[Largest], value);
    tally[value > 0.5 ? Lumen : Background] += 1.0;
    for (int c = 0; c < 3 && value > 0.5; ++c)
    {
      tally[Low + c] = std::min(tally[Low + c], double(at[c]));
      tally[High + c] = std::max(tally[High + c], double(at[c]));
    }
  }
  const std::vector<double> all = mrnav::GatherAll(group, tally);
  double missing = 0.0;
  for (std::size_t r = 0; r < all.size(); r += Count)
  {
    missing += all[r + Missing];
    survey.Lumen += all[r + Lumen];
    survey.Background += all[r + Background];
    survey.Invalid += all[r + Invalid];
    survey.Largest = std::max(survey.Largest, all[r + Largest]);
    for (int c = 0; c < 3; ++c)
    {
      survey.Low[c] = std::min(survey.Low[c], all[r + Low + c]);
      survey.High[c] = std::max(survey.High[c], all[r + High + c]);
    }
  }
  if (missing > 0.0)
  {
    survey.Labels = nullptr; // some process has none: every process refuses alike
  }
  return survey;
}

// A label is 0 (background) and 1 (lumen): anything else gives plausible nonsense (the raw
// angiogram connected directly reads as one lumen filling the image).
std::string LabelProblem(const LabelSurvey& survey)
{
  std::ostringstream problem;
  const std::string name = survey.Labels && survey.Labels->GetName() ? survey.Labels->GetName() : "scalars";
  if (!survey.Labels)
  {
    problem << "the input has no label array: connect VesselSegmentation's label image.";
  }
  else if (survey.Invalid > 0 || survey.Largest > 1.5)
  {
    problem << "the input's '" << name << "' is not a label of 0 and 1 (" << vtkIdType(survey.Invalid)
            << " NaN or infinite voxels, largest value " << survey.Largest
            << "): connect the Vessel Segmentation's output, not the angiogram itself.";
  }
  else if (survey.Background == 0)
  {
    problem << "the label has no background voxel (every voxel is lumen), so no radius can be measured: "
               "connect the Vessel Segmentation's output, not the angiogram itself.";
  }
  else if (survey.Lumen == 0)
  {
    problem << "the label image has no lumen voxel (no value above 0.5): check the segmentation's seed "
               "point and threshold.";
  }
  else if (survey.Lumen < 8)
  {
    problem << "the label holds " << vtkIdType(survey.Lumen)
            << " lumen voxels, too few for a centerline (at least 8): check the segmentation's seed point "
               "and threshold.";
  }
  return problem.str();
}

// The lumen's bounding box and two voxels of background around it (within the image: the
// lumen level reaches a voxel beyond the label, and the wall's rays read it there), gathered on
// process 0: the label at one byte per voxel, the lumen level when every process has one.
struct LumenCrop
{
  Box Crop;
  std::vector<unsigned char> Lumen;
  std::vector<float> Level;
};

LumenCrop GatherLumen(
  mrnav::Processes& group, vtkImageData* input, const LabelSurvey& survey, const int whole[6])
{
  LumenCrop result;
  for (int c = 0; c < 3; ++c)
  {
    result.Crop.Lo[c] = std::max(0L, long(survey.Low[c]) - 2);
    result.Crop.Hi[c] = std::min(long(whole[2 * c + 1] - whole[2 * c] + 1), long(survey.High[c]) + 3);
  }
  std::vector<Box> targets(group.Count());
  targets[0] = result.Crop;
  vtkDataArray* level = input->GetPointData()->GetArray("LumenLevel");
  const std::vector<int> haveLevel =
    mrnav::GatherAll(group, std::vector<int>{ level && input->GetFieldData()->GetArray("EdgeFraction") });
  // Memory short on one process (process 0 takes the whole box) stops all of them alike.
  mrnav::Together(group,
    [&]
    {
      try
      {
        std::vector<unsigned char> mine(survey.Held.Count());
        for (vtkIdType i = 0; i < vtkIdType(mine.size()); ++i)
        {
          mine[i] = survey.Labels->GetComponent(i, 0) > 0.5;
        }
        result.Lumen.resize(targets[group.Rank()].Count());
        mrnav::Redistribute(group, survey.Pieces, survey.Pieces, mine.data(), targets, result.Lumen.data());
        std::vector<unsigned char>().swap(mine);
        if (std::find(haveLevel.begin(), haveLevel.end(), 0) == haveLevel.end())
        {
          std::vector<float> levels(survey.Held.Count());
          for (vtkIdType i = 0; i < vtkIdType(levels.size()); ++i)
          {
            levels[i] = static_cast<float>(level->GetComponent(i, 0));
          }
          result.Level.resize(targets[group.Rank()].Count());
          mrnav::Redistribute(
            group, survey.Pieces, survey.Pieces, levels.data(), targets, result.Level.data());
        }
      }
      catch (const std::bad_alloc&)
      {
        throw std::runtime_error("a process lacks the memory to gather the lumen's bounding box (" +
          std::to_string(result.Crop.Count()) +
          " voxels): crop the image to the vessel, or use more memory.");
      }
    });
  return result;
}

// The lines as polylines with the radius per point, the length per line, and the voxel size
// (Centerline PCHIP's spline smooths at its scale).
void WriteLines(
  vtkPolyData* output, const mrnav::Extraction& extraction, const double spacing[3], bool outlets)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> radius, length;
  radius->SetName("MaximumInscribedSphereRadius");
  length->SetName("Length");
  for (const mrnav::ExtractedLine& line : extraction.Lines)
  {
    lines->InsertNextCell(static_cast<vtkIdType>(line.Points.size()));
    for (std::size_t i = 0; i < line.Points.size(); ++i)
    {
      lines->InsertCellPoint(points->InsertNextPoint(line.Points[i].data()));
      radius->InsertNextValue(line.Radii[i]);
    }
    length->InsertNextValue(line.Length);
  }
  output->SetPoints(points);
  output->SetLines(lines);
  output->GetPointData()->AddArray(radius);
  output->GetPointData()->SetActiveScalars(radius->GetName());
  output->GetCellData()->AddArray(length);
  vtkNew<vtkDoubleArray> imageSpacing;
  imageSpacing->SetName("ImageSpacing");
  imageSpacing->SetNumberOfComponents(3);
  imageSpacing->InsertNextTuple(spacing);
  output->GetFieldData()->AddArray(imageSpacing);
  if (outlets)
  {
    vtkNew<vtkIntArray> passedOver;
    passedOver->SetName("OutletsPassedOver");
    passedOver->InsertNextValue(static_cast<int>(extraction.OutletsPassedOver));
    output->GetFieldData()->AddArray(passedOver);
  }
}
} // namespace

std::string vtkMRNavCenterlineExtraction::SettingsProblem() const
{
  std::ostringstream problem;
  if (!(this->CostPower >= 0.0) || !std::isfinite(this->CostPower))
  {
    problem << "CostPower is " << this->CostPower << "; it must be a finite power >= 0 (2 by default).";
  }
  else if (!(this->MinimumBranchLength >= 0.0) || !std::isfinite(this->MinimumBranchLength) ||
    !(this->MinimumBranchRadius >= 0.0) || !std::isfinite(this->MinimumBranchRadius))
  {
    problem << "MinimumBranchLength is " << this->MinimumBranchLength << " and MinimumBranchRadius "
            << this->MinimumBranchRadius << "; each must be a finite length >= 0 mm (5 and 0 by default).";
  }
  return problem.str();
}

void vtkMRNavCenterlineExtraction::ReadSettings(mrnav::ExtractionOptions& options)
{
  options.CostPower = this->CostPower;
  options.UseSourcePoint = this->UseSourcePoint;
  std::copy(this->SourcePoint, this->SourcePoint + 3, options.SourcePoint.begin());
  options.TargetPoints = this->TargetPoints;
  options.Outlets.MinimumBranchLength = this->MinimumBranchLength;
  options.Outlets.MinimumBranchRadius = this->MinimumBranchRadius;
  const std::string ignored =
    this->UseSourcePoint ? "" : mrnav::IgnoredPoint("SourcePoint", this->SourcePoint, "UseSourcePoint");
  if (!ignored.empty())
  {
    vtkWarningMacro("CenterlineExtraction: " << ignored);
  }
  const mrnav::OutletOptions defaults;
  if (!this->TargetPoints.empty() &&
    (this->MinimumBranchLength != defaults.MinimumBranchLength ||
      this->MinimumBranchRadius != defaults.MinimumBranchRadius))
  {
    vtkWarningMacro(
      "CenterlineExtraction: MinimumBranchLength and MinimumBranchRadius choose the outlets only "
      "without Target Points; with targets given they are ignored.");
  }
}

int vtkMRNavCenterlineExtraction::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const bool spread = mrnav::OnePiecePerProcess(outInfo);
  if (!spread && outInfo->Get(Pipeline::UPDATE_PIECE_NUMBER()) > 0)
  {
    return 1; // the lines are process 0's; the others would only repeat them
  }
  mrnav::ControllerProcesses many(vtkMultiProcessController::GetGlobalController());
  mrnav::Processes one;
  mrnav::Processes& group = spread ? static_cast<mrnav::Processes&>(many) : one;
  int whole[6] = { 0, -1, 0, -1, 0, -1 };
  inputVector[0]->GetInformationObject(0)->Get(Pipeline::WHOLE_EXTENT(), whole);
  const LabelSurvey survey = SurveyLabel(group, input, whole);
  std::string problem = LabelProblem(survey);
  if (problem.empty())
  {
    problem = this->SettingsProblem();
  }
  try
  {
    if (!problem.empty())
    {
      throw std::invalid_argument(problem); // every process refuses alike
    }
    LumenCrop crop = GatherLumen(group, input, survey, whole);
    if (group.Rank() != 0)
    {
      return 1;
    }
    int extent[6];
    mrnav::BoxExtent(crop.Crop, whole, extent);
    MaskImage::Pointer lumen = mrnav::ImageOfExtent<unsigned char>(input, extent);
    std::copy(crop.Lumen.begin(), crop.Lumen.end(), lumen->GetBufferPointer());
    std::vector<unsigned char>().swap(crop.Lumen);
    FloatImage::Pointer level;
    mrnav::ExtractionOptions options;
    this->ReadSettings(options);
    if (!crop.Level.empty())
    {
      // With Vessel Segmentation's lumen level the wall is found to a fraction of a voxel.
      level = mrnav::ImageOfExtent<float>(input, extent);
      std::copy(crop.Level.begin(), crop.Level.end(), level->GetBufferPointer());
      options.Edge = input->GetFieldData()->GetArray("EdgeFraction")->GetTuple1(0);
    }
    const mrnav::Extraction extraction = mrnav::ExtractCenterlines(lumen, level, options,
      [this](double done)
      {
        this->UpdateProgress(done);
        return !this->GetAbortExecute(); // ParaView's abort
      });
    if (extraction.Truncated)
    {
      vtkWarningMacro("CenterlineExtraction: the tree has more than "
        << options.Outlets.MaximumOutlets << " outlets; the first " << options.Outlets.MaximumOutlets
        << " are kept. Raise MinimumBranchLength or MinimumBranchRadius, or give target points.");
    }
    WriteLines(output, extraction, input->GetSpacing(), this->TargetPoints.empty());
  }
  catch (const itk::ExceptionObject& e)
  {
    output->Initialize();
    vtkErrorMacro("CenterlineExtraction: " << mrnav::ITKFailure(e));
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    if (group.Rank() == 0)
    {
      vtkErrorMacro("CenterlineExtraction: " << e.what());
    }
  }
  return 1;
}

void vtkMRNavCenterlineExtraction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Targets: " << this->TargetPoints.size() << "\n"
     << indent << "CostPower: " << this->CostPower << "\n"
     << indent << "MinimumBranchLength: " << this->MinimumBranchLength << "\n"
     << indent << "MinimumBranchRadius: " << this->MinimumBranchRadius << "\n";
}

// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavCenterlinePCHIP.h"

#include "CenterlineBranches.h"
#include "CenterlineResampler.h"
#include "mrnavEmptyPiece.h"
#include "mrnavNewArray.h"
#include "mrnavPolylines.h"
#include "mrnavRadiusArray.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataObject.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMRNavCenterlinePCHIP);

namespace
{

vtkSmartPointer<vtkDoubleArray> MakeArray(const char* name, int components, vtkIdType tuples)
{
  return mrnav::NewArray<vtkDoubleArray>(name, components, tuples);
}

// Every line fitted (the first 20 % of the progress); lines from one source share their trunk,
// smoothed again with one trunk between them. Throws std::invalid_argument naming the line.
std::vector<std::unique_ptr<mrnav::CenterlineResampler>> FitLines(
  vtkAlgorithm* self, vtkPolyData* input, vtkDataArray* radius, mrnav::ResampleOptions options)
{
  const mrnav::Polylines lines = mrnav::ReadPolylines(input, radius);
  const auto& xyz = lines.Points;
  const auto& radii = lines.Radii;
  const auto numberOfLines = static_cast<vtkIdType>(xyz.size());
  std::vector<std::unique_ptr<mrnav::CenterlineResampler>> fitted;
  auto fit = [&](vtkIdType i)
  {
    try
    {
      return std::make_unique<mrnav::CenterlineResampler>(
        xyz[i].data(), radius ? radii[i].data() : nullptr, xyz[i].size() / 3, options);
    }
    catch (const std::exception& e)
    {
      throw std::invalid_argument("Line " + std::to_string(i) + ": " + e.what());
    }
  };
  for (vtkIdType lineIndex = 0; lineIndex < numberOfLines; ++lineIndex)
  {
    fitted.push_back(fit(lineIndex));
  }
  std::vector<std::vector<double>> smoothed, scales;
  for (const auto& line : fitted)
  {
    smoothed.push_back(line->Smoothed());
    scales.push_back(line->SmoothingScale());
  }
  // (only lines smoothed at the vessel's scale have a trunk to share: skip the pairing otherwise)
  const bool atScale =
    std::any_of(smoothed.begin(), smoothed.end(), [](const auto& p) { return !p.empty(); });
  const std::vector<std::vector<double>> trunks = atScale
    ? mrnav::SharedTrunks(smoothed, scales, mrnav::SharedPoints(xyz))
    : std::vector<std::vector<double>>(numberOfLines);
  for (vtkIdType lineIndex = 0; lineIndex < numberOfLines; ++lineIndex)
  {
    if (!trunks[lineIndex].empty())
    {
      options.Trunk = trunks[lineIndex];
      fitted[lineIndex] = fit(lineIndex);
    }
    if (fitted[lineIndex]->IsClosed())
    {
      vtkWarningWithObjectMacro(self,
        "Line " << lineIndex
                << " is closed (its ends coincide): its Tortuosity is undefined "
                   "and reported as 0.");
    }
    self->UpdateProgress(0.2 * (lineIndex + 1) / numberOfLines);
  }
  return fitted;
}

// The samples of every line (the rest of the progress), allocated once at their final size: the
// points, Abscissa, the radius (the path's scalar: downstream filters pick it), the geometry
// when asked, and per line its input cell data, Length, Tortuosity and SplineTolerance (when
// smoothed by the spline).
void WriteSamples(vtkAlgorithm* self, vtkPolyData* output, vtkPolyData* input,
  const std::vector<std::unique_ptr<mrnav::CenterlineResampler>>& fitted, vtkDataArray* radius, bool geometry,
  bool spline)
{
  const auto numberOfLines = static_cast<vtkIdType>(fitted.size());
  vtkIdType total = 0;
  for (const auto& line : fitted)
  {
    total += static_cast<vtkIdType>(line->NumberOfSamples());
  }
  vtkSmartPointer<vtkDoubleArray> coordinates = MakeArray("Points", 3, total);
  vtkNew<vtkPoints> points;
  points->SetData(coordinates);
  double* pointData = coordinates->GetPointer(0);
  vtkPointData* outPD = output->GetPointData();
  auto abscissa = MakeArray("Abscissa", 1, total);
  outPD->AddArray(abscissa);
  vtkSmartPointer<vtkDoubleArray> radiusOut;
  if (radius)
  {
    radiusOut = MakeArray(radius->GetName(), 1, total);
    outPD->SetScalars(radiusOut);
  }
  vtkSmartPointer<vtkDoubleArray> curvature, torsion, tangent, normal, binormal;
  if (geometry)
  {
    curvature = MakeArray("Curvature", 1, total);
    torsion = MakeArray("Torsion", 1, total);
    tangent = MakeArray("FrenetTangent", 3, total);
    normal = MakeArray("FrenetNormal", 3, total);
    binormal = MakeArray("FrenetBinormal", 3, total);
    for (vtkDoubleArray* array :
      { curvature.Get(), torsion.Get(), tangent.Get(), normal.Get(), binormal.Get() })
    {
      outPD->AddArray(array);
    }
  }
  auto pointer = [](vtkDoubleArray* array, vtkIdType offset)
  { return array ? array->GetPointer(array->GetNumberOfComponents() * offset) : nullptr; };
  vtkCellData* inCD = input->GetCellData();
  vtkCellData* outCD = output->GetCellData();
  outCD->CopyAllocate(inCD, numberOfLines);
  auto length = MakeArray("Length", 1, numberOfLines);
  auto tortuosity = MakeArray("Tortuosity", 1, numberOfLines);
  auto splineTolerance = MakeArray("SplineTolerance", 1, numberOfLines);
  // 64-bit cell arrays are what vtkCellArray stores: SetData then shares them, not copies.
  using CellIds = vtkCellArray::ArrayType64;
  auto offsets = mrnav::NewArray<CellIds>("Offsets", 1, numberOfLines + 1);
  auto connectivity = mrnav::NewArray<CellIds>("Connectivity", 1, total);
  const vtkIdType firstLineCellId = input->GetNumberOfVerts();
  vtkIdType offset = 0;
  for (vtkIdType i = 0; i < numberOfLines; ++i)
  {
    const mrnav::CenterlineResampler& line = *fitted[i];
    mrnav::ResampleOutput out;
    out.Points = pointData + 3 * offset;
    out.Abscissa = pointer(abscissa, offset);
    out.Radius = pointer(radiusOut, offset);
    out.Curvature = pointer(curvature, offset);
    out.Torsion = pointer(torsion, offset);
    out.Tangent = pointer(tangent, offset);
    out.Normal = pointer(normal, offset);
    out.Binormal = pointer(binormal, offset);
    const auto n = static_cast<vtkIdType>(line.NumberOfSamples());
    vtkSMPTools::For(0, n, 65536,
      [&](vtkIdType first, vtkIdType last)
      {
        line.Evaluate(out, static_cast<std::size_t>(first), static_cast<std::size_t>(last));
        std::iota(
          connectivity->GetPointer(offset + first), connectivity->GetPointer(offset + last), offset + first);
      });
    offsets->SetValue(i, offset);
    offset += n;
    length->SetValue(i, line.Length());
    tortuosity->SetValue(i, line.Tortuosity());
    splineTolerance->SetValue(i, line.SmoothingTolerance());
    outCD->CopyData(inCD, firstLineCellId + i, i);
    self->UpdateProgress(0.2 + 0.8 * (i + 1) / numberOfLines);
  }
  offsets->SetValue(numberOfLines, offset);
  outCD->AddArray(length);
  outCD->AddArray(tortuosity);
  if (spline)
  {
    outCD->AddArray(splineTolerance);
  }
  output->GetFieldData()->PassData(input->GetFieldData());
  vtkNew<vtkCellArray> outLines;
  outLines->SetData(offsets, connectivity);
  output->SetPoints(points);
  output->SetLines(outLines);
}

// Lines closer than this (mm) share their course (Centerline Branches' default): the resampled
// trunk of lines from one source is one curve.
constexpr double SharedTolerance = 0.05;

// FlowShare: the share of the inlet's flow at every sample (mrnav::MurrayFlowShares).
void WriteFlowShares(vtkPolyData* output)
{
  vtkDataArray* radius = output->GetPointData()->GetScalars();
  auto* points = vtkDoubleArray::SafeDownCast(output->GetPoints()->GetData());
  vtkCellArray* lines = output->GetLines();
  std::vector<mrnav::BranchLine> views;
  std::vector<vtkIdType> firsts;
  for (vtkIdType i = 0; i < lines->GetNumberOfCells(); ++i)
  {
    const vtkIdType first = lines->GetOffsetsArray()->GetComponent(i, 0);
    const vtkIdType count = lines->GetCellSize(i);
    views.push_back({ points->GetPointer(3 * first), vtkDoubleArray::SafeDownCast(radius)->GetPointer(first),
      static_cast<std::size_t>(count) });
    firsts.push_back(first);
  }
  const auto shares = mrnav::MurrayFlowShares(views, SharedTolerance);
  auto array = MakeArray("FlowShare", 1, output->GetNumberOfPoints());
  for (std::size_t i = 0; i < shares.size(); ++i)
  {
    std::copy(shares[i].begin(), shares[i].end(), array->GetPointer(firsts[i]));
  }
  output->GetPointData()->AddArray(array);
}

// The lines whose radius falls to `minimum` (mm) or below are left out of the output (after the
// flow split saw them); their ends, narrowest radii and where those lie go to field arrays.
// Returns the sentence refusing an output with no line left, else empty.
std::string LeaveOutNarrowLines(vtkPolyData* output, double minimum)
{
  vtkPointData* pointData = output->GetPointData();
  vtkDataArray* radius = pointData->GetScalars();
  vtkDataArray* abscissa = pointData->GetArray("Abscissa");
  vtkCellArray* lines = output->GetLines();
  auto ends = MakeArray("LeftOutLineEnd", 3, 0);
  auto narrowest = MakeArray("LeftOutNarrowestRadius", 1, 0);
  auto where = MakeArray("LeftOutNarrowestAbscissa", 1, 0);
  vtkNew<vtkPolyData> kept;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  kept->GetPointData()->CopyAllocate(pointData);
  kept->GetCellData()->CopyAllocate(output->GetCellData());
  vtkNew<vtkCellArray> keptLines;
  double widest = 0.0;
  for (vtkIdType i = 0; i < lines->GetNumberOfCells(); ++i)
  {
    const vtkIdType first = lines->GetOffsetsArray()->GetComponent(i, 0), count = lines->GetCellSize(i);
    vtkIdType least = first;
    for (vtkIdType j = first; j < first + count; ++j)
    {
      least = radius->GetComponent(j, 0) < radius->GetComponent(least, 0) ? j : least;
    }
    widest = std::max(widest, radius->GetComponent(least, 0));
    if (radius->GetComponent(least, 0) <= minimum)
    {
      ends->InsertNextTuple(output->GetPoint(first + count - 1));
      narrowest->InsertNextValue(radius->GetComponent(least, 0));
      where->InsertNextValue(abscissa->GetComponent(least, 0));
      continue;
    }
    keptLines->InsertNextCell(count);
    for (vtkIdType j = first; j < first + count; ++j)
    {
      const vtkIdType id = points->InsertNextPoint(output->GetPoint(j));
      kept->GetPointData()->CopyData(pointData, j, id);
      keptLines->InsertCellPoint(id);
    }
    kept->GetCellData()->CopyData(output->GetCellData(), i, keptLines->GetNumberOfCells() - 1);
  }
  if (keptLines->GetNumberOfCells() == 0)
  {
    output->Initialize();
    std::ostringstream s;
    s << "every line's lumen narrows to the Minimum Lumen Radius (" << minimum
      << " mm) or below somewhere: the widest line's narrowest is " << widest
      << " mm. Lower Minimum Lumen Radius (a smaller sphere) or give lines it can pass.";
    return s.str();
  }
  kept->SetPoints(points);
  kept->SetLines(keptLines);
  kept->GetFieldData()->PassData(output->GetFieldData());
  for (vtkDoubleArray* array : { ends.Get(), narrowest.Get(), where.Get() })
  {
    kept->GetFieldData()->AddArray(array);
  }
  output->ShallowCopy(kept);
  return std::string();
}
} // namespace

vtkMRNavCenterlinePCHIP::vtkMRNavCenterlinePCHIP()
{
  // No radius array by default; RequestData then looks for VMTK's names.
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "");
}

int vtkMRNavCenterlinePCHIP::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  // Errors leave the output empty and return 1: one clear message, not a second one
  // from the executive about a failed request.
  if (mrnav::EmptyPieceOfMany(outputVector, input))
  {
    return 1;
  }
  if (!input || input->GetNumberOfPoints() == 0)
  {
    vtkErrorMacro("The input is empty: connect a polydata with centerline polylines "
                  "(e.g. a VMTK centerline).");
    return 1;
  }
  vtkCellArray* lines = input->GetLines();
  if (!lines || lines->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input has " << input->GetNumberOfCells()
                                   << " cells but no lines: CenterlinePCHIP resamples polylines "
                                      "(line or poly-line cells).");
    return 1;
  }
  std::string problem;
  vtkDataArray* radius = mrnav::FindRadiusArray(this, input, problem);
  mrnav::ResampleOptions options;
  if (problem.empty())
  {
    problem = this->ReadSettings(input, options);
  }
  if (!problem.empty())
  {
    vtkErrorMacro(<< problem);
    return 1;
  }
  std::vector<std::unique_ptr<mrnav::CenterlineResampler>> fitted;
  try
  {
    fitted = FitLines(this, input, radius, options);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 1;
  }
  WriteSamples(this, output, input, fitted, radius, this->ComputeGeometry,
    mrnav::EffectiveSmoothing(options) == mrnav::SmoothingMethod::Spline);
  if (this->FlowSplit == FLOW_MURRAY && radius)
  {
    try
    {
      WriteFlowShares(output);
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro(<< "FlowSplit Murray: " << e.what());
      output->Initialize();
    }
  }
  else if (this->FlowSplit == FLOW_MURRAY && output->GetNumberOfLines() > 1)
  {
    vtkWarningMacro("FlowSplit Murray needs the lumen radius, and the input has none: every line "
                    "carries the inlet's whole flow (no FlowShare array). Give a radius array.");
  }
  if (this->MinimumLumenRadius > 0.0 && radius && output->GetNumberOfLines() > 0)
  {
    const std::string none = LeaveOutNarrowLines(output, this->MinimumLumenRadius);
    if (!none.empty())
    {
      vtkErrorMacro(<< none);
    }
  }
  else if (this->MinimumLumenRadius > 0.0 && !radius)
  {
    vtkWarningMacro(
      "Minimum Lumen Radius needs the lumen radius, and the input has none: every line is kept.");
  }
  return 1;
}

std::string vtkMRNavCenterlinePCHIP::ReadSettings(vtkPolyData* input, mrnav::ResampleOptions& options)
{
  options.StepLength = this->StepLength;
  options.Method = static_cast<mrnav::CurvatureMethod>(this->CurvatureMethod);
  options.Smoothing = static_cast<mrnav::SmoothingMethod>(this->SmoothingMethod);
  options.SplineTolerance = this->SplineTolerance;
  options.SmoothingIterations = this->SmoothingIterations;
  options.SmoothingFactor = this->SmoothingFactor;
  if (vtkDataArray* spacing = input->GetFieldData()->GetArray("ImageSpacing"))
  {
    double sum = 0.0;
    const int components = spacing->GetNumberOfComponents();
    for (int c = 0; c < components; ++c)
    {
      sum += spacing->GetNumberOfTuples() > 0 ? spacing->GetComponent(0, c) : std::nan("");
    }
    options.ImageSpacing = components > 0 ? sum / components : std::nan("");
    if (!(options.ImageSpacing > 0.0) || !std::isfinite(options.ImageSpacing))
    {
      return "The input's ImageSpacing field array holds no finite, positive voxel size; remove it "
             "or write the spacing (mm) of the image the centerline came from.";
    }
  }
  if (this->SmoothingIterations > 0 &&
    mrnav::EffectiveSmoothing(options) != mrnav::SmoothingMethod::Laplacian)
  {
    vtkWarningMacro("SmoothingIterations ("
      << this->SmoothingIterations
      << ") applies to SmoothingMethod Laplacian only and is ignored; set "
         "SmoothingMethod to Laplacian to use it.");
  }
  return std::string();
}

void vtkMRNavCenterlinePCHIP::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StepLength: " << this->StepLength << "\n";
  os << indent << "CurvatureMethod: "
     << mrnav::CurvatureMethodName(static_cast<mrnav::CurvatureMethod>(this->CurvatureMethod)) << "\n";
  os << indent << "SmoothingMethod: "
     << mrnav::SmoothingMethodName(static_cast<mrnav::SmoothingMethod>(this->SmoothingMethod)) << "\n";
  os << indent << "SplineTolerance: " << this->SplineTolerance << "\n";
  os << indent << "SmoothingIterations: " << this->SmoothingIterations << "\n";
  os << indent << "SmoothingFactor: " << this->SmoothingFactor << "\n";
  os << indent << "ComputeGeometry: " << this->ComputeGeometry << "\n";
  os << indent << "FlowSplit: " << (this->FlowSplit == FLOW_MURRAY ? "Murray" : "Conserved") << "\n";
  os << indent << "MinimumLumenRadius: " << this->MinimumLumenRadius << "\n";
}

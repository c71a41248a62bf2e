// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavCenterlineBranches.h"

#include "CenterlineBranches.h"
#include "mrnavPolylines.h"
#include "mrnavRadiusArray.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMRNavCenterlineBranches);

vtkMRNavCenterlineBranches::vtkMRNavCenterlineBranches()
{
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "");
}

namespace
{
// Output 0: the tracts, their points copied with every point array (a tract's first point is
// the previous one's last: each tract is a polyline of its own, as VMTK writes them), with VMTK's
// cell arrays and each tract's length.
void WriteTracts(
  vtkPolyData* output, vtkPolyData* input, const mrnav::Polylines& lines, const mrnav::BranchSplit& split)
{
  vtkPointData* in = input->GetPointData();
  vtkPointData* out = output->GetPointData();
  vtkIdType total = 0;
  for (const auto& tract : split.Tracts)
  {
    total += static_cast<vtkIdType>(tract.Last - tract.First + 1);
  }
  out->CopyAllocate(in, total);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> cells;
  auto intArray = [&](const char* name)
  {
    vtkNew<vtkIntArray> a;
    a->SetName(name);
    output->GetCellData()->AddArray(a);
    return a.GetPointer();
  };
  vtkIntArray* centerlineIds = intArray("CenterlineIds");
  vtkIntArray* tractIds = intArray("TractIds");
  vtkIntArray* groupIds = intArray("GroupIds");
  vtkIntArray* blanking = intArray("Blanking");
  vtkNew<vtkDoubleArray> length;
  length->SetName("Length");
  output->GetCellData()->AddArray(length);
  for (const auto& tract : split.Tracts)
  {
    cells->InsertNextCell(static_cast<vtkIdType>(tract.Last - tract.First + 1));
    double total = 0.0;
    for (std::size_t k = tract.First; k <= tract.Last; ++k)
    {
      const double* p = &lines.Points[tract.Line][3 * k];
      if (k > tract.First)
      {
        total += std::sqrt(std::pow(p[0] - p[-3], 2) + std::pow(p[1] - p[-2], 2) + std::pow(p[2] - p[-1], 2));
      }
      const vtkIdType id = points->InsertNextPoint(p);
      out->CopyData(in, lines.Ids[tract.Line][k], id);
      cells->InsertCellPoint(id);
    }
    centerlineIds->InsertNextValue(static_cast<int>(tract.Line));
    tractIds->InsertNextValue(tract.TractId);
    groupIds->InsertNextValue(tract.GroupId);
    blanking->InsertNextValue(tract.Blanked ? 1 : 0);
    length->InsertNextValue(total);
  }
  output->SetPoints(points);
  output->SetLines(cells);
}

// Output 1: where each bifurcation begins.
void WriteBifurcations(vtkPolyData* bifurcations, const mrnav::BranchSplit& split)
{
  vtkNew<vtkPoints> forks;
  vtkNew<vtkCellArray> vertices;
  vtkNew<vtkIntArray> forkGroups;
  forkGroups->SetName("GroupIds");
  for (const auto& fork : split.Bifurcations)
  {
    vertices->InsertNextCell(1);
    vertices->InsertCellPoint(forks->InsertNextPoint(fork.Point.data()));
    forkGroups->InsertNextValue(fork.GroupId);
  }
  bifurcations->SetPoints(forks);
  bifurcations->SetVerts(vertices);
  bifurcations->GetPointData()->AddArray(forkGroups);
}
} // namespace

int vtkMRNavCenterlineBranches::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* bifurcations = vtkPolyData::GetData(outputVector, 1);
  output->Initialize();
  bifurcations->Initialize();
  if (!input || !input->GetLines() || input->GetLines()->GetNumberOfCells() == 0)
  {
    vtkErrorMacro("The input has no lines: connect centerlines (Centerline Extraction, Centerline PCHIP "
                  "or VMTK's).");
    return 1;
  }
  std::string radiusError;
  vtkDataArray* radius = mrnav::FindRadiusArray(this, input, radiusError);
  if (!radiusError.empty())
  {
    vtkErrorMacro(<< radiusError);
    return 1;
  }
  const mrnav::Polylines lines = mrnav::ReadPolylines(input, radius);
  std::vector<mrnav::BranchLine> branchLines;
  for (std::size_t i = 0; i < lines.Points.size(); ++i)
  {
    branchLines.push_back(
      { lines.Points[i].data(), radius ? lines.Radii[i].data() : nullptr, lines.Ids[i].size() });
  }
  mrnav::BranchSplit split;
  try
  {
    split = mrnav::SplitBranches(branchLines, this->SharedTolerance);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 1;
  }
  WriteTracts(output, input, lines, split);
  WriteBifurcations(bifurcations, split);
  return 1;
}

void vtkMRNavCenterlineBranches::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SharedTolerance: " << this->SharedTolerance << "\n";
}

// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavCenterlineBranches.h"

#include "CenterlineBranches.h"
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

  // Each line's points and radii, and the input point ids behind them.
  std::vector<std::vector<double>> xyz, radii;
  std::vector<std::vector<vtkIdType>> ids;
  auto it = vtk::TakeSmartPointer(input->GetLines()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType count;
    const vtkIdType* cell;
    it->GetCurrentCell(count, cell);
    xyz.emplace_back(3 * count);
    radii.emplace_back(radius ? count : 0);
    ids.emplace_back(cell, cell + count);
    for (vtkIdType j = 0; j < count; ++j)
    {
      input->GetPoint(cell[j], &xyz.back()[3 * j]);
      if (radius)
      {
        radii.back()[j] = radius->GetComponent(cell[j], 0);
      }
    }
  }
  std::vector<mrnav::BranchLine> lines;
  for (std::size_t i = 0; i < xyz.size(); ++i)
  {
    lines.push_back({ xyz[i].data(), radius ? radii[i].data() : nullptr, ids[i].size() });
  }
  mrnav::BranchSplit split;
  try
  {
    split = mrnav::SplitBranches(lines, this->SharedTolerance);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro(<< e.what());
    return 1;
  }

  // Output 0: the tracts, their points copied with every point array (a tract's first point is
  // the previous one's last: each tract is a polyline of its own, as VMTK writes them).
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
      const double* p = &xyz[tract.Line][3 * k];
      if (k > tract.First)
      {
        total += std::sqrt(std::pow(p[0] - p[-3], 2) + std::pow(p[1] - p[-2], 2) + std::pow(p[2] - p[-1], 2));
      }
      const vtkIdType id = points->InsertNextPoint(p);
      out->CopyData(in, ids[tract.Line][k], id);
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

  // Output 1: where each bifurcation begins.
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
  return 1;
}

void vtkMRNavCenterlineBranches::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SharedTolerance: " << this->SharedTolerance << "\n";
}

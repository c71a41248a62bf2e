// SPDX-License-Identifier: BSD-3-Clause
// VTK-side helper shared by MRNav's filters: a polydata's line cells as the core reads them.
#ifndef mrnavPolylines_h
#define mrnavPolylines_h

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkDataArray.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <vector>

namespace mrnav
{
/// Per line cell, in order: its points as x, y, z, x, ... (mm), its radii (none without a radius
/// array) and the input point ids behind them.
struct Polylines
{
  std::vector<std::vector<double>> Points, Radii;
  std::vector<std::vector<vtkIdType>> Ids;
};

inline Polylines ReadPolylines(vtkPolyData* input, vtkDataArray* radius)
{
  Polylines lines;
  auto it = vtk::TakeSmartPointer(input->GetLines()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType count;
    const vtkIdType* cell;
    it->GetCurrentCell(count, cell);
    lines.Points.emplace_back(3 * count);
    lines.Radii.emplace_back(radius ? count : 0);
    lines.Ids.emplace_back(cell, cell + count);
    for (vtkIdType j = 0; j < count; ++j)
    {
      input->GetPoint(cell[j], &lines.Points.back()[3 * j]);
      if (radius)
      {
        lines.Radii.back()[j] = radius->GetComponent(cell[j], 0);
      }
    }
  }
  return lines;
}
} // namespace mrnav

#endif

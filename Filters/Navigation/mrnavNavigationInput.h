// SPDX-License-Identifier: BSD-3-Clause
// VTK-side helpers of the navigation filters: the planned path and the flow from their inputs.
#ifndef mrnavNavigationInput_h
#define mrnavNavigationInput_h

#include "BloodFlow.h"
#include "NavigationSimulator.h"
#include "mrnavRadiusArray.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTable.h"

#include <stdexcept>
#include <string>
#include <vector>

namespace mrnav
{
/// Line `lineIndex` of `input` as a NavigationPath (mm in), with the radius array the algorithm
/// selects and the Curvature and FlowShare point arrays when there are (CenterlinePCHIP's
/// FlowSplit writes FlowShare). Throws std::invalid_argument.
inline NavigationPath ReadNavigationPath(vtkAlgorithm* algorithm, vtkPolyData* input, int lineIndex)
{
  if (!input || input->GetNumberOfLines() == 0)
  {
    throw std::invalid_argument(
      "the Path input has no line: connect a centerline (e.g. from CenterlinePCHIP).");
  }
  if (lineIndex < 0 || lineIndex >= input->GetNumberOfLines())
  {
    throw std::invalid_argument("PathIndex " + std::to_string(lineIndex) + " names no line; the input has " +
      std::to_string(input->GetNumberOfLines()) + ".");
  }
  std::string error;
  vtkDataArray* radius = FindRadiusArray(algorithm, input, error);
  if (!error.empty())
  {
    throw std::invalid_argument(error);
  }
  vtkDataArray* curvature = input->GetPointData()->GetArray("Curvature");
  if (curvature && curvature->GetNumberOfComponents() != 1)
  {
    curvature = nullptr;
  }
  vtkDataArray* share = input->GetPointData()->GetArray("FlowShare");
  if (share && share->GetNumberOfComponents() != 1)
  {
    share = nullptr;
  }
  vtkNew<vtkIdList> ids;
  input->GetLines()->GetCellAtId(lineIndex, ids);
  const vtkIdType n = ids->GetNumberOfIds();
  std::vector<double> xyz(3 * n), radii, curvatures, shares;
  for (vtkIdType i = 0; i < n; ++i)
  {
    input->GetPoint(ids->GetId(i), &xyz[3 * i]);
    if (radius)
    {
      radii.push_back(radius->GetComponent(ids->GetId(i), 0));
    }
    if (curvature)
    {
      curvatures.push_back(curvature->GetComponent(ids->GetId(i), 0));
    }
    if (share)
    {
      shares.push_back(share->GetComponent(ids->GetId(i), 0));
    }
  }
  return NavigationPath(xyz.data(), radius ? radii.data() : nullptr, curvature ? curvatures.data() : nullptr,
    static_cast<std::size_t>(n), share ? shares.data() : nullptr);
}

/// The blood flow: the table's Time (s) and FlowRate (ml/s) columns, repeated with its field
/// data Period when it has one; a constant `meanFlowRate` without a table. Throws (PeriodicFlow
/// checks the samples).
inline PeriodicFlow ReadFlow(vtkTable* table, double meanFlowRate)
{
  if (!table)
  {
    return PeriodicFlow(meanFlowRate);
  }
  vtkDataArray* time = vtkDataArray::SafeDownCast(table->GetColumnByName("Time"));
  vtkDataArray* flow = vtkDataArray::SafeDownCast(table->GetColumnByName("FlowRate"));
  if (!time || !flow)
  {
    throw std::invalid_argument(
      "the Flow input needs the columns Time (s) and FlowRate (ml/s), as BloodFlowWaveform writes them.");
  }
  FlowWaveform waveform;
  for (vtkIdType i = 0; i < time->GetNumberOfTuples(); ++i)
  {
    waveform.Time.push_back(time->GetComponent(i, 0));
    waveform.FlowRate.push_back(flow->GetComponent(i, 0));
  }
  vtkDataArray* period = vtkDataArray::SafeDownCast(table->GetFieldData()->GetAbstractArray("Period"));
  return PeriodicFlow(waveform, period && period->GetNumberOfTuples() ? period->GetComponent(0, 0) : 0.0);
}
} // namespace mrnav

#endif

// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavNavigabilityMap.h"

#include "mrnavEmptyPiece.h"
#include "mrnavFieldData.h"
#include "mrnavNavigationInput.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

vtkStandardNewMacro(vtkMRNavNavigabilityMap);

void vtkMRNavNavigabilityMap::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TrackingPeriod: " << this->TrackingPeriod << " s\n";
  os << indent << "LumenRadiusOffset: " << this->LumenRadiusOffset << " mm\n";
}

namespace
{
// Per point of the path: what eq (3) plans, what the flow does, the gradient each part of the
// task needs, the margin and whether the point is navigable.
void WritePointArrays(vtkPolyData* output, const std::vector<mrnav::NavigabilityPoint>& map,
  const mrnav::NavigabilityRequirements& needs, double& worst, double& worstAt, double& blocked,
  double& swept)
{
  using Point = mrnav::NavigabilityPoint;
  const std::pair<const char*, std::function<double(const Point&)>> scalars[] = {
    { "Abscissa", [](const Point& p) { return p.Abscissa * 1e3; } },
    { "SetpointSpeed", [](const Point& p) { return p.SetpointSpeed * 1e3; } },
    { "PeakFlowVelocity", [](const Point& p) { return p.PeakFlowVelocity * 1e3; } },
    { "LevitationGradient", [](const Point& p) { return p.LevitationGradient * 1e3; } },
    { "HoldingGradient", [](const Point& p) { return p.HoldingGradient * 1e3; } },
    { "CurvatureGradient", [](const Point& p) { return p.CurvatureGradient * 1e3; } },
    { "RequiredGradientMagnitude", [](const Point& p) { return p.RequiredGradient.norm() * 1e3; } },
    { "GradientMargin", [](const Point& p) { return p.Margin * 1e3; } },
    { "CorridorRadius", [](const Point& p) { return p.CorridorRadius * 1e3; } },
    { "MaxSphereRadius", [](const Point& p) { return p.MaxSphereRadius * 1e3; } },
  };
  const vtkIdType n = static_cast<vtkIdType>(map.size());
  vtkPointData* pd = output->GetPointData();
  for (const auto& [name, value] : scalars)
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      array->SetValue(i, value(map[i]));
    }
    pd->AddArray(array);
  }
  // The per-axis limit each point needs: what RequiredMaxGradient is the largest of.
  vtkNew<vtkDoubleArray> pointRequired;
  pointRequired->SetName("PointRequiredMaxGradient");
  pointRequired->SetNumberOfTuples(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    pointRequired->SetValue(i, needs.PointRequiredMaxGradient[i] * 1e3);
  }
  pd->AddArray(pointRequired);
  vtkNew<vtkDoubleArray> required;
  required->SetName("RequiredGradient");
  required->SetNumberOfComponents(3);
  required->SetNumberOfTuples(n);
  vtkNew<vtkIntArray> navigable;
  navigable->SetName("Navigable");
  navigable->SetNumberOfTuples(n);
  worst = map.front().Margin;
  worstAt = map.front().Abscissa;
  blocked = swept = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const mrnav::Vector3 g = map[i].RequiredGradient * 1e3;
    required->SetTypedTuple(i, g.data());
    navigable->SetValue(i, map[i].Navigable ? 1 : 0);
    if (map[i].Margin < worst)
    {
      worst = map[i].Margin;
      worstAt = map[i].Abscissa;
    }
    if (i > 0 && !(map[i].Navigable && map[i - 1].Navigable))
    {
      blocked += map[i].Abscissa - map[i - 1].Abscissa;
    }
    if (i > 0 && (map[i].Swept || map[i - 1].Swept))
    {
      swept += map[i].Abscissa - map[i - 1].Abscissa;
    }
  }
  pd->AddArray(required);
  pd->AddArray(navigable);
}

// The lumen widened by `offset` (mm; negative narrows it), refused when that leaves the sphere
// (radius in m) no room anywhere along it.
mrnav::NavigationPath Offset(const mrnav::NavigationPath& path, double offset, double sphere)
{
  if (!std::isfinite(offset))
  {
    throw std::invalid_argument("LumenRadiusOffset must be a finite number of mm (0: the lumen as given).");
  }
  if (offset == 0.0)
  {
    return path;
  }
  const mrnav::NavigationPath lumen = path.Widened(offset * 1e-3);
  if (sphere >= lumen.MinimumRadius())
  {
    throw std::invalid_argument("LumenRadiusOffset (" + std::to_string(offset) +
      " mm) narrows the lumen to " + std::to_string(std::max(0.0, path.MinimumRadius() * 1e3 + offset)) +
      " mm at its narrowest, which leaves the sphere (radius " + std::to_string(sphere * 1e3) +
      " mm) no room: give a smaller offset or sphere.");
  }
  return lumen;
}

// The path's verdict and the scanner's and the task's requirements as field data.
void WriteVerdict(vtkPolyData* output, const std::vector<mrnav::NavigabilityPoint>& map,
  const mrnav::NavigabilityRequirements& needs, const mrnav::NavigationOptions& o, double worst,
  double worstAt, double blocked, double swept)
{
  vtkFieldData* fd = output->GetFieldData();
  auto add = [fd](const char* name, double value) { mrnav::AddFieldValue(fd, name, value); };
  const bool everywhere =
    std::all_of(map.begin(), map.end(), [](const auto& point) { return point.Navigable; });
  add("Navigable", everywhere ? 1 : 0);
  const mrnav::NavigationModel model(o);
  add("CanLevitate", model.Moment() > 0.0 && model.CanLevitate(o.MaxGradient) ? 1 : 0);
  add("WorstMargin", worst * 1e3);
  add("WorstAbscissa", worstAt * 1e3);
  add("NonNavigableLength", blocked * 1e3);
  add("SweptLength", swept * 1e3); // of which the flow sweeps the sphere on, however hard it brakes
  add("MaxGradient", o.MaxGradient.maxCoeff() * 1e3); // the scanner's, after its profile
  add("MaxSlewRate", o.MaxSlewRate);
  add("RequiredMaxGradient", needs.RequiredMaxGradient * 1e3);
  add("LargestSphereRadius", needs.LargestSphereRadius * 1e3);
  add("RequiredFlowFraction", needs.RequiredFlowFraction);
}
} // namespace

int vtkMRNavNavigabilityMap::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  output->Initialize();
  if (mrnav::EmptyPieceOfMany(outputVector, vtkPolyData::GetData(inputVector[0], 0)))
  {
    return 1;
  }
  mrnav::NavigationOptions o;
  std::vector<mrnav::NavigabilityPoint> map;
  mrnav::NavigabilityRequirements needs;
  try
  {
    this->FillModelOptions(o);
    o.TrackingPeriod = this->TrackingPeriod;
    const mrnav::NavigationPath path =
      Offset(mrnav::ReadNavigationPath(this, vtkPolyData::GetData(inputVector[0], 0), this->PathIndex),
        this->LumenRadiusOffset, o.Sphere.Radius);
    const mrnav::PeriodicFlow flow =
      mrnav::ReadFlow(vtkTable::GetData(inputVector[1], 0), this->MeanFlowRate);
    map = mrnav::AssessNavigability(path, flow, o);
    needs = mrnav::AssessRequirements(path, flow, o); // what it would take
    vtkNew<vtkPoints> points;
    points->SetDataTypeToDouble();
    vtkNew<vtkCellArray> line;
    line->InsertNextCell(static_cast<vtkIdType>(map.size()));
    for (std::size_t i = 0; i < map.size(); ++i)
    {
      const mrnav::Vector3 p = path.PointAt(i) * 1e3;
      line->InsertCellPoint(points->InsertNextPoint(p.data()));
    }
    output->SetPoints(points);
    output->SetLines(line);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("NavigabilityMap: " << e.what());
    return 1;
  }

  double worst = 0.0, worstAt = 0.0, blocked = 0.0, swept = 0.0;
  WritePointArrays(output, map, needs, worst, worstAt, blocked, swept);
  WriteVerdict(output, map, needs, o, worst, worstAt, blocked, swept);
  return 1;
}

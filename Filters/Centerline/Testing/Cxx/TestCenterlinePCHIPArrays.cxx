// SPDX-License-Identifier: BSD-3-Clause
// The filter's output arrays, names and values on two lines with known geometry.
#include "MRNavTesting.h"
#include "vtkMRNavCenterlinePCHIP.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <iostream>

namespace
{
bool Near(double a, double b, double tolerance)
{
  return std::abs(a - b) <= tolerance;
}
} // namespace

int TestCenterlinePCHIPArrays(int, char*[])
{
  // A vertex cell first (cell data of lines start after it), then a straight line of 10 mm
  // with a radius from 2 to 1 mm, then a quarter circle of radius 20 mm.
  constexpr double R = 20.0;
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("MaximumInscribedSphereRadius");
  vtkNew<vtkCellArray> verts, lines;
  verts->InsertNextCell({ 0 });
  lines->InsertNextCell(5);
  for (int i = 0; i < 5; ++i)
  {
    lines->InsertCellPoint(points->InsertNextPoint(2.5 * i, 0.0, 0.0));
    radius->InsertNextValue(2.0 - 0.25 * i);
  }
  lines->InsertNextCell(31);
  for (int i = 0; i <= 30; ++i)
  {
    const double a = 0.5 * M_PI * i / 30.0;
    lines->InsertCellPoint(points->InsertNextPoint(R * std::cos(a), R * std::sin(a), 5.0));
    radius->InsertNextValue(1.0);
  }
  vtkNew<vtkIntArray> ids;
  ids->SetName("CenterlineIds");
  for (int v : { 7, 0, 1 })
  {
    ids->InsertNextValue(v);
  }
  vtkNew<vtkPolyData> input;
  input->SetPoints(points);
  input->SetVerts(verts);
  input->SetLines(lines);
  input->GetPointData()->AddArray(radius);
  input->GetCellData()->AddArray(ids);

  vtkNew<vtkMRNavCenterlinePCHIP> filter;
  filter->SetInputData(input);
  filter->SetStepLength(0.5);
  filter->Update();
  vtkPolyData* out = filter->GetOutput();

  const double arc = 0.5 * M_PI * R;
  MRNavCheck(out->GetNumberOfLines() == 2, "two output lines");
  MRNavCheck(out->GetNumberOfVerts() == 0, "vertex cells are not copied");
  vtkPointData* pd = out->GetPointData();
  for (const char* name : { "Abscissa", "Curvature", "Torsion", "MaximumInscribedSphereRadius" })
  {
    MRNavCheck(pd->GetArray(name) && pd->GetArray(name)->GetNumberOfComponents() == 1, name);
  }
  for (const char* name : { "FrenetTangent", "FrenetNormal", "FrenetBinormal" })
  {
    MRNavCheck(pd->GetArray(name) && pd->GetArray(name)->GetNumberOfComponents() == 3, name);
  }
  vtkDataArray* length = out->GetCellData()->GetArray("Length");
  vtkDataArray* tortuosity = out->GetCellData()->GetArray("Tortuosity");
  vtkDataArray* lineIds = out->GetCellData()->GetArray("CenterlineIds");
  MRNavCheck(length && tortuosity && lineIds, "cell arrays Length, Tortuosity and the input's CenterlineIds");
  if (MRNavFailures())
  {
    return EXIT_FAILURE;
  }
  MRNavCheck(
    lineIds->GetTuple1(0) == 0 && lineIds->GetTuple1(1) == 1, "cell data of the lines, not of the vertex");
  MRNavCheck(Near(length->GetTuple1(0), 10.0, 1e-12), "straight length");
  MRNavCheck(Near(tortuosity->GetTuple1(0), 0.0, 1e-12), "straight tortuosity");
  // Chord length of 30 equal chords of a quarter circle.
  const double chords = 30 * 2.0 * R * std::sin(0.25 * M_PI / 30.0);
  MRNavCheck(Near(length->GetTuple1(1), chords, 1e-9), "arc length as the sum of chords");
  MRNavCheck(Near(length->GetTuple1(1), arc, 2e-3 * arc), "arc length");
  MRNavCheck(Near(tortuosity->GetTuple1(1), chords / (R * std::sqrt(2.0)) - 1.0, 1e-9), "arc tortuosity");

  // Line 0: 21 samples at 0, 0.5, ..., 10; line 1: 0, 0.5, ..., and its end.
  const vtkIdType n0 = 21;
  const vtkIdType n1 = static_cast<vtkIdType>(std::floor(chords / 0.5)) + 2;
  MRNavCheck(out->GetNumberOfPoints() == n0 + n1, "number of samples");
  vtkDataArray* s = pd->GetArray("Abscissa");
  vtkDataArray* k = pd->GetArray("Curvature");
  vtkDataArray* r = pd->GetArray("MaximumInscribedSphereRadius");
  vtkDataArray* normal = pd->GetArray("FrenetNormal");
  for (vtkIdType i = 0; i < n0; ++i)
  {
    MRNavCheck(Near(s->GetTuple1(i), 0.5 * i, 1e-12), "abscissa on the straight line");
    MRNavCheck(Near(out->GetPoint(i)[0], 0.5 * i, 1e-12), "points on the straight line");
    MRNavCheck(Near(r->GetTuple1(i), 2.0 - 0.05 * i, 1e-12), "linear radius kept linear by PCHIP");
    MRNavCheck(k->GetTuple1(i) == 0.0, "no curvature on a straight line");
  }
  MRNavCheck(Near(s->GetTuple1(n0 + n1 - 1), chords, 1e-12), "the end sample");
  for (vtkIdType i = n0 + 4; i < n0 + n1 - 4; ++i)
  {
    // A not-a-knot spline through 1 mm chords of a 20 mm circle is within 2.2e-4 of 1/R
    // (SciPy's CubicSpline on the same points gives the same).
    MRNavCheck(Near(k->GetTuple1(i), 1.0 / R, 3e-4 / R), "quarter circle curvature 1/R");
    const double* p = out->GetPoint(i);
    const double* nv = normal->GetTuple3(i);
    MRNavCheck(Near(nv[0], -p[0] / std::hypot(p[0], p[1]), 1e-3), "normal towards the centre");
  }

  // Geometry off: positions, abscissa and radius only.
  filter->ComputeGeometryOff();
  filter->Update();
  MRNavCheck(!out->GetPointData()->GetArray("Curvature") && out->GetPointData()->GetArray("Abscissa") &&
      out->GetPointData()->GetArray("MaximumInscribedSphereRadius"),
    "ComputeGeometry off keeps Abscissa and the radius only");

  // "None" resamples without a radius even when one is there.
  filter->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "None");
  filter->Update();
  MRNavCheck(!out->GetPointData()->GetArray("MaximumInscribedSphereRadius"), "None drops the radius");
  return MRNavFailures() ? EXIT_FAILURE : EXIT_SUCCESS;
}

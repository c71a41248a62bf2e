// SPDX-License-Identifier: BSD-3-Clause
// Every bad input gives one clear error, an empty output and no crash.
#include "vtkMRNavCenterlinePCHIP.h"

#include "MRNavTesting.h"
#include "vtkCellArray.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace
{
vtkSmartPointer<vtkPolyData> MakeLine(const std::vector<double>& xyz)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  const vtkIdType n = static_cast<vtkIdType>(xyz.size() / 3);
  lines->InsertNextCell(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    points->InsertNextPoint(&xyz[3 * i]);
    lines->InsertCellPoint(i);
  }
  data->SetPoints(points);
  data->SetLines(lines);
  return data;
}

// Runs the filter; true when exactly the expected error came and the output is empty.
bool ExpectError(const char* label, vtkPolyData* input, const std::string& fragment,
  void (*configure)(vtkMRNavCenterlinePCHIP*) = nullptr)
{
  vtkNew<vtkMRNavCenterlinePCHIP> filter;
  vtkNew<MRNavErrorCounter> errors;
  filter->AddObserver(vtkCommand::ErrorEvent, errors);
  filter->SetInputData(input);
  if (configure)
  {
    configure(filter);
  }
  filter->Update();
  const std::string& message = errors->Message;
  const vtkIdType points = filter->GetOutput()->GetNumberOfPoints();
  const bool ok = errors->Count == 1 && message.find(fragment) != std::string::npos && points == 0;
  if (!ok)
  {
    std::cerr << label << ": expected one error with '" << fragment << "' and an empty output; got "
              << errors->Count << " error(s) '" << message << "' and " << points << " points\n";
  }
  return ok;
}
} // namespace

int TestCenterlinePCHIPBadInput(int, char*[])
{
  bool ok = true;

  vtkNew<vtkPolyData> empty;
  ok &= ExpectError("empty dataset", empty, "The input is empty");

  vtkSmartPointer<vtkPolyData> noLines = MakeLine({ 0, 0, 0, 1, 0, 0, 0, 1, 0 });
  vtkNew<vtkCellArray> polys;
  polys->InsertNextCell({ 0, 1, 2 });
  noLines->SetLines(nullptr);
  noLines->SetPolys(polys);
  ok &= ExpectError("no lines", noLines, "but no lines");

  ok &= ExpectError("single point", MakeLine({ 1, 2, 3 }), "single distinct point");
  ok &= ExpectError("repeated point", MakeLine({ 1, 2, 3, 1, 2, 3, 1, 2, 3 }), "single distinct point");
  ok &= ExpectError("NaN", MakeLine({ 0, 0, 0, NAN, 1, 0, 2, 0, 0 }), "point 1 of the line has a NaN");

  ok &= ExpectError("negative step", MakeLine({ 0, 0, 0, 1, 0, 0 }), "StepLength is -0.5",
    [](vtkMRNavCenterlinePCHIP* f) { f->SetStepLength(-0.5); });
  ok &= ExpectError("absurd step", MakeLine({ 0, 0, 0, 1000, 0, 0 }), "increase StepLength",
    [](vtkMRNavCenterlinePCHIP* f) { f->SetStepLength(1e-7); });
  ok &= ExpectError("missing radius array", MakeLine({ 0, 0, 0, 1, 0, 0 }), "'Radius' is not a point array",
    [](vtkMRNavCenterlinePCHIP* f)
    { f->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Radius"); });

  vtkSmartPointer<vtkPolyData> vectorRadius = MakeLine({ 0, 0, 0, 1, 0, 0 });
  vtkNew<vtkDoubleArray> radius3;
  radius3->SetName("Radius");
  radius3->SetNumberOfComponents(3);
  radius3->SetNumberOfTuples(2);
  radius3->Fill(1.0);
  vectorRadius->GetPointData()->AddArray(radius3);
  ok &= ExpectError("radius with 3 components", vectorRadius, "it must have one");

  vtkSmartPointer<vtkPolyData> nanRadius = MakeLine({ 0, 0, 0, 1, 0, 0 });
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("MaximumInscribedSphereRadius");
  radius->SetNumberOfTuples(2);
  radius->SetValue(0, 1.0);
  radius->SetValue(1, NAN);
  nanRadius->GetPointData()->AddArray(radius);
  ok &= ExpectError("NaN radius", nanRadius, "Line 0: point 1 has radius nan");

  ok &= ExpectError("negative spline tolerance", MakeLine({ 0, 0, 0, 1, 0, 0 }), "SplineTolerance is -0.1",
    [](vtkMRNavCenterlinePCHIP* f)
    {
      f->SetSmoothingMethod(vtkMRNavCenterlinePCHIP::SMOOTHING_SPLINE);
      f->SetSplineTolerance(-0.1);
    });
  // A spline with no voxel size: cross-validation, which five points cannot carry.
  ok &= ExpectError("too few points for cross-validation",
    MakeLine({ 0, 0, 0, 1, 0, 0, 2, 1, 0, 3, 1, 1, 4, 2, 1 }), "too few to estimate its noise",
    [](vtkMRNavCenterlinePCHIP* f) { f->SetSmoothingMethod(vtkMRNavCenterlinePCHIP::SMOOTHING_SPLINE); });
  ok &= ExpectError("too many Laplacian passes", MakeLine({ 0, 0, 0, 1, 0, 0 }),
    "SmoothingIterations must be within",
    [](vtkMRNavCenterlinePCHIP* f)
    {
      f->SetSmoothingMethod(vtkMRNavCenterlinePCHIP::SMOOTHING_LAPLACIAN);
      f->SetSmoothingIterations(1000000000);
    });
  vtkSmartPointer<vtkPolyData> badSpacing = MakeLine({ 0, 0, 0, 1, 0, 0 });
  vtkNew<vtkDoubleArray> spacing;
  spacing->SetName("ImageSpacing");
  spacing->SetNumberOfComponents(3);
  spacing->InsertNextTuple3(0.5, -0.5, NAN);
  badSpacing->GetFieldData()->AddArray(spacing);
  ok &= ExpectError("bad ImageSpacing", badSpacing, "ImageSpacing field array holds no finite, positive");

  return ok ? EXIT_SUCCESS : EXIT_FAILURE;
}

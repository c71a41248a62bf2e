// SPDX-License-Identifier: BSD-3-Clause
// Centerline extraction on a synthetic straight vessel of known axis and radius, and one error
// per bad input.
#include "MRNavTesting.h"
#include "vtkMRNavCenterlineExtraction.h"

#include "vtkCellData.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <string>

namespace
{
// 60 x 30 x 30 voxels of 0.5 mm from the origin; a lumen of radius 3 mm around the line
// y = z = 7.25 mm (the centre of the voxel grid) along x.
vtkSmartPointer<vtkImageData> Vessel(bool empty = false)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(60, 30, 30);
  image->SetSpacing(0.5, 0.5, 0.5);
  vtkNew<vtkFloatArray> label;
  label->SetName("Label");
  label->SetNumberOfTuples(60 * 30 * 30);
  for (int k = 0; k < 30; ++k)
  {
    for (int j = 0; j < 30; ++j)
    {
      for (int i = 0; i < 60; ++i)
      {
        const double r = std::hypot(j * 0.5 - 7.25, k * 0.5 - 7.25);
        label->SetValue(i + 60 * (j + 30 * k), !empty && r < 3.0 && i > 1 && i < 58 ? 1.0f : 0.0f);
      }
    }
  }
  image->GetPointData()->AddArray(label);
  return image;
}

void ExpectError(const char* label, vtkImageData* input, const std::string& fragment, bool farTarget = false)
{
  vtkNew<vtkMRNavCenterlineExtraction> f;
  vtkNew<MRNavErrorCounter> errors;
  f->AddObserver(vtkCommand::ErrorEvent, errors);
  f->SetInputData(input);
  if (farTarget)
  {
    f->AddTargetPoint(200.0, 200.0, 200.0);
  }
  f->Update();
  MRNavCheck(errors->Count == 1 && errors->Message.find(fragment) != std::string::npos &&
      f->GetOutput()->GetNumberOfPoints() == 0,
    std::string(label) + ": one error with '" + fragment + "', got " + std::to_string(errors->Count) + " '" +
      errors->Message + "'");
}
} // namespace

int TestCenterlineExtraction(int, char*[])
{
  vtkNew<vtkMRNavCenterlineExtraction> f;
  f->SetInputData(Vessel());
  f->UseSourcePointOn();
  f->SetSourcePoint(2.0, 7.0, 8.0);
  f->AddTargetPoint(26.5, 7.5, 7.0);
  f->Update();
  vtkPolyData* out = f->GetOutput();
  MRNavCheck(out->GetNumberOfLines() == 1 && out->GetNumberOfPoints() > 40, "one line from source to target");
  vtkDataArray* radius = out->GetPointData()->GetArray("MaximumInscribedSphereRadius");
  vtkDataArray* length = out->GetCellData()->GetArray("Length");
  MRNavCheck(radius && length, "radius and length arrays");
  if (radius && length && out->GetNumberOfPoints() > 0)
  {
    double worst = 0.0;
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); ++i)
    {
      const double* p = out->GetPoint(i);
      worst = std::max(worst, std::hypot(p[1] - 7.25, p[2] - 7.25));
      if (p[0] > 5.0 && p[0] < 24.0) // away from the ends
      {
        MRNavCheck(std::abs(radius->GetTuple1(i) - 3.0) <= 0.5,
          "radius within one voxel of 3 mm: " + std::to_string(radius->GetTuple1(i)));
      }
    }
    // The axis runs between voxel centres and the path keeps to voxels: within two of them.
    MRNavCheck(
      worst <= 1.0, "the line stays within two voxels of the axis (" + std::to_string(worst) + " mm)");
    MRNavCheck(std::abs(out->GetPoint(0)[0] - 2.0) <= 0.5, "the line starts at the source");
    MRNavCheck(std::abs(length->GetTuple1(0) - 24.5) < 1.5, "length about 24.5 mm");
  }

  ExpectError("empty label", Vessel(true), "no lumen voxel");
  vtkNew<vtkImageData> blank;
  blank->SetDimensions(4, 4, 4);
  ExpectError("no label array", blank, "no label array");
  ExpectError("target far from the lumen", Vessel(), "more than 10 voxels from any lumen voxel", true);
  return MRNavFailures() ? EXIT_FAILURE : EXIT_SUCCESS;
}

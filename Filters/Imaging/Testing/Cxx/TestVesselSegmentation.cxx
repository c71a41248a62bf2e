// SPDX-License-Identifier: BSD-3-Clause
// Vessel segmentation on a synthetic bright tube with a direction matrix: the label covers the
// tube, the surface lies in the physical frame, and bad input gives one error each.
#include "MRNavTesting.h"
#include "vtkMRNavVesselSegmentation.h"

#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkMatrix3x3.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <functional>
#include <string>

namespace
{
// A 40 x 30 x 30 image, spacing 0.5 mm, origin (10, 20, 30), axes x and y swapped by the
// direction matrix; a bright tube of radius 2 mm along the image's i axis through its centre.
vtkSmartPointer<vtkImageData> Tube(bool withScalars = true)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(40, 30, 30);
  image->SetSpacing(0.5, 0.5, 0.5);
  image->SetOrigin(10, 20, 30);
  const double direction[9] = { 0, 1, 0, 1, 0, 0, 0, 0, 1 };
  image->SetDirectionMatrix(direction);
  vtkNew<vtkFloatArray> intensity;
  intensity->SetName("Intensity");
  intensity->SetNumberOfTuples(40 * 30 * 30);
  for (int k = 0; k < 30; ++k)
  {
    for (int j = 0; j < 30; ++j)
    {
      for (int i = 0; i < 40; ++i)
      {
        const double r = std::hypot((j - 14.5) * 0.5, (k - 14.5) * 0.5);
        // a grey lumen, brightest on its axis (an image of two values would be taken as a label)
        intensity->SetValue(i + 40 * (j + 30 * k), r < 2.0 ? static_cast<float>(100.0 - 10.0 * r) : 0.0f);
      }
    }
  }
  if (withScalars)
  {
    image->GetPointData()->SetScalars(intensity);
  }
  return image;
}

void ExpectError(const char* label, vtkImageData* input, const std::string& fragment,
  const std::function<void(vtkMRNavVesselSegmentation*)>& setup = {})
{
  vtkNew<vtkMRNavVesselSegmentation> f;
  vtkNew<MRNavErrorCounter> errors;
  f->AddObserver(vtkCommand::ErrorEvent, errors);
  f->SetInputData(input);
  if (setup)
  {
    setup(f);
  }
  f->Update();
  MRNavCheck(errors->Count == 1 && errors->Message.find(fragment) != std::string::npos,
    std::string(label) + ": one error with '" + fragment + "', got " + std::to_string(errors->Count) + " '" +
      errors->Message + "'");
}
} // namespace

// Counts progress events with a value strictly between 0 and 1 (ITK's, forwarded).
class ProgressCounter : public vtkCommand
{
public:
  static ProgressCounter* New() { return new ProgressCounter; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    const double value = *static_cast<double*>(data);
    this->Count += value > 0.0 && value < 1.0;
  }
  int Count = 0;
};

int TestVesselSegmentation(int, char*[])
{
  vtkNew<vtkMRNavVesselSegmentation> f;
  vtkNew<ProgressCounter> progress;
  f->AddObserver(vtkCommand::ProgressEvent, progress);
  f->SetInputData(Tube());
  f->SetSigmaMinimum(1.0);
  f->SetSigmaMaximum(2.0);
  f->SetNumberOfSigmaSteps(2);
  f->Update();
  vtkImageData* out = f->GetOutput();
  MRNavCheck(
    progress->Count > 3, "ITK's progress reaches the VTK filter (" + std::to_string(progress->Count) + ")");
  vtkDataArray* label = out->GetPointData()->GetArray("Label");
  MRNavCheck(label && out->GetPointData()->GetArray("Vesselness"), "Label and Vesselness");
  MRNavCheck(out->GetPointData()->GetArrayName(0) == std::string("Label"), "Label is the first array");
  if (label)
  {
    int inside = 0, found = 0, outsideFound = 0, lumen = 0, lumenFound = 0, beyondWall = 0;
    for (int k = 0; k < 30; ++k)
    {
      for (int j = 0; j < 30; ++j)
      {
        for (int i = 4; i < 36; ++i) // away from the open ends
        {
          const double r = std::hypot((j - 14.5) * 0.5, (k - 14.5) * 0.5);
          const bool labelled = label->GetTuple1(i + 40 * (j + 30 * k)) > 0;
          inside += r < 1.5;
          found += r < 1.5 && labelled;
          outsideFound += r > 3.5 && labelled;
          lumen += r < 2.0;
          lumenFound += r < 2.0 && labelled;
          beyondWall += r > 2.0 && labelled;
        }
      }
    }
    MRNavCheck(found > 0.95 * inside,
      "the label covers the tube's core: " + std::to_string(found) + " of " + std::to_string(inside));
    MRNavCheck(outsideFound == 0, "nothing far outside the tube is labelled");
    MRNavCheck(lumenFound == lumen && beyondWall == 0,
      "grown to the edge, the label is the tube's lumen: " + std::to_string(lumenFound) + " of " +
        std::to_string(lumen) + ", " + std::to_string(beyondWall) + " beyond the wall");
  }
  MRNavCheck(out->GetDirectionMatrix()->GetElement(0, 1) == 1.0, "the direction matrix is kept");
  vtkPolyData* surface = vtkPolyData::SafeDownCast(f->GetOutputDataObject(1));
  MRNavCheck(surface && surface->GetNumberOfPoints() > 100, "a lumen surface");
  if (surface && surface->GetNumberOfPoints() > 0)
  {
    // Physical frame: the tube runs along the image's i axis, i.e. along world y (swapped).
    double bounds[6];
    surface->GetBounds(bounds);
    MRNavCheck(bounds[3] - bounds[2] > 15.0 && bounds[1] - bounds[0] < 6.0, "the surface runs along world y");
    MRNavCheck(std::abs(0.5 * (bounds[0] + bounds[1]) - (10 + 7.25)) < 0.5, "centred where the tube is");
  }

  ExpectError("no scalars", Tube(false), "no point scalars");
  vtkNew<vtkImageData> flat;
  flat->SetDimensions(10, 10, 1);
  vtkNew<vtkFloatArray> zeros;
  zeros->SetNumberOfTuples(100);
  zeros->Fill(0.0);
  flat->GetPointData()->SetScalars(zeros);
  ExpectError("2-D image", flat, "at least 3 voxels");
  ExpectError("seed in the background", Tube(), "is not in a vessel",
    [](vtkMRNavVesselSegmentation* f)
    {
      f->SetUseSeedPoint(true);
      f->SetSeedPoint(10.2, 20.2, 30.2); // a corner: background
    });
  ExpectError("edge fraction 1", Tube(), "EdgeFraction must lie",
    [](vtkMRNavVesselSegmentation* f) { f->SetEdgeFraction(1.0); });
  ExpectError("negative growth", Tube(), "MaximumGrowth must be",
    [](vtkMRNavVesselSegmentation* f) { f->SetMaximumGrowth(-1.0); });
  return MRNavFailures() ? EXIT_FAILURE : EXIT_SUCCESS;
}

// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavVirtualFixtureTube.h"

#include "VirtualFixture.h"
#include "mrnavEmptyPiece.h"
#include "mrnavPolylines.h"
#include "mrnavRadiusArray.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSignedCharArray.h"
#include "vtkTubeFilter.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkMRNavVirtualFixtureTube);

vtkMRNavVirtualFixtureTube::vtkMRNavVirtualFixtureTube()
{
  this->SetNumberOfOutputPorts(3);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "");
}

int vtkMRNavVirtualFixtureTube::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 2 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

namespace
{
// Per centerline point: the corridor's radius (negative where the sphere cannot pass), whether
// the sphere fits, and the tube's radius (a pinch, not a hole, where it cannot pass); `largest`
// is the largest lumen radius. The sentence refusing a bad point, else empty.
std::string Corridor(vtkPolyData* input, vtkDataArray* radius, double sphere, double margin,
  vtkDoubleArray* corridor, vtkSignedCharArray* fits, vtkDoubleArray* tubeRadius, double& largest)
{
  const vtkIdType n = input->GetNumberOfPoints();
  corridor->SetName("CorridorRadius");
  corridor->SetNumberOfTuples(n);
  tubeRadius->SetName("TubeRadius");
  tubeRadius->SetNumberOfTuples(n);
  fits->SetName("Fits");
  fits->SetNumberOfTuples(n);
  largest = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double lumen = radius->GetComponent(i, 0);
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(lumen) || lumen < 0.0)
    {
      return "the radius at point " + std::to_string(i) + " is " + std::to_string(lumen) +
        "; radii must be finite and >= 0 mm (clean the centerline).";
    }
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      return "point " + std::to_string(i) + " has a NaN or infinite coordinate; clean the centerline.";
    }
    const double r = mrnav::CorridorRadius(lumen, sphere, margin);
    corridor->SetValue(i, r);
    fits->SetValue(i, r >= 0.0 ? 1 : 0);
    tubeRadius->SetValue(i, std::max(r, 1e-3));
    largest = std::max(largest, lumen); // the grid's padding, whichever function is sampled
  }
  return std::string();
}

// The tube around the centerline at the corridor's radius, capped.
void Tube(vtkPolyData* surface, vtkPolyData* input, vtkDoubleArray* corridor, vtkSignedCharArray* fits,
  vtkDoubleArray* tubeRadius, int sides)
{
  vtkNew<vtkPolyData> tubeInput;
  tubeInput->CopyStructure(input);
  tubeInput->GetPointData()->AddArray(corridor);
  tubeInput->GetPointData()->AddArray(fits);
  tubeInput->GetPointData()->SetScalars(tubeRadius);
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputData(tubeInput);
  tube->SetVaryRadiusToVaryRadiusByAbsoluteScalar();
  tube->SetNumberOfSides(sides);
  tube->CappingOn();
  tube->Update();
  surface->ShallowCopy(tube->GetOutput());
  surface->GetPointData()->RemoveArray("TubeRadius");
}

// The tube function (negative inside, 0 on the wall) of every line, sampled on a grid over the
// centerline's bounds padded by twice the largest lumen radius.
void SampleTube(vtkImageData* image, vtkPolyData* input, const std::vector<double>& pointRadius,
  const int dims[3], double largest)
{
  mrnav::TubeFunction function;
  const mrnav::Polylines lines = mrnav::ReadPolylines(input, nullptr);
  for (std::size_t c = 0; c < lines.Points.size(); ++c)
  {
    std::vector<double> radii;
    for (vtkIdType id : lines.Ids[c])
    {
      radii.push_back(pointRadius[id]);
    }
    function.AddLine(lines.Points[c].data(), radii.data(), radii.size());
  }
  double bounds[6];
  input->GetBounds(bounds);
  double origin[3], spacing[3];
  for (int c = 0; c < 3; ++c)
  {
    origin[c] = bounds[2 * c] - 2.0 * largest;
    spacing[c] = (bounds[2 * c + 1] - bounds[2 * c] + 4.0 * largest) / (dims[c] - 1);
  }
  image->SetDimensions(dims[0], dims[1], dims[2]);
  image->SetOrigin(origin);
  image->SetSpacing(spacing);
  vtkNew<vtkDoubleArray> values;
  values->SetName("TubeFunction");
  values->SetNumberOfTuples(static_cast<vtkIdType>(dims[0]) * dims[1] * dims[2]);
  function.Sample(origin, spacing, dims, values->GetPointer(0));
  image->GetPointData()->SetScalars(values);
}
} // namespace

std::string vtkMRNavVirtualFixtureTube::SettingsProblem(vtkPolyData* input) const
{
  const int* dims = this->SampleDimensions;
  if (!(this->SphereRadius >= 0.0 && this->SafetyMargin >= 0.0 && std::isfinite(this->SphereRadius) &&
        std::isfinite(this->SafetyMargin)))
  {
    return "SphereRadius and SafetyMargin must be finite and >= 0 mm.";
  }
  // The tube holds NumberOfSides points per centerline point, about 50 bytes each with its normals,
  // strips and arrays: beyond 2e7 (1 GB) VTK's allocation would end the process instead.
  if (static_cast<double>(input->GetNumberOfPoints()) * this->NumberOfSides > 2e7)
  {
    return "a tube of " + std::to_string(input->GetNumberOfPoints()) + " points x " +
      std::to_string(this->NumberOfSides) +
      " sides would take more than 1 GB; lower Number Of Sides or resample the centerline with a longer "
      "Step Length.";
  }
  if (this->SampleFunction &&
    (dims[0] < 2 || dims[1] < 2 || dims[2] < 2 || double(dims[0]) * dims[1] * dims[2] > 1e8))
  {
    return "SampleDimensions must be at least 2 and at most 1e8 voxels in all.";
  }
  return std::string();
}

int vtkMRNavVirtualFixtureTube::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* surface = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* centerline = vtkPolyData::GetData(outputVector, 1);
  vtkImageData* image = vtkImageData::GetData(outputVector, 2);
  surface->Initialize();
  centerline->Initialize();
  image->Initialize();
  std::string error;
  vtkDataArray* radius = input ? mrnav::FindRadiusArray(this, input, error) : nullptr;
  if (mrnav::EmptyPieceOfMany(outputVector, input))
  {
    return 1;
  }
  if (!input || input->GetNumberOfLines() == 0)
  {
    error =
      "the input has no line: connect a centerline with a lumen radius (e.g. CenterlinePCHIP's output).";
  }
  else if (error.empty() && !radius)
  {
    error =
      "the centerline has no radius array: name it in Radius Array Name (e.g. MaximumInscribedSphereRadius).";
  }
  if (error.empty())
  {
    error = this->SettingsProblem(input);
  }
  // The corridor along the input's own points.
  vtkNew<vtkDoubleArray> corridor, tubeRadius;
  vtkNew<vtkSignedCharArray> fits;
  double largest = 0.0;
  if (error.empty())
  {
    error =
      Corridor(input, radius, this->SphereRadius, this->SafetyMargin, corridor, fits, tubeRadius, largest);
  }
  if (!error.empty())
  {
    vtkErrorMacro("VirtualFixtureTube: " << error);
    return 1;
  }
  centerline->CopyStructure(input);
  centerline->GetPointData()->PassData(input->GetPointData());
  centerline->GetPointData()->AddArray(corridor);
  centerline->GetPointData()->AddArray(fits);
  Tube(surface, input, corridor, fits, tubeRadius, this->NumberOfSides);
  this->UpdateProgress(0.3);
  if (this->SampleFunction)
  {
    std::vector<double> radii(input->GetNumberOfPoints());
    for (vtkIdType i = 0; i < input->GetNumberOfPoints(); ++i)
    {
      radii[i] =
        this->FunctionRadius == LUMEN ? radius->GetComponent(i, 0) : std::max(0.0, corridor->GetValue(i));
    }
    SampleTube(image, input, radii, this->SampleDimensions, largest);
  }
  return 1;
}

void vtkMRNavVirtualFixtureTube::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SphereRadius: " << this->SphereRadius << " mm\n"
     << indent << "SafetyMargin: " << this->SafetyMargin << " mm\n"
     << indent << "SampleFunction: " << this->SampleFunction << "\n"
     << indent << "FunctionRadius: " << (this->FunctionRadius == LUMEN ? "Lumen" : "Corridor") << "\n";
}

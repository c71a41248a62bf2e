// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavVirtualFixtureTube.h"

#include "VirtualFixture.h"
#include "mrnavEmptyPiece.h"
#include "mrnavRadiusArray.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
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
  if (!error.empty())
  {
    vtkErrorMacro("VirtualFixtureTube: " << error);
    return 1;
  }
  if (!(this->SphereRadius >= 0.0 && this->SafetyMargin >= 0.0 && std::isfinite(this->SphereRadius) &&
        std::isfinite(this->SafetyMargin)))
  {
    vtkErrorMacro("VirtualFixtureTube: SphereRadius and SafetyMargin must be finite and >= 0 mm.");
    return 1;
  }

  // The corridor along the input's own points.
  const vtkIdType n = input->GetNumberOfPoints();
  // The tube holds NumberOfSides points per centerline point, about 50 bytes each with its normals,
  // strips and arrays: beyond 2e7 (1 GB) VTK's allocation would end the process instead.
  if (static_cast<double>(n) * this->NumberOfSides > 2e7)
  {
    vtkErrorMacro("VirtualFixtureTube: a tube of "
      << n << " points x " << this->NumberOfSides
      << " sides would take more than 1 GB; lower Number Of Sides or "
         "resample the centerline with a longer Step Length.");
    return 1;
  }
  vtkNew<vtkDoubleArray> corridor, tubeRadius;
  corridor->SetName("CorridorRadius");
  corridor->SetNumberOfTuples(n);
  tubeRadius->SetName("TubeRadius");
  tubeRadius->SetNumberOfTuples(n);
  vtkNew<vtkSignedCharArray> fits;
  fits->SetName("Fits");
  fits->SetNumberOfTuples(n);
  double largest = 0.0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double lumen = radius->GetComponent(i, 0);
    double p[3];
    input->GetPoint(i, p);
    if (!std::isfinite(lumen) || lumen < 0.0)
    {
      vtkErrorMacro("VirtualFixtureTube: the radius at point "
        << i << " is " << lumen << "; radii must be finite and >= 0 mm (clean the centerline).");
      return 1;
    }
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      vtkErrorMacro(
        "VirtualFixtureTube: point " << i << " has a NaN or infinite coordinate; clean the centerline.");
      return 1;
    }
    const double r = mrnav::CorridorRadius(lumen, this->SphereRadius, this->SafetyMargin);
    corridor->SetValue(i, r);
    fits->SetValue(i, r >= 0.0 ? 1 : 0);
    tubeRadius->SetValue(i, std::max(r, 1e-3)); // a pinch, not a hole, where the sphere cannot pass
    largest = std::max(largest, lumen);         // the grid's padding, whichever function is sampled
  }
  centerline->CopyStructure(input);
  centerline->GetPointData()->PassData(input->GetPointData());
  centerline->GetPointData()->AddArray(corridor);
  centerline->GetPointData()->AddArray(fits);

  vtkNew<vtkPolyData> tubeInput;
  tubeInput->CopyStructure(input);
  tubeInput->GetPointData()->AddArray(corridor);
  tubeInput->GetPointData()->AddArray(fits);
  tubeInput->GetPointData()->SetScalars(tubeRadius);
  vtkNew<vtkTubeFilter> tube;
  tube->SetInputData(tubeInput);
  tube->SetVaryRadiusToVaryRadiusByAbsoluteScalar();
  tube->SetNumberOfSides(this->NumberOfSides);
  tube->CappingOn();
  tube->Update();
  surface->ShallowCopy(tube->GetOutput());
  surface->GetPointData()->RemoveArray("TubeRadius");
  this->UpdateProgress(0.3);

  if (this->SampleFunction)
  {
    mrnav::TubeFunction function;
    vtkNew<vtkIdList> ids;
    std::vector<double> xyz, radii;
    for (vtkIdType c = 0; c < input->GetNumberOfLines(); ++c)
    {
      input->GetLines()->GetCellAtId(c, ids);
      xyz.resize(3 * ids->GetNumberOfIds());
      radii.resize(ids->GetNumberOfIds());
      for (vtkIdType j = 0; j < ids->GetNumberOfIds(); ++j)
      {
        input->GetPoint(ids->GetId(j), &xyz[3 * j]);
        radii[j] = this->FunctionRadius == LUMEN ? radius->GetComponent(ids->GetId(j), 0)
                                                 : std::max(0.0, corridor->GetValue(ids->GetId(j)));
      }
      function.AddLine(xyz.data(), radii.data(), radii.size());
    }
    const int* dims = this->SampleDimensions;
    if (dims[0] < 2 || dims[1] < 2 || dims[2] < 2 || double(dims[0]) * dims[1] * dims[2] > 1e8)
    {
      vtkErrorMacro("VirtualFixtureTube: SampleDimensions must be at least 2 and at most 1e8 voxels in all.");
      surface->Initialize();
      centerline->Initialize();
      return 1;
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

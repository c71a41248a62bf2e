// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavSyntheticAngiogram.h"

#include "SyntheticAngiogram.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>
#include <cmath>

vtkStandardNewMacro(vtkMRNavSyntheticAngiogram);

vtkMRNavSyntheticAngiogram::vtkMRNavSyntheticAngiogram()
{
  this->SetNumberOfInputPorts(0);
  this->SetNumberOfOutputPorts(2);
}

int vtkMRNavSyntheticAngiogram::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

int vtkMRNavSyntheticAngiogram::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* out)
{
  vtkInformation* info = out->GetInformationObject(0);
  const int extent[6] = { 0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0,
    this->Dimensions[2] - 1 };
  const double spacing[3] = { this->Spacing, this->Spacing, this->Spacing }, origin[3] = { 0, 0, 0 };
  info->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  info->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1); // a process makes just its part (under MPI)
  info->Set(vtkDataObject::SPACING(), spacing, 3);
  info->Set(vtkDataObject::ORIGIN(), origin, 3);
  vtkDataObject::SetPointDataActiveScalarInfo(info, VTK_FLOAT, 1);
  return 1;
}

int vtkMRNavSyntheticAngiogram::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* out)
{
  vtkImageData* image = vtkImageData::GetData(out, 0);
  vtkPolyData* centerlines = vtkPolyData::GetData(out, 1);
  image->Initialize();
  centerlines->Initialize();
  mrnav::SyntheticAngiogramOptions options;
  std::copy(this->Dimensions, this->Dimensions + 3, options.Dimensions.begin());
  options.Spacing = this->Spacing;
  options.RadiusScale = this->RadiusScale;
  options.Noise = this->Noise;
  options.Seed = static_cast<unsigned>(this->Seed);
  // The part asked for (a process's slab under MPI), within the image.
  std::array<int, 6> extent{ 0, this->Dimensions[0] - 1, 0, this->Dimensions[1] - 1, 0,
    this->Dimensions[2] - 1 };
  vtkInformation* imageInfo = out->GetInformationObject(0);
  if (imageInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    int asked[6];
    imageInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), asked);
    for (int c = 0; c < 3; ++c)
    {
      extent[2 * c] = std::max(extent[2 * c], asked[2 * c]);
      extent[2 * c + 1] = std::min(extent[2 * c + 1], asked[2 * c + 1]);
    }
  }
  if (extent[1] >= extent[0] && extent[3] >= extent[2] &&
    extent[5] >= extent[4]) // else none is asked for here
  {
    std::vector<float> voxels;
    try
    {
      voxels = mrnav::MakeSyntheticAngiogram(options, extent);
    }
    catch (const std::exception& e)
    {
      vtkErrorMacro("SyntheticAngiogram: " << e.what());
      return 1;
    }
    image->SetExtent(extent.data());
    image->SetSpacing(this->Spacing, this->Spacing, this->Spacing);
    vtkNew<vtkFloatArray> intensity;
    intensity->SetName("Intensity");
    intensity->SetNumberOfTuples(static_cast<vtkIdType>(voxels.size()));
    std::copy(voxels.begin(), voxels.end(), intensity->GetPointer(0));
    image->GetPointData()->SetScalars(intensity);
  }

  // The true centerlines: inlet -> fork -> each outlet, a point per voxel spacing (process 0's:
  // the others would only repeat them).
  vtkInformation* lineInfo = out->GetInformationObject(1);
  if (lineInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) &&
    lineInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER()) > 0)
  {
    return 1;
  }
  const auto tree = mrnav::SyntheticVesselTree(options);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("MaximumInscribedSphereRadius");
  for (int branch = 1; branch <= 2; ++branch)
  {
    lines->InsertNextCell(0);
    vtkIdType count = 0;
    for (const auto* segment : { &tree[0], &tree[branch] })
    {
      double length = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        length += (segment->End[c] - segment->Start[c]) * (segment->End[c] - segment->Start[c]);
      }
      const int steps = std::max(1, static_cast<int>(std::ceil(std::sqrt(length) / this->Spacing)));
      for (int s = segment == &tree[0] ? 0 : 1; s <= steps; ++s)
      {
        double p[3];
        for (int c = 0; c < 3; ++c)
        {
          p[c] = segment->Start[c] + (segment->End[c] - segment->Start[c]) * s / steps;
        }
        lines->InsertCellPoint(points->InsertNextPoint(p));
        radius->InsertNextValue(segment->Radius);
        ++count;
      }
    }
    lines->UpdateCellCount(count);
  }
  centerlines->SetPoints(points);
  centerlines->SetLines(lines);
  centerlines->GetPointData()->AddArray(radius);
  return 1;
}

void vtkMRNavSyntheticAngiogram::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Dimensions: " << this->Dimensions[0] << " " << this->Dimensions[1] << " "
     << this->Dimensions[2] << ", Spacing " << this->Spacing << " mm, RadiusScale " << this->RadiusScale
     << ", Noise " << this->Noise << "\n";
}

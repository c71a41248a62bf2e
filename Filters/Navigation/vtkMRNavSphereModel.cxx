// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavSphereModel.h"

#include "NavigationSimulator.h"

#include "vtkInformation.h"

vtkMRNavSphereModel::vtkMRNavSphereModel()
{
  this->SetNumberOfInputPorts(2);
  this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "");
}

int vtkMRNavSphereModel::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return 1;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkTable");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

void vtkMRNavSphereModel::FillModelOptions(mrnav::NavigationOptions& o) const
{
  using mrnav::Vector3;
  o.Sphere.Radius = this->SphereRadius * 1e-3;
  o.Sphere.Density = this->SphereDensity;
  o.Sphere.Magnetization = this->Magnetization;
  o.BloodDensity = this->BloodDensity;
  o.BloodViscosity = this->BloodViscosity * 1e-3;
  o.CarreauBlood = this->CarreauViscosity;
  o.Profile = static_cast<mrnav::FlowProfile>(this->FlowProfile);
  o.FlowDirection = this->FlowDirection == 0 ? 1.0 : -1.0;
  o.FlowFraction = this->FlowFraction;
  o.Drag = static_cast<mrnav::DragModel>(this->DragModel);
  o.SeedDragCoefficient = this->SeedDragCoefficient;
  o.WallEffect = this->WallEffect;
  o.Gravity = Vector3(this->Gravity[0], this->Gravity[1], this->Gravity[2]);
  o.MaxGradient = Vector3(this->MaxGradient[0], this->MaxGradient[1], this->MaxGradient[2]) * 1e-3;
  o.MaxSlewRate = this->MaxSlewRate;
  mrnav::ApplyScannerProfile(static_cast<mrnav::ScannerProfile>(this->ScannerProfile), o);
  o.V0 = this->V0 * 1e-3;
  o.K0 = this->K0 * 1e3;
  o.R0 = this->R0;
  o.RGC = this->RGC * 1e-3;
  o.SafetyMargin = this->SafetyMargin * 1e-3;
}

void vtkMRNavSphereModel::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "SphereRadius: " << this->SphereRadius << " mm\n"
     << indent << "DragModel: " << this->DragModel << "\n"
     << indent << "FlowProfile: " << this->FlowProfile << "\n"
     << indent << "ScannerProfile: " << this->ScannerProfile << "\n"
     << indent << "MaxSlewRate: " << this->MaxSlewRate << " T/m/s\n"
     << indent << "MaxGradient: " << this->MaxGradient[0] << " " << this->MaxGradient[1] << " "
     << this->MaxGradient[2] << " mT/m\n";
}

// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMRNavVirtualFixtureTube
 * @brief The virtual-fixture corridor around a centerline: the seed's white boundary.
 *
 * Input: a (resampled) centerline with the lumen radius (mm). Corridor radius = lumen radius -
 * SphereRadius - SafetyMargin per point; Fits is 0 where that is below zero (the sphere cannot
 * pass). Output 0: the corridor surface, a tube of varying radius (where the sphere does not
 * fit it pinches to a thread), with CorridorRadius and Fits. Output 1: the centerline with
 * CorridorRadius and Fits. Output 2 (SampleFunction on): the corridor, or the lumen with
 * FunctionRadius Lumen, as VMTK's vtkvmtkPolyBallLine implicit function sampled on an image
 * (mm^2, negative inside) over the centerline's bounds padded by twice the largest lumen
 * radius, as vmtkcenterlinemodeller samples it (so both functions share one grid).
 */
#ifndef vtkMRNavVirtualFixtureTube_h
#define vtkMRNavVirtualFixtureTube_h

#include "MRNavNavigationModule.h"
#include "vtkDataObject.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

class MRNAVNAVIGATION_EXPORT vtkMRNavVirtualFixtureTube : public vtkPolyDataAlgorithm
{
public:
  static vtkMRNavVirtualFixtureTube* New();
  vtkTypeMacro(vtkMRNavVirtualFixtureTube, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FunctionRadii
  {
    CORRIDOR = 0,
    LUMEN = 1
  };

  /// The lumen radius point array by name; empty looks for Radius, then MaximumInscribedSphereRadius.
  void SetRadiusArrayName(const char* name)
  {
    this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name ? name : "");
  }
  vtkSetMacro(SphereRadius, double);
  vtkGetMacro(SphereRadius, double);
  vtkSetMacro(SafetyMargin, double);
  vtkGetMacro(SafetyMargin, double);
  vtkSetClampMacro(NumberOfSides, int, 3, 256);
  vtkGetMacro(NumberOfSides, int);
  vtkSetMacro(SampleFunction, bool);
  vtkGetMacro(SampleFunction, bool);
  vtkBooleanMacro(SampleFunction, bool);
  vtkSetVector3Macro(SampleDimensions, int);
  vtkGetVector3Macro(SampleDimensions, int);
  vtkSetClampMacro(FunctionRadius, int, CORRIDOR, LUMEN);
  vtkGetMacro(FunctionRadius, int);

protected:
  vtkMRNavVirtualFixtureTube();
  ~vtkMRNavVirtualFixtureTube() override = default;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The sentence refusing a bad setting for this input, empty when they are good.
  std::string SettingsProblem(vtkPolyData* input) const;

  double SphereRadius = 0.3, SafetyMargin = 0.1;
  int NumberOfSides = 24;
  bool SampleFunction = false;
  int SampleDimensions[3] = { 64, 64, 64 };
  int FunctionRadius = CORRIDOR;

private:
  vtkMRNavVirtualFixtureTube(const vtkMRNavVirtualFixtureTube&) = delete;
  void operator=(const vtkMRNavVirtualFixtureTube&) = delete;
};

#endif

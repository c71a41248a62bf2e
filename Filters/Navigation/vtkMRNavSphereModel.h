// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMRNavSphereModel
 * @brief The physical model both navigation filters share: the sphere, the blood, the drag law,
 * the scanner's amplitude and the velocity set-point, with the path (port 0) and the optional
 * flow table (port 1) as inputs.
 *
 * Properties are in the GUI's units (mm, mT/m, ml/s, mPa s, kg/m3, A/m, m/s2, mm/s, 1/mm, s);
 * FillModelOptions() turns them into the SI options of the VTK-free core.
 */
#ifndef vtkMRNavSphereModel_h
#define vtkMRNavSphereModel_h

#include "MRNavNavigationModule.h"
#include "vtkDataObject.h"
#include "vtkPolyDataAlgorithm.h"

namespace mrnav
{
struct NavigationOptions;
}

class MRNAVNAVIGATION_EXPORT vtkMRNavSphereModel : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(vtkMRNavSphereModel, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The lumen radius point array by name (input array 0); empty looks for Radius, then
  /// MaximumInscribedSphereRadius.
  void SetRadiusArrayName(const char* name)
  {
    this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name ? name : "");
  }

  enum FlowProfiles
  {
    PLUG = 0,
    POISEUILLE = 1
  };
  enum DragModels
  {
    SEED = 0,
    STOKES = 1,
    SCHILLER_NAUMANN = 2
  };

  vtkSetMacro(PathIndex, int);
  vtkGetMacro(PathIndex, int);
  vtkSetMacro(SphereRadius, double);
  vtkGetMacro(SphereRadius, double);
  vtkSetMacro(SphereDensity, double);
  vtkGetMacro(SphereDensity, double);
  vtkSetMacro(Magnetization, double);
  vtkGetMacro(Magnetization, double);
  vtkSetMacro(BloodDensity, double);
  vtkGetMacro(BloodDensity, double);
  vtkSetMacro(BloodViscosity, double);
  vtkGetMacro(BloodViscosity, double);
  vtkSetMacro(CarreauViscosity, bool);
  vtkGetMacro(CarreauViscosity, bool);
  vtkSetClampMacro(FlowProfile, int, 0, 1);
  vtkGetMacro(FlowProfile, int);
  vtkSetClampMacro(FlowDirection, int, 0, 1);
  vtkGetMacro(FlowDirection, int);
  vtkSetMacro(MeanFlowRate, double);
  vtkGetMacro(MeanFlowRate, double);
  /// The share of the flow left by an occlusion upstream (a balloon), in [0, 1] (1: none).
  vtkSetMacro(FlowFraction, double);
  vtkGetMacro(FlowFraction, double);
  vtkSetClampMacro(DragModel, int, 0, 2);
  vtkGetMacro(DragModel, int);
  vtkSetMacro(SeedDragCoefficient, double);
  vtkGetMacro(SeedDragCoefficient, double);
  vtkSetMacro(WallEffect, bool);
  vtkGetMacro(WallEffect, bool);
  vtkSetVector3Macro(Gravity, double);
  vtkGetVector3Macro(Gravity, double);
  enum ScannerProfiles
  {
    CLINICAL = 0,
    HIGH_GRADIENT_INSERT = 1,
    CUSTOM = 2
  };
  /// Clinical (40 mT/m, 200 T/m/s), HighGradientInsert (443 mT/m, 200 T/m/s) or Custom (default:
  /// MaxGradient and MaxSlewRate as set); the presets replace those two.
  vtkSetMacro(ScannerProfile, int);
  vtkGetMacro(ScannerProfile, int);
  vtkSetVector3Macro(MaxGradient, double);
  vtkGetVector3Macro(MaxGradient, double);
  /// (T/m/s) Gradients move between commands as ramps no steeper than this (Custom profile).
  vtkSetMacro(MaxSlewRate, double);
  vtkGetMacro(MaxSlewRate, double);
  vtkSetMacro(V0, double);
  vtkGetMacro(V0, double);
  vtkSetMacro(K0, double);
  vtkGetMacro(K0, double);
  vtkSetMacro(R0, double);
  vtkGetMacro(R0, double);
  vtkSetMacro(RGC, double);
  vtkGetMacro(RGC, double);
  vtkSetMacro(SafetyMargin, double);
  vtkGetMacro(SafetyMargin, double);

protected:
  vtkMRNavSphereModel();
  ~vtkMRNavSphereModel() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  /// The model's options in SI (the rest of NavigationOptions keeps its defaults). Throws
  /// std::invalid_argument for an unknown ScannerProfile.
  void FillModelOptions(mrnav::NavigationOptions& options) const;

  int PathIndex = 0;
  double SphereRadius = 0.3, SphereDensity = 8120.0, Magnetization = 1.9496e6;
  double BloodDensity = 1025.0, BloodViscosity = 3.5;
  bool CarreauViscosity = false;
  int FlowProfile = POISEUILLE, FlowDirection = 0;
  double MeanFlowRate = 1.0, FlowFraction = 1.0;
  int DragModel = SCHILLER_NAUMANN;
  double SeedDragCoefficient = 0.47;
  bool WallEffect = false;
  double Gravity[3] = { 0.0, -9.81, 0.0 };
  int ScannerProfile = CUSTOM;
  double MaxGradient[3] = { 40.0, 40.0, 40.0 };
  double MaxSlewRate = 200.0;
  double V0 = 10.0, K0 = 0.05, R0 = 1.0, RGC = 0.3;
  double SafetyMargin = 0.1;

private:
  vtkMRNavSphereModel(const vtkMRNavSphereModel&) = delete;
  void operator=(const vtkMRNavSphereModel&) = delete;
};

#endif

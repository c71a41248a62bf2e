// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMRNavCenterlinePCHIP
 * @brief Resamples centerline polylines by PCHIP and computes their geometry.
 *
 * Each line cell of the input is handled on its own: consecutive duplicate points are
 * dropped, the parameter is the cumulative chord length s (mm), positions and the radius
 * are interpolated per coordinate by PCHIP (SciPy's PchipInterpolator), and samples are
 * taken every StepLength mm (plus the end point). Curvature, torsion and the Frenet frame
 * follow CurvatureMethod (see mrnav::CenterlineResampler for why PCHIP's own second
 * derivative is not the default). The numerics live in the VTK-free MRNavCore library.
 *
 * Point arrays: Abscissa (mm), Curvature (1/mm), Torsion (1/mm), FrenetTangent,
 * FrenetNormal, FrenetBinormal, the radius array under its input name, and with FlowSplit
 * Murray and a radius, FlowShare (the share of the inlet's flow each point carries, which the
 * navigation filters read).
 * Cell arrays: Length (mm), Tortuosity (Length / |last - first| - 1), and the input's
 * cell arrays copied over.
 */
#ifndef vtkMRNavCenterlinePCHIP_h
#define vtkMRNavCenterlinePCHIP_h

#include "MRNavCenterlineModule.h"
#include "vtkDataObject.h"
#include "vtkPolyDataAlgorithm.h"

#include <string>

namespace mrnav
{
struct ResampleOptions; // CenterlineResampler.h, the core's
}

class MRNAVCENTERLINE_EXPORT vtkMRNavCenterlinePCHIP : public vtkPolyDataAlgorithm
{
public:
  static vtkMRNavCenterlinePCHIP* New();
  vtkTypeMacro(vtkMRNavCenterlinePCHIP, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum CurvatureMethods
  {
    SMOOTH = 0,     ///< C2 cubic spline through the same points (accurate; default)
    SEED_PCHIP = 1, ///< seed eq (1) on PCHIP derivatives (jumps at knots)
    DISCRETE = 2    ///< VMTK's vtkvmtkCenterlineGeometry finite differences
  };

  /// The radius point array by name (input array 0): empty looks for Radius, then VMTK's
  /// MaximumInscribedSphereRadius; "None" resamples without a radius.
  void SetRadiusArrayName(const char* name)
  {
    this->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, name ? name : "");
  }

  ///@{
  /// Distance between output samples along the line (mm); 0 keeps the input points.
  vtkSetMacro(StepLength, double);
  vtkGetMacro(StepLength, double);
  ///@}

  ///@{
  /// How curvature, torsion and the Frenet frame are computed; positions always come from PCHIP.
  vtkSetClampMacro(CurvatureMethod, int, SMOOTH, DISCRETE);
  vtkGetMacro(CurvatureMethod, int);
  ///@}

  enum SmoothingMethods
  {
    SMOOTHING_NONE = 0,      ///< the points as they are
    SMOOTHING_LAPLACIAN = 1, ///< VMTK's passes: SmoothingIterations, SmoothingFactor
    SMOOTHING_SPLINE = 2,    ///< penalised smoothing spline at SplineTolerance
    SMOOTHING_AUTOMATIC = 3  ///< from an image: at the vessel's scale with a radius, else Spline; else None
  };
  ///@{
  /// How the input points are smoothed before PCHIP and the curvature are fitted to them.
  vtkSetClampMacro(SmoothingMethod, int, SMOOTHING_NONE, SMOOTHING_AUTOMATIC);
  vtkGetMacro(SmoothingMethod, int);
  ///@}
  ///@{
  /// Spline: the RMS scatter of the points across the path (mm). 0 (default): a tenth of the
  /// mean of the input's ImageSpacing field array (written by Centerline Extraction), else
  /// estimated by generalised cross-validation.
  vtkSetMacro(SplineTolerance, double);
  vtkGetMacro(SplineTolerance, double);
  ///@}
  ///@{
  /// Laplacian: passes (at most 10000) and the fraction of the way to the neighbours' mean.
  vtkSetMacro(SmoothingIterations, int);
  vtkGetMacro(SmoothingIterations, int);
  vtkSetMacro(SmoothingFactor, double);
  vtkGetMacro(SmoothingFactor, double);
  ///@}

  enum FlowSplits
  {
    FLOW_CONSERVED = 0, ///< every line carries the inlet's whole flow (no FlowShare array)
    FLOW_MURRAY = 1     ///< a tree's flow divides as the cubes of its branches' radii (default)
  };
  ///@{
  /// How the inlet's flow divides among the lines of a tree from one source (FlowShare).
  vtkSetClampMacro(FlowSplit, int, FLOW_CONSERVED, FLOW_MURRAY);
  vtkGetMacro(FlowSplit, int);
  ///@}

  ///@{
  /// Lines whose lumen radius falls to this (mm) or below anywhere are left out of the output,
  /// after the flow is divided among all of them; each one's end, narrowest radius and where it
  /// is along the line go to the LeftOut* field arrays. 0 (default): every line is kept.
  vtkSetClampMacro(MinimumLumenRadius, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MinimumLumenRadius, double);
  ///@}

  ///@{
  /// Off: positions, Abscissa and radius only (no curvature, torsion or Frenet arrays).
  vtkSetMacro(ComputeGeometry, bool);
  vtkGetMacro(ComputeGeometry, bool);
  vtkBooleanMacro(ComputeGeometry, bool);
  ///@}

protected:
  vtkMRNavCenterlinePCHIP();
  ~vtkMRNavCenterlinePCHIP() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// The settings for the resampler (the voxel size from the input's ImageSpacing), with a
  /// warning for an ignored one; the sentence refusing a bad ImageSpacing, else empty.
  std::string ReadSettings(vtkPolyData* input, mrnav::ResampleOptions& options);

  double StepLength = 0.1;
  int CurvatureMethod = SMOOTH;
  int SmoothingMethod = SMOOTHING_AUTOMATIC;
  double SplineTolerance = 0.0;
  int SmoothingIterations = 0;
  double SmoothingFactor = 0.1;
  bool ComputeGeometry = true;
  int FlowSplit = FLOW_MURRAY;
  double MinimumLumenRadius = 0.0;

private:
  vtkMRNavCenterlinePCHIP(const vtkMRNavCenterlinePCHIP&) = delete;
  void operator=(const vtkMRNavCenterlinePCHIP&) = delete;
};

#endif

// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMRNavNavigabilityMap
 * @brief Point by point, what the scanner must give to navigate a path, and whether it can.
 *
 * For each point of the path (input 0; flow table on input 1, else MeanFlowRate): the gradient
 * to levitate the sphere against gravity (LevitationGradient), to hold the planned speed against
 * the peak-flow drag on the axis (HoldingGradient), to follow the curve (CurvatureGradient), the
 * three together (RequiredGradient, vector), PointRequiredMaxGradient (the per-axis limit at
 * which the point is navigable), Navigable and GradientMargin (mT/m) against MaxGradient,
 * CorridorRadius and MaxSphereRadius (mm). Field data: Navigable (every point), CanLevitate,
 * WorstMargin (mT/m), WorstAbscissa, NonNavigableLength and SweptLength (mm), MaxGradient and MaxSlewRate
 * after the Scanner Profile, and the requirements RequiredMaxGradient, LargestSphereRadius and
 * RequiredFlowFraction.
 * LumenRadiusOffset maps the lumen widened or narrowed by that much.
 * The numbers come from mrnav::AssessNavigability.
 */
#ifndef vtkMRNavNavigabilityMap_h
#define vtkMRNavNavigabilityMap_h

#include "vtkMRNavSphereModel.h"

class MRNAVNAVIGATION_EXPORT vtkMRNavNavigabilityMap : public vtkMRNavSphereModel
{
public:
  static vtkMRNavNavigabilityMap* New();
  vtkTypeMacro(vtkMRNavNavigabilityMap, vtkMRNavSphereModel);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// s between tracked positions: the plan's delay, over which the sphere must stay near the axis
  /// in a bend (the simulator's TrackingPeriod).
  vtkSetMacro(TrackingPeriod, double);
  vtkGetMacro(TrackingPeriod, double);

  /// mm added to the lumen radius along the whole path before it is mapped (negative: narrowed),
  /// as the Ensemble Study's LumenRadiusUncertainty draws it; the study maps at minus that
  /// uncertainty, the narrowest lumen the procedure allows. 0: the lumen as given.
  vtkSetMacro(LumenRadiusOffset, double);
  vtkGetMacro(LumenRadiusOffset, double);

protected:
  vtkMRNavNavigabilityMap() = default;
  ~vtkMRNavNavigabilityMap() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double TrackingPeriod = 0.1;
  double LumenRadiusOffset = 0.0;

private:
  vtkMRNavNavigabilityMap(const vtkMRNavNavigabilityMap&) = delete;
  void operator=(const vtkMRNavNavigabilityMap&) = delete;
};

#endif

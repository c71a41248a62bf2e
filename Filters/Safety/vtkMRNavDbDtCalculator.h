// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMRNavDbDtCalculator
 * @brief dB/dt of a gradient waveform and its IEC 60601-2-33 compliance.
 *
 * Input: a table with a time column (s) and the gradient in mT/m, as one 3-component column
 * (default Time and Gradient: what MRbotNavigationSimulator writes on its GradientWaveform port)
 * or three scalar columns. Output: a table with one row per sample interval: Time (its start),
 * SlewRate (T/m/s, vector), DbDt (T/s at Distance, vector), DbDtMagnitude, DbDtAtPatient (T/s at
 * PatientRadius), RampDuration (ms: the effective stimulus duration), LimitNormal,
 * LimitFirstLevel, LimitCardiac (T/s), CompliantNormal, CompliantFirstLevel; field data PeakDbDt,
 * PeakDbDtAtPatient, PeakSlewRate, WorstMarginNormal, WorstMarginFirstLevel, WorstRampTime,
 * CompliantNormal, CompliantFirstLevel, Ramps. The numbers come from mrnav::AnalyzeDbDt.
 */
#ifndef vtkMRNavDbDtCalculator_h
#define vtkMRNavDbDtCalculator_h

#include "MRNavSafetyModule.h"
#include "vtkTableAlgorithm.h"

#include <string>

class MRNAVSAFETY_EXPORT vtkMRNavDbDtCalculator : public vtkTableAlgorithm
{
public:
  static vtkMRNavDbDtCalculator* New();
  vtkTypeMacro(vtkMRNavDbDtCalculator, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The time column (s).
  vtkSetStdStringFromCharMacro(TimeArrayName);
  vtkGetCharFromStdStringMacro(TimeArrayName);
  /// The gradient as one 3-component column (mT/m); empty or None uses the three columns below.
  vtkSetStdStringFromCharMacro(GradientArrayName);
  vtkGetCharFromStdStringMacro(GradientArrayName);
  vtkSetStdStringFromCharMacro(GradientXArrayName);
  vtkGetCharFromStdStringMacro(GradientXArrayName);
  vtkSetStdStringFromCharMacro(GradientYArrayName);
  vtkGetCharFromStdStringMacro(GradientYArrayName);
  vtkSetStdStringFromCharMacro(GradientZArrayName);
  vtkGetCharFromStdStringMacro(GradientZArrayName);
  /// Distance from the isocentre (m) for dB/dt (seed eq (14): 0.5), and a second one reported.
  vtkSetMacro(Distance, double);
  vtkGetMacro(Distance, double);
  vtkSetMacro(PatientRadius, double);
  vtkGetMacro(PatientRadius, double);

protected:
  vtkMRNavDbDtCalculator() = default;
  ~vtkMRNavDbDtCalculator() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string TimeArrayName = "Time";
  std::string GradientArrayName = "Gradient";
  std::string GradientXArrayName = "GradientX", GradientYArrayName = "GradientY",
              GradientZArrayName = "GradientZ";
  double Distance = 0.5;
  double PatientRadius = 0.25;

private:
  vtkMRNavDbDtCalculator(const vtkMRNavDbDtCalculator&) = delete;
  void operator=(const vtkMRNavDbDtCalculator&) = delete;
};

#endif

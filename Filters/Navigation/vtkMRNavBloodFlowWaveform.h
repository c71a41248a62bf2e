// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMRNavBloodFlowWaveform
 * @brief Source of a blood flow rate waveform: a table Time (s), FlowRate (ml/s).
 *
 * Presets: Steady (constant MeanFlowRate, 1 ml/s as in the seed), Normal (an arterial cycle,
 * 70 bpm), Tachycardia (130 bpm: diastole shortened more than systole), Table (a two-column
 * file such as openBF's inlets). The pulsatile shapes are built in mrnav::MakeFlowWaveform
 * (sources there). Field data: Period (s, the cycle the simulator repeats), HeartRate (bpm).
 */
#ifndef vtkMRNavBloodFlowWaveform_h
#define vtkMRNavBloodFlowWaveform_h

#include "MRNavNavigationModule.h"
#include "vtkTableAlgorithm.h"

#include <string>

class MRNAVNAVIGATION_EXPORT vtkMRNavBloodFlowWaveform : public vtkTableAlgorithm
{
public:
  static vtkMRNavBloodFlowWaveform* New();
  vtkTypeMacro(vtkMRNavBloodFlowWaveform, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Presets
  {
    STEADY = 0,
    NORMAL = 1,
    TACHYCARDIA = 2,
    TABLE = 3
  };

  vtkSetClampMacro(Preset, int, STEADY, TABLE);
  vtkGetMacro(Preset, int);
  /// Heart rate (bpm) of the Normal and Tachycardia shapes; 0 takes the preset's (70, 130).
  vtkSetMacro(HeartRate, double);
  vtkGetMacro(HeartRate, double);
  /// Mean flow (ml/s) over a cycle; Steady is this constant.
  vtkSetMacro(MeanFlowRate, double);
  vtkGetMacro(MeanFlowRate, double);
  /// Length of the table (s) and its sample spacing (s); not used by Table.
  vtkSetMacro(Duration, double);
  vtkGetMacro(Duration, double);
  vtkSetMacro(SampleInterval, double);
  vtkGetMacro(SampleInterval, double);
  /// Table: the file and the unit of its flow column (0 ml/s, 1 m3/s, 2 l/min).
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  vtkSetClampMacro(FlowUnit, int, 0, 2);
  vtkGetMacro(FlowUnit, int);

  /// The heart rate in use (bpm): HeartRate, or the preset's own when it is 0; 0 for Steady and Table.
  double GetEffectiveHeartRate() const;

protected:
  vtkMRNavBloodFlowWaveform();
  ~vtkMRNavBloodFlowWaveform() override = default;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Preset = STEADY;
  double HeartRate = 0.0;
  double MeanFlowRate = 1.0;
  double Duration = 5.0;
  double SampleInterval = 0.005;
  std::string FileName;
  int FlowUnit = 0;

private:
  vtkMRNavBloodFlowWaveform(const vtkMRNavBloodFlowWaveform&) = delete;
  void operator=(const vtkMRNavBloodFlowWaveform&) = delete;
};

#endif

// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMRNavFlowWaveformReader
 * @brief Reads a blood flow waveform from a two-column text table (time, flow).
 *
 * The format of openBF's inlet files (.dat): one sample per line, time (s) then flow,
 * separated by blanks, a comma or a semicolon; '#' starts a comment line. FlowUnit says what
 * the second column is in (openBF writes m³/s). Output: a vtkTable with the columns Time (s)
 * and FlowRate (ml/s). Parsing lives in the VTK-free mrnav::ReadFlowWaveform.
 */
#ifndef vtkMRNavFlowWaveformReader_h
#define vtkMRNavFlowWaveformReader_h

#include "MRNavReadersModule.h"
#include "vtkTableAlgorithm.h"

#include <string>

class MRNAVREADERS_EXPORT vtkMRNavFlowWaveformReader : public vtkTableAlgorithm
{
public:
  static vtkMRNavFlowWaveformReader* New();
  vtkTypeMacro(vtkMRNavFlowWaveformReader, vtkTableAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FlowUnits
  {
    MILLILITRES_PER_SECOND = 0,
    CUBIC_METRES_PER_SECOND = 1,
    LITRES_PER_MINUTE = 2
  };

  ///@{
  /// The text file to read.
  vtkSetStdStringFromCharMacro(FileName);
  vtkGetCharFromStdStringMacro(FileName);
  ///@}

  ///@{
  /// Unit of the file's second column; the output FlowRate is always in ml/s.
  vtkSetClampMacro(FlowUnit, int, MILLILITRES_PER_SECOND, LITRES_PER_MINUTE);
  vtkGetMacro(FlowUnit, int);
  ///@}

protected:
  vtkMRNavFlowWaveformReader();
  ~vtkMRNavFlowWaveformReader() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string FileName;
  int FlowUnit = MILLILITRES_PER_SECOND;

private:
  vtkMRNavFlowWaveformReader(const vtkMRNavFlowWaveformReader&) = delete;
  void operator=(const vtkMRNavFlowWaveformReader&) = delete;
};

#endif

// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMRNavNavigationPredictor
 * @brief Predicts, per vessel path, whether and how well the default controller navigates it,
 * from the path's features and the conditions, in microseconds where a simulation takes
 * milliseconds (the seed paper's future work).
 *
 * Input 0 (Path): lines in mm with a lumen radius point array (selected, or Radius /
 * MaximumInscribedSphereRadius) and, if present, Curvature (1/mm): CenterlinePCHIP's or
 * CenterlineBranches' output. Input 1 (Flow, optional): the simulator's flow table. The
 * conditions are the MRbot Navigation Simulator's properties (this class is one).
 *
 * Output: the lines, with cell data per line: CleanArrivalProbability, PredictedTimeToTarget (s)
 * and PredictedRMSError (mm), each with a Range (low, high: the prediction divided and multiplied
 * by its spread model's factor), CleanArrivalContributions (XGBoost's contribution of each
 * feature, and the bias, to the log-odds of a clean arrival: what limits the path) and
 * NavigationFeatures (the inputs, named per component). Conditions or path features (length,
 * curvature, torsion, lumen) outside the model's training ranges are refused with an error
 * naming them, and the output then holds only the field data
 * OutsideTrainingRanges (the sentence) and OutsideTrainingRangesBy (the largest excess as a
 * share of its range). The model is mrnav::NavigationPredictor.
 */
#ifndef vtkMRNavNavigationPredictor_h
#define vtkMRNavNavigationPredictor_h

#include "MRNavNavigationModule.h"
#include "vtkMRNavMRbotNavigationSimulator.h"

#include <string>

class MRNAVNAVIGATION_EXPORT vtkMRNavNavigationPredictor : public vtkMRNavMRbotNavigationSimulator
{
public:
  static vtkMRNavNavigationPredictor* New();
  vtkTypeMacro(vtkMRNavNavigationPredictor, vtkMRNavMRbotNavigationSimulator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The folder of a model written by train_predictor.py; empty (default): the bundled model.
  vtkSetStdStringFromCharMacro(ModelDirectory);
  vtkGetCharFromStdStringMacro(ModelDirectory);

  /// The bundled model's folder: NavigationPredictor beside this library when installed, else
  /// the source tree's Data/NavigationPredictor.
  static std::string BundledModelDirectory();

protected:
  vtkMRNavNavigationPredictor();
  ~vtkMRNavNavigationPredictor() override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  std::string ModelDirectory;

private:
  vtkMRNavNavigationPredictor(const vtkMRNavNavigationPredictor&) = delete;
  void operator=(const vtkMRNavNavigationPredictor&) = delete;
};

#endif

// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavNavigationPredictor.h"

#include "NavigationFeatures.h"
#include "NavigationPredictor.h"
#include "mrnavEmptyPiece.h"
#include "mrnavFieldData.h"
#include "mrnavNavigationInput.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkIdList.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <dlfcn.h>
#include <fstream>
#include <vector>

vtkStandardNewMacro(vtkMRNavNavigationPredictor);

vtkMRNavNavigationPredictor::vtkMRNavNavigationPredictor()
{
  this->SetNumberOfOutputPorts(1);
}

vtkMRNavNavigationPredictor::~vtkMRNavNavigationPredictor() = default;

std::string vtkMRNavNavigationPredictor::BundledModelDirectory()
{
  Dl_info info;
  if (dladdr(reinterpret_cast<void*>(&vtkMRNavNavigationPredictor::BundledModelDirectory), &info) &&
    info.dli_fname)
  {
    std::string library = info.dli_fname;
    const std::string installed = library.substr(0, library.find_last_of('/') + 1) + "NavigationPredictor";
    if (std::ifstream(installed + "/CleanArrival.json").good())
    {
      return installed;
    }
  }
  return MRNAV_PREDICTOR_SOURCE_DIR;
}

int vtkMRNavNavigationPredictor::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPolyData");
  return 1;
}

int vtkMRNavNavigationPredictor::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  return 1; // a prediction per line: no time steps
}

namespace
{
// The lines (and their points), each with its prediction and the features it was made from.
void WritePredictions(vtkPolyData* output, vtkPolyData* input,
  const std::vector<std::vector<double>>& features,
  const std::vector<mrnav::NavigationPrediction>& predictions)
{
  const vtkIdType lines = input->GetNumberOfLines();
  output->SetPoints(input->GetPoints());
  output->GetPointData()->PassData(input->GetPointData());
  vtkNew<vtkCellArray> cells;
  vtkNew<vtkIdList> ids;
  for (vtkIdType line = 0; line < lines; ++line)
  {
    input->GetLines()->GetCellAtId(line, ids);
    cells->InsertNextCell(ids);
  }
  output->SetLines(cells);
  const std::vector<std::string>& names = mrnav::NavigationFeatureNames();
  auto add = [&](const char* name, int components) -> vtkDoubleArray*
  {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfComponents(components);
    a->SetNumberOfTuples(lines);
    output->GetCellData()->AddArray(a);
    return a;
  };
  vtkDoubleArray* probability = add("CleanArrivalProbability", 1);
  vtkDoubleArray* time = add("PredictedTimeToTarget", 1);
  vtkDoubleArray* timeRange = add("PredictedTimeToTargetRange", 2);
  vtkDoubleArray* rms = add("PredictedRMSError", 1);
  vtkDoubleArray* rmsRange = add("PredictedRMSErrorRange", 2);
  vtkDoubleArray* contributions = add("CleanArrivalContributions", static_cast<int>(names.size() + 1));
  vtkDoubleArray* inputs = add("NavigationFeatures", static_cast<int>(names.size()));
  for (std::size_t k = 0; k < names.size(); ++k)
  {
    contributions->SetComponentName(k, names[k].c_str());
    inputs->SetComponentName(k, names[k].c_str());
  }
  contributions->SetComponentName(names.size(), "Bias");
  vtkNew<vtkStringArray> limit;
  limit->SetName("LimitedMostBy");
  limit->SetNumberOfValues(lines);
  output->GetCellData()->AddArray(limit);
  for (vtkIdType line = 0; line < lines; ++line)
  {
    const mrnav::NavigationPrediction& p = predictions[line];
    probability->SetValue(line, p.CleanArrivalProbability);
    time->SetValue(line, p.TimeToTarget);
    timeRange->SetTuple2(line, p.TimeToTarget / p.TimeToTargetSpread, p.TimeToTarget * p.TimeToTargetSpread);
    rms->SetValue(line, p.RMSError);
    rmsRange->SetTuple2(line, p.RMSError / p.RMSErrorSpread, p.RMSError * p.RMSErrorSpread);
    contributions->SetTypedTuple(line, p.Contributions.data());
    limit->SetValue(line, p.LimitedMostBy);
    inputs->SetTypedTuple(line, features[line].data());
  }
}
} // namespace

int vtkMRNavNavigationPredictor::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkTable* flowTable = vtkTable::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (mrnav::EmptyPieceOfMany(outputVector, input))
  {
    return 1; // another process holds the lines
  }
  const vtkIdType lines = input ? input->GetNumberOfLines() : 0;
  std::vector<std::vector<double>> features;
  std::vector<mrnav::NavigationPrediction> predictions;
  const std::string directory = this->ModelDirectory.empty() ? BundledModelDirectory() : this->ModelDirectory;
  try
  {
    // Loaded for each update (about 40 ms, shared by all its lines) and freed with it: boosters
    // kept in the filter would be freed at exit after XGBoost's own statics, which aborts the
    // process (pvpython ending on SystemExit with a predictor in the pipeline did).
    const mrnav::NavigationPredictor model(directory);
    const mrnav::PeriodicFlow flow = mrnav::ReadFlow(flowTable, this->MeanFlowRate);
    mrnav::NavigationOptions o;
    this->FillNavigationOptions(o);
    const std::string untrained = mrnav::UntrainedOptions(o);
    if (!untrained.empty())
    {
      mrnav::AddFieldText(output->GetFieldData(), "OutsideTrainingRanges", untrained);
      throw std::invalid_argument(untrained + ": set it back, or retrain with it varied.");
    }
    for (vtkIdType line = 0; line < std::max<vtkIdType>(lines, 1); ++line)
    {
      const mrnav::NavigationPath path = mrnav::ReadNavigationPath(this, input, static_cast<int>(line));
      // The path alone first: one outside the training is refused as such, before the options'
      // checks that it may fail too (no trained sphere fits a 0.1 mm lumen).
      double excess = 0.0;
      std::string outside = model.OutsideTrainingRanges(path, &excess);
      if (outside.empty())
      {
        features.push_back(mrnav::NavigationFeatures(path, flow, o));
        outside = model.OutsideTrainingRanges(features.back(), &excess);
      }
      if (!outside.empty())
      {
        mrnav::AddFieldText(output->GetFieldData(), "OutsideTrainingRanges", outside);
        mrnav::AddFieldValue(output->GetFieldData(), "OutsideTrainingRangesBy", excess);
        throw std::invalid_argument("line " + std::to_string(line) + ": " + outside +
          "; the model would extrapolate. Bring the conditions and the path inside, simulate it with the "
          "MRbot Navigation Simulator, or retrain over wider ranges (scripts/train-predictor.sh).");
      }
      this->UpdateProgress(0.9 * (line + 1) / std::max<vtkIdType>(lines, 1));
    }
    predictions = model.Predict(features);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("NavigationPredictor: " << e.what());
    return 1;
  }

  WritePredictions(output, input, features, predictions);
  mrnav::AddFieldText(output->GetFieldData(), "ModelDirectory", directory);
  this->UpdateProgress(1.0);
  return 1;
}

void vtkMRNavNavigationPredictor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ModelDirectory: " << this->ModelDirectory << "\n";
}

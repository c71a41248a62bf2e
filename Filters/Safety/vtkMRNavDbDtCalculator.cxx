// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavDbDtCalculator.h"

#include "GradientSafety.h"
#include "mrnavFieldData.h"
#include "mrnavNewArray.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkSignedCharArray.h"
#include "vtkSmartPointer.h"
#include "vtkTable.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

vtkStandardNewMacro(vtkMRNavDbDtCalculator);

namespace
{
template <class ArrayT>
vtkSmartPointer<ArrayT> Column(vtkTable* table, const char* name, int components, vtkIdType rows)
{
  auto array = mrnav::NewArray<ArrayT>(name, components, rows);
  table->AddColumn(array);
  return array;
}

vtkDataArray* Find(
  vtkTable* table, const std::string& name, int components, const char* role, const char* orElse = "")
{
  vtkDataArray* array = vtkDataArray::SafeDownCast(table->GetColumnByName(name.c_str()));
  if (!array)
  {
    throw std::invalid_argument(std::string("the input has no column '") + name + "' for the " + role +
      "; name the right column in the filter's properties" + orElse + ".");
  }
  if (array->GetNumberOfComponents() != components)
  {
    throw std::invalid_argument(std::string("the ") + role + " column '" + name + "' has " +
      std::to_string(array->GetNumberOfComponents()) + " components; it needs " + std::to_string(components) +
      ".");
  }
  return array;
}
} // namespace

namespace
{
// The dB/dt of each ramp of the waveform (`n` times, gradients in mT/m) as the output's rows,
// and its peaks, margins and compliance as field data; throws std::invalid_argument for a
// waveform the analysis refuses.
void WriteAnalysis(vtkTable* output, const double* time, const double* gradient, vtkIdType n, double distance,
  double patientRadius)
{
  const vtkIdType rows = n > 0 ? n - 1 : 0;
  vtkNew<vtkTable> result;
  auto start = Column<vtkDoubleArray>(result, "Time", 1, rows);
  auto slew = Column<vtkDoubleArray>(result, "SlewRate", 3, rows);
  auto dbdt = Column<vtkDoubleArray>(result, "DbDt", 3, rows);
  auto magnitude = Column<vtkDoubleArray>(result, "DbDtMagnitude", 1, rows);
  auto patient = Column<vtkDoubleArray>(result, "DbDtAtPatient", 1, rows);
  auto ramp = Column<vtkDoubleArray>(result, "RampDuration", 1, rows);
  auto normal = Column<vtkDoubleArray>(result, "LimitNormal", 1, rows);
  auto first = Column<vtkDoubleArray>(result, "LimitFirstLevel", 1, rows);
  auto cardiac = Column<vtkDoubleArray>(result, "LimitCardiac", 1, rows);
  auto okNormal = Column<vtkSignedCharArray>(result, "CompliantNormal", 1, rows);
  auto okFirst = Column<vtkSignedCharArray>(result, "CompliantFirstLevel", 1, rows);
  mrnav::DbDtOptions options;
  options.Distance = distance;
  options.PatientRadius = patientRadius;
  options.GradientScale = 1e-3;    // mT/m in, T/m inside
  options.RampDurationScale = 1e3; // ms out
  mrnav::DbDtArrays out;
  out.SlewRate = slew->GetPointer(0);
  out.DbDt = dbdt->GetPointer(0);
  out.DbDtMagnitude = magnitude->GetPointer(0);
  out.DbDtAtPatient = patient->GetPointer(0);
  out.RampDuration = ramp->GetPointer(0);
  out.LimitNormal = normal->GetPointer(0);
  out.LimitFirstLevel = first->GetPointer(0);
  out.LimitCardiac = cardiac->GetPointer(0);
  out.CompliantNormal = okNormal->GetPointer(0);
  out.CompliantFirstLevel = okFirst->GetPointer(0);
  const mrnav::DbDtSummary summary =
    mrnav::AnalyzeDbDt(time, gradient, static_cast<std::size_t>(n), options, out);
  std::copy(time, time + rows, start->GetPointer(0));
  output->ShallowCopy(result);

  vtkFieldData* fd = output->GetFieldData();
  auto add = [fd](const char* name, double value) { mrnav::AddFieldValue(fd, name, value); };
  add("PeakDbDt", summary.PeakDbDt);
  add("PeakDbDtAtPatient", summary.PeakDbDtAtPatient);
  add("PeakSlewRate", summary.PeakSlewRate);
  add("WorstMarginNormal", summary.WorstMarginNormal);
  add("WorstMarginFirstLevel", summary.WorstMarginFirstLevel);
  add("WorstRampTime", summary.WorstTime);
  add("CompliantNormal", summary.CompliantNormal ? 1 : 0);
  add("CompliantFirstLevel", summary.CompliantFirstLevel ? 1 : 0);
  add("Ramps", static_cast<double>(summary.Ramps));
  add("Distance", distance);
}
} // namespace

int vtkMRNavDbDtCalculator::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* input = vtkTable::GetData(inputVector[0], 0);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  output->Initialize();
  // The waveform as contiguous doubles: the input's own buffers when they already are.
  std::vector<double> timeCopy, gradientCopy;
  const double* time = nullptr;
  const double* gradient = nullptr;
  vtkIdType n = 0;
  try
  {
    if (!input)
    {
      throw std::invalid_argument(
        "connect a table of time and gradient (e.g. the simulator's GradientWaveform).");
    }
    vtkDataArray* t = Find(input, this->TimeArrayName, 1, "time (s)");
    n = t->GetNumberOfTuples();
    if (auto* d = vtkDoubleArray::SafeDownCast(t))
    {
      time = d->GetPointer(0);
    }
    else
    {
      timeCopy.resize(n);
      for (vtkIdType i = 0; i < n; ++i)
      {
        timeCopy[i] = t->GetComponent(i, 0);
      }
      time = timeCopy.data();
    }
    // Empty or None (typed in pvpython): the three single columns.
    const bool columns = this->GradientArrayName.empty() || this->GradientArrayName == "None";
    vtkDataArray* g = columns ? nullptr
                              : Find(input, this->GradientArrayName, 3, "gradient (mT/m)",
                                  ", or set Gradient Array Name to None for three single columns");
    if (auto* d = vtkDoubleArray::SafeDownCast(g))
    {
      gradient = d->GetPointer(0);
    }
    else
    {
      gradientCopy.resize(3 * n);
      const std::string* names[] = { &this->GradientXArrayName, &this->GradientYArrayName,
        &this->GradientZArrayName };
      for (int c = 0; c < 3; ++c)
      {
        vtkDataArray* column = g ? g : Find(input, *names[c], 1, "gradient (mT/m)");
        for (vtkIdType i = 0; i < n; ++i)
        {
          gradientCopy[3 * i + c] = column->GetComponent(i, g ? c : 0);
        }
      }
      gradient = gradientCopy.data();
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("DbDtCalculator: " << e.what());
    return 1;
  }

  try
  {
    WriteAnalysis(output, time, gradient, n, this->Distance, this->PatientRadius);
  }
  catch (const std::exception& e)
  {
    output->Initialize();
    vtkErrorMacro("DbDtCalculator: " << e.what());
  }
  return 1;
}

void vtkMRNavDbDtCalculator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TimeArrayName: " << this->TimeArrayName << "\n"
     << indent << "GradientArrayName: " << this->GradientArrayName << "\n"
     << indent << "Distance: " << this->Distance << " m\n"
     << indent << "PatientRadius: " << this->PatientRadius << " m\n";
}

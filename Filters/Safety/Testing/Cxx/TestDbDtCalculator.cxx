// SPDX-License-Identifier: BSD-3-Clause
// The dB/dt calculator through VTK: units, columns, field data, and one error per bad input.
#include "MRNavTesting.h"
#include "vtkMRNavDbDtCalculator.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkTable.h"

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace
{
// A table Time (s) and Gradient (mT/m, x only) or three columns.
vtkSmartPointer<vtkTable> Waveform(
  const std::vector<double>& t, const std::vector<double>& gx, bool columns = false)
{
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> time, gradient, x, y, z;
  time->SetName("Time");
  gradient->SetName("Gradient");
  gradient->SetNumberOfComponents(3);
  x->SetName("GradientX");
  y->SetName("GradientY");
  z->SetName("GradientZ");
  for (std::size_t i = 0; i < t.size(); ++i)
  {
    time->InsertNextValue(t[i]);
    gradient->InsertNextTuple3(gx[i], 0.0, 0.0);
    x->InsertNextValue(gx[i]);
    y->InsertNextValue(0.0);
    z->InsertNextValue(0.0);
  }
  table->AddColumn(time);
  if (columns)
  {
    table->AddColumn(x);
    table->AddColumn(y);
    table->AddColumn(z);
  }
  else
  {
    table->AddColumn(gradient);
  }
  return table;
}

double Field(vtkTable* t, const char* name)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(t->GetFieldData()->GetAbstractArray(name));
  return a ? a->GetTuple1(0) : NAN;
}

void ExpectError(const char* label, vtkTable* input, const std::string& fragment, double distance = 0.5)
{
  vtkNew<vtkMRNavDbDtCalculator> f;
  vtkNew<MRNavErrorCounter> errors;
  f->AddObserver(vtkCommand::ErrorEvent, errors);
  f->SetInputData(input);
  f->SetDistance(distance);
  f->Update();
  MRNavCheck(errors->Count == 1 && errors->Message.find(fragment) != std::string::npos &&
      f->GetOutput()->GetNumberOfRows() == 0,
    std::string(label) + ": one error with '" + fragment + "', got " + std::to_string(errors->Count) + " '" +
      errors->Message + "'");
}
} // namespace

int TestDbDtCalculator(int, char*[])
{
  // 40 mT/m in 0.2 ms at 0.5 m: 100 T/s against a 44.8 T/s normal-mode limit.
  vtkNew<vtkMRNavDbDtCalculator> f;
  f->SetInputData(Waveform({ 0.0, 1e-3, 1.2e-3, 5e-3 }, { 0.0, 0.0, 40.0, 40.0 }));
  f->Update();
  vtkTable* out = f->GetOutput();
  vtkDataArray* dbdt = vtkDataArray::SafeDownCast(out->GetColumnByName("DbDt"));
  vtkDataArray* ramp = vtkDataArray::SafeDownCast(out->GetColumnByName("RampDuration"));
  vtkDataArray* limit = vtkDataArray::SafeDownCast(out->GetColumnByName("LimitNormal"));
  vtkDataArray* ok = vtkDataArray::SafeDownCast(out->GetColumnByName("CompliantNormal"));
  MRNavCheck(
    out->GetNumberOfRows() == 3 && dbdt && ramp && limit && ok, "one row per interval with the columns");
  if (dbdt && ramp && limit && ok)
  {
    MRNavCheck(std::abs(dbdt->GetComponent(1, 0) - 100.0) < 1e-9, "100 T/s");
    MRNavCheck(std::abs(ramp->GetTuple1(1) - 0.2) < 1e-9, "ramp of 0.2 ms");
    MRNavCheck(std::abs(limit->GetTuple1(1) - 44.8) < 1e-9, "limit 44.8 T/s");
    MRNavCheck(ok->GetTuple1(1) == 0 && ok->GetTuple1(0) == 1, "the ramp fails, the plateau passes");
  }
  MRNavCheck(
    Field(out, "CompliantNormal") == 0 && std::abs(Field(out, "PeakDbDt") - 100.0) < 1e-9, "field data");
  MRNavCheck(std::abs(Field(out, "WorstRampTime") - 1e-3) < 1e-12, "the worst ramp starts at 1 ms");

  // The same step over 1 ms, from three columns: 20 T/s, passes.
  f->SetInputData(Waveform({ 0.0, 1e-3, 2e-3 }, { 0.0, 40.0, 40.0 }, true));
  f->SetGradientArrayName("");
  f->Update();
  MRNavCheck(Field(f->GetOutput(), "CompliantNormal") == 1 &&
      std::abs(Field(f->GetOutput(), "PeakDbDt") - 20.0) < 1e-9,
    "1 ms step: 20 T/s, compliant");

  ExpectError("no time column", vtkNew<vtkTable>(), "no column 'Time'");
  ExpectError("single sample", Waveform({ 0.0 }, { 1.0 }), "1 sample(s)");
  ExpectError("non-increasing time", Waveform({ 0.0, 1.0, 0.5 }, { 0.0, 1.0, 2.0 }), "does not increase");
  ExpectError("NaN", Waveform({ 0.0, 1.0 }, { 0.0, NAN }), "NaN");
  ExpectError("zero distance", Waveform({ 0.0, 1.0 }, { 0.0, 1.0 }), "Distance and PatientRadius", 0.0);
  return MRNavFailures() ? EXIT_FAILURE : EXIT_SUCCESS;
}

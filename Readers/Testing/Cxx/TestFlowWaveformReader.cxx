// SPDX-License-Identifier: BSD-3-Clause
// The waveform reader: units, columns, and one clear error for a missing or bad file.
#include "vtkMRNavFlowWaveformReader.h"

#include "MRNavTesting.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkTable.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
std::string WriteFile(const std::string& name, const std::string& text)
{
  const std::string path = std::string(std::getenv("TMPDIR") ? std::getenv("TMPDIR") : "/tmp") + "/" + name;
  std::ofstream(path) << text;
  return path;
}
} // namespace

int TestFlowWaveformReader(int, char*[])
{
  // openBF's layout: time (s) and flow (m3/s), blank-separated.
  const std::string good =
    WriteFile("mrnav-waveform.dat", "# t Q\n0.0 4.5e-06\n0.5, 1.0e-05\n\n1.0\t5e-06\n");
  vtkNew<vtkMRNavFlowWaveformReader> reader;
  reader->SetFileName(good.c_str());
  reader->SetFlowUnit(vtkMRNavFlowWaveformReader::CUBIC_METRES_PER_SECOND);
  reader->Update();
  vtkTable* table = reader->GetOutput();
  vtkDataArray* time = vtkDataArray::SafeDownCast(table->GetColumnByName("Time"));
  vtkDataArray* flow = vtkDataArray::SafeDownCast(table->GetColumnByName("FlowRate"));
  MRNavCheck(time && flow && table->GetNumberOfRows() == 3, "three rows of Time and FlowRate");
  if (time && flow)
  {
    MRNavCheck(time->GetTuple1(1) == 0.5, "time in s");
    MRNavCheck(std::abs(flow->GetTuple1(0) - 4.5) < 1e-12, "m3/s read as ml/s");
    MRNavCheck(std::abs(flow->GetTuple1(1) - 10.0) < 1e-12, "comma separator");
  }
  reader->SetFlowUnit(vtkMRNavFlowWaveformReader::LITRES_PER_MINUTE);
  reader->Update();
  flow = vtkDataArray::SafeDownCast(reader->GetOutput()->GetColumnByName("FlowRate"));
  MRNavCheck(flow && std::abs(flow->GetTuple1(1) - 1e-5 * 1000.0 / 60.0) < 1e-15, "l/min read as ml/s");

  struct Bad
  {
    const char* label;
    std::string path;
    const char* fragment;
  };
  const Bad cases[] = {
    { "missing", "/nonexistent/mrnav.dat", "does not exist" },
    { "one column", WriteFile("mrnav-one.dat", "0 1\n1\n"), "line 2: found 1 columns" },
    { "text", WriteFile("mrnav-text.dat", "0 1\n1 abc\n"), "'abc' is not a number" },
    { "decreasing", WriteFile("mrnav-down.dat", "0 1\n1 2\n0.5 3\n"), "does not increase" },
    { "nan", WriteFile("mrnav-nan.dat", "0 1\n1 nan\n"), "NaN or infinite" },
    { "single", WriteFile("mrnav-single.dat", "0 1\n"), "needs at least two" },
    { "empty", WriteFile("mrnav-empty.dat", ""), "needs at least two" },
  };
  for (const Bad& bad : cases)
  {
    vtkNew<vtkMRNavFlowWaveformReader> r;
    vtkNew<MRNavErrorCounter> errors;
    r->AddObserver(vtkCommand::ErrorEvent, errors);
    r->SetFileName(bad.path.c_str());
    r->Update();
    const bool ok = errors->Count == 1 && errors->Message.find(bad.fragment) != std::string::npos &&
      r->GetOutput()->GetNumberOfColumns() == 0;
    if (!ok)
    {
      std::cerr << bad.label << ": expected one error with '" << bad.fragment << "', got " << errors->Count
                << " '" << errors->Message << "'\n";
      ++MRNavFailures();
    }
  }
  for (const char* name : { "waveform", "one", "text", "down", "nan", "single", "empty" })
  {
    std::remove(WriteFile(std::string("mrnav-") + name + ".dat", "").c_str());
  }
  return MRNavFailures() ? EXIT_FAILURE : EXIT_SUCCESS;
}

// SPDX-License-Identifier: BSD-3-Clause
// The navigation filters through VTK: units at the wrapper, ports, time, field data, and one
// clear error with empty outputs for each bad input.
#include "MRNavTesting.h"
#include "vtkMRNavBloodFlowWaveform.h"
#include "vtkMRNavMRbotNavigationSimulator.h"
#include "vtkMRNavNavigabilityMap.h"
#include "vtkMRNavVirtualFixtureTube.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <string>

namespace
{
// A straight vessel along x, points every mm, lumen radius (mm) in "Radius" (or no array).
vtkSmartPointer<vtkPolyData> Vessel(double length, double radius, bool withRadius = true)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> line;
  vtkNew<vtkDoubleArray> r;
  r->SetName("Radius");
  const int n = std::max(2, static_cast<int>(length) + 1); // zero length: two equal points
  line->InsertNextCell(n);
  for (int i = 0; i < n; ++i)
  {
    line->InsertCellPoint(points->InsertNextPoint(i * length / (n - 1), 0.0, 0.0));
    r->InsertNextValue(radius);
  }
  data->SetPoints(points);
  data->SetLines(line);
  if (withRadius)
  {
    data->GetPointData()->AddArray(r);
  }
  return data;
}

double Field(vtkFieldData* fd, const char* name)
{
  vtkDataArray* a = vtkDataArray::SafeDownCast(fd->GetAbstractArray(name));
  return a && a->GetNumberOfTuples() ? a->GetTuple1(0) : NAN;
}

std::string Text(vtkFieldData* fd, const char* name)
{
  vtkStringArray* a = vtkStringArray::SafeDownCast(fd->GetAbstractArray(name));
  return a && a->GetNumberOfValues() ? a->GetValue(0) : "";
}

void TestWaveformSource()
{
  vtkNew<vtkMRNavBloodFlowWaveform> w;
  w->SetPreset(vtkMRNavBloodFlowWaveform::TACHYCARDIA);
  w->SetMeanFlowRate(6.5);
  w->SetDuration(2.0);
  w->SetSampleInterval(0.001);
  w->Update();
  vtkTable* t = w->GetOutput();
  MRNavCheck(t->GetNumberOfRows() == 2001, "waveform rows at 1 ms over 2 s");
  MRNavCheck(
    std::abs(Field(t->GetFieldData(), "Period") - 60.0 / 130.0) < 1e-12, "tachycardia period 60/130 s");
  MRNavCheck(Field(t->GetFieldData(), "HeartRate") == 130.0, "HeartRate 0 takes the preset's 130 bpm");
  vtkDataArray* q = vtkDataArray::SafeDownCast(t->GetColumnByName("FlowRate"));
  MRNavCheck(q && q->GetRange()[1] > 1.8 * 6.5, "systolic peak about twice the mean");

  vtkNew<MRNavErrorCounter> errors;
  w->AddObserver(vtkCommand::ErrorEvent, errors);
  w->SetPreset(vtkMRNavBloodFlowWaveform::TABLE);
  w->SetFileName("/nonexistent/inlet.dat");
  w->Update();
  MRNavCheck(errors->Count == 1 && errors->Message.find("does not exist") != std::string::npos &&
      w->GetOutput()->GetNumberOfRows() == 0,
    "Table without a file: one error, empty table (" + errors->Message + ")");
}

void TestOpenLoopTerminalVelocityThroughVTK()
{
  // Stokes, plug flow, no gravity, 10 mT/m along x: v = u + V M G / (6 pi mu R) in mm/s.
  vtkNew<vtkMRNavMRbotNavigationSimulator> sim;
  sim->SetInputData(0, Vessel(300, 5.0));
  sim->SetControllerMode(vtkMRNavMRbotNavigationSimulator::OPEN_LOOP);
  sim->SetConstantGradient(10.0, 0.0, 0.0);
  sim->SetGravity(0.0, 0.0, 0.0);
  sim->SetDragModel(vtkMRNavSphereModel::STOKES);
  sim->SetFlowProfile(vtkMRNavSphereModel::PLUG);
  sim->SetMaxTime(1.0);
  sim->Update();
  vtkPolyData* path = sim->GetOutput(0);
  const double pi = 3.14159265358979323846;
  const double volume = 4.0 / 3.0 * pi * std::pow(0.3e-3, 3);
  const double expected =
    // permendur's saturation magnetisation, mu0 M = 2.45 T
    1e3 * (1e-6 / (pi * 25e-6) + volume * 1.9496e6 * 0.010 / (6 * pi * 3.5e-3 * 0.3e-3));
  vtkDataArray* v = path->GetPointData()->GetArray("Velocity");
  MRNavCheck(v && std::abs(v->GetComponent(v->GetNumberOfTuples() - 1, 0) / expected - 1.0) < 0.01,
    "terminal velocity through the filter (mm/s)");
  MRNavCheck(Text(path->GetFieldData(), "EndReason") == "MaxTime", "the run ends on MaxTime");
  MRNavCheck(Field(path->GetFieldData(), "Reached") == 0.0, "not reached");
  for (const char* name : { "Time", "Abscissa", "SetpointVelocity", "PositionError", "Gradient",
         "MagneticForce", "DragForce", "FlowVelocity", "Reynolds", "CorridorClearance", "WallContact" })
  {
    MRNavCheck(path->GetPointData()->GetArray(name) != nullptr, std::string("point array ") + name);
  }
  vtkTable* table = vtkTable::SafeDownCast(sim->GetOutputDataObject(1));
  MRNavCheck(
    table && table->GetNumberOfRows() == path->GetNumberOfPoints(), "one table row per trajectory sample");

  // Port 2 follows the requested time.
  sim->UpdateInformation();
  sim->GetOutputInformation(2)->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), 0.5);
  sim->Update(2);
  vtkPolyData* sphere = vtkPolyData::SafeDownCast(sim->GetOutputDataObject(2));
  vtkDataArray* time = sphere->GetPointData()->GetArray("Time");
  MRNavCheck(sphere->GetNumberOfPoints() == 1 && time && std::abs(time->GetTuple1(0) - 0.5) < 1e-9,
    "the sphere at t = 0.5 s");
  vtkInformation* info = sim->GetOutputInformation(2);
  MRNavCheck(info->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), "port 2 announces its time steps");
}

void ExpectOneError(const char* label, const std::function<void(vtkMRNavMRbotNavigationSimulator*)>& setup,
  const std::string& fragment)
{
  vtkNew<vtkMRNavMRbotNavigationSimulator> sim;
  vtkNew<MRNavErrorCounter> errors;
  sim->AddObserver(vtkCommand::ErrorEvent, errors);
  sim->SetInputData(0, Vessel(50, 3.0));
  sim->SetMaxTime(1.0);
  setup(sim);
  sim->Update();
  const bool ok = errors->Count == 1 && errors->Message.find(fragment) != std::string::npos &&
    sim->GetOutput(0)->GetNumberOfPoints() == 0 &&
    vtkTable::SafeDownCast(sim->GetOutputDataObject(1))->GetNumberOfRows() == 0;
  MRNavCheck(ok,
    std::string(label) + ": expected one error with '" + fragment + "', got " +
      std::to_string(errors->Count) + " '" + errors->Message + "'");
}

void TestBadInput()
{
  ExpectOneError(
    "no radius", [](vtkMRNavMRbotNavigationSimulator* s) { s->SetInputData(0, Vessel(50, 3, false)); },
    "no radius array");
  ExpectOneError(
    "sphere too large", [](vtkMRNavMRbotNavigationSimulator* s) { s->SetSphereRadius(4.0); },
    "larger than the lumen");
  ExpectOneError(
    "zero-length path", [](vtkMRNavMRbotNavigationSimulator* s) { s->SetInputData(0, Vessel(0, 3)); },
    "fewer than two distinct points");
  ExpectOneError(
    "zero tracking period", [](vtkMRNavMRbotNavigationSimulator* s) { s->SetTrackingPeriod(0.0); },
    "must be > 0 s");
  ExpectOneError(
    "time step above the tracking period", [](vtkMRNavMRbotNavigationSimulator* s) { s->SetTimeStep(0.5); },
    "TimeStep must not exceed");
  ExpectOneError(
    "no line", [](vtkMRNavMRbotNavigationSimulator* s) { s->SetInputData(0, vtkNew<vtkPolyData>()); },
    "has no line");
  ExpectOneError(
    "bad path index", [](vtkMRNavMRbotNavigationSimulator* s) { s->SetPathIndex(3); }, "PathIndex 3");
}

void TestNavigabilityMap()
{
  vtkNew<vtkMRNavNavigabilityMap> map;
  map->SetInputData(0, Vessel(50, 3.0));
  map->SetMaxGradient(20.0, 20.0, 20.0);
  map->Update();
  vtkPolyData* out = map->GetOutput();
  MRNavCheck(Field(out->GetFieldData(), "Navigable") == 0.0, "20 mT/m with gravity: not navigable");
  MRNavCheck(Field(out->GetFieldData(), "CanLevitate") == 0.0, "20 mT/m cannot levitate");
  vtkDataArray* lift = out->GetPointData()->GetArray("LevitationGradient");
  MRNavCheck(lift && std::abs(lift->GetTuple1(0) - 35.7) < 0.1, "levitation needs 35.7 mT/m");
  map->SetMaxGradient(40.0, 40.0, 40.0);
  map->Update();
  MRNavCheck(Field(map->GetOutput()->GetFieldData(), "CanLevitate") == 1.0, "40 mT/m can levitate");
  MRNavCheck(
    Field(map->GetOutput()->GetFieldData(), "Navigable") == 1.0, "and navigate 1 ml/s in a 3 mm vessel");
  MRNavCheck(Field(map->GetOutput()->GetFieldData(), "SweptLength") == 0.0, "nowhere swept on by the flow");
  // 20 ml/s: faster than 40 mT/m can brake once the weight is held, all along the vessel.
  map->SetMeanFlowRate(20.0);
  map->Update();
  vtkFieldData* fast = map->GetOutput()->GetFieldData();
  MRNavCheck(Field(fast, "Navigable") == 0.0 && Field(fast, "SweptLength") > 0.0 &&
      std::abs(Field(fast, "SweptLength") - Field(fast, "NonNavigableLength")) < 1e-9,
    "at 20 ml/s the flow sweeps the sphere on wherever it is not navigable");
}
void TestVirtualFixtureTube()
{
  // A vessel narrowing from 2 mm to 0.3 mm: the 0.3 mm sphere with 0.1 mm margin fits while the
  // lumen exceeds 0.4 mm.
  vtkSmartPointer<vtkPolyData> vessel = Vessel(20, 2.0);
  vtkDataArray* radius = vessel->GetPointData()->GetArray("Radius");
  for (vtkIdType i = 0; i < radius->GetNumberOfTuples(); ++i)
  {
    radius->SetTuple1(i, 2.0 - 1.7 * i / 20.0);
  }
  vtkNew<vtkMRNavVirtualFixtureTube> tube;
  tube->SetInputData(vessel);
  tube->SampleFunctionOn();
  tube->SetSampleDimensions(16, 8, 8);
  tube->Update();
  vtkPolyData* line = vtkPolyData::SafeDownCast(tube->GetOutputDataObject(1));
  vtkDataArray* corridor = line->GetPointData()->GetArray("CorridorRadius");
  vtkDataArray* fits = line->GetPointData()->GetArray("Fits");
  MRNavCheck(corridor && fits, "CorridorRadius and Fits on the centerline");
  if (corridor && fits)
  {
    for (vtkIdType i = 0; i < corridor->GetNumberOfTuples(); ++i)
    {
      const double lumen = 2.0 - 1.7 * i / 20.0;
      MRNavCheck(
        std::abs(corridor->GetTuple1(i) - (lumen - 0.4)) < 1e-12, "corridor = lumen - sphere - margin");
      MRNavCheck(fits->GetTuple1(i) == (lumen >= 0.4 ? 1 : 0), "Fits marks where the sphere cannot pass");
    }
  }
  vtkPolyData* surface = tube->GetOutput(0);
  MRNavCheck(surface->GetNumberOfPolys() + surface->GetNumberOfStrips() > 0 &&
      surface->GetPointData()->GetArray("Fits"),
    "a corridor surface with Fits");
  double bounds[6];
  surface->GetBounds(bounds);
  MRNavCheck(
    bounds[3] <= 1.6 + 1e-6 && bounds[3] >= 1.5, "the surface's widest radius is the corridor's (1.6 mm)");
  vtkImageData* image = vtkImageData::SafeDownCast(tube->GetOutputDataObject(2));
  MRNavCheck(image && image->GetNumberOfPoints() == 16 * 8 * 8, "the sampled function");

  vtkNew<vtkMRNavVirtualFixtureTube> bad;
  vtkNew<MRNavErrorCounter> errors;
  bad->AddObserver(vtkCommand::ErrorEvent, errors);
  bad->SetInputData(Vessel(20, 2.0, false));
  bad->Update();
  MRNavCheck(errors->Count == 1 && errors->Message.find("no radius array") != std::string::npos &&
      bad->GetOutput(0)->GetNumberOfPoints() == 0,
    "no radius: one error, empty output");
}
} // namespace

int TestNavigationFilters(int, char*[])
{
  TestWaveformSource();
  TestOpenLoopTerminalVelocityThroughVTK();
  TestBadInput();
  TestNavigabilityMap();
  TestVirtualFixtureTube();
  return MRNavFailures() ? EXIT_FAILURE : EXIT_SUCCESS;
}

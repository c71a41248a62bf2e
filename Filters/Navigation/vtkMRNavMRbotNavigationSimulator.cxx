// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavMRbotNavigationSimulator.h"

#include "mrnavEmptyPiece.h"
#include "mrnavFieldData.h"
#include "mrnavNavigationInput.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <cmath>
#include <functional>

vtkStandardNewMacro(vtkMRNavMRbotNavigationSimulator);

namespace
{
using mrnav::NavigationSample;
using mrnav::Vector3;

// One output series: name, components, and how to read it from a sample in output units.
struct Series
{
  const char* Name;
  int Components;
  std::function<Vector3(const NavigationSample&)> Value;
};

const std::vector<Series>& AllSeries()
{
  static const std::vector<Series> series = {
    { "Time", 1, [](const NavigationSample& s) { return Vector3(s.Time, 0, 0); } },
    { "Abscissa", 1, [](const NavigationSample& s) { return Vector3(s.Abscissa * 1e3, 0, 0); } },
    { "Velocity", 3, [](const NavigationSample& s) { return Vector3(s.Velocity * 1e3); } },
    { "SetpointVelocity", 3, [](const NavigationSample& s) { return Vector3(s.SetpointVelocity * 1e3); } },
    { "PositionError", 1, [](const NavigationSample& s) { return Vector3(s.PositionError * 1e3, 0, 0); } },
    { "Gradient", 3, [](const NavigationSample& s) { return Vector3(s.Gradient * 1e3); } },
    { "MagneticForce", 3, [](const NavigationSample& s) { return s.MagneticForce; } },
    { "DragForce", 3, [](const NavigationSample& s) { return s.DragForce; } },
    { "FlowVelocity", 3, [](const NavigationSample& s) { return Vector3(s.FlowVelocity * 1e3); } },
    { "Reynolds", 1, [](const NavigationSample& s) { return Vector3(s.Reynolds, 0, 0); } },
    { "CorridorClearance", 1,
      [](const NavigationSample& s) { return Vector3(s.CorridorClearance * 1e3, 0, 0); } },
    { "WallContact", 1, [](const NavigationSample& s) { return Vector3(s.WallContact ? 1.0 : 0.0, 0, 0); } },
  };
  return series;
}

} // namespace

vtkMRNavMRbotNavigationSimulator::vtkMRNavMRbotNavigationSimulator()
{
  this->SetNumberOfOutputPorts(4);
}

vtkMRNavMRbotNavigationSimulator::~vtkMRNavMRbotNavigationSimulator() = default;

int vtkMRNavMRbotNavigationSimulator::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 1 || port == 3 ? "vtkTable" : "vtkPolyData");
  return 1;
}

int vtkMRNavMRbotNavigationSimulator::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The sphere (port 2) is time-aware: one step per tracking period, up to MaxTime. Port 0
  // carries the same steps so that ParaView's time keeper (which reads port 0) animates it.
  const double period = this->TrackingPeriod > 0.0 ? this->TrackingPeriod : 0.1;
  const std::size_t count = static_cast<std::size_t>(
    std::min(100000.0, std::max(1.0, std::floor(std::max(this->MaxTime, 0.0) / period)) + 1));
  std::vector<double> steps(count);
  for (std::size_t i = 0; i < count; ++i)
  {
    steps[i] = i * period;
  }
  const double range[2] = { 0.0, steps.back() };
  for (int port : { 0, 2 })
  {
    vtkInformation* info = outputVector->GetInformationObject(port);
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), steps.data(), static_cast<int>(count));
    info->Set(vtkStreamingDemandDrivenPipeline::TIME_RANGE(), range, 2);
  }
  return 1;
}

void vtkMRNavMRbotNavigationSimulator::FillNavigationOptions(mrnav::NavigationOptions& o) const
{
  this->FillModelOptions(o);
  o.RampSafety = static_cast<mrnav::SafetyMode>(this->SafetyMode);
  o.SafetyDistance = this->SafetyDistance;
  o.GradientUpdatePeriod = this->GradientUpdatePeriod;
  o.PropulsionDutyCycle = this->PropulsionDutyCycle;
  o.TrackingPeriod = this->TrackingPeriod;
  o.TrackingNoise = this->TrackingNoise * 1e-3;
  o.TrackingLatency = this->TrackingLatency;
  o.NoiseSeed = static_cast<unsigned>(this->NoiseSeed);
  o.Release = static_cast<mrnav::ReleaseTiming>(this->ReleaseTiming);
  o.ReleasePhase = this->ReleasePhase;
  o.Controller = static_cast<mrnav::ControllerMode>(this->ControllerMode);
  o.PredictionHorizon = this->PredictionHorizon;
  o.ConstantGradient =
    Vector3(this->ConstantGradient[0], this->ConstantGradient[1], this->ConstantGradient[2]) * 1e-3;
  o.Kr = this->Kr;
  o.Kp = this->Kp;
  o.Ki = this->Ki;
  o.Kd = this->Kd;
  o.TimeStep = this->TimeStep;
  o.MaxTime = this->MaxTime;
  o.StallTime = this->StallTime;
  o.OutputEvery = this->OutputEvery;
}

bool vtkMRNavMRbotNavigationSimulator::Simulate(vtkInformationVector** inputVector)
{
  vtkPolyData* pathData = vtkPolyData::GetData(inputVector[0], 0);
  vtkTable* flowTable = vtkTable::GetData(inputVector[1], 0);
  vtkMTimeType stamp = std::max(this->GetMTime(), pathData ? pathData->GetMTime() : 0);
  stamp = std::max(stamp, flowTable ? flowTable->GetMTime() : 0);
  if (this->Result && stamp <= this->ResultTime)
  {
    return true; // the animation asks for new times; the navigation itself is unchanged
  }
  this->Result.reset();
  mrnav::NavigationOptions o;
  try
  {
    this->FillNavigationOptions(o);
    const mrnav::NavigationPath path = mrnav::ReadNavigationPath(this, pathData, this->PathIndex);
    const mrnav::PeriodicFlow flow = mrnav::ReadFlow(flowTable, this->MeanFlowRate);
    // ParaView's abort (vtkAlgorithm::AbortExecute) ends the navigation at the next progress step.
    struct Aborted
    {
      double Fraction;
    };
    try
    {
      this->Result = std::make_unique<mrnav::NavigationResult>(mrnav::SimulateNavigation(path, flow, o,
        [this](double f)
        {
          this->UpdateProgress(f);
          if (this->GetAbortExecute())
          {
            throw Aborted{ f };
          }
        }));
    }
    catch (const Aborted& a)
    {
      vtkWarningMacro("MRbotNavigationSimulator: aborted at " << std::lround(100.0 * a.Fraction)
                                                              << " % of MaxTime; the outputs are empty.");
      return false;
    }
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("MRbotNavigationSimulator: " << e.what());
    return false;
  }
  this->ResultTime = stamp;
  if (!this->Result->Reached)
  {
    vtkWarningMacro("The sphere did not reach the end (" << mrnav::EndReasonName(this->Result->Reason)
                                                         << "): " << this->Result->Explanation);
  }
  return true;
}

namespace
{
// Port 0: the trajectory (the seed's red path) with every series as point arrays and the run's
// outcome as field data; port 1: the same series and outcome for line charts.
void WriteTrajectory(vtkPolyData* trajectory, vtkTable* table, const mrnav::NavigationResult& r)
{
  const vtkIdType n = static_cast<vtkIdType>(r.Samples.size());
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const Vector3 p = r.Samples[i].Position * 1e3;
    points->SetPoint(i, p.data());
    line->InsertCellPoint(i);
  }
  trajectory->SetPoints(points);
  trajectory->SetLines(line);
  for (const Series& s : AllSeries())
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(s.Name);
    array->SetNumberOfComponents(s.Components);
    array->SetNumberOfTuples(n);
    for (vtkIdType i = 0; i < n; ++i)
    {
      const Vector3 v = s.Value(r.Samples[i]);
      array->SetTypedTuple(i, v.data());
    }
    trajectory->GetPointData()->AddArray(array);
    table->AddColumn(array); // port 1: the same series for line charts
  }
  vtkFieldData* fd = trajectory->GetFieldData();
  mrnav::AddFieldValue(fd, "Reached", r.Reached ? 1 : 0);
  mrnav::AddFieldText(fd, "EndReason", mrnav::EndReasonName(r.Reason));
  mrnav::AddFieldText(fd, "EndExplanation", r.Explanation);
  mrnav::AddFieldValue(fd, "TimeToTarget", r.TimeToTarget);
  mrnav::AddFieldValue(fd, "RMSError", r.RMSError * 1e3);
  mrnav::AddFieldValue(fd, "MaxError", r.MaxError * 1e3);
  mrnav::AddFieldValue(fd, "WallContacts", r.WallContacts);
  mrnav::AddFieldValue(fd, "CorridorViolations", static_cast<double>(r.Violations.size()));
  vtkNew<vtkDoubleArray> violationTimes, violationPlaces;
  violationTimes->SetName("CorridorViolationTimes");
  violationPlaces->SetName("CorridorViolationAbscissae");
  for (const mrnav::CorridorViolation& v : r.Violations)
  {
    violationTimes->InsertNextValue(v.Time);
    violationPlaces->InsertNextValue(v.Abscissa * 1e3);
  }
  fd->AddArray(violationTimes);
  fd->AddArray(violationPlaces);
  mrnav::AddFieldValue(fd, "PeakGradient", r.PeakGradient * 1e3);
  mrnav::AddFieldValue(fd, "PeakSlewRate", r.PeakSlewRate);
  table->GetFieldData()->ShallowCopy(fd);
}

// Port 3: the gradient waveform's breakpoints, mT/m.
void WriteWaveform(vtkTable* waveform, const mrnav::NavigationResult& r)
{
  vtkNew<vtkDoubleArray> breakTimes, breakGradients;
  breakTimes->SetName("Time");
  breakGradients->SetName("Gradient");
  breakGradients->SetNumberOfComponents(3);
  for (const auto& [t, g] : r.GradientWaveform)
  {
    breakTimes->InsertNextValue(t);
    const Vector3 millitesla = g * 1e3;
    breakGradients->InsertNextTypedTuple(millitesla.data());
  }
  waveform->AddColumn(breakTimes);
  waveform->AddColumn(breakGradients);
}

// Port 2: the sphere at the requested time (the last recorded sample at or before it).
void WriteSphere(vtkPolyData* sphere, const mrnav::NavigationResult& r, double time, double sphereRadius)
{
  const auto after = std::upper_bound(
    r.Samples.begin(), r.Samples.end(), time, [](double t, const NavigationSample& s) { return t < s.Time; });
  const NavigationSample& now = after == r.Samples.begin() ? r.Samples.front() : *(after - 1);
  vtkNew<vtkPoints> centre;
  centre->SetDataTypeToDouble();
  const Vector3 p = now.Position * 1e3;
  centre->InsertNextPoint(p.data());
  vtkNew<vtkCellArray> vertex;
  vertex->InsertNextCell({ 0 });
  sphere->SetPoints(centre);
  sphere->SetVerts(vertex);
  for (const Series& s : AllSeries())
  {
    vtkNew<vtkDoubleArray> array;
    array->SetName(s.Name);
    array->SetNumberOfComponents(s.Components);
    const Vector3 v = s.Value(now);
    array->InsertNextTypedTuple(v.data());
    sphere->GetPointData()->AddArray(array);
  }
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("SphereRadius");
  radius->InsertNextValue(sphereRadius);
  sphere->GetPointData()->AddArray(radius);
  sphere->GetInformation()->Set(vtkDataObject::DATA_TIME_STEP(), time);
}
} // namespace

int vtkMRNavMRbotNavigationSimulator::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* trajectory = vtkPolyData::GetData(outputVector, 0);
  vtkTable* table = vtkTable::GetData(outputVector, 1);
  vtkPolyData* sphere = vtkPolyData::GetData(outputVector, 2);
  vtkTable* waveform = vtkTable::GetData(outputVector, 3);
  trajectory->Initialize();
  table->Initialize();
  sphere->Initialize();
  waveform->Initialize();
  if (mrnav::EmptyPieceOfMany(outputVector, vtkPolyData::GetData(inputVector[0], 0)))
  {
    return 1;
  }
  if (!this->Simulate(inputVector))
  {
    return 1; // the error is reported; the outputs stay empty
  }
  WriteTrajectory(trajectory, table, *this->Result);
  WriteWaveform(waveform, *this->Result);
  vtkInformation* info = outputVector->GetInformationObject(2);
  double time = 0.0;
  if (info->Has(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP()))
  {
    time = info->Get(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP());
  }
  WriteSphere(sphere, *this->Result, time, this->SphereRadius);
  return 1;
}

void vtkMRNavMRbotNavigationSimulator::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ControllerMode: " << this->ControllerMode << "\n"
     << indent << "PredictionHorizon: " << this->PredictionHorizon << " s\n"
     << indent << "TrackingPeriod: " << this->TrackingPeriod << " s\n"
     << indent << "TimeStep: " << this->TimeStep << " s\n";
}

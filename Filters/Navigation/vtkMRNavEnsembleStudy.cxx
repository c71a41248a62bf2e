// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMRNavEnsembleStudy.h"

#include "EnsembleStudy.h"
#include "mrnavFieldData.h"
#include "mrnavNavigationInput.h"

#include "vtkCommunicator.h"
#include "vtkDoubleArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <thread>

vtkStandardNewMacro(vtkMRNavEnsembleStudy);
vtkCxxSetObjectMacro(vtkMRNavEnsembleStudy, Controller, vtkMultiProcessController);

namespace
{
const char* const FlowNames[] = { "Steady", "Normal", "Tachycardia", "Input" };

template <class T, class V>
void Append(vtkObject* self, std::vector<T>& axis, V value)
{
  axis.push_back(static_cast<T>(value));
  self->Modified();
}

template <class T>
void Clear(vtkObject* self, std::vector<T>& axis)
{
  axis.clear();
  self->Modified();
}
} // namespace

vtkMRNavEnsembleStudy::vtkMRNavEnsembleStudy()
{
  this->SetNumberOfOutputPorts(2); // the runs, and the Uncertainty mode's summary
  this->SetController(vtkMultiProcessController::GetGlobalController());
}

vtkMRNavEnsembleStudy::~vtkMRNavEnsembleStudy()
{
  this->SetController(nullptr);
}

void vtkMRNavEnsembleStudy::AddFlow(int preset)
{
  Append(this, this->Flows, preset);
}
void vtkMRNavEnsembleStudy::RemoveAllFlows()
{
  Clear(this, this->Flows);
}
void vtkMRNavEnsembleStudy::AddHeartRate(double bpm)
{
  Append(this, this->HeartRates, bpm);
}
void vtkMRNavEnsembleStudy::RemoveAllHeartRates()
{
  Clear(this, this->HeartRates);
}
void vtkMRNavEnsembleStudy::AddTrackingPeriod(double s)
{
  Append(this, this->TrackingPeriods, s);
}
void vtkMRNavEnsembleStudy::RemoveAllTrackingPeriods()
{
  Clear(this, this->TrackingPeriods);
}
void vtkMRNavEnsembleStudy::AddNoiseSeed(int seed)
{
  Append(this, this->NoiseSeeds, seed);
}
void vtkMRNavEnsembleStudy::RemoveAllNoiseSeeds()
{
  Clear(this, this->NoiseSeeds);
}
void vtkMRNavEnsembleStudy::AddSphereRadius(double mm)
{
  Append(this, this->SphereRadii, mm);
}
void vtkMRNavEnsembleStudy::RemoveAllSphereRadii()
{
  Clear(this, this->SphereRadii);
}
void vtkMRNavEnsembleStudy::AddMaxGradient(double g)
{
  Append(this, this->MaxGradients, g);
}
void vtkMRNavEnsembleStudy::RemoveAllMaxGradients()
{
  Clear(this, this->MaxGradients);
}

int vtkMRNavEnsembleStudy::ThreadsToUse(int processes) const
{
  if (this->NumberOfThreads > 0)
  {
    return this->NumberOfThreads;
  }
  // One process: every core. Under MPI the processes already share the cores out.
  return processes > 1 ? 1 : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

double vtkMRNavEnsembleStudy::FlowDuration() const
{
  return std::max(this->MaxTime, 1.0); // the presets' span: a run never outlasts MaxTime
}

int vtkMRNavEnsembleStudy::FillOutputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
  return 1;
}

int vtkMRNavEnsembleStudy::RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*)
{
  return 1; // a summary table: no time steps
}

int vtkMRNavEnsembleStudy::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every process needs the whole path (and flow): ask for the one piece, not this process's.
  for (int port = 0; port < 2; ++port)
  {
    if (vtkInformation* info = inputVector[port]->GetInformationObject(0))
    {
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
      info->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
    }
  }
  return 1;
}

namespace
{
constexpr std::size_t Width = mrnav::ScenarioOutcome::Count + 1; // a run's values and a failure flag

// Everything a run could refuse, refused before any process runs anything: the options, and
// each pulsatile flow (its heart rate, and the samples the run's duration asks for).
void CheckScenarios(const std::vector<mrnav::Scenario>& scenarios, const mrnav::NavigationOptions& base,
  const mrnav::NavigationPath& path, double meanFlow, double duration)
{
  std::set<std::pair<int, double>> flows;
  for (const auto& scenario : scenarios)
  {
    mrnav::ValidateNavigationOptions(mrnav::ScenarioOptions(base, scenario), path);
    const double heartRate = mrnav::EffectiveHeartRate(scenario.Flow, scenario.HeartRate);
    if (heartRate > 0.0 && flows.insert({ static_cast<int>(scenario.Flow), heartRate }).second)
    {
      mrnav::MakeFlowWaveform(scenario.Flow, heartRate, meanFlow, duration, 0.005);
    }
  }
}

// The runs' table, one row per run with what it drew; returns per combination of the
// Uncertainty mode its runs, clean, wall-contact and not-reached counts.
std::vector<std::array<std::size_t, 4>> WriteRuns(vtkTable* output,
  const std::vector<mrnav::Scenario>& scenarios, std::size_t combinations,
  const mrnav::NavigationOptions& base, const std::vector<double>& rows, double tableMean,
  double meanFlowRate)
{
  auto column = [output](const char* name, auto array)
  {
    array->SetName(name);
    array->SetNumberOfTuples(0);
    output->AddColumn(array);
    return array;
  };
  auto scenarioId = column("Scenario", vtkSmartPointer<vtkIntArray>::New());
  auto flowName = column("Flow", vtkSmartPointer<vtkStringArray>::New());
  auto heartRate = column("HeartRate", vtkSmartPointer<vtkDoubleArray>::New());
  auto period = column("TrackingPeriod", vtkSmartPointer<vtkDoubleArray>::New());
  auto seed = column("NoiseSeed", vtkSmartPointer<vtkIntArray>::New());
  auto radius = column("SphereRadius", vtkSmartPointer<vtkDoubleArray>::New());
  auto gradient = column("MaxGradient", vtkSmartPointer<vtkDoubleArray>::New());
  auto reached = column("Reached", vtkSmartPointer<vtkIntArray>::New());
  auto reason = column("EndReason", vtkSmartPointer<vtkStringArray>::New());
  auto timeToTarget = column("TimeToTarget", vtkSmartPointer<vtkDoubleArray>::New());
  auto rms = column("RMSError", vtkSmartPointer<vtkDoubleArray>::New());
  auto maxError = column("MaxError", vtkSmartPointer<vtkDoubleArray>::New());
  auto contacts = column("WallContacts", vtkSmartPointer<vtkIntArray>::New());
  auto violations = column("CorridorViolations", vtkSmartPointer<vtkIntArray>::New());
  auto peakGradient = column("PeakGradient", vtkSmartPointer<vtkDoubleArray>::New());
  auto peakSlew = column("PeakSlewRate", vtkSmartPointer<vtkDoubleArray>::New());
  auto peakDbDt = column("PeakDbDt", vtkSmartPointer<vtkDoubleArray>::New());
  auto margin = column("WorstMarginNormal", vtkSmartPointer<vtkDoubleArray>::New());
  auto compliant = column("CompliantNormal", vtkSmartPointer<vtkIntArray>::New());
  auto ofNominal = column("Nominal", vtkSmartPointer<vtkIntArray>::New());
  auto meanFlow = column("MeanFlowRate", vtkSmartPointer<vtkDoubleArray>::New());
  auto magnetization = column("MagnetizationScale", vtkSmartPointer<vtkDoubleArray>::New());
  auto radiusOffset = column("LumenRadiusOffset", vtkSmartPointer<vtkDoubleArray>::New());
  auto releasePhase = column("ReleasePhase", vtkSmartPointer<vtkDoubleArray>::New());
  std::vector<std::array<std::size_t, 4>> classes(
    combinations, { 0, 0, 0, 0 }); // runs, clean, contact, not reached
  for (std::size_t i = 0; i < scenarios.size(); ++i)
  {
    const mrnav::Scenario& s = scenarios[i];
    const auto o = mrnav::ScenarioOutcome::FromValues(&rows[i * Width]);
    scenarioId->InsertNextValue(static_cast<int>(i));
    flowName->InsertNextValue(FlowNames[static_cast<int>(s.Flow)]);
    heartRate->InsertNextValue(mrnav::EffectiveHeartRate(s.Flow, s.HeartRate));
    period->InsertNextValue(s.TrackingPeriod);
    seed->InsertNextValue(static_cast<int>(s.NoiseSeed));
    const mrnav::NavigationOptions used = mrnav::ScenarioOptions(base, s);
    radius->InsertNextValue(used.Sphere.Radius * 1e3);
    gradient->InsertNextValue(used.MaxGradient.maxCoeff() * 1e3);
    reached->InsertNextValue(o.Reached ? 1 : 0);
    reason->InsertNextValue(mrnav::EndReasonName(o.Reason));
    timeToTarget->InsertNextValue(o.TimeToTarget);
    rms->InsertNextValue(o.RMSError * 1e3);
    maxError->InsertNextValue(o.MaxError * 1e3);
    contacts->InsertNextValue(static_cast<int>(o.WallContacts));
    violations->InsertNextValue(static_cast<int>(o.CorridorViolations));
    peakGradient->InsertNextValue(o.PeakGradient * 1e3);
    peakSlew->InsertNextValue(o.PeakSlewRate);
    peakDbDt->InsertNextValue(o.PeakDbDt);
    margin->InsertNextValue(o.WorstMarginNormal);
    compliant->InsertNextValue(o.CompliantNormal ? 1 : 0);
    ofNominal->InsertNextValue(static_cast<int>(combinations == 0 ? i : s.Nominal));
    meanFlow->InsertNextValue(
      s.Flow == mrnav::FlowPreset::Table ? tableMean : meanFlowRate * s.MeanFlowScale);
    magnetization->InsertNextValue(s.MagnetizationScale);
    radiusOffset->InsertNextValue(s.RadiusOffset * 1e3);
    releasePhase->InsertNextValue(used.ReleasePhase);
    if (combinations > 0)
    {
      auto& c = classes[s.Nominal];
      ++c[0];
      ++c[o.Clean() ? 1 : o.Reached ? 2 : 3];
    }
  }
  return classes;
}

// The Uncertainty mode's summary: per combination its runs, outcome classes and the clean
// arrival's probability with its Wilson interval.
void WriteSummary(vtkTable* summary, const std::vector<mrnav::Scenario>& nominal,
  const mrnav::NavigationOptions& base, const std::vector<std::array<std::size_t, 4>>& classes)
{
  for (std::size_t i = 0; i < nominal.size(); ++i)
  {
    const mrnav::Scenario& s = nominal[i];
    const mrnav::Proportion clean = mrnav::WilsonInterval(classes[i][1], classes[i][0]);
    const mrnav::NavigationOptions used = mrnav::ScenarioOptions(base, s);
    const std::pair<const char*, double> values[] = { { "Scenario", static_cast<double>(i) },
      { "HeartRate", mrnav::EffectiveHeartRate(s.Flow, s.HeartRate) }, { "TrackingPeriod", s.TrackingPeriod },
      { "SphereRadius", used.Sphere.Radius * 1e3 }, { "MaxGradient", used.MaxGradient.maxCoeff() * 1e3 },
      { "Runs", static_cast<double>(classes[i][0]) }, { "Clean", static_cast<double>(classes[i][1]) },
      { "WallContact", static_cast<double>(classes[i][2]) },
      { "NotReached", static_cast<double>(classes[i][3]) }, { "CleanProbability", clean.Estimate },
      { "CleanIntervalLow", clean.Low }, { "CleanIntervalHigh", clean.High } };
    if (i == 0)
    {
      vtkNew<vtkStringArray> flows;
      flows->SetName("Flow");
      summary->AddColumn(flows);
      for (const auto& [name, value] : values)
      {
        vtkNew<vtkDoubleArray> array;
        array->SetName(name);
        summary->AddColumn(array);
      }
    }
    vtkStringArray::SafeDownCast(summary->GetColumnByName("Flow"))
      ->InsertNextValue(FlowNames[static_cast<int>(s.Flow)]);
    for (const auto& [name, value] : values)
    {
      vtkDoubleArray::SafeDownCast(summary->GetColumnByName(name))->InsertNextValue(value);
    }
  }
}
} // namespace

std::vector<mrnav::Scenario> vtkMRNavEnsembleStudy::MakeScenarios(
  std::vector<mrnav::Scenario>& nominal, bool flowInput) const
{
  mrnav::ScenarioAxes axes;
  for (int flow : this->Flows)
  {
    if (flow < 0 || flow > 3)
    {
      throw std::invalid_argument("Flows holds " + std::to_string(flow) +
        ": use 0 Steady, 1 Normal, 2 Tachycardia or 3 (the Flow input).");
    }
    if (flow == 3 && !flowInput)
    {
      throw std::invalid_argument("Flows holds 3 (the Flow input) but no flow table is connected.");
    }
    axes.Flows.push_back(static_cast<mrnav::FlowPreset>(flow));
  }
  axes.HeartRates = this->HeartRates;
  axes.TrackingPeriods = this->TrackingPeriods;
  for (int seed : this->NoiseSeeds)
  {
    axes.NoiseSeeds.push_back(static_cast<unsigned>(seed));
  }
  for (double r : this->SphereRadii)
  {
    axes.SphereRadii.push_back(std::max(r, 0.0) * 1e-3);
  }
  for (double g : this->MaxGradients)
  {
    axes.MaxGradients.push_back(std::max(g, 0.0) * 1e-3);
  }
  if (this->SamplingMode != GRID && this->NumberOfSamples < 1)
  {
    throw std::invalid_argument("NumberOfSamples must be at least 1.");
  }
  const auto samples = static_cast<std::size_t>(this->NumberOfSamples);
  const auto seed = static_cast<unsigned>(this->RandomSeed);
  if (this->SamplingMode == UNCERTAINTY)
  {
    mrnav::ProcedureUncertainty uncertainty;
    uncertainty.MeanFlow = this->MeanFlowUncertainty;
    uncertainty.HeartRate = this->HeartRateUncertainty;
    uncertainty.Magnetization = this->MagnetizationUncertainty;
    uncertainty.LumenRadius = this->LumenRadiusUncertainty * 1e-3;
    uncertainty.ReleasePhase = this->ReleasePhaseUncertainty;
    nominal = mrnav::ScenarioGrid(axes);
    return mrnav::UncertaintyEnsemble(
      nominal, uncertainty, samples, seed, static_cast<std::size_t>(this->FirstSample));
  }
  return this->SamplingMode == RANDOM ? mrnav::RandomScenarios(axes, samples, seed)
                                      : mrnav::ScenarioGrid(axes);
}

std::vector<double> vtkMRNavEnsembleStudy::RunScenarios(const std::vector<mrnav::Scenario>& scenarios,
  const mrnav::NavigationOptions& base, const mrnav::NavigationPath& path,
  const mrnav::PeriodicFlow& flowTable, int processes, int rank)
{
  // Run every processes-th scenario; the rows (plus a failure flag) are summed over processes.
  const std::size_t n = scenarios.size(), width = Width;
  std::vector<double> mine(n * width, 0.0), all(n * width, 0.0);
  std::string failure; // this process's first failed run, with its scenario
  std::mutex failing;
  const std::size_t share = (n + processes - 1 - rank) / processes;
  std::atomic<std::size_t> next{ 0 }, done{ 0 };
  // Each thread takes this process's next scenario: the runs are independent and deterministic,
  // so the rows do not depend on which thread ran them. Only the calling thread reports progress.
  auto work = [&](bool reports)
  {
    for (std::size_t k = next++; k < share; k = next++)
    {
      const std::size_t i = rank + k * processes;
      std::string failed;
      if (this->GetAbortExecute()) // ParaView's abort: skip the rest, but reach the reduction
      {
        failed = "aborted after " + std::to_string(done) + " of this process's " + std::to_string(share) +
          " scenarios; the table is empty";
      }
      else
      {
        try
        {
          const auto values =
            mrnav::RunScenario(path, scenarios[i], base, flowTable, this->MeanFlowRate, this->FlowDuration())
              .Values();
          std::copy(values.begin(), values.end(), mine.begin() + i * width);
        }
        catch (const std::exception& e)
        {
          failed = "scenario " + std::to_string(i) + " failed: " + e.what();
        }
      }
      if (!failed.empty())
      {
        mine[i * width + width - 1] = 1.0;
        const std::lock_guard<std::mutex> lock(failing);
        failure = failure.empty() ? failed : failure;
      }
      if (this->GetAbortExecute())
      {
        continue; // no progress is reported once stopped
      }
      ++done;
      if (reports)
      {
        this->UpdateProgress(static_cast<double>(done) / std::max<std::size_t>(share, 1));
      }
    }
  };
  std::vector<std::thread> helpers;
  for (int t = 1; t < this->ThreadsToUse(processes); ++t)
  {
    helpers.emplace_back(work, false);
  }
  work(true);
  for (std::thread& helper : helpers)
  {
    helper.join();
  }
  if (processes > 1)
  {
    this->Controller->AllReduce(
      mine.data(), all.data(), static_cast<vtkIdType>(mine.size()), vtkCommunicator::SUM_OP);
  }
  else
  {
    all.swap(mine);
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    if (all[i * width + width - 1] != 0.0)
    {
      throw std::runtime_error(
        failure.empty() ? "scenario " + std::to_string(i) + " failed on another process" : failure);
    }
  }
  return all;
}

int vtkMRNavEnsembleStudy::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  vtkTable* summary = vtkTable::GetData(outputVector, 1);
  output->Initialize();
  summary->Initialize();
  const int processes = this->Controller ? this->Controller->GetNumberOfProcesses() : 1;
  const int rank = this->Controller ? this->Controller->GetLocalProcessId() : 0;
  // Every process has the same inputs, so they all stop here together on bad input.
  mrnav::NavigationOptions base;
  std::unique_ptr<mrnav::NavigationPath> path;
  std::unique_ptr<mrnav::PeriodicFlow> flowTable;
  std::vector<mrnav::Scenario> scenarios, nominal;
  std::vector<double> rows;
  try
  {
    this->FillNavigationOptions(base);
    vtkTable* flowInput = vtkTable::GetData(inputVector[1], 0);
    path = std::make_unique<mrnav::NavigationPath>(
      mrnav::ReadNavigationPath(this, vtkPolyData::GetData(inputVector[0], 0), this->PathIndex));
    flowTable = std::make_unique<mrnav::PeriodicFlow>(mrnav::ReadFlow(flowInput, this->MeanFlowRate));
    scenarios = this->MakeScenarios(nominal, flowInput != nullptr);
    CheckScenarios(scenarios, base, *path, this->MeanFlowRate, this->FlowDuration());
    rows = this->RunScenarios(scenarios, base, *path, *flowTable, processes, rank);
  }
  catch (const std::exception& e)
  {
    vtkErrorMacro("EnsembleStudy: " << e.what());
    return 1;
  }
  if (rank != 0)
  {
    return 1; // process 0 holds the table
  }
  const auto classes =
    WriteRuns(output, scenarios, nominal.size(), base, rows, flowTable->Mean(), this->MeanFlowRate);
  WriteSummary(summary, nominal, base, classes);
  mrnav::AddFieldValue(output->GetFieldData(), "Runs", static_cast<double>(scenarios.size()));
  mrnav::AddFieldValue(output->GetFieldData(), "Processes", processes);
  return 1;
}

void vtkMRNavEnsembleStudy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Axes: " << this->Flows.size() << " flows, " << this->HeartRates.size() << " heart rates, "
     << this->TrackingPeriods.size() << " tracking periods, " << this->NoiseSeeds.size() << " seeds, "
     << this->SphereRadii.size() << " radii, " << this->MaxGradients.size() << " gradients\n"
     << indent << "SamplingMode: "
     << (this->SamplingMode == GRID        ? "Grid"
            : this->SamplingMode == RANDOM ? "Random"
                                           : "Uncertainty")
     << "\n"
     << indent << "Uncertainty: mean flow +-" << this->MeanFlowUncertainty << ", heart rate +-"
     << this->HeartRateUncertainty << ", magnetization +-" << this->MagnetizationUncertainty
     << ", lumen radius +-" << this->LumenRadiusUncertainty << " mm, release phase "
     << (this->ReleasePhaseUncertainty ? "over the cycle" : "fixed") << "\n";
}

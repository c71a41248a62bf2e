// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class vtkMRNavEnsembleStudy
 * @brief Many navigations of one path: a grid (or a random sample of it) of scenarios, one row each.
 *
 * The axes: Flows (presets Steady 0, Normal 1, Tachycardia 2, or 3 for the Flow input's table),
 * HeartRates (bpm; 0 is the preset's own, 70 or 130), TrackingPeriods (s), NoiseSeeds (of the
 * tracking noise, TrackingNoise mm), SphereRadii (mm) and MaxGradients (mT/m on every axis);
 * 0 in the last two keeps SphereRadius and MaxGradient. Everything else is the simulator's
 * properties (this class is one). Each run is the simulator's navigation plus the dB/dt analysis
 * of its exact gradient waveform (IEC normal mode at 0.5 m).
 *
 * Sampling Uncertainty runs every combination NumberOfSamples times over what a procedure does
 * not control (mrnav::ProcedureUncertainty: the mean flow, heart rate and magnetisation within
 * +- their fractions, the lumen radius within +- LumenRadiusUncertainty mm, the release phase
 * over the cycle, a new noise sequence each draw), and its second output, Summary, gives each
 * combination's clean-arrival probability (reached, no time step in contact with the wall) with
 * its Wilson 95 % interval.
 *
 * On one process the runs are spread over NumberOfThreads threads (every core by default).
 * In parallel (pvbatch or pvserver under MPI) every process reads the whole path, runs every
 * size-th scenario, and the rows are summed across processes; the table is the same for any
 * number of processes, and process 0 outputs it (the others an empty table, so that ParaView's
 * gathering does not repeat rows). Field data: Runs, Processes.
 */
#ifndef vtkMRNavEnsembleStudy_h
#define vtkMRNavEnsembleStudy_h

#include "MRNavNavigationModule.h"
#include "vtkMRNavMRbotNavigationSimulator.h"

#include <vector>

class vtkMultiProcessController;

namespace mrnav
{
struct Scenario; // the core's EnsembleStudy.h
class PeriodicFlow;
class NavigationPath;
}

class MRNAVNAVIGATION_EXPORT vtkMRNavEnsembleStudy : public vtkMRNavMRbotNavigationSimulator
{
public:
  static vtkMRNavEnsembleStudy* New();
  vtkTypeMacro(vtkMRNavEnsembleStudy, vtkMRNavMRbotNavigationSimulator);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The scenario axes (each at least one value).
  void AddFlow(int preset);
  void RemoveAllFlows();
  void AddHeartRate(double bpm);
  void RemoveAllHeartRates();
  void AddTrackingPeriod(double seconds);
  void RemoveAllTrackingPeriods();
  void AddNoiseSeed(int seed);
  void RemoveAllNoiseSeeds();
  void AddSphereRadius(double mm);
  void RemoveAllSphereRadii();
  void AddMaxGradient(double mTPerM);
  void RemoveAllMaxGradients();
  ///@}

  enum Sampling
  {
    GRID = 0,
    RANDOM = 1,
    UNCERTAINTY = 2
  };
  ///@{
  /// Grid: every combination. Random: NumberOfSamples distinct combinations drawn with RandomSeed.
  /// Uncertainty: every combination, NumberOfSamples draws of the uncertainty each (RandomSeed).
  vtkSetClampMacro(SamplingMode, int, GRID, UNCERTAINTY);
  vtkGetMacro(SamplingMode, int);
  vtkSetMacro(NumberOfSamples, int);
  vtkGetMacro(NumberOfSamples, int);
  vtkSetMacro(RandomSeed, int);
  vtkGetMacro(RandomSeed, int);
  ///@}

  ///@{
  /// The Uncertainty mode's ranges, half-widths about the nominal: fractions of the mean flow
  /// (0.15), heart rate (0.10) and magnetisation (0.05), each in [0, 1); the lumen radius in mm
  /// (0: exact); whether the release phase is drawn over the whole cycle (on). FirstSample skips
  /// the seed's first draws, so that an ensemble is extended by its new draws alone.
  vtkSetMacro(MeanFlowUncertainty, double);
  vtkGetMacro(MeanFlowUncertainty, double);
  vtkSetMacro(HeartRateUncertainty, double);
  vtkGetMacro(HeartRateUncertainty, double);
  vtkSetMacro(MagnetizationUncertainty, double);
  vtkGetMacro(MagnetizationUncertainty, double);
  vtkSetMacro(LumenRadiusUncertainty, double);
  vtkGetMacro(LumenRadiusUncertainty, double);
  vtkSetClampMacro(FirstSample, int, 0, VTK_INT_MAX);
  vtkGetMacro(FirstSample, int);
  vtkSetMacro(ReleasePhaseUncertainty, bool);
  vtkGetMacro(ReleasePhaseUncertainty, bool);
  vtkBooleanMacro(ReleasePhaseUncertainty, bool);
  ///@}

  ///@{
  /// Threads that run this process's scenarios side by side; 0 (the default): every core on a
  /// single process, one per process under MPI. The table is the same for any number.
  vtkSetClampMacro(NumberOfThreads, int, 0, 256);
  vtkGetMacro(NumberOfThreads, int);
  ///@}

  ///@{
  /// The processes to split the runs over (default: the global controller; none: this process).
  void SetController(vtkMultiProcessController* controller);
  vtkGetObjectMacro(Controller, vtkMultiProcessController);
  ///@}

protected:
  vtkMRNavEnsembleStudy();
  ~vtkMRNavEnsembleStudy() override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  double FlowDuration() const;
  int ThreadsToUse(int processes) const;
  /// The runs the properties ask for and, in the Uncertainty mode, the combinations they are
  /// draws of (`nominal`); throws std::invalid_argument with the sentence to show.
  std::vector<mrnav::Scenario> MakeScenarios(std::vector<mrnav::Scenario>& nominal, bool flowInput) const;
  /// Every run's values (this process's share on its threads, summed over the processes); throws
  /// std::runtime_error with the first failure.
  std::vector<double> RunScenarios(const std::vector<mrnav::Scenario>& scenarios,
    const mrnav::NavigationOptions& base, const mrnav::NavigationPath& path,
    const mrnav::PeriodicFlow& flowTable, int processes, int rank);

  std::vector<int> Flows{ 0, 1, 2 };
  std::vector<double> HeartRates{ 0.0 }, TrackingPeriods{ 0.1, 0.2 };
  std::vector<int> NoiseSeeds{ 1 };
  std::vector<double> SphereRadii{ 0.0 }, MaxGradients{ 0.0 };
  int SamplingMode = GRID, NumberOfSamples = 20, RandomSeed = 1;
  double MeanFlowUncertainty = 0.15, HeartRateUncertainty = 0.10, MagnetizationUncertainty = 0.05;
  double LumenRadiusUncertainty = 0.0;
  bool ReleasePhaseUncertainty = true;
  int NumberOfThreads = 0, FirstSample = 0;
  vtkMultiProcessController* Controller = nullptr;

private:
  vtkMRNavEnsembleStudy(const vtkMRNavEnsembleStudy&) = delete;
  void operator=(const vtkMRNavEnsembleStudy&) = delete;
};

#endif

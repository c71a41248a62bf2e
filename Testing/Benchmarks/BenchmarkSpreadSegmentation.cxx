// SPDX-License-Identifier: BSD-3-Clause
// Seconds and peak memory of the Vessel Segmentation spread over MPI processes, without
// ParaView's own cost per process (Python, the client-server layers: some 350 MB in pvbatch).
// Usage: mpiexec -n N BenchmarkSpreadSegmentation NX NY NZ. Each process makes its slab of a
// Synthetic Angiogram (0.4 mm voxels) and segments it with the defaults and one ITK thread; process
// 0 prints the seconds, the largest process's peak memory and its memory before the segmentation.
#include "vtkMRNavSyntheticAngiogram.h"
#include "vtkMRNavVesselSegmentation.h"

#include "PeakMemory.h"

#include "vtkCommunicator.h"
#include "vtkImageData.h"
#include "vtkMPIController.h"
#include "vtkNew.h"

#include "itkMultiThreaderBase.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>

using mrnav::PeakMegabytes;

int main(int argc, char* argv[])
{
  vtkNew<vtkMPIController> controller;
  controller->Initialize(&argc, &argv);
  vtkMultiProcessController::SetGlobalController(controller);
  const int rank = controller->GetLocalProcessId(), processes = controller->GetNumberOfProcesses();
  if (argc < 4)
  {
    if (rank == 0)
    {
      std::fprintf(stderr, "usage: mpiexec -n N BenchmarkSpreadSegmentation NX NY NZ\n");
    }
    controller->Finalize();
    return 2;
  }
  itk::MultiThreaderBase::SetGlobalDefaultNumberOfThreads(1);
  itk::MultiThreaderBase::SetGlobalMaximumNumberOfThreads(1);
  vtkNew<vtkMRNavSyntheticAngiogram> source;
  source->SetDimensions(std::atoi(argv[1]), std::atoi(argv[2]), std::atoi(argv[3]));
  vtkNew<vtkMRNavVesselSegmentation> segmentation;
  segmentation->SetInputConnection(source->GetOutputPort(0));
  source->UpdatePiece(rank, processes, 0); // the process's part, made before the clock starts
  double before = PeakMegabytes(), largestBefore = 0.0;
  controller->Barrier();
  const auto start = std::chrono::steady_clock::now();
  segmentation->UpdatePiece(rank, processes, 0);
  controller->Barrier();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  double peak = PeakMegabytes(), largest = 0.0;
  controller->Reduce(&peak, &largest, 1, vtkCommunicator::MAX_OP, 0);
  controller->Reduce(&before, &largestBefore, 1, vtkCommunicator::MAX_OP, 0);
  const int written = segmentation->GetOutput()->GetNumberOfPoints() > 0;
  int pieces = 0;
  controller->Reduce(&written, &pieces, 1, vtkCommunicator::SUM_OP, 0);
  if (rank == 0)
  {
    std::printf("processes %d\n", processes);
    std::printf("pieces_written %d\n", pieces);
    std::printf("seconds %.3f\n", seconds);
    std::printf("peak_megabytes %.0f\n", largest);
    std::printf("before_megabytes %.0f\n", largestBefore);
  }
  controller->Finalize();
  return 0;
}

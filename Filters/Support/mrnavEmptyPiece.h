// SPDX-License-Identifier: BSD-3-Clause
// VTK-side helper shared by MRNav's filters: under MPI a process may hold no part of a polydata
// input (the extracted centerline is process 0's), and its piece of the output is then empty,
// silently; a lone process's empty input stays an error.
#ifndef mrnavEmptyPiece_h
#define mrnavEmptyPiece_h

#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkStreamingDemandDrivenPipeline.h"

namespace mrnav
{
inline bool EmptyPieceOfMany(vtkInformationVector* outputVector, vtkDataSet* input)
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  vtkInformation* out = outputVector->GetInformationObject(0);
  return (!input || input->GetNumberOfPoints() == 0) && out->Has(Pipeline::UPDATE_NUMBER_OF_PIECES()) &&
    out->Get(Pipeline::UPDATE_NUMBER_OF_PIECES()) > 1;
}
} // namespace mrnav

#endif

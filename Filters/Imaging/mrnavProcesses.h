// SPDX-License-Identifier: BSD-3-Clause
// The processes of ParaView's controller (pvbatch or pvserver under MPI; one process in a
// built-in session) for the imaging algorithms, which know them only as mrnav::Processes, and
// the boxes of voxels they exchange as VTK extents.
#ifndef mrnavProcesses_h
#define mrnavProcesses_h

#include "Distribution.h"

#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <numeric>
#include <vector>

namespace mrnav
{
/// The voxels of a VTK extent as a box of the image whose whole extent is `whole`.
inline Box ExtentBox(const int extent[6], const int whole[6])
{
  Box box;
  for (int c = 0; c < 3; ++c)
  {
    box.Lo[c] = extent[2 * c] - whole[2 * c];
    box.Hi[c] = extent[2 * c + 1] - whole[2 * c] + 1;
  }
  return box;
}

/// The VTK extent of a box of the image whose whole extent is `whole`.
inline void BoxExtent(const Box& box, const int whole[6], int extent[6])
{
  for (int c = 0; c < 3; ++c)
  {
    extent[2 * c] = int(box.Lo[c]) + whole[2 * c];
    extent[2 * c + 1] = int(box.Hi[c]) - 1 + whole[2 * c];
  }
}

/// True when an output is asked for one piece per process of ParaView's controller, this
/// process's own (as pvbatch and pvserver under MPI ask): the request the filters spread their
/// work over the processes for. Every process answers alike.
inline bool OnePiecePerProcess(vtkInformation* output)
{
  using Pipeline = vtkStreamingDemandDrivenPipeline;
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const int processes = controller ? controller->GetNumberOfProcesses() : 1;
  return processes > 1 && output->Has(Pipeline::UPDATE_NUMBER_OF_PIECES()) &&
    output->Get(Pipeline::UPDATE_NUMBER_OF_PIECES()) == processes &&
    output->Get(Pipeline::UPDATE_PIECE_NUMBER()) == controller->GetLocalProcessId();
}

class ControllerProcesses final : public Processes
{
public:
  explicit ControllerProcesses(vtkMultiProcessController* controller)
    : Controller(controller)
  {
  }

  int Rank() const override { return this->Controller ? this->Controller->GetLocalProcessId() : 0; }
  int Count() const override { return this->Controller ? this->Controller->GetNumberOfProcesses() : 1; }

protected:
  std::vector<std::vector<char>> GatherParts(std::vector<char> mine) override
  {
    const int n = this->Count();
    if (n == 1)
    {
      return { std::move(mine) };
    }
    vtkIdType length = static_cast<vtkIdType>(mine.size());
    std::vector<vtkIdType> lengths(n, 0), offsets(n, 0);
    this->Controller->AllGather(&length, lengths.data(), 1);
    std::partial_sum(lengths.begin(), lengths.end() - 1, offsets.begin() + 1);
    std::vector<char> all(std::size_t(offsets.back() + lengths.back()) + 1); // + 1: never empty
    mine.push_back(0);
    this->Controller->AllGatherV(mine.data(), all.data(), length, lengths.data(), offsets.data());
    std::vector<std::vector<char>> parts(n);
    for (int r = 0; r < n; ++r)
    {
      parts[r].assign(all.begin() + offsets[r], all.begin() + offsets[r] + lengths[r]);
    }
    return parts;
  }

  std::vector<std::vector<char>> ExchangeParts(std::vector<std::vector<char>> out) override
  {
    // Pairwise, each process taking its partners in rank order and the lower rank of a pair
    // sending first: no cycle of processes waiting on each other can form.
    const int me = this->Rank(), n = this->Count();
    std::vector<std::vector<char>> in(n);
    for (int other = 0; other < n; ++other)
    {
      if (other == me)
      {
        in[me] = std::move(out[me]);
        continue;
      }
      auto send = [&]
      {
        const vtkIdType length = static_cast<vtkIdType>(out[other].size());
        this->Controller->Send(&length, 1, other, LengthTag);
        if (length > 0)
        {
          this->Controller->Send(out[other].data(), length, other, DataTag);
        }
        std::vector<char>().swap(out[other]); // sent: its memory is free for what comes in
      };
      auto receive = [&]
      {
        vtkIdType length = 0;
        this->Controller->Receive(&length, 1, other, LengthTag);
        in[other].resize(std::size_t(length));
        if (length > 0)
        {
          this->Controller->Receive(in[other].data(), length, other, DataTag);
        }
      };
      if (me < other)
      {
        send();
        receive();
      }
      else
      {
        receive();
        send();
      }
    }
    return in;
  }

private:
  static constexpr int LengthTag = 7301, DataTag = 7302;
  vtkMultiProcessController* Controller;
};
} // namespace mrnav

#endif

// SPDX-License-Identifier: BSD-3-Clause
// MRNav imaging algorithms: an image spread over processes in slabs, without VTK or MPI. The
// processes are reached through `Processes` (one process by default; the VTK filters pass one
// built on ParaView's controller), and every reduction here is exact — counts, extremes and the
// union of samples — so that a result does not depend on how many processes computed it.
#pragma once

#include <array>
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace mrnav
{
/// The voxels [Lo, Hi) of the whole image, by index (x, y, z).
struct Box
{
  std::array<long, 3> Lo{ 0, 0, 0 };
  std::array<long, 3> Hi{ 0, 0, 0 };

  long Size(int axis) const { return Hi[axis] > Lo[axis] ? Hi[axis] - Lo[axis] : 0; }
  std::size_t Count() const { return std::size_t(Size(0)) * std::size_t(Size(1)) * std::size_t(Size(2)); }
  bool Empty() const { return Count() == 0; }
  bool Contains(const std::array<long, 3>& index) const;
  /// The offset of a voxel of the box in a buffer that holds the box, x fastest.
  std::size_t Offset(long i, long j, long k) const
  {
    return (std::size_t(k - Lo[2]) * std::size_t(Size(1)) + std::size_t(j - Lo[1])) * std::size_t(Size(0)) +
      std::size_t(i - Lo[0]);
  }
  bool operator==(const Box& other) const { return Lo == other.Lo && Hi == other.Hi; }
};

Box Intersection(const Box& a, const Box& b);

/// Slab `rank` of `ranks`: the planes of `whole` along `axis` cut into `ranks` runs as even as can
/// be (empty when there are fewer planes than ranks).
Box Slab(const Box& whole, int axis, int rank, int ranks);

/// `box` with `planes` more on both sides along `axis`, within `whole`.
Box Grow(const Box& box, int axis, long planes, const Box& whole);

/// Thrown by the collectives of the processes that did not fail when another did (Processes::Fail),
/// so that all of them stop at the same call instead of waiting for one that has left.
struct PeerFailure : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

/// The processes a computation is spread over; this class is the one process that has it all.
/// Every call is collective: all processes make it, in the same order. Each collective first
/// asks whether a process has failed (one more small gather), so that a failure on some of the
/// processes stops them all (see Together).
class Processes
{
public:
  virtual ~Processes() = default;
  virtual int Rank() const { return 0; }
  virtual int Count() const { return 1; }
  /// Every process's bytes, in rank order, on every process.
  std::vector<std::vector<char>> AllGather(std::vector<char> mine)
  {
    this->Check(nullptr);
    return this->GatherParts(std::move(mine));
  }
  /// `out[r]` goes to process r; returns what each process sent to this one, in rank order.
  std::vector<std::vector<char>> AllToAll(std::vector<std::vector<char>> out)
  {
    this->Check(nullptr);
    return this->ExchangeParts(std::move(out));
  }
  /// The end of a run of collectives: throws PeerFailure if another process failed after its
  /// last collective.
  void Agree() { this->Check(nullptr); }
  /// Said by a process that failed (`why`) in place of its next collective: the others throw
  /// PeerFailure at the collective they are in or come to next, or at their Agree.
  void Fail(const std::string& why) { this->Check(&why); }

protected:
  /// The exchanges themselves, as AllGather and AllToAll.
  virtual std::vector<std::vector<char>> GatherParts(std::vector<char> mine) { return { std::move(mine) }; }
  virtual std::vector<std::vector<char>> ExchangeParts(std::vector<std::vector<char>> out) { return out; }

private:
  void Check(const std::string* failure)
  {
    if (this->Count() == 1)
    {
      return;
    }
    std::vector<char> mine;
    if (failure)
    {
      mine.push_back(1); // never empty: an empty part means "no failure here"
      mine.insert(mine.end(), failure->begin(), failure->end());
    }
    const std::vector<std::vector<char>> all = this->GatherParts(std::move(mine));
    for (int r = 0; r < this->Count() && !failure; ++r)
    {
      if (!all[r].empty())
      {
        throw PeerFailure("the process of rank " + std::to_string(r) + " (of " +
          std::to_string(this->Count()) + ") failed: " + std::string(all[r].begin() + 1, all[r].end()));
      }
    }
  }
};

/// Runs `work`, which makes collective calls on `processes`, so that an exception on any process
/// stops them all alike: the failing one rethrows its own, the others throw PeerFailure at the
/// collective they meet next or at the end of `work`, none waits for ever.
template <class Work>
void Together(Processes& processes, Work&& work)
{
  try
  {
    work();
  }
  catch (const PeerFailure&)
  {
    throw;
  }
  catch (const std::exception& e)
  {
    processes.Fail(e.what());
    throw;
  }
  catch (...)
  {
    processes.Fail("an unknown error");
    throw;
  }
  processes.Agree();
}

/// Every process's values, concatenated in rank order, on every process.
template <class T>
std::vector<T> GatherAll(Processes& processes, const std::vector<T>& mine)
{
  std::vector<char> bytes(mine.size() * sizeof(T));
  if (!bytes.empty())
  {
    std::memcpy(bytes.data(), mine.data(), bytes.size());
  }
  std::vector<T> all;
  for (const std::vector<char>& part : processes.AllGather(std::move(bytes)))
  {
    const std::size_t n = part.size() / sizeof(T);
    all.resize(all.size() + n);
    if (n)
    {
      std::memcpy(all.data() + all.size() - n, part.data(), part.size());
    }
  }
  return all;
}

/// Every process's box (each gives its own), in rank order, on every process.
std::vector<Box> GatherBoxes(Processes& processes, const Box& mine);

/// Copies the voxels of `region` from `source` (a buffer holding `sourceBox`) to `target` (one
/// holding `targetBox`); `region` lies in both.
template <class T>
void CopyRegion(const T* source, const Box& sourceBox, T* target, const Box& targetBox, const Box& region)
{
  const std::size_t row = std::size_t(region.Size(0)) * sizeof(T);
  for (long k = region.Lo[2]; k < region.Hi[2]; ++k)
  {
    for (long j = region.Lo[1]; j < region.Hi[1]; ++j)
    {
      std::memcpy(
        target + targetBox.Offset(region.Lo[0], j, k), source + sourceBox.Offset(region.Lo[0], j, k), row);
    }
  }
}

/// Moves an image from one spread to another: process r holds `source` over `sourceBoxes[r]`
/// and gives the voxels of `from[r]` (a part of its source box; parts that overlap must agree
/// there, as pieces sharing a boundary plane do); it receives into `target`, over
/// `targetBoxes[r]`, every voxel of that box that some `from` part holds.
template <class T>
void Redistribute(Processes& processes, const std::vector<Box>& from, const std::vector<Box>& sourceBoxes,
  const T* source, const std::vector<Box>& targetBoxes, T* target)
{
  const int me = processes.Rank(), count = processes.Count();
  if (int(from.size()) != count || int(sourceBoxes.size()) != count || int(targetBoxes.size()) != count)
  {
    throw std::logic_error("Redistribute: one box per process is needed.");
  }
  // This process's own part is copied straight across; the others' go through AllToAll.
  const Box own = Intersection(from[me], targetBoxes[me]);
  if (!own.Empty())
  {
    CopyRegion(source, sourceBoxes[me], target, targetBoxes[me], own);
  }
  std::vector<std::vector<char>> out(count);
  for (int r = 0; r < count; ++r)
  {
    if (r == me)
    {
      continue;
    }
    const Box region = Intersection(from[me], targetBoxes[r]);
    out[r].resize(region.Count() * sizeof(T));
    if (!region.Empty())
    {
      CopyRegion(source, sourceBoxes[me], reinterpret_cast<T*>(out[r].data()), region, region);
    }
  }
  const std::vector<std::vector<char>> in = processes.AllToAll(std::move(out));
  for (int r = 0; r < count; ++r)
  {
    const Box region = Intersection(from[r], targetBoxes[me]);
    if (r != me && !region.Empty())
    {
      if (in[r].size() != region.Count() * sizeof(T))
      {
        throw std::logic_error("Redistribute: a process sent a part of the wrong size.");
      }
      CopyRegion(reinterpret_cast<const T*>(in[r].data()), region, target, targetBoxes[me], region);
    }
  }
}
} // namespace mrnav

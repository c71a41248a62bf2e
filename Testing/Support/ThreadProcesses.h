// SPDX-License-Identifier: BSD-3-Clause
// mrnav::Processes as threads of one test program: `RunOnProcesses(n, work)` runs `work(group)`
// on n threads that exchange through shared mailboxes, so that the spread algorithms are tested
// at several process counts without MPI.
#pragma once

#include "Distribution.h"

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace mrnav
{
class ThreadProcesses final : public Processes
{
public:
  struct Shared
  {
    explicit Shared(int count)
      : Count(count)
      , Mail(count, std::vector<std::vector<char>>(count))
    {
    }
    const int Count;
    std::vector<std::vector<std::vector<char>>> Mail; // [from][to]
    std::mutex Mutex;
    std::condition_variable Turn;
    int Waiting = 0;
    long Generation = 0;
    bool Failed = false; // a thread left by an exception: the others must not wait for it

    void Barrier()
    {
      std::unique_lock<std::mutex> lock(this->Mutex);
      const long generation = this->Generation;
      if (++this->Waiting == this->Count)
      {
        this->Waiting = 0;
        ++this->Generation;
        this->Turn.notify_all();
        return;
      }
      this->Turn.wait(lock, [&] { return this->Generation != generation || this->Failed; });
      if (this->Generation == generation)
      {
        throw std::runtime_error("another process failed inside a collective call");
      }
    }

    void Fail()
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Failed = true;
      this->Turn.notify_all();
    }
  };

  ThreadProcesses(Shared& shared, int rank)
    : S(shared)
    , Me(rank)
  {
  }
  int Rank() const override { return this->Me; }
  int Count() const override { return this->S.Count; }

protected:
  std::vector<std::vector<char>> GatherParts(std::vector<char> mine) override
  {
    std::vector<std::vector<char>> out(this->S.Count, mine);
    return this->ExchangeParts(std::move(out));
  }

  std::vector<std::vector<char>> ExchangeParts(std::vector<std::vector<char>> out) override
  {
    for (int r = 0; r < this->S.Count; ++r)
    {
      this->S.Mail[this->Me][r] = std::move(out[r]);
    }
    this->S.Barrier();
    std::vector<std::vector<char>> in(this->S.Count);
    for (int r = 0; r < this->S.Count; ++r)
    {
      in[r] = std::move(this->S.Mail[r][this->Me]);
    }
    this->S.Barrier();
    return in;
  }

private:
  Shared& S;
  const int Me;
};

/// Runs `work` on `count` threads, each with its own rank; rethrows the first exception (of the
/// lowest rank: a thread that failed alone makes the others fail, not hang).
inline void RunOnProcesses(int count, const std::function<void(Processes&)>& work)
{
  ThreadProcesses::Shared shared(count);
  std::vector<std::exception_ptr> failures(count);
  std::vector<std::thread> threads;
  for (int r = 0; r < count; ++r)
  {
    threads.emplace_back(
      [&, r]
      {
        ThreadProcesses group(shared, r);
        try
        {
          work(group);
        }
        catch (...)
        {
          failures[r] = std::current_exception();
          shared.Fail();
        }
      });
  }
  for (std::thread& t : threads)
  {
    t.join();
  }
  for (const std::exception_ptr& failure : failures)
  {
    if (failure)
    {
      std::rethrow_exception(failure);
    }
  }
}
} // namespace mrnav

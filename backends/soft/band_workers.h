// The threads that render a frame's bands together (book 5.4): the calling
// thread and threads - 1 workers, started once with the backend and parked
// between frames, so that a frame starts no thread and allocates nothing. Each
// thread runs the same job with its own index; the job takes bands from a
// shared counter and renders them with that thread's own scratch.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace facet::soft {

class BandWorkers {
 public:
  using Job = void (*)(std::uint32_t thread, void* user);

  // Starts threads - 1 workers (threads 0 is taken as 1). Where the system
  // refuses a thread, fewer run: threads() says how many.
  explicit BandWorkers(std::uint32_t threads);
  ~BandWorkers();
  BandWorkers(const BandWorkers&) = delete;
  BandWorkers& operator=(const BandWorkers&) = delete;

  std::uint32_t threads() const { return std::uint32_t(workers_.size()) + 1; }

  // Runs job(i, user) on every thread, i = 0 on the caller, and returns once
  // every one has returned.
  void run(Job job, void* user);

 private:
  void work(std::uint32_t thread);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  Job job_ = nullptr;
  void* user_ = nullptr;
  std::uint64_t generation_ = 0;  // one more per run: a worker's signal to start
  std::uint32_t running_ = 0;     // workers still in this run's job
  bool stopping_ = false;
};

}  // namespace facet::soft

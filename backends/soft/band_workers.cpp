#include "backends/soft/band_workers.h"

#include <system_error>

namespace facet::soft {

BandWorkers::BandWorkers(std::uint32_t threads) {
  const std::uint32_t extra = threads > 1 ? threads - 1 : 0;
  workers_.reserve(extra);
  for (std::uint32_t i = 0; i < extra; ++i) {
    try {
      workers_.emplace_back([this, i] { work(i + 1); });
    } catch (const std::system_error&) {
      break;  // fewer threads, the same picture
    }
  }
}

BandWorkers::~BandWorkers() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  start_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void BandWorkers::run(Job job, void* user) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = job;
    user_ = user;
    running_ = std::uint32_t(workers_.size());
    ++generation_;
  }
  start_.notify_all();
  job(0, user);
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return running_ == 0; });
}

void BandWorkers::work(std::uint32_t thread) {
  std::uint64_t seen = 0;
  for (;;) {
    Job job = nullptr;
    void* user = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
      job = job_;
      user = user_;
    }
    job(thread, user);
    std::lock_guard<std::mutex> lock(mutex_);
    if (--running_ == 0) done_.notify_one();
  }
}

}  // namespace facet::soft

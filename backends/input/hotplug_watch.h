// Input nodes that appear, change and go while the program runs: inotify on
// the input folder (/dev/input) for IN_CREATE, IN_ATTRIB and IN_DELETE
// (inotify(7)), and a timerfd for retries. On a system with udev a node
// appears as root:root 0600 and udev gives it its group and mode a moment
// later (an IN_ATTRIB), so a node that refuses at first is retried on its
// IN_ATTRIB and after a short backoff (RetryBackoff), before the refusal is
// reported. Both fds go into the frame loop's poll set; nothing blocks.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "runtime/core/error.h"

namespace facet::evdev {

enum class NodeChange : unsigned char {
  appeared = 0,  // IN_CREATE, IN_MOVED_TO
  changed,       // IN_ATTRIB: its owner or mode changed
  removed,       // IN_DELETE, IN_MOVED_FROM
};

using NodeChangeCallback = void (*)(NodeChange change, const char* name, void* user);

class HotplugWatch {
 public:
  // device_unavailable naming the folder and the call that failed.
  static Result<HotplugWatch> open(const std::string& folder);
  HotplugWatch(HotplugWatch&& other) noexcept;
  HotplugWatch& operator=(HotplugWatch&& other) noexcept;
  HotplugWatch(const HotplugWatch&) = delete;
  HotplugWatch& operator=(const HotplugWatch&) = delete;
  ~HotplugWatch();

  int fd() const { return fd_; }
  // Reads every queued inotify event, calling `callback` for each one about
  // a name in the folder. An overflowed queue (IN_Q_OVERFLOW) is reported
  // as `changed` with an empty name: look at every node again.
  void read(NodeChangeCallback callback, void* user);

 private:
  HotplugWatch() = default;
  int fd_ = -1;
};

// Nodes to try again, each at its own time: 20 ms after the first refusal,
// doubling, max_attempts in all (about 5 s), in a fixed table.
class RetryBackoff {
 public:
  static constexpr std::size_t capacity = 16;
  static constexpr int max_attempts = 8;
  static constexpr std::int64_t first_delay_ns = 20'000'000;

  // Starts (or keeps) retrying `path` from `now_ns`; false when the table is full.
  bool schedule(const std::string& path, std::int64_t now_ns);
  // The next retry of `path` is due now (an IN_ATTRIB came for it).
  void hurry(const std::string& path, std::int64_t now_ns);
  void cancel(const std::string& path);
  // A path whose retry is due at `now_ns`, advanced to its next time; or
  // nullopt. `last` is set on its final attempt, after which it is forgotten.
  std::optional<std::string> take_due(std::int64_t now_ns, bool& last);
  // The earliest time a retry is due; nullopt when none waits.
  std::optional<std::int64_t> next_due() const;
  bool waiting(const std::string& path) const;

 private:
  struct Entry {
    std::string path;  // empty: a free entry
    std::int64_t due_ns = 0;
    int attempts = 0;
  };
  Entry* find(const std::string& path);
  std::array<Entry, capacity> entries_{};
};

// A timerfd on CLOCK_MONOTONIC armed at absolute times (timerfd_create(2)).
class RetryTimer {
 public:
  static Result<RetryTimer> open();
  RetryTimer(RetryTimer&& other) noexcept;
  RetryTimer& operator=(RetryTimer&& other) noexcept;
  RetryTimer(const RetryTimer&) = delete;
  RetryTimer& operator=(const RetryTimer&) = delete;
  ~RetryTimer();
  int fd() const { return fd_; }
  // Fires at `time_ns` (CLOCK_MONOTONIC); nullopt disarms.
  void arm(std::optional<std::int64_t> time_ns);
  void acknowledge();  // reads the expiry count so the fd is no longer readable

 private:
  RetryTimer() = default;
  int fd_ = -1;
};

std::int64_t monotonic_now_ns();

}  // namespace facet::evdev

// The frame loop's poll() set on Linux: one poll() over the display's fd, a
// signalfd for SIGINT and SIGTERM, a timerfd for deadlines, and the fds that
// input, GPIO and camera drivers add (add_fd), up to a fixed capacity. No
// code runs in a signal handler: SIGINT and SIGTERM are blocked and read from
// the signalfd (signalfd(2)), so a quit is seen between two polls, never in
// the middle of a libdrm call. Deadlines are CLOCK_MONOTONIC nanoseconds, the
// time of loop::SteadyClock, armed as absolute timerfd times (timerfd_create(2),
// TFD_TIMER_ABSTIME): a wait with nothing to do sleeps in the kernel.
//
// Create it on the main thread before any other thread starts, so that the
// threads inherit the blocked signals; the destructor restores the mask.
#pragma once

#include <poll.h>
#include <signal.h>

#include <array>
#include <cstddef>
#include <memory>

#include "runtime/loop/event_source.h"

namespace facet::loop {

struct EventLoopDesc {
  bool quit_on_signals = true;  // SIGINT and SIGTERM through a signalfd
};

class EventLoop final : public EventSource {
 public:
  // fds add_fd takes: eight evdev devices and hotplug (10), GPIO chips and their
  // watch, the camera and its retry, the display, the console: room for all.
  static constexpr std::size_t capacity = 32;

  // device_unavailable naming the call (signalfd, timerfd_create) that failed.
  static Result<std::unique_ptr<EventLoop>> create(const EventLoopDesc& desc = {});
  ~EventLoop() override;
  EventLoop(const EventLoop&) = delete;
  EventLoop& operator=(const EventLoop&) = delete;

  Result<std::int32_t> add_fd(int fd, std::uint32_t events, FdCallback callback, void* user) override;
  void remove_fd(std::int32_t id) override;
  Result<Wake> wait_until(std::optional<std::int64_t> deadline_ns) override;
  bool quit_requested() const override { return quit_signal_ != 0; }

  int quit_signal() const { return quit_signal_; }  // SIGINT or SIGTERM once asked; 0 before

 private:
  struct Watch {
    int fd = -1;  // -1: a free slot
    short events = 0;
    FdCallback callback = nullptr;
    void* user = nullptr;
  };
  EventLoop() = default;
  Status arm_timer(std::optional<std::int64_t> deadline_ns);
  std::size_t fill_poll_set(std::int32_t* watch_of_entry);
  bool read_signals();
  bool read_timer();

  int signal_fd_ = -1;
  int timer_fd_ = -1;
  bool restore_mask_ = false;
  sigset_t old_mask_{};
  int quit_signal_ = 0;
  std::array<Watch, capacity> watches_{};
  std::array<pollfd, capacity + 2> poll_set_{};
};

}  // namespace facet::loop

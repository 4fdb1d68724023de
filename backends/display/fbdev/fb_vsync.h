// FBIO_WAITFORVSYNC where it works, and not at all where it does not. Many
// fbdev drivers lack it (ENOTTY; EINVAL from some, ENOSYS under qemu-user),
// and on some it waits for a refresh that never comes until a timeout of the
// driver's. Each wait is timed on the clock: an error or a wait longer than
// the timeout is a failure. After `failures_allowed` failures in a row the
// waiter says so once in the log and never calls the ioctl again; the display
// then paces its frames on the clock instead.
#pragma once

#include <cstdint>

#include "backends/display/fbdev/fb_device.h"
#include "backends/display/fbdev/fbdev_display_desc.h"
#include "runtime/loop/clock.h"

namespace facet::fbdev {

class VsyncWaiter {
 public:
  VsyncWaiter(FbDevice& device, loop::Clock& clock, std::int32_t timeout_ms, std::int32_t failures_allowed,
              FbdevLog log);

  // Waits for the next vertical blank: true when it came in time; false when
  // the wait failed or the waiter is off (nothing is called then).
  bool wait();
  bool enabled() const { return enabled_; }
  std::uint64_t waits() const { return waits_; }        // ioctls made
  std::uint64_t failures() const { return failures_; }  // of them, failed

 private:
  void fail(const char* why, int error);

  FbDevice& device_;
  loop::Clock& clock_;
  std::int64_t timeout_ns_;
  std::int32_t failures_allowed_;
  FbdevLog log_;
  bool enabled_ = true;
  std::int32_t in_a_row_ = 0;
  std::uint64_t waits_ = 0, failures_ = 0;
};

}  // namespace facet::fbdev

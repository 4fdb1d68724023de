// The self-disabling FBIO_WAITFORVSYNC (fb_vsync.h).
#include "backends/display/fbdev/fb_vsync.h"

#include <cstring>
#include <string>

namespace facet::fbdev {

VsyncWaiter::VsyncWaiter(FbDevice& device, loop::Clock& clock, std::int32_t timeout_ms, std::int32_t failures_allowed,
                         FbdevLog log)
    : device_(device),
      clock_(clock),
      timeout_ns_(std::int64_t(timeout_ms) * 1'000'000),
      failures_allowed_(failures_allowed < 1 ? 1 : failures_allowed),
      log_(log) {}

bool VsyncWaiter::wait() {
  if (!enabled_) return false;
  const std::int64_t start = clock_.now_ns();
  const int error = device_.wait_for_vsync();
  ++waits_;
  if (error != 0) {
    fail("failed", error);
    return false;
  }
  if (clock_.now_ns() - start > timeout_ns_) {
    fail("took longer than the flip timeout", 0);
    return false;
  }
  in_a_row_ = 0;
  return true;
}

void VsyncWaiter::fail(const char* why, int error) {
  ++failures_;
  if (++in_a_row_ < failures_allowed_) return;
  enabled_ = false;
  std::string line = device_.path() + ": FBIO_WAITFORVSYNC " + why;
  if (error != 0) line += std::string(" (") + std::strerror(error) + ")";
  line += " " + std::to_string(in_a_row_) + " times in a row: no longer called; frames are paced by the clock";
  log_line(log_, line);
}

}  // namespace facet::fbdev

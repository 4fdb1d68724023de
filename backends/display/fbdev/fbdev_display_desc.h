// What the fbdev display is asked for: the display interface's DisplayDesc,
// where `device` is the node (/dev/fbN; empty: /dev/fb0), and the seams a test
// replaces: the device itself (a fake FbDevice), the clock that paces frames
// where the driver has no vsync wait, and the log.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "backends/display/display.h"
#include "backends/display/fbdev/fb_device.h"
#include "runtime/loop/clock.h"

namespace facet::fbdev {

// One line for the tools to print ("/dev/fb0: ..."), from the display's thread.
struct FbdevLog {
  void (*write)(void* user, std::string_view line) = nullptr;  // nullptr: stderr
  void* user = nullptr;
};

void log_line(const FbdevLog& log, const std::string& line);

// The fbdev meaning of DisplayDesc's fields:
// - device: the node, /dev/fbN; empty: /dev/fb0.
// - mode: preferred or current (what the framebuffer is set to; fbdev has no
//   list of modes), or WxH equal to it; another size is unsupported.
// - format: undefined, or the framebuffer's own (from its bit fields).
// - present: vsync and mailbox pan at the refresh and wait for it at the next
//   acquire; immediate pans without waiting (it may tear).
// - buffers: 2 where the virtual height holds two screens (3 is taken as 2);
//   else one, the visible one, that the shadow is copied into.
// - flip_timeout_ms: the longest FBIO_WAITFORVSYNC may take before it counts
//   as failed.
struct FbdevDisplayDesc {
  display::DisplayDesc display;
  std::unique_ptr<FbDevice> device;  // null: open display.device
  loop::Clock* clock = nullptr;      // null: the steady clock
  // Consecutive FBIO_WAITFORVSYNC failures (unsupported, or longer than
  // flip_timeout_ms) after which it is called no more, logged once.
  std::int32_t vsync_failures_allowed = 3;
  FbdevLog log;
};

}  // namespace facet::fbdev

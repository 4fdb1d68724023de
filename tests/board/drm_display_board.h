// What the board tests of facet's DRM display (drm_display_*_test.cpp) share:
// the fixture that requires vkms, a desc for a mode on its Virtual-1
// connector with the display's log printed, and the wait for every flip
// presented.
#pragma once

#include <gtest/gtest.h>

#include "backends/display/drm/drm_display.h"
#include "backends/loop/event_loop.h"
#include "backends/loop/frame_loop.h"

namespace facet::board {

// Requires vkms's card with a connected connector: skips outside the board,
// fails on it. No fd of the test is left open (DRM master stays free).
class VkmsDisplayTest : public ::testing::Test {
 protected:
  void SetUp() override;
};

// Virtual-1 at `mode` ("640x480", "current"), the display's log lines printed.
drm::DrmDisplayDesc vkms_desc(const char* mode);

// Reads flip events until no presented frame is waiting for one.
::testing::AssertionResult wait_all_flips(display::Display& display);

// Runs `app` on `display` in a game-mode frame loop over `events` (the poll
// set, with SIGINT and SIGTERM on its signalfd) until `max_frames` (0: a quit).
Result<loop::LoopEnd> run_game_loop(display::Display& display, loop::EventLoop& events, const loop::FrameApp& app,
                                    std::uint64_t max_frames);

}  // namespace facet::board

// The DRM display board tests' fixture and helpers (drm_display_board.h).
#include "tests/board/drm_display_board.h"

#include <poll.h>

#include <cstdio>
#include <string>

#include "runtime/loop/clock.h"
#include "tests/board/drm_card.h"

namespace facet::board {

namespace {

constexpr int kFlipTimeoutMs = 2000;

void print_line(void* /*user*/, std::string_view line) {
  std::printf("drm: %.*s\n", static_cast<int>(line.size()), line.data());
  std::fflush(stdout);  // the log survives a crash of the test program
}

}  // namespace

void VkmsDisplayTest::SetUp() {
  std::string error;
  const bool found = open_connected_card("vkms", error) != nullptr;  // closed again at once
  FACET_REQUIRE_DEVICE(found, error);
}

drm::DrmDisplayDesc vkms_desc(const char* mode) {
  drm::DrmDisplayDesc desc;
  desc.display.connector = "Virtual-1";
  auto request = display::parse_mode_request(mode);
  EXPECT_TRUE(request.ok()) << mode;
  if (request) desc.display.mode = *request;
  desc.log = drm::DrmLog{print_line, nullptr};
  return desc;
}

::testing::AssertionResult wait_all_flips(display::Display& display) {
  while (display.timing().pending > 0) {
    pollfd readable{display.event_fd(), POLLIN, 0};
    if (::poll(&readable, 1, kFlipTimeoutMs) != 1) {
      return ::testing::AssertionFailure() << "no flip event within " << kFlipTimeoutMs << " ms";
    }
    if (Status events = display.dispatch_events(); !events) return ::testing::AssertionFailure() << events.message();
  }
  return ::testing::AssertionSuccess();
}

Result<loop::LoopEnd> run_game_loop(display::Display& display, loop::EventLoop& events, const loop::FrameApp& app,
                                    std::uint64_t max_frames) {
  loop::SteadyClock clock;
  loop::FrameLoopDesc desc;
  desc.display = &display;
  desc.events = &events;
  desc.clock = &clock;
  desc.pacing.mode = loop::LoopMode::game;
  desc.app = app;
  desc.max_frames = max_frames;
  Result<std::unique_ptr<loop::FrameLoop>> frame_loop = loop::FrameLoop::create(desc);
  if (!frame_loop) return frame_loop.error();
  return (*frame_loop)->run();
}

}  // namespace facet::board

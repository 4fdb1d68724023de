// The fbdev display on a framebuffer in memory: pans that alternate, the
// virtual height grown for them or one buffer where it cannot be, the vsync
// wait that turns itself off, the bytes of a frame (turned too), blanking,
// and the requests and screens it refuses.
#include "backends/display/fbdev/fbdev_display.h"

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "tests/display/fbdev/fake_fb_device.h"

namespace facet::fbdev {
namespace {

using testing::FakeFbState;

struct Opened {
  std::unique_ptr<FbdevDisplay> display;
  std::vector<std::string> log;
};

void keep_line(void* user, std::string_view line) { static_cast<std::vector<std::string>*>(user)->emplace_back(line); }

Result<std::unique_ptr<FbdevDisplay>> open_fake(FakeFbState& state, loop::FakeClock& clock,
                                                std::vector<std::string>& log, display::DisplayDesc display = {}) {
  state.clock = &clock;
  FbdevDisplayDesc desc;
  desc.display = display;
  desc.device = testing::fake_device(state);
  desc.clock = &clock;
  desc.log = {keep_line, &log};
  return FbdevDisplay::open(std::move(desc));
}

// Fills the target's logical image with a colour of the frame's number and presents it.
void draw_frame(FbdevDisplay& display, std::uint32_t value) {
  Result<display::Target> target = display.acquire();
  ASSERT_TRUE(target) << target.error().message;
  const ColorSurface& color = target->cpu.color;
  for (std::int32_t y = 0; y < color.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(static_cast<std::uint8_t*>(color.pixels) + y * color.stride_bytes);
    for (std::int32_t x = 0; x < color.width; ++x) row[x] = value + std::uint32_t(y * color.width + x);
  }
  ASSERT_TRUE(display.present());
}

std::uint32_t screen_pixel(const FakeFbState& state, std::uint32_t screen, std::uint32_t x, std::uint32_t y) {
  std::uint32_t pixel = 0;
  const std::size_t at = std::size_t(screen * state.variable.yres + y) * state.fixed.line_length + x * 4;
  std::memcpy(&pixel, state.memory.data() + at, 4);
  return pixel;
}

TEST(FbdevDisplay, PansBetweenTwoScreensAndWaitsForTheRefreshAtTheNextAcquire) {
  FakeFbState state;
  testing::set_screen(state, 16, 8, 2);
  loop::FakeClock clock;
  std::vector<std::string> log;
  auto display = open_fake(state, clock, log);
  ASSERT_TRUE(display) << display.error().message;
  FbdevDisplay& fb = **display;
  EXPECT_EQ(fb.info().driver, "fbdev");
  EXPECT_EQ(fb.info().device, "/dev/fb-fake");
  EXPECT_EQ(fb.info().format, PixelFormat::xrgb8888);
  EXPECT_EQ(fb.info().buffer_count, 2);
  EXPECT_TRUE(fb.output().panning);
  EXPECT_FALSE(fb.output().grew_virtual);
  EXPECT_TRUE(state.puts.empty());

  for (std::uint32_t frame = 1; frame <= 4; ++frame) draw_frame(fb, frame * 1000);
  EXPECT_EQ(state.pans, (std::vector<std::uint32_t>{8, 0, 8, 0}));
  EXPECT_EQ(state.vsync_waits, 3);  // before frames 2, 3 and 4; frame 4's refresh is still to come
  EXPECT_FALSE(fb.target_ready());
  EXPECT_EQ(fb.timing().presented, 4u);
  EXPECT_EQ(fb.timing().flips, 3u);
  EXPECT_EQ(fb.timing().last.frame, 3u);
  // Frame 3 is in screen 1 (yoffset 8), frame 4 in screen 0.
  EXPECT_EQ(screen_pixel(state, 1, 0, 0), 3000u);
  EXPECT_EQ(screen_pixel(state, 0, 5, 2), 4000u + 2 * 16 + 5);
  EXPECT_EQ(screen_pixel(state, 1, 15, 7), 3000u + 7 * 16 + 15);
}

TEST(FbdevDisplay, GrowsTheVirtualHeightForPanAndPutsItBackOnClose) {
  FakeFbState state;
  testing::set_screen(state, 16, 8, 1);
  loop::FakeClock clock;
  std::vector<std::string> log;
  {
    auto display = open_fake(state, clock, log);
    ASSERT_TRUE(display) << display.error().message;
    EXPECT_TRUE((*display)->output().grew_virtual);
    EXPECT_EQ((*display)->output().virtual_height, 16u);
    EXPECT_EQ((*display)->info().buffer_count, 2);
    draw_frame(**display, 1);
    EXPECT_EQ(state.pans, (std::vector<std::uint32_t>{8}));
  }
  EXPECT_EQ(state.puts, (std::vector<std::uint32_t>{16, 8}));
  EXPECT_EQ(state.variable.yres_virtual, 8u);
  EXPECT_EQ(state.variable.yoffset, 0u);
}

TEST(FbdevDisplay, PansBackToTheRowsFoundOnClose) {
  FakeFbState state;
  testing::set_screen(state, 16, 8, 2);
  loop::FakeClock clock;
  std::vector<std::string> log;
  {
    auto display = open_fake(state, clock, log);
    ASSERT_TRUE(display);
    draw_frame(**display, 1);
  }
  EXPECT_EQ(state.pans, (std::vector<std::uint32_t>{8, 0}));
}

TEST(FbdevDisplay, OneBufferWhereTheVirtualHeightCannotGrow) {
  FakeFbState state;
  testing::set_screen(state, 16, 8, 1);
  state.max_virtual_height = 0;
  loop::FakeClock clock;
  std::vector<std::string> log;
  auto display = open_fake(state, clock, log);
  ASSERT_TRUE(display) << display.error().message;
  FbdevDisplay& fb = **display;
  EXPECT_EQ(fb.info().buffer_count, 1);
  EXPECT_FALSE(fb.output().panning);
  draw_frame(fb, 10);
  draw_frame(fb, 20);
  EXPECT_TRUE(state.pans.empty());
  EXPECT_EQ(screen_pixel(state, 0, 3, 1), 20u + 16 + 3);
  EXPECT_EQ(state.vsync_waits, 1);  // frames are still paced by the refresh
  bool logged = false;
  for (const std::string& line : log) logged |= line.find("one buffer, no pan") != std::string::npos;
  EXPECT_TRUE(logged);
}

TEST(FbdevDisplay, NoPanStepMeansOneBufferWithoutTryingToGrow) {
  FakeFbState state;
  testing::set_screen(state, 16, 8, 2);
  state.fixed.ypanstep = 0;
  loop::FakeClock clock;
  std::vector<std::string> log;
  auto display = open_fake(state, clock, log);
  ASSERT_TRUE(display);
  EXPECT_EQ((*display)->info().buffer_count, 1);
  EXPECT_TRUE(state.puts.empty());
  draw_frame(**display, 1);
  EXPECT_TRUE(state.pans.empty());
}

TEST(FbdevDisplay, AFailingVsyncWaitIsCalledThreeTimesWarnedOnceAndThenFramesArePacedByTheClock) {
  FakeFbState state;
  testing::set_screen(state, 16, 8, 2);
  state.vsync_error = ENOTTY;
  loop::FakeClock clock(1'000'000'000);
  std::vector<std::string> log;
  auto display = open_fake(state, clock, log);
  ASSERT_TRUE(display);
  FbdevDisplay& fb = **display;
  for (std::uint32_t frame = 1; frame <= 10; ++frame) draw_frame(fb, frame);
  EXPECT_EQ(state.vsync_waits, 3);
  EXPECT_FALSE(fb.vsync().enabled());
  EXPECT_EQ(fb.vsync().failures(), 3u);
  int warnings = 0;
  for (const std::string& line : log) warnings += line.find("FBIO_WAITFORVSYNC") != std::string::npos;
  EXPECT_EQ(warnings, 1);
  // Nine refreshes waited for on the clock at 60 Hz (no pixel clock: the default).
  EXPECT_EQ(clock.now_ns() - 1'000'000'000, 9 * 16'666'667);
  EXPECT_EQ(fb.timing().flips, 9u);
  EXPECT_EQ(state.pans.size(), 10u);
}

TEST(FbdevDisplay, AVsyncWaitLongerThanTheTimeoutCountsAsAFailure) {
  FakeFbState state;
  testing::set_screen(state, 16, 8, 2);
  state.vsync_takes_ns = 300'000'000;
  loop::FakeClock clock;
  std::vector<std::string> log;
  display::DisplayDesc request;
  request.flip_timeout_ms = 100;
  auto display = open_fake(state, clock, log, request);
  ASSERT_TRUE(display);
  for (std::uint32_t frame = 1; frame <= 6; ++frame) draw_frame(**display, frame);
  EXPECT_EQ(state.vsync_waits, 3);
  EXPECT_FALSE((*display)->vsync().enabled());
}

TEST(FbdevDisplay, AVsyncWaitThatWorksAgainResetsTheCount) {
  FakeFbState state;
  testing::set_screen(state, 16, 8, 2);
  loop::FakeClock clock;
  std::vector<std::string> log;
  auto display = open_fake(state, clock, log);
  ASSERT_TRUE(display);
  for (int round = 0; round < 4; ++round) {
    state.vsync_error = EIO;
    draw_frame(**display, 1);
    draw_frame(**display, 2);
    state.vsync_error = 0;
    draw_frame(**display, 3);
  }
  EXPECT_TRUE((*display)->vsync().enabled());
  EXPECT_EQ((*display)->vsync().failures(), 7u);  // round 0 fails once, the others twice: never three in a row
}

TEST(FbdevDisplay, ImmediateNeverWaits) {
  FakeFbState state;
  testing::set_screen(state, 16, 8, 2);
  loop::FakeClock clock;
  std::vector<std::string> log;
  display::DisplayDesc request;
  request.present = display::PresentMode::immediate;
  auto display = open_fake(state, clock, log, request);
  ASSERT_TRUE(display);
  for (std::uint32_t frame = 1; frame <= 5; ++frame) draw_frame(**display, frame);
  EXPECT_EQ(state.vsync_waits, 0);
  EXPECT_EQ(clock.now_ns(), 0);
  EXPECT_EQ((*display)->timing().flips, 5u);
  EXPECT_EQ(state.pans, (std::vector<std::uint32_t>{8, 0, 8, 0, 8}));
}

TEST(FbdevDisplay, ATurnedPanelGetsTheLogicalImageTurned) {
  FakeFbState state;
  testing::set_screen(state, 16, 8, 2);
  loop::FakeClock clock;
  std::vector<std::string> log;
  display::DisplayDesc request;
  request.rotation = Rotation::cw90;
  auto display = open_fake(state, clock, log, request);
  ASSERT_TRUE(display);
  EXPECT_EQ((*display)->info().width, 8);
  EXPECT_EQ((*display)->info().height, 16);
  draw_frame(**display, 100);
  // Logical (x, y) of the 8x16 image lands at (16 - 1 - y, x) on the 16x8 screen.
  for (std::uint32_t y = 0; y < 16; ++y)
    for (std::uint32_t x = 0; x < 8; ++x) ASSERT_EQ(screen_pixel(state, 1, 15 - y, x), 100u + y * 8 + x);
}

TEST(FbdevDisplay, BandsWrittenToTheOutputAreNotOverwrittenByTheShadow) {
  FakeFbState state;
  testing::set_screen(state, 16, 8, 2);
  loop::FakeClock clock;
  std::vector<std::string> log;
  auto display = open_fake(state, clock, log);
  ASSERT_TRUE(display);
  Result<display::Target> target = (*display)->acquire();
  ASSERT_TRUE(target);
  const ColorSurface& out = target->cpu.output.surface;
  EXPECT_EQ(out.stride_bytes, 64);
  auto* row = reinterpret_cast<std::uint32_t*>(static_cast<std::uint8_t*>(out.pixels) + 3 * out.stride_bytes);
  row[4] = 0xABCDEFu;
  ASSERT_TRUE((*display)->present({display::CpuWritten::output}));
  EXPECT_EQ(screen_pixel(state, 1, 4, 3), 0xABCDEFu);
  EXPECT_EQ(state.pans, (std::vector<std::uint32_t>{8}));
}

TEST(FbdevDisplay, BlanksAndUnblanksAndUnblanksOnClose) {
  FakeFbState state;
  testing::set_screen(state, 16, 8, 2);
  loop::FakeClock clock;
  std::vector<std::string> log;
  {
    auto display = open_fake(state, clock, log);
    ASSERT_TRUE(display);
    ASSERT_TRUE((*display)->set_power(false));
    EXPECT_FALSE((*display)->powered());
    draw_frame(**display, 1);  // frames go on while blanked
    ASSERT_TRUE((*display)->set_power(true));
    ASSERT_TRUE((*display)->set_power(false));
  }
  EXPECT_EQ(state.blanks,
            (std::vector<int>{FB_BLANK_POWERDOWN, FB_BLANK_UNBLANK, FB_BLANK_POWERDOWN, FB_BLANK_UNBLANK}));
}

TEST(FbdevDisplay, ADriverWithoutBlankingSaysUnsupported) {
  FakeFbState state;
  testing::set_screen(state, 16, 8, 2);
  state.blank_error = EINVAL;
  loop::FakeClock clock;
  std::vector<std::string> log;
  auto display = open_fake(state, clock, log);
  ASSERT_TRUE(display);
  Status off = (*display)->set_power(false);
  EXPECT_EQ(off.code(), ErrorCode::unsupported);
  EXPECT_NE(off.message().find("/dev/fb-fake"), std::string::npos);
  EXPECT_TRUE((*display)->powered());
}

TEST(FbdevDisplay, AnRgb565ScreenIsRgb565) {
  FakeFbState state;
  testing::set_screen(state, 16, 8, 2, 16);
  loop::FakeClock clock;
  std::vector<std::string> log;
  auto display = open_fake(state, clock, log);
  ASSERT_TRUE(display) << display.error().message;
  EXPECT_EQ((*display)->info().format, PixelFormat::rgb565);
  EXPECT_EQ((*display)->info().bytes_per_buffer, 16u * 8u * 2u);
  EXPECT_EQ((*display)->info().shadow_bytes, 16u * 8u * 2u);
}

TEST(FbdevDisplay, RefusesAnotherFormatOrSizeThanTheScreens) {
  FakeFbState state;
  testing::set_screen(state, 16, 8, 2);
  loop::FakeClock clock;
  std::vector<std::string> log;
  display::DisplayDesc request;
  request.format = PixelFormat::rgb565;
  auto display = open_fake(state, clock, log, request);
  ASSERT_FALSE(display);
  EXPECT_EQ(display.code(), ErrorCode::unsupported);
  EXPECT_NE(display.error().message.find("XRGB8888"), std::string::npos) << display.error().message;
  request = {};
  request.mode = display::parse_mode_request("640x480").value();
  display = open_fake(state, clock, log, request);
  ASSERT_FALSE(display);
  EXPECT_NE(display.error().message.find("16x8"), std::string::npos) << display.error().message;
  request.mode = display::parse_mode_request("16x8").value();
  EXPECT_TRUE(open_fake(state, clock, log, request));
}

TEST(FbdevDisplay, RefusesScreenInfoThatDoesNotFitItsMemory) {
  FakeFbState state;
  testing::set_screen(state, 16, 8, 2);
  state.fixed.line_length = 32;  // less than 16 pixels of 4 bytes
  loop::FakeClock clock;
  std::vector<std::string> log;
  auto display = open_fake(state, clock, log);
  ASSERT_FALSE(display);
  EXPECT_EQ(display.code(), ErrorCode::bad_format);
  testing::set_screen(state, 16, 8, 2);
  state.fixed.smem_len = 100;
  display = open_fake(state, clock, log);
  ASSERT_FALSE(display);
  EXPECT_NE(display.error().message.find("100 bytes of screen memory"), std::string::npos);
  testing::set_screen(state, 16, 8, 2);
  state.variable.yres = 0;
  EXPECT_EQ(open_fake(state, clock, log).code(), ErrorCode::bad_format);
}

TEST(FbdevDisplay, ANodeThatIsNotThereIsNamed) {
  FbdevDisplayDesc desc;
  desc.display.device = "/nonexistent/fb7";
  auto display = FbdevDisplay::open(std::move(desc));
  ASSERT_FALSE(display);
  EXPECT_EQ(display.code(), ErrorCode::device_unavailable);
  EXPECT_NE(display.error().message.find("/nonexistent/fb7"), std::string::npos);
}

TEST(FbdevDisplay, AFileThatIsNotAFramebufferIsNamed) {
  FbdevDisplayDesc desc;
  desc.display.device = "/dev/null";
  auto display = FbdevDisplay::open(std::move(desc));
  ASSERT_FALSE(display);
  EXPECT_EQ(display.code(), ErrorCode::device_unavailable);
  EXPECT_NE(display.error().message.find("/dev/null: FBIOGET_FSCREENINFO"), std::string::npos)
      << display.error().message;
}

}  // namespace
}  // namespace facet::fbdev

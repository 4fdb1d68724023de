// The fbdev display on a framebuffer in memory: pans that alternate, the
// virtual height grown for them or one buffer where it cannot be, the vsync
// wait that turns itself off, the bytes of a frame (turned too), blanking,
// and the requests and screens it refuses.
#include "backends/display/fbdev/fbdev_display.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "tests/display/fbdev/fake_fb_device.h"

namespace facet::fbdev {
namespace {

using testing::FakeFbState;

void keep_line(void* user, std::string_view line) { static_cast<std::vector<std::string>*>(user)->emplace_back(line); }

// A fake framebuffer of 16x8 XRGB8888 with two screens of virtual height,
// its clock and the display's log.
class FbdevDisplayTest : public ::testing::Test {
 protected:
  void SetUp() override { testing::set_screen(state, 16, 8, 2); }

  Result<std::unique_ptr<FbdevDisplay>> open(display::DisplayDesc display = {}) {
    state.clock = &clock;
    FbdevDisplayDesc desc;
    desc.display = display;
    desc.device = testing::fake_device(state);
    desc.clock = &clock;
    desc.log = {keep_line, &log};
    return FbdevDisplay::open(std::move(desc));
  }
  // Opens with `display`, failing the test where it does not open.
  std::unique_ptr<FbdevDisplay> opened(display::DisplayDesc display = {}) {
    Result<std::unique_ptr<FbdevDisplay>> made = open(display);
    EXPECT_TRUE(made) << made.error().message;
    return made ? std::move(*made) : nullptr;
  }
  int lines_with(const std::string& text) const {
    int count = 0;
    for (const std::string& line : log) count += line.find(text) != std::string::npos;
    return count;
  }

  FakeFbState state;
  loop::FakeClock clock;
  std::vector<std::string> log;
};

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

TEST_F(FbdevDisplayTest, PansBetweenTwoScreensAndWaitsForTheRefreshAtTheNextAcquire) {
  auto fb = opened();
  ASSERT_TRUE(fb);
  EXPECT_EQ(fb->info().driver, "fbdev");
  EXPECT_EQ(fb->info().device, "/dev/fb-fake");
  EXPECT_EQ(fb->info().format, PixelFormat::xrgb8888);
  EXPECT_EQ(fb->info().buffer_count, 2);
  EXPECT_TRUE(fb->output().panning);
  EXPECT_FALSE(fb->output().grew_virtual);
  EXPECT_TRUE(state.puts.empty());

  for (std::uint32_t frame = 1; frame <= 4; ++frame) draw_frame(*fb, frame * 1000);
  EXPECT_EQ(state.pans, (std::vector<std::uint32_t>{8, 0, 8, 0}));
  EXPECT_EQ(state.vsync_waits, 3);  // before frames 2, 3 and 4; frame 4's refresh is still to come
  EXPECT_FALSE(fb->target_ready());
  EXPECT_EQ(fb->timing().presented, 4u);
  EXPECT_EQ(fb->timing().flips, 3u);
  EXPECT_EQ(fb->timing().last.frame, 3u);
  // Frame 3 is in screen 1 (yoffset 8), frame 4 in screen 0.
  EXPECT_EQ(screen_pixel(state, 1, 0, 0), 3000u);
  EXPECT_EQ(screen_pixel(state, 0, 5, 2), 4000u + 2 * 16 + 5);
  EXPECT_EQ(screen_pixel(state, 1, 15, 7), 3000u + 7 * 16 + 15);
}

TEST_F(FbdevDisplayTest, GrowsTheVirtualHeightForPanAndPutsItBackOnClose) {
  testing::set_screen(state, 16, 8, 1);
  {
    auto fb = opened();
    ASSERT_TRUE(fb);
    EXPECT_TRUE(fb->output().grew_virtual);
    EXPECT_EQ(fb->output().virtual_height, 16u);
    EXPECT_EQ(fb->info().buffer_count, 2);
    draw_frame(*fb, 1);
    EXPECT_EQ(state.pans, (std::vector<std::uint32_t>{8}));
  }
  EXPECT_EQ(state.puts, (std::vector<std::uint32_t>{16, 8}));
  EXPECT_EQ(state.variable.yres_virtual, 8u);
  EXPECT_EQ(state.variable.yoffset, 0u);
}

TEST_F(FbdevDisplayTest, PansBackToTheRowsFoundOnClose) {
  {
    auto fb = opened();
    ASSERT_TRUE(fb);
    draw_frame(*fb, 1);
  }
  EXPECT_EQ(state.pans, (std::vector<std::uint32_t>{8, 0}));
}

TEST_F(FbdevDisplayTest, OneBufferWhereTheVirtualHeightCannotGrow) {
  testing::set_screen(state, 16, 8, 1);
  state.max_virtual_height = 0;
  auto fb = opened();
  ASSERT_TRUE(fb);
  EXPECT_EQ(fb->info().buffer_count, 1);
  EXPECT_FALSE(fb->output().panning);
  draw_frame(*fb, 10);
  draw_frame(*fb, 20);
  EXPECT_TRUE(state.pans.empty());
  EXPECT_EQ(screen_pixel(state, 0, 3, 1), 20u + 16 + 3);
  EXPECT_EQ(state.vsync_waits, 1);  // frames are still paced by the refresh
  EXPECT_EQ(lines_with("one buffer, no pan"), 1);
}

TEST_F(FbdevDisplayTest, NoPanStepMeansOneBufferWithoutTryingToGrow) {
  state.fixed.ypanstep = 0;
  auto fb = opened();
  ASSERT_TRUE(fb);
  EXPECT_EQ(fb->info().buffer_count, 1);
  EXPECT_TRUE(state.puts.empty());
  draw_frame(*fb, 1);
  EXPECT_TRUE(state.pans.empty());
}

TEST_F(FbdevDisplayTest, AFailingVsyncWaitIsCalledThreeTimesWarnedOnceAndThenFramesArePacedByTheClock) {
  state.vsync_error = ENOTTY;
  clock.advance(1'000'000'000);
  auto fb = opened();
  ASSERT_TRUE(fb);
  for (std::uint32_t frame = 1; frame <= 10; ++frame) draw_frame(*fb, frame);
  EXPECT_EQ(state.vsync_waits, 3);
  EXPECT_FALSE(fb->vsync().enabled());
  EXPECT_EQ(fb->vsync().failures(), 3u);
  EXPECT_EQ(lines_with("FBIO_WAITFORVSYNC"), 1);
  // Nine refreshes waited for on the clock at 60 Hz (no pixel clock: the default).
  EXPECT_EQ(clock.now_ns() - 1'000'000'000, 9 * 16'666'667);
  EXPECT_EQ(fb->timing().flips, 9u);
  EXPECT_EQ(state.pans.size(), 10u);
}

TEST_F(FbdevDisplayTest, AVsyncWaitLongerThanTheTimeoutCountsAsAFailure) {
  state.vsync_takes_ns = 300'000'000;
  display::DisplayDesc request;
  request.flip_timeout_ms = 100;
  auto fb = opened(request);
  ASSERT_TRUE(fb);
  for (std::uint32_t frame = 1; frame <= 6; ++frame) draw_frame(*fb, frame);
  EXPECT_EQ(state.vsync_waits, 3);
  EXPECT_FALSE(fb->vsync().enabled());
}

TEST_F(FbdevDisplayTest, AVsyncWaitThatWorksAgainResetsTheCount) {
  auto fb = opened();
  ASSERT_TRUE(fb);
  for (int round = 0; round < 4; ++round) {
    state.vsync_error = EIO;
    draw_frame(*fb, 1);
    draw_frame(*fb, 2);
    state.vsync_error = 0;
    draw_frame(*fb, 3);
  }
  EXPECT_TRUE(fb->vsync().enabled());
  EXPECT_EQ(fb->vsync().failures(), 7u);  // round 0 fails once, the others twice: never three in a row
}

TEST_F(FbdevDisplayTest, ImmediateNeverWaits) {
  display::DisplayDesc request;
  request.present = display::PresentMode::immediate;
  auto fb = opened(request);
  ASSERT_TRUE(fb);
  for (std::uint32_t frame = 1; frame <= 5; ++frame) draw_frame(*fb, frame);
  EXPECT_EQ(state.vsync_waits, 0);
  EXPECT_EQ(clock.now_ns(), 0);
  EXPECT_EQ(fb->timing().flips, 5u);
  EXPECT_EQ(state.pans, (std::vector<std::uint32_t>{8, 0, 8, 0, 8}));
}

TEST_F(FbdevDisplayTest, DrmsEmulationIsNotWaitedForAgainAfterItsPan) {
  std::snprintf(state.fixed.id, sizeof state.fixed.id, "vc4drmfb");
  auto fb = opened();
  ASSERT_TRUE(fb);
  EXPECT_TRUE(fb->output().pan_shows);
  for (std::uint32_t frame = 1; frame <= 4; ++frame) draw_frame(*fb, frame);
  EXPECT_EQ(state.vsync_waits, 0);
  EXPECT_EQ(fb->timing().flips, 4u);
  EXPECT_TRUE(fb->target_ready());
  EXPECT_EQ(state.pans, (std::vector<std::uint32_t>{8, 0, 8, 0}));
}

TEST_F(FbdevDisplayTest, DrmsEmulationWithOneBufferIsStillPacedByTheRefresh) {
  std::snprintf(state.fixed.id, sizeof state.fixed.id, "vc4drmfb");
  state.fixed.ypanstep = 0;
  auto fb = opened();
  ASSERT_TRUE(fb);
  EXPECT_FALSE(fb->output().panning);
  for (std::uint32_t frame = 1; frame <= 3; ++frame) draw_frame(*fb, frame);
  EXPECT_EQ(state.vsync_waits, 2);
}

TEST_F(FbdevDisplayTest, ATurnedPanelGetsTheLogicalImageTurned) {
  display::DisplayDesc request;
  request.rotation = Rotation::cw90;
  auto fb = opened(request);
  ASSERT_TRUE(fb);
  EXPECT_EQ(fb->info().width, 8);
  EXPECT_EQ(fb->info().height, 16);
  draw_frame(*fb, 100);
  // Logical (x, y) of the 8x16 image lands at (16 - 1 - y, x) on the 16x8 screen.
  for (std::uint32_t y = 0; y < 16; ++y)
    for (std::uint32_t x = 0; x < 8; ++x) ASSERT_EQ(screen_pixel(state, 1, 15 - y, x), 100u + y * 8 + x);
}

TEST_F(FbdevDisplayTest, BandsWrittenToTheOutputAreNotOverwrittenByTheShadow) {
  auto fb = opened();
  ASSERT_TRUE(fb);
  Result<display::Target> target = fb->acquire();
  ASSERT_TRUE(target);
  const ColorSurface& out = target->cpu.output.surface;
  EXPECT_EQ(out.stride_bytes, 64);
  auto* row = reinterpret_cast<std::uint32_t*>(static_cast<std::uint8_t*>(out.pixels) + 3 * out.stride_bytes);
  row[4] = 0xABCDEFu;
  ASSERT_TRUE(fb->present({display::CpuWritten::output}));
  EXPECT_EQ(screen_pixel(state, 1, 4, 3), 0xABCDEFu);
  EXPECT_EQ(state.pans, (std::vector<std::uint32_t>{8}));
}

TEST_F(FbdevDisplayTest, BlanksAndUnblanksAndUnblanksOnClose) {
  {
    auto fb = opened();
    ASSERT_TRUE(fb);
    ASSERT_TRUE(fb->set_power(false));
    EXPECT_FALSE(fb->powered());
    draw_frame(*fb, 1);  // frames go on while blanked
    ASSERT_TRUE(fb->set_power(true));
    ASSERT_TRUE(fb->set_power(false));
  }
  EXPECT_EQ(state.blanks,
            (std::vector<int>{FB_BLANK_POWERDOWN, FB_BLANK_UNBLANK, FB_BLANK_POWERDOWN, FB_BLANK_UNBLANK}));
}

TEST_F(FbdevDisplayTest, ADriverWithoutBlankingSaysUnsupported) {
  state.blank_error = EINVAL;
  auto fb = opened();
  ASSERT_TRUE(fb);
  Status off = fb->set_power(false);
  EXPECT_EQ(off.code(), ErrorCode::unsupported);
  EXPECT_NE(off.message().find("/dev/fb-fake"), std::string::npos);
  EXPECT_TRUE(fb->powered());
}

TEST_F(FbdevDisplayTest, AnRgb565ScreenIsRgb565) {
  testing::set_screen(state, 16, 8, 2, 16);
  auto fb = opened();
  ASSERT_TRUE(fb);
  EXPECT_EQ(fb->info().format, PixelFormat::rgb565);
  EXPECT_EQ(fb->info().bytes_per_buffer, 16u * 8u * 2u);
  EXPECT_EQ(fb->info().shadow_bytes, 16u * 8u * 2u);
}

TEST_F(FbdevDisplayTest, RefusesAnotherFormatOrSizeThanTheScreens) {
  display::DisplayDesc request;
  request.format = PixelFormat::rgb565;
  auto refused = open(request);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.code(), ErrorCode::unsupported);
  EXPECT_NE(refused.error().message.find("XRGB8888"), std::string::npos) << refused.error().message;
  request = {};
  request.mode = display::parse_mode_request("640x480").value();
  refused = open(request);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("16x8"), std::string::npos) << refused.error().message;
  request.mode = display::parse_mode_request("16x8").value();
  EXPECT_TRUE(open(request));
}

TEST_F(FbdevDisplayTest, RefusesScreenInfoThatDoesNotFitItsMemory) {
  state.fixed.line_length = 32;  // less than 16 pixels of 4 bytes
  EXPECT_EQ(open().code(), ErrorCode::bad_format);
  testing::set_screen(state, 16, 8, 2);
  state.fixed.smem_len = 100;
  auto refused = open();
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("100 bytes of screen memory"), std::string::npos);
  testing::set_screen(state, 16, 8, 2);
  state.variable.yres = 0;
  EXPECT_EQ(open().code(), ErrorCode::bad_format);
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

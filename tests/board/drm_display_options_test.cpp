// What facet's DRM display is asked for, on vkms: a turned panel (the CRC vkms
// computes of the scan-out is that of the logical image turned, by 90 as
// configured and by 270 from a panel orientation read through the seam and
// display.rotation 180), RGB565 among
// the primary plane's formats, a connector the card does not have, and a
// card another process is DRM master of, each refused with the reason.
#include "backends/display/drm/drm_display.h"
#include "runtime/backend/rotation.h"
#include "tests/board/drm_card.h"
#include "tests/board/drm_crc_capture.h"
#include "tests/board/drm_display_board.h"
#include "tests/board/soft_scene_frames.h"
#include "tests/board/vkms_crc.h"

#include <xf86drm.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace facet::board {
namespace {

constexpr int kCrcTimeoutMs = 2000;

::testing::AssertionResult flip_one_frame(drm::DrmDisplay& display, SoftSceneFrames& scene,
                                          std::vector<std::uint8_t>* logical = nullptr) {
  auto target = display.acquire();
  if (!target) return ::testing::AssertionFailure() << target.error().message;
  if (Status drawn = scene.draw(target->cpu.color, 7); !drawn) return ::testing::AssertionFailure() << drawn.message();
  if (logical != nullptr) {
    const auto* bytes = static_cast<const std::uint8_t*>(target->cpu.color.pixels);
    logical->assign(bytes, bytes + std::size_t(target->cpu.color.stride_bytes) * target->cpu.color.height);
  }
  if (Status presented = display.present(); !presented) return ::testing::AssertionFailure() << presented.message();
  return wait_all_flips(display);
}

using DrmDisplayOptions = VkmsDisplayTest;

// A panel orientation as a connector would report it (vkms reports none).
std::optional<std::string> panel_right_side_up(void* /*user*/, std::uint32_t /*connector*/, const char* name) {
  if (std::string_view(name) == "panel orientation") return std::string("Right Side Up");
  return std::nullopt;
}

// Opens the panel turned by `configured` (and by a "Right Side Up" panel
// orientation when `panel` is set), flips one frame, and checks vkms's CRC
// against the software render turned by `expected` as a panel shows it.
void scan_out_turned(Rotation configured, bool panel, Rotation expected) {
  drm::DrmDisplayDesc desc = vkms_desc("640x480");
  desc.display.rotation = configured;
  if (panel) desc.properties = drm::ConnectorProperties{panel_right_side_up, nullptr};
  auto opened = drm::DrmDisplay::open(desc);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  drm::DrmDisplay& display = **opened;
  ASSERT_EQ(display.info().rotation, expected);
  ASSERT_EQ(display.output().panel_orientation, panel ? "Right Side Up" : "");
  ASSERT_EQ(display.info().width, 480) << "the logical image of a panel turned by 90 or 270 degrees is portrait";
  ASSERT_EQ(display.info().height, 640);
  SoftSceneFrames scene("cube");
  ASSERT_TRUE(scene.error().empty()) << scene.error();
  CrcCapture capture(card_minor(display.info().device), display.output().crtc.index, "auto");
  ASSERT_TRUE(capture.error().empty()) << capture.error();
  std::vector<std::uint8_t> logical;
  ASSERT_TRUE(flip_one_frame(display, scene, &logical));
  // The scan-out the test expects: the logical image turned, as a panel shows it.
  std::vector<std::uint32_t> turned(640u * 480u);
  const RotatedOutput out{{turned.data(), 640 * 4, 640, 480, PixelFormat::xrgb8888}, expected, 480, 640};
  copy_rotated(out, logical.data(), 480 * 4, Rect{0, 0, 480, 640});
  const std::uint32_t crc = vkms_frame_crc_xrgb8888(turned, 640, 480, 640);
  const auto sequence = static_cast<std::uint32_t>(display.timing().last.sequence);
  for (;;) {
    const auto entry = capture.next(kCrcTimeoutMs);
    ASSERT_TRUE(entry) << capture.error();
    if (entry->frame < sequence) continue;
    EXPECT_EQ(entry->crc, crc) << "vblank " << entry->frame << ", the frame flipped at " << sequence;
    break;
  }
}

TEST_F(DrmDisplayOptions, ATurnedPanelScansOutTheLogicalImageTurned) {
  scan_out_turned(Rotation::cw90, false, Rotation::cw90);
}

TEST_F(DrmDisplayOptions, APanelOrientationCombinesWithTheConfiguredRotation) {
  // Right Side Up (90) and display.rotation 180: 270.
  scan_out_turned(Rotation::cw180, true, Rotation::cw270);
}

TEST_F(DrmDisplayOptions, Rgb565IsScannedOutWhenAsked) {
  drm::DrmDisplayDesc desc = vkms_desc("640x480");
  desc.display.format = PixelFormat::rgb565;
  auto opened = drm::DrmDisplay::open(desc);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  drm::DrmDisplay& display = **opened;
  EXPECT_EQ(display.info().format, PixelFormat::rgb565);
  EXPECT_GE(display.info().bytes_per_buffer, 640u * 480u * 2u);
  EXPECT_LT(display.info().bytes_per_buffer, 640u * 480u * 4u);
  SoftSceneFrames scene("cube");
  ASSERT_TRUE(scene.error().empty()) << scene.error();
  ASSERT_TRUE(flip_one_frame(display, scene));
  EXPECT_EQ(display.timing().flips, 1u);
}

// Three buffers: a frame is drawn while the previous one's flip is queued;
// vsync then waits for it, mailbox replaces the frame waiting by the newer one.
TEST_F(DrmDisplayOptions, AThirdBufferQueuesOneFrameAndMailboxReplacesIt) {
  SoftSceneFrames scene("cube");
  ASSERT_TRUE(scene.error().empty()) << scene.error();
  for (const display::PresentMode present : {display::PresentMode::vsync, display::PresentMode::mailbox}) {
    SCOPED_TRACE(display::present_mode_name(present));
    drm::DrmDisplayDesc desc = vkms_desc("640x480");
    desc.display.buffers = 3;
    desc.display.present = present;
    auto opened = drm::DrmDisplay::open(desc);
    ASSERT_TRUE(opened.ok()) << opened.error().message;
    drm::DrmDisplay& display = **opened;
    // Frames 2 and 3 are presented as drawn by frame 1, right after it, so
    // that they come before the first flip's vblank (vkms's 60 Hz).
    const auto present_frame = [&](bool draw) {
      auto target = display.acquire();
      ASSERT_TRUE(target.ok()) << target.error().message;
      if (draw) {
        ASSERT_TRUE(scene.draw(target->cpu.color, 1).ok());
      }
      ASSERT_TRUE(display.present().ok());
    };
    present_frame(true);
    ASSERT_TRUE(display.target_ready()) << "the third buffer is free while the first flip is queued";
    present_frame(false);
    const bool queued = display.timing().pending == 2;  // frame 2 waits for the first flip
    if (queued) {
      EXPECT_EQ(display.target_ready(), present == display::PresentMode::mailbox);
    }
    present_frame(false);
    std::printf("drm: %s, 3 buffers: frame 2 %s\n", display::present_mode_name(present),
                queued ? "was queued behind the first flip" : "came after the first flip's vblank");
    ASSERT_TRUE(wait_all_flips(display));
    const display::FlipTiming timing = display.timing();
    EXPECT_EQ(timing.presented, 3u);
    EXPECT_EQ(timing.flips + timing.dropped, 3u) << "every frame was shown or, in mailbox, replaced";
    EXPECT_EQ(timing.last.frame, 3u) << "the newest frame is on screen";
    if (present == display::PresentMode::vsync) {
      EXPECT_EQ(timing.dropped, 0u);
    }
  }
}

TEST_F(DrmDisplayOptions, AConnectorTheCardLacksIsRefusedNamingTheCard) {
  drm::DrmDisplayDesc desc = vkms_desc("640x480");
  desc.display.connector = "HDMI-A-1";
  const auto opened = drm::DrmDisplay::open(desc);
  ASSERT_FALSE(opened.ok());
  EXPECT_EQ(opened.code(), ErrorCode::device_unavailable);
  EXPECT_NE(opened.error().message.find("no connector HDMI-A-1"), std::string::npos) << opened.error().message;
  EXPECT_NE(opened.error().message.find("/dev/dri/card0 (vkms)"), std::string::npos) << opened.error().message;
}

TEST_F(DrmDisplayOptions, AnotherMasterIsExplained) {
  std::string error;
  auto master = open_connected_card("vkms", error);  // the first opener is DRM master
  ASSERT_NE(master, nullptr) << error;
  ASSERT_TRUE(drmIsMaster(master->fd.get()));
  const auto opened = drm::DrmDisplay::open(vkms_desc("640x480"));
  ASSERT_FALSE(opened.ok());
  EXPECT_EQ(opened.code(), ErrorCode::device_unavailable);
  EXPECT_NE(opened.error().message.find("cannot become DRM master"), std::string::npos) << opened.error().message;
  EXPECT_NE(opened.error().message.find("another process drives this card"), std::string::npos)
      << opened.error().message;
}

}  // namespace
}  // namespace facet::board

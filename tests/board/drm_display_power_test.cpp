// The DRM display's power on vkms, in a running frame loop: DPMS off at frame
// 10 and on at frame 20 of 30, by atomic commits (the CRTC's ACTIVE) and by
// the legacy DPMS property; the loop never fails (no flip reaches the inactive
// CRTC, which would answer EINVAL), the kernel reads the CRTC inactive while
// off, the frames presented off are counted as dropped, and the last frame's
// CRC after power on is its software render's. The black-frame fallback:
// vkms's CRC while off is that of a black frame.
#include <fcntl.h>
#include <xf86drm.h>
#include <xf86drmMode.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "backends/display/drm/drm_display.h"
#include "tests/board/drm_card.h"
#include "tests/board/drm_crc_capture.h"
#include "tests/board/drm_display_board.h"
#include "tests/board/soft_scene_frames.h"
#include "tests/board/vkms_crc.h"

namespace facet::board {
namespace {

constexpr int kCrcTimeoutMs = 2000;
constexpr std::uint64_t kOffAt = 10, kOnAt = 20, kFrames = 30;

using DrmDisplayPower = VkmsDisplayTest;

std::uint32_t surface_crc(const ColorSurface& surface) {
  const std::size_t pitch = static_cast<std::size_t>(surface.stride_bytes) / 4;
  return vkms_frame_crc_xrgb8888({static_cast<const std::uint32_t*>(surface.pixels), pitch * surface.height},
                                 surface.width, surface.height, pitch);
}

// The value of an object's property by name, read on a fd of the test's own
// (atomic, so that the CRTC lists ACTIVE); -1 without one.
std::int64_t property_value(const std::string& node, std::uint32_t object, std::uint32_t type, const char* name) {
  UniqueFd fd(::open(node.c_str(), O_RDWR | O_CLOEXEC));
  if (drmSetClientCap(fd.get(), DRM_CLIENT_CAP_ATOMIC, 1) != 0) return -1;
  drmModeObjectProperties* properties = drmModeObjectGetProperties(fd.get(), object, type);
  if (properties == nullptr) return -1;
  std::int64_t value = -1;
  for (std::uint32_t i = 0; i < properties->count_props; ++i) {
    if (drmModePropertyRes* property = drmModeGetProperty(fd.get(), properties->props[i])) {
      if (std::strcmp(property->name, name) == 0) value = static_cast<std::int64_t>(properties->prop_values[i]);
      drmModeFreeProperty(property);
    }
  }
  drmModeFreeObjectProperties(properties);
  return value;
}

struct PowerRun {
  drm::DrmDisplay* display = nullptr;
  SoftSceneFrames* scene = nullptr;
  std::uint32_t last_crc = 0;
  std::int64_t active_while_off = -1;
  std::int64_t dpms_while_off = -1;
  bool powered_while_off = true;
};

Status render_and_switch_power(const display::Target& target, display::PresentDesc&, void* user) {
  auto& run = *static_cast<PowerRun*>(user);
  if (target.frame == kOffAt || target.frame == kOnAt) {
    if (Status power = run.display->set_power(target.frame == kOnAt); !power) return power;
  }
  if (target.frame == kOffAt + 5) {
    run.powered_while_off = run.display->powered();
    const auto& output = run.display->output();
    run.active_while_off = property_value(run.display->info().device, output.crtc.id, DRM_MODE_OBJECT_CRTC, "ACTIVE");
    run.dpms_while_off =
        property_value(run.display->info().device, output.connector_id, DRM_MODE_OBJECT_CONNECTOR, "DPMS");
  }
  if (Status drawn = run.scene->draw(target.cpu.color, static_cast<std::uint32_t>(target.frame)); !drawn) return drawn;
  run.last_crc = surface_crc(target.cpu.color);
  return Status::success();
}

// The CRC vkms computes of what the CRTC shows next.
std::optional<std::uint32_t> shown_crc(const drm::DrmDisplay& display, std::string& error) {
  CrcCapture capture(card_minor(display.info().device), display.output().crtc.index, "auto");
  if (!capture.error().empty()) {
    error = capture.error();
    return std::nullopt;
  }
  const auto entry = capture.next(kCrcTimeoutMs);
  if (!entry) error = capture.error();
  return entry ? std::optional(entry->crc) : std::nullopt;
}

void dpms_off_and_on_in_a_running_loop(drm::AtomicUse atomic) {
  drm::DrmDisplayDesc desc = vkms_desc("640x480");
  desc.atomic = atomic;
  auto opened = drm::DrmDisplay::open(desc);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  drm::DrmDisplay& display = **opened;
  SoftSceneFrames scene("cube");
  ASSERT_TRUE(scene.error().empty()) << scene.error();
  auto events = loop::EventLoop::create();
  ASSERT_TRUE(events.ok()) << events.error().message;
  PowerRun run;
  run.display = &display;
  run.scene = &scene;
  const Result<loop::LoopEnd> end =
      run_game_loop(display, **events, {&run, nullptr, render_and_switch_power, nullptr}, kFrames);
  ASSERT_TRUE(end.ok()) << "the loop failed around DPMS: " << end.error().message;
  EXPECT_EQ(*end, loop::LoopEnd::frame_limit);
  EXPECT_FALSE(run.powered_while_off);
  EXPECT_EQ(run.active_while_off, 0) << "the CRTC's ACTIVE while DPMS is off";
  if (atomic == drm::AtomicUse::off) {
    EXPECT_EQ(run.dpms_while_off, DRM_MODE_DPMS_OFF) << "the connector's DPMS property while off";
  }
  EXPECT_TRUE(display.powered());
  ASSERT_TRUE(wait_all_flips(display));
  const display::FlipTiming timing = display.timing();
  EXPECT_EQ(timing.presented, kFrames);
  EXPECT_EQ(timing.dropped, kOnAt - kOffAt) << "the frames presented while off";
  EXPECT_EQ(timing.flips, kFrames - (kOnAt - kOffAt));
  EXPECT_EQ(timing.last.frame, kFrames);
  EXPECT_EQ(property_value(display.info().device, display.output().crtc.id, DRM_MODE_OBJECT_CRTC, "ACTIVE"), 1);
  std::string error;
  const auto crc = shown_crc(display, error);
  ASSERT_TRUE(crc) << error;
  EXPECT_EQ(*crc, run.last_crc) << "the last frame after DPMS on";
  std::printf("drm: DPMS (%s): %llu presented, %llu dropped while off, %llu flipped, last CRC 0x%08x\n",
              display.output().atomic ? "atomic" : "legacy", static_cast<unsigned long long>(timing.presented),
              static_cast<unsigned long long>(timing.dropped), static_cast<unsigned long long>(timing.flips), *crc);
}

TEST_F(DrmDisplayPower, DpmsOffAndOnInARunningLoopWithAtomicCommits) {
  dpms_off_and_on_in_a_running_loop(drm::AtomicUse::automatic);
}

TEST_F(DrmDisplayPower, DpmsOffAndOnInARunningLoopWithTheLegacyProperty) {
  dpms_off_and_on_in_a_running_loop(drm::AtomicUse::off);
}

TEST_F(DrmDisplayPower, BlackFramesStandInForPanelsThatIgnoreDpms) {
  drm::DrmDisplayDesc desc = vkms_desc("640x480");
  desc.power_off = drm::PowerOff::black;
  auto opened = drm::DrmDisplay::open(desc);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  drm::DrmDisplay& display = **opened;
  SoftSceneFrames scene("cube");
  ASSERT_TRUE(scene.error().empty()) << scene.error();
  const auto present_frame = [&](std::uint32_t frame) -> std::uint32_t {
    auto target = display.acquire();
    EXPECT_TRUE(target.ok()) << target.error().message;
    if (!target) return 0;
    EXPECT_TRUE(scene.draw(target->cpu.color, frame).ok());
    const std::uint32_t crc = surface_crc(target->cpu.color);
    EXPECT_TRUE(display.present().ok());
    return crc;
  };
  present_frame(1);
  ASSERT_TRUE(display.set_power(false).ok());
  EXPECT_FALSE(display.powered());
  present_frame(2);
  ASSERT_TRUE(wait_all_flips(display));
  const std::vector<std::uint32_t> black(640u * 480u, 0u);
  std::string error;
  auto crc = shown_crc(display, error);
  ASSERT_TRUE(crc) << error;
  EXPECT_EQ(*crc, vkms_frame_crc_xrgb8888(black, 640, 480, 640)) << "a black frame while off";
  EXPECT_EQ(property_value(display.info().device, display.output().crtc.id, DRM_MODE_OBJECT_CRTC, "ACTIVE"), 1)
      << "black frames leave the CRTC on";
  ASSERT_TRUE(display.set_power(true).ok());
  const std::uint32_t expected = present_frame(3);
  ASSERT_TRUE(wait_all_flips(display));
  crc = shown_crc(display, error);
  ASSERT_TRUE(crc) << error;
  EXPECT_EQ(*crc, expected) << "frames shown again after power on";
}

}  // namespace
}  // namespace facet::board

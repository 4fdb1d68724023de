// The DRM display following its connector on vkms, in a running frame loop:
// the connector turned off through sysfs at frame 10 and back (detect) at
// frame 20 of 40, each followed by a change written to the card's uevent
// file, which makes the kernel broadcast a uevent (vkms polls no connector,
// so writing the status alone sends none). The loop never fails: the display
// goes headless inside while the connector is gone and shows frames again
// when it returns; the uevents arrive through the loop's poll set; the last
// frame's CRC is its software render's.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "backends/display/drm/drm_display.h"
#include "tests/board/drm_card.h"
#include "tests/board/drm_crc_capture.h"
#include "tests/board/drm_display_board.h"
#include "tests/board/soft_scene_frames.h"
#include "tests/board/vkms_crc.h"

namespace facet::board {
namespace {

constexpr int kCrcTimeoutMs = 2000;
constexpr std::uint64_t kOffAt = 10, kBackAt = 20, kFrames = 40;

using DrmDisplayHotplug = VkmsDisplayTest;

struct HotplugRun {
  drm::DrmDisplay* display = nullptr;
  SoftSceneFrames* scene = nullptr;
  std::string status_path, uevent_path, error;
  std::uint64_t rendered = 0, lost_seen = 0;
  std::uint32_t last_crc = 0;
};

std::uint32_t surface_crc(const ColorSurface& surface) {
  const std::size_t pitch = static_cast<std::size_t>(surface.stride_bytes) / 4;
  return vkms_frame_crc_xrgb8888({static_cast<const std::uint32_t*>(surface.pixels), pitch * surface.height},
                                 surface.width, surface.height, pitch);
}

Status render_and_plug(const display::Target& target, display::PresentDesc&, void* user) {
  auto& run = *static_cast<HotplugRun*>(user);
  if (target.frame == kOffAt || target.frame == kBackAt) {
    std::string written = write_text(run.status_path, target.frame == kOffAt ? "off" : "detect");
    if (written.empty()) written = write_text(run.uevent_path, "change");
    if (!written.empty() && run.error.empty()) run.error = written;
  }
  if (target.frame == kBackAt - 1) run.lost_seen = run.display->output().hotplug.lost;
  ++run.rendered;
  if (Status drawn = run.scene->draw(target.cpu.color, static_cast<std::uint32_t>(target.frame)); !drawn) return drawn;
  run.last_crc = surface_crc(target.cpu.color);
  return Status::success();
}

// The card's connector status back to what the kernel detects, whatever the test did.
class DetectOnExit {
 public:
  explicit DetectOnExit(std::string path) : path_(std::move(path)) {}
  ~DetectOnExit() { write_text(path_, "detect"); }

 private:
  std::string path_;
};

TEST_F(DrmDisplayHotplug, AConnectorTurnedOffAndOnWhileTheLoopRunsComesBack) {
  drm::DrmDisplayDesc desc = vkms_desc("640x480");
  desc.hotplug = true;
  auto opened = drm::DrmDisplay::open(desc);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  drm::DrmDisplay& display = **opened;
  ASSERT_TRUE(display.output().hotplug.uevents) << "the uevent socket did not open";
  SoftSceneFrames scene("cube");
  ASSERT_TRUE(scene.error().empty()) << scene.error();
  const std::string card = "/sys/class/drm/card" + std::to_string(card_minor(display.info().device));
  HotplugRun run;
  run.display = &display;
  run.scene = &scene;
  run.status_path = card + "-" + display.info().connector + "/status";
  run.uevent_path = card + "/uevent";
  DetectOnExit detect(run.status_path);

  auto events = loop::EventLoop::create();
  ASSERT_TRUE(events.ok()) << events.error().message;
  const Result<loop::LoopEnd> end =
      run_game_loop(display, **events, {&run, nullptr, render_and_plug, nullptr}, kFrames);
  ASSERT_TRUE(end.ok()) << "the loop ended with the connector's change: " << end.error().message;
  EXPECT_EQ(*end, loop::LoopEnd::frame_limit);
  EXPECT_TRUE(run.error.empty()) << run.error;
  EXPECT_EQ(run.rendered, kFrames) << "rendering went on while the connector was gone";
  EXPECT_EQ(run.lost_seen, 1u) << "the connector was gone before it came back";
  const auto& hotplug = display.output().hotplug;
  EXPECT_EQ(hotplug.lost, 1u);
  EXPECT_EQ(hotplug.returned, 1u);
  EXPECT_GE(hotplug.card_events, 2u) << "the card's uevents, read from the loop's poll set";
  ASSERT_TRUE(wait_all_flips(display));
  const display::FlipTiming timing = display.timing();
  EXPECT_EQ(timing.presented, kFrames);
  EXPECT_GE(timing.dropped, 5u) << "frames presented while the connector was gone";
  EXPECT_EQ(timing.last.frame, kFrames) << "the last frame was shown";
  CrcCapture capture(card_minor(display.info().device), display.output().crtc.index, "auto");
  ASSERT_TRUE(capture.error().empty()) << capture.error();
  const auto entry = capture.next(kCrcTimeoutMs);
  ASSERT_TRUE(entry) << capture.error();
  EXPECT_EQ(entry->crc, run.last_crc) << "the last frame after the connector came back";
  std::printf("drm: hotplug: %llu uevents of the card, lost %llu, back %llu; %llu presented, %llu dropped\n",
              static_cast<unsigned long long>(hotplug.card_events), static_cast<unsigned long long>(hotplug.lost),
              static_cast<unsigned long long>(hotplug.returned), static_cast<unsigned long long>(timing.presented),
              static_cast<unsigned long long>(timing.dropped));
}

}  // namespace
}  // namespace facet::board

// The device probe (backends/probe) on the board's real devices, through the
// real roots: the vkms card and its Virtual-1 connector, the uinput devices
// this test makes (a multitouch screen, a key device) classified by their
// capabilities, the gpio-sim chip it makes with its named lines, and vivid's
// capture formats; then the starter configuration for them. The report is
// printed, as facet-probe prints it, into the test's log.
#include "backends/probe/probe_report.h"
#include "backends/probe/report_json.h"
#include "backends/probe/report_text.h"
#include "backends/probe/starter_config.h"
#include "runtime/config/config_print.h"
#include "tests/board/gpio_sim_chip.h"
#include "tests/board/uinput_device.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

namespace facet::board {
namespace {

using probe::ProbeReport;

ProbeReport probe_real_roots() {
  auto report = probe::probe_machine(probe::ProbeRoots{});
  EXPECT_TRUE(report) << report.error().message;
  return report ? *report : ProbeReport{};
}

template <class Device, class Match>
const Device* find(const std::vector<Device>& devices, Match match) {
  const auto found = std::find_if(devices.begin(), devices.end(), match);
  return found == devices.end() ? nullptr : &*found;
}

std::string json_text(const nlohmann::json& json) {
  return json.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

TEST(Probe, FindsTheVkmsCardWithItsConnectedVirtualConnector) {
  const ProbeReport report = probe_real_roots();
  const auto* card = find(report.drm_cards, [](const probe::DrmCard& c) { return c.driver == "vkms"; });
  FACET_REQUIRE_DEVICE(card != nullptr, "the probe lists no DRM card of the vkms driver");
  EXPECT_EQ(card->source, probe::source_ioctl);
  EXPECT_EQ(card->error, "");
  EXPECT_EQ(card->by_path, "") << "no udev, so no /dev/dri/by-path";
  // Its writeback connector is listed only to clients that ask for it
  // (DRM_CLIENT_CAP_WRITEBACK_CONNECTORS), which the probe does not.
  ASSERT_EQ(card->connectors.size(), 1u);
  const probe::DrmConnector& connector = card->connectors[0];
  EXPECT_EQ(connector.name, "Virtual-1");
  EXPECT_EQ(connector.status, "connected");
  EXPECT_EQ(connector.dpms, "On") << "the DPMS property, read by its enum name";
  ASSERT_FALSE(connector.modes.empty());
  // vkms's connector has no EDID; its modes are the kernel's standard ones with
  // 1024x768 preferred (vkms_output.c: drm_set_preferred_mode).
  const auto preferred = std::count_if(connector.modes.begin(), connector.modes.end(),
                                       [](const probe::DrmMode& mode) { return mode.preferred; });
  EXPECT_EQ(preferred, 1);
  const auto* xga = find(connector.modes, [](const probe::DrmMode& m) { return m.preferred; });
  ASSERT_NE(xga, nullptr);
  EXPECT_EQ(xga->width, 1024u);
  EXPECT_EQ(xga->height, 768u);
  EXPECT_GT(xga->refresh_hz, 0u);
  EXPECT_EQ(connector.monitor_name, "");
}

// vkms's fbdev emulation, loaded with drm_fbdev_overalloc=200: what the fbdev
// display pans in (two screens of virtual height, pan step 1) and its layout.
TEST(Probe, FindsTheVkmsFramebufferWithRoomToPan) {
  const ProbeReport report = probe_real_roots();
  const auto* fb = find(report.fbdev, [](const probe::FbDevice& f) { return f.name == "vkmsdrmfb"; });
  FACET_REQUIRE_DEVICE(fb != nullptr, "the probe lists no vkmsdrmfb framebuffer");
  EXPECT_EQ(fb->source, probe::source_ioctl);
  EXPECT_EQ(fb->virtual_height, 2 * fb->height);
  EXPECT_EQ(fb->pan_step, 1u);
  EXPECT_EQ(fb->layout, "red 16/8, green 8/8, blue 0/8, transp 0/0");
}

TEST(Probe, ClassifiesTheUinputTouchScreenAndKeys) {
  std::string error;
  const Evdev touch_description = touchscreen_description();
  const Evdev keys_description_ = keys_description();
  const Uinput touch = create_uinput(*touch_description, error);
  FACET_REQUIRE_DEVICE(touch != nullptr, error);
  const Uinput keys = create_uinput(*keys_description_, error);
  ASSERT_NE(keys, nullptr) << error;
  // Waits for devtmpfs to make both nodes.
  ASSERT_TRUE(open_reader(*touch, error).device) << error;
  ASSERT_TRUE(open_reader(*keys, error).device) << error;

  const ProbeReport report = probe_real_roots();
  const std::string touch_node = libevdev_uinput_get_devnode(touch.get());
  const std::string keys_node = libevdev_uinput_get_devnode(keys.get());
  const auto* screen = find(report.input, [&](const probe::InputDevice& d) { return d.path == touch_node; });
  const auto* buttons = find(report.input, [&](const probe::InputDevice& d) { return d.path == keys_node; });
  ASSERT_NE(screen, nullptr) << touch_node << " not in the report";
  ASSERT_NE(buttons, nullptr) << keys_node << " not in the report";

  EXPECT_EQ(screen->name, "facet board touchscreen");
  EXPECT_EQ(screen->kind, "touchscreen");
  EXPECT_TRUE(screen->direct);
  EXPECT_FALSE(screen->pointer);
  EXPECT_TRUE(screen->multitouch);
  EXPECT_EQ(screen->mt_slots, kTouchscreenSlots);
  EXPECT_EQ(screen->keys, std::vector<std::string>{"BTN_TOUCH"});
  EXPECT_TRUE(screen->can_open);
  EXPECT_EQ(screen->source, probe::source_ioctl);
  EXPECT_TRUE(screen->calibration.empty()) << "no udev database on the board";

  EXPECT_EQ(buttons->kind, "keys");
  EXPECT_FALSE(buttons->multitouch);
  EXPECT_EQ(buttons->keys, (std::vector<std::string>{"KEY_ENTER", "KEY_VOLUMEDOWN", "KEY_VOLUMEUP", "KEY_POWER"}));

  const config::InputConfig input = probe::starter_config(report).input;
  EXPECT_EQ(input.devices, std::vector<std::string>{touch_node});
  EXPECT_EQ(input.calibration, (std::array<double, 6>{1, 0, 0, 0, 1, 0}));
}

TEST(Probe, ListsTheGpioSimChipsNamedLines) {
  const GpioSimChip sim("facet-probe", "facet-probe-sim", {"BUTTON_A", "BUTTON_B", "LED_STATUS"});
  FACET_REQUIRE_DEVICE(sim.error().empty(), "gpio-sim: " + sim.error());
  const ProbeReport report = probe_real_roots();
  const auto* chip = find(report.gpio_chips, [&](const probe::GpioChip& c) { return c.name == sim.chip_name(); });
  ASSERT_NE(chip, nullptr) << sim.chip_name() << " not in the report";
  EXPECT_EQ(chip->error, "");
  EXPECT_EQ(chip->label, "facet-probe-sim");
  EXPECT_EQ(chip->num_lines, 3u);
  ASSERT_EQ(chip->lines.size(), 3u);
  EXPECT_EQ(chip->lines[0].name, "BUTTON_A");
  EXPECT_EQ(chip->lines[1].name, "BUTTON_B");
  EXPECT_EQ(chip->lines[2].name, "LED_STATUS");
  for (const probe::GpioLine& line : chip->lines) {
    EXPECT_EQ(line.direction, "input") << line.offset;
    EXPECT_FALSE(line.used) << line.offset;
  }

  const std::vector<config::GpioLine> lines = probe::starter_config(report).gpio.lines;
  const auto button_a = std::find_if(lines.begin(), lines.end(), [](const config::GpioLine& line) {
    return line.chip == "facet-probe-sim" && line.lines == std::vector<config::GpioLineRef>{{"BUTTON_A", -1}};
  });
  ASSERT_NE(button_a, lines.end()) << "no configuration line for BUTTON_A";
  EXPECT_EQ(button_a->role, config::GpioRole::key);
  EXPECT_EQ(button_a->action, "button_a");
}

TEST(Probe, ListsVividsCaptureFormatsAndSizes) {
  const ProbeReport report = probe_real_roots();
  const auto* vivid = find(report.video, [](const probe::V4l2Device& d) { return d.driver == "vivid"; });
  FACET_REQUIRE_DEVICE(vivid != nullptr, "the probe lists no V4L2 device of the vivid driver");
  EXPECT_EQ(vivid->error, "");
  EXPECT_TRUE(vivid->capture);
  const auto* yuyv = find(vivid->formats, [](const probe::V4l2Format& f) { return f.fourcc == "YUYV"; });
  ASSERT_NE(yuyv, nullptr) << "no YUYV among " << vivid->formats.size() << " formats";
  // vivid's webcam input (input 0) has discrete sizes, 640x480 among them.
  const auto* vga = find(
      yuyv->sizes, [](const probe::V4l2FrameSize& s) { return s.width == 640 && s.height == 480 && s.max_width == 0; });
  EXPECT_NE(vga, nullptr);

  const config::CameraConfig camera = probe::starter_config(report).camera;
  EXPECT_EQ(camera.device, vivid->path);
  EXPECT_EQ(camera.format, vivid->formats.front().fourcc);
}

// Everything at once, printed into the test's log as facet-probe prints it
// (the same text, JSON and configuration functions).
TEST(Probe, ReportsTheWholeBoard) {
  std::string error;
  const Evdev description = touchscreen_description();
  const Uinput touch = create_uinput(*description, error);
  FACET_REQUIRE_DEVICE(touch != nullptr, error);
  ASSERT_TRUE(open_reader(*touch, error).device) << error;
  const GpioSimChip sim("facet-probe-all", "facet-probe-all", {"BUTTON_A", "LED_STATUS"});
  ASSERT_EQ(sim.error(), "");
  const ProbeReport report = probe_real_roots();
  const std::string text = probe::report_text(report);
  EXPECT_NE(text.find("connector Virtual-1: connected"), std::string::npos) << text;
  EXPECT_NE(text.find("\"facet board touchscreen\", touchscreen, direct, multitouch 10 slots"), std::string::npos)
      << text;
  EXPECT_NE(text.find("label \"facet-probe-all\", 2 lines"), std::string::npos) << text;
  EXPECT_NE(text.find("format YUYV"), std::string::npos) << text;
  EXPECT_EQ(text.find("no "), std::string::npos) << "a class reported empty:\n" << text;
  std::printf("facet-probe:\n%s", text.c_str());
  std::printf("facet-probe --json:\n%s\n", json_text(probe::report_json(report)).c_str());
  std::printf("facet-probe --emit-config:\n%s", config::config_to_json(probe::starter_config(report)).c_str());
}

}  // namespace
}  // namespace facet::board

// The starter configuration (backends/probe/starter_config.h) from reports
// built by hand: which GPIO lines become keys or LEDs, which camera format,
// the fallbacks (fbdev when no connector is connected, identity calibration),
// what is kept of the base configuration, and that the JSON facet-probe
// writes of it reads back as the same configuration.
#include "backends/probe/starter_config.h"

#include <gtest/gtest.h>

#include "runtime/config/config_print.h"
#include "runtime/config/config_sources.h"

namespace facet::probe {
namespace {

GpioLine line(unsigned int offset, const std::string& name, const std::string& direction, bool used = false) {
  GpioLine result;
  result.offset = offset;
  result.name = name;
  result.direction = direction;
  result.used = used;
  result.consumer = used ? "kernel" : "";
  return result;
}

ProbeReport report_with_gpio() {
  ProbeReport report;
  GpioChip chip;
  chip.name = "gpiochip2";
  chip.label = "gpio-sim.0-node0";
  chip.lines = {line(0, "BUTTON A", "input"), line(1, "", "input"), line(2, "LED_STATUS", "output"),
                line(3, "SD_DETECT", "input", true)};
  chip.lines[0].active_low = true;
  report.gpio_chips.push_back(chip);
  return report;
}

TEST(StarterConfig, NamedFreeLinesBecomeKeysAndLeds) {
  const config::DeviceConfig config = starter_config(report_with_gpio());
  ASSERT_EQ(config.gpio.lines.size(), 2u) << "the unnamed line and the one in use are left out";
  const config::GpioLine& key = config.gpio.lines[0];
  EXPECT_EQ(key.role, config::GpioRole::key);
  EXPECT_EQ(key.chip, "gpio-sim.0-node0") << "by its label, which does not change between boots";
  EXPECT_EQ(key.lines, (std::vector<config::GpioLineRef>{{"BUTTON A", -1}}));
  EXPECT_EQ(key.action, "button_a");
  EXPECT_TRUE(key.active_low);
  const config::GpioLine& led = config.gpio.lines[1];
  EXPECT_EQ(led.role, config::GpioRole::led);
  EXPECT_EQ(led.name, "led_status");
  EXPECT_EQ(led.action, "");
  EXPECT_EQ(config.display, config::DisplayConfig{}) << "nothing found for the display";
}

TEST(StarterConfig, TheFirstCaptureDeviceWithAFormat) {
  ProbeReport report;
  V4l2Device output;
  output.path = "/dev/video0";
  V4l2Device camera;
  camera.path = "/dev/video1";
  camera.by_path = "/dev/v4l/by-path/platform-usb-video-index0";
  camera.capture = true;
  camera.formats = {{"MJPG", "Motion-JPEG", {{1280, 720, 0, 0, 0, 0}, {640, 480, 0, 0, 0, 0}}},
                    {"YUYV", "YUYV 4:2:2", {}}};
  report.video = {output, camera};
  config::CameraConfig found = starter_config(report).camera;
  EXPECT_EQ(found.device, camera.by_path);
  EXPECT_EQ(found.format, "MJPG");
  EXPECT_EQ(found.width, 1280);
  EXPECT_EQ(found.height, 720);

  report.video[1].formats[0].sizes = {{16, 16, 1920, 1080, 2, 2}};
  found = starter_config(report).camera;
  EXPECT_EQ(found.width, 640) << "a range of sizes keeps the configuration's size";
  EXPECT_EQ(found.height, 480);
}

TEST(StarterConfig, FbdevWhenNoConnectorIsConnected) {
  ProbeReport report;
  DrmCard card;
  card.path = "/dev/dri/card0";
  card.connectors = {{"HDMI-A-1", "disconnected", {}, "", "", 0, 0, ""}};
  FbDevice fb;
  fb.path = "/dev/fb0";
  report.drm_cards = {card};
  report.fbdev = {fb};
  const config::DisplayConfig display = starter_config(report).display;
  EXPECT_EQ(display.driver, config::DisplayDriver::fbdev);
  EXPECT_EQ(display.device, "/dev/fb0");
  EXPECT_EQ(display.connector, "");
}

TEST(StarterConfig, TouchScreensOnlyWithIdentityCalibrationWithoutUdev) {
  ProbeReport report;
  InputDevice touch;
  touch.path = "/dev/input/event1";
  touch.kind = "touchscreen";
  InputDevice mouse;
  mouse.path = "/dev/input/event0";
  mouse.kind = "mouse";
  report.input = {mouse, touch};
  config::DeviceConfig base;
  base.input.calibration = {2, 0, 0, 0, 2, 0};
  const config::InputConfig input = starter_config(report, base).input;
  EXPECT_EQ(input.devices, std::vector<std::string>{"/dev/input/event1"});
  EXPECT_EQ(input.calibration, (std::array<double, 6>{1, 0, 0, 0, 1, 0}));
}

TEST(StarterConfig, KeepsWhatTheBaseSaysOfTheRest) {
  config::DeviceConfig base;
  base.renderer.threads = 4;
  base.idle.dim_after_s = 60;
  base.camera.fps = 15;
  const config::DeviceConfig config = starter_config(report_with_gpio(), base);
  EXPECT_EQ(config.renderer, base.renderer);
  EXPECT_EQ(config.idle, base.idle);
  EXPECT_EQ(config.camera, base.camera) << "no camera found";
  EXPECT_NE(config.gpio, base.gpio);
}

TEST(StarterConfig, ItsJsonReadsBackAsTheSameConfiguration) {
  ProbeReport report = report_with_gpio();
  DrmCard card;
  card.path = "/dev/dri/card1";
  card.by_path = "/dev/dri/by-path/platform-gpu-card";
  card.connectors = {{"DSI-1", "connected", {}, "", "", 0, 0, ""}};
  report.drm_cards = {card};
  InputDevice touch;
  touch.path = "/dev/input/event3";
  touch.kind = "touchscreen";
  touch.calibration = {0, -1, 1, 1, 0, 0};
  report.input = {touch};
  const config::DeviceConfig config = starter_config(report);
  config::ResolvedConfig read_back;
  const Status status = config::apply_config_json(read_back, config::config_to_json(config), "emitted");
  ASSERT_TRUE(status) << status.message();
  EXPECT_EQ(read_back.config, config) << config::config_to_json(config);
  EXPECT_EQ(read_back.config.display.connector, "DSI-1");
  EXPECT_EQ(read_back.config.input.calibration, (std::array<double, 6>{0, -1, 1, 1, 0, 0}));
}

}  // namespace
}  // namespace facet::probe

// --print-config writes JSON that reads back to the same configuration; the
// origins report and the start log's summary say what they should.
#include <gtest/gtest.h>

#include "runtime/config/config_keys.h"
#include "runtime/config/config_print.h"
#include "runtime/config/config_sources.h"

namespace facet::config {
namespace {

DeviceConfig round_trip(const DeviceConfig& config) {
  ResolvedConfig resolved;
  const std::string text = config_to_json(config);
  const Status status = apply_config_json(resolved, text, "printed");
  EXPECT_TRUE(status.ok()) << status.message() << "\n" << text;
  return resolved.config;
}

DeviceConfig everything_set() {
  DeviceConfig c;
  c.display = {DisplayDriver::drm,
               "/dev/dri/by-path/platform-gpu-card",
               "DSI-1",
               DisplayMode{DisplayMode::Kind::size, 800, 480, 60},
               Rotation::cw90,
               PixelFormat::rgb565_be,
               PresentMode::immediate,
               3,
               false,
               false,
               true,
               false,
               "rpi_backlight",
               "/dev/spidev0.0"};
  c.renderer = {RendererBackend::gles2, Visibility{Visibility::Mode::scanline, 4}, 8};
  c.input.devices = {"/dev/input/by-path/platform-fe205000.i2c-event", "/dev/input/event5"};
  c.input.hotplug = false;
  c.input.calibration = {0.5, -1.25, 1, 1, 0, 1e-3};
  c.input.touch_follows_rotation = false;
  c.input.grab = true;
  c.input.keys = {{"KEY_ENTER", "select"}, {"BTN_LEFT", "press"}};
  c.gpio.lines = {
      GpioLine{GpioRole::key, "gpiochip0", {{"", 17}}, "select", "", true, GpioBias::pull_up, 20},
      GpioLine{
          GpioRole::encoder, "/dev/gpiochip1", {{"ROT_A", -1}, {"", 6}}, "scroll", "", false, GpioBias::disable, 2},
      GpioLine{GpioRole::led, "pinctrl-bcm2711", {{"", 22}}, "", "status", false, GpioBias::as_is, 0}};
  c.camera = {"/dev/video0", "MJPG", 1920, 1080, 60};
  c.idle = {120, 600, false, 10};
  c.log = {LogLevel::off, LogLevel::debug, LogLevel::error, LogLevel::warn, LogLevel::info};
  return c;
}

TEST(ConfigPrint, DefaultsRoundTrip) { EXPECT_EQ(round_trip(DeviceConfig{}), DeviceConfig{}); }

TEST(ConfigPrint, EverythingSetRoundTrips) {
  const DeviceConfig c = everything_set();
  ASSERT_NE(c, DeviceConfig{});
  EXPECT_EQ(round_trip(c), c);
}

TEST(ConfigPrint, EveryKeyIsPrintedButTheDetectedOnes) {
  const std::string defaults = config_to_json(DeviceConfig{});
  EXPECT_EQ(defaults.find("\"device\""), std::string::npos);
  EXPECT_EQ(defaults.find("\"connector\""), std::string::npos);
  const std::string all = config_to_json(everything_set());
  for (const ConfigKey& key : config_keys())
    EXPECT_NE(all.find("\"" + std::string(short_name_of(key)) + "\":"), std::string::npos) << key.name;
  EXPECT_EQ(all.back(), '\n');
  EXPECT_EQ(all.substr(0, 30), "{\n  \"display\": {\n    \"driver\":");
}

TEST(ConfigPrint, PrintedJsonIsStableAfterOneRoundTrip) {
  const std::string once = config_to_json(everything_set());
  EXPECT_EQ(config_to_json(round_trip(everything_set())), once);
}

TEST(ConfigPrint, OriginsReportNamesEachSource) {
  CommandLineConfig command_line;
  command_line.assignments = {"display.rotation=90"};
  Result<ResolvedConfig> resolved = resolve_config({{"FACET_DISPLAY", "drm:connector=HDMI-A-1"}}, command_line);
  ASSERT_TRUE(resolved.ok());
  const std::string report = origins_report(*resolved);
  EXPECT_NE(report.find("display.driver = \"drm\"  # environment FACET_DISPLAY (driver)\n"), std::string::npos);
  EXPECT_NE(report.find("display.rotation = 90  # flag --set\n"), std::string::npos);
  EXPECT_NE(report.find("display.device = (detected at start)  # default\n"), std::string::npos);
  EXPECT_NE(report.find("log.camera = \"info\"  # default\n"), std::string::npos);
  EXPECT_EQ(std::count(report.begin(), report.end(), '\n'), std::ptrdiff_t(config_keys().size()));
}

TEST(ConfigPrint, SummaryIsOneLine) {
  Result<ResolvedConfig> resolved = resolve_config({{"FACET_DISPLAY", "drm:connector=HDMI-A-1"}}, {});
  ASSERT_TRUE(resolved.ok());
  const std::string summary = config_summary(*resolved);
  EXPECT_EQ(summary.find('\n'), std::string::npos);
  EXPECT_EQ(summary,
            "display.driver=drm display.connector=HDMI-A-1 display.mode=preferred display.rotation=0 "
            "display.format=auto renderer.backend=auto renderer.visibility=full renderer.threads=1 input.devices=[] "
            "gpio.lines=0 (set by file: 0, environment: 2, flags: 0)");
}

}  // namespace
}  // namespace facet::config

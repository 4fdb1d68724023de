// The JSON file source: values, origins, and every kind of bad input with the
// exact message (the file, line:column or JSON pointer, the key, a suggestion).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "runtime/config/config_sources.h"

namespace facet::config {
namespace {

Status load(ResolvedConfig& resolved, std::string_view text) { return apply_config_json(resolved, text, "dev.json"); }

std::string error_of(std::string_view text) {
  ResolvedConfig resolved;
  const Status status = load(resolved, text);
  EXPECT_FALSE(status.ok()) << text;
  EXPECT_EQ(resolved.config, DeviceConfig{}) << "a failed file changes nothing";
  return status.message();
}

TEST(ConfigJson, SetsEveryKindOfValue) {
  ResolvedConfig resolved;
  const Status status = load(resolved, R"({
    "display": {"driver": "drm", "device": "/dev/dri/card1", "connector": "DSI-1", "mode": "800x480@60",
                "rotation": 180, "format": "RGB565", "present": "mailbox", "buffers": 3},
    "renderer": {"backend": "soft", "visibility": "band:32", "threads": 4},
    "input": {"devices": ["/dev/input/event2"], "hotplug": false, "calibration": [0, -1, 1, 1, 0, 0],
              "touch_follows_rotation": false, "grab": true, "keys": {"KEY_ENTER": "select"}},
    "gpio": {"lines": [{"role": "key", "chip": "gpiochip0", "line": 17, "action": "select", "active_low": true,
                        "bias": "pull-up", "debounce_ms": 10},
                       {"role": "encoder", "lines": ["ROT_A", 23], "action": "scroll", "step": "half"}]},
    "camera": {"device": "/dev/video0", "format": "MJPG", "width": 1280, "height": 720, "fps": 15},
    "idle": {"dim_after_s": 60, "off_after_s": 300, "wake_on_touch": false},
    "log": {"drm": "debug", "gpio": "off"}
  })");
  ASSERT_TRUE(status.ok()) << status.message();
  const DeviceConfig& c = resolved.config;
  EXPECT_EQ(c.display.driver, DisplayDriver::drm);
  EXPECT_EQ(c.display.device, "/dev/dri/card1");
  EXPECT_EQ(c.display.connector, "DSI-1");
  EXPECT_EQ(c.display.mode, (DisplayMode{DisplayMode::Kind::size, 800, 480, 60}));
  EXPECT_EQ(c.display.rotation, Rotation::cw180);
  EXPECT_EQ(c.display.format, PixelFormat::rgb565);
  EXPECT_EQ(c.display.present, PresentMode::mailbox);
  EXPECT_EQ(c.display.buffers, 3);
  EXPECT_EQ(c.renderer.backend, RendererBackend::soft);
  EXPECT_EQ(c.renderer.visibility, (Visibility{Visibility::Mode::band, 32}));
  EXPECT_EQ(c.renderer.threads, 4);
  EXPECT_EQ(c.input.devices, std::vector<std::string>{"/dev/input/event2"});
  EXPECT_FALSE(c.input.hotplug);
  EXPECT_EQ(c.input.calibration, (std::array<double, 6>{0, -1, 1, 1, 0, 0}));
  EXPECT_FALSE(c.input.touch_follows_rotation);
  EXPECT_TRUE(c.input.grab);
  EXPECT_EQ(c.input.keys.at("KEY_ENTER"), "select");
  ASSERT_EQ(c.gpio.lines.size(), 2u);
  EXPECT_EQ(c.gpio.lines[0].lines, (std::vector<GpioLineRef>{GpioLineRef{"", 17}}));
  EXPECT_TRUE(c.gpio.lines[0].active_low);
  EXPECT_EQ(c.gpio.lines[0].bias, GpioBias::pull_up);
  EXPECT_EQ(c.gpio.lines[0].debounce_ms, 10);
  EXPECT_EQ(c.gpio.lines[1].role, GpioRole::encoder);
  EXPECT_EQ(c.gpio.lines[1].lines, (std::vector<GpioLineRef>{{"ROT_A", -1}, {"", 23}}));
  EXPECT_EQ(c.gpio.lines[1].chip, "gpiochip0");
  EXPECT_EQ(c.gpio.lines[1].step, GpioStep::half);
  EXPECT_EQ(c.gpio.lines[0].step, GpioStep::full);
  EXPECT_EQ(c.camera.format, "MJPG");
  EXPECT_EQ(c.camera.fps, 15);
  EXPECT_EQ(c.idle.off_after_s, 300);
  EXPECT_FALSE(c.idle.wake_on_touch);
  EXPECT_EQ(c.log.drm, LogLevel::debug);
  EXPECT_EQ(c.log.gpio, LogLevel::off);
  EXPECT_EQ(c.log.display, LogLevel::info);
}

TEST(ConfigJson, RecordsTheFileAndPointerOfEachKey) {
  ResolvedConfig resolved;
  ASSERT_TRUE(load(resolved, R"({"display": {"rotation": 90}})").ok());
  EXPECT_EQ(resolved.origin_of("display.rotation"), (ValueOrigin{OriginKind::file, "dev.json", "/display/rotation"}));
  EXPECT_EQ(resolved.origin_of("display.driver").kind, OriginKind::default_value);
  EXPECT_EQ(describe_origin(resolved.origin_of("display.rotation")), "file dev.json at /display/rotation");
}

TEST(ConfigJson, SyntaxErrorHasLineAndColumn) {
  EXPECT_EQ(error_of("{\n  \"display\": {\"rotation\": 9O}\n}"),
            "dev.json:2:28: invalid JSON: syntax error while parsing object - invalid literal; last read: '9O'; "
            "expected '}'");
  EXPECT_EQ(error_of("{\"display\": {}"),
            "dev.json:1:15: invalid JSON: syntax error while parsing object - unexpected end of input; expected '}'");
}

TEST(ConfigJson, UnknownKeySuggestsTheNearest) {
  EXPECT_EQ(error_of(R"({"display": {"conector": "HDMI-A-1"}})"),
            "dev.json: /display/conector: unknown key \"conector\" (did you mean \"connector\"?)");
  EXPECT_EQ(error_of(R"({"dispaly": {}})"),
            "dev.json: /dispaly: unknown section \"dispaly\" (did you mean \"display\"?)");
  EXPECT_EQ(error_of(R"({"display": {"colour": 1}})"), "dev.json: /display/colour: unknown key \"colour\"");
  EXPECT_EQ(error_of(R"({"gpio": {"lines": [{"line": 4, "actve_low": true}]}})"),
            "dev.json: /gpio/lines/0/actve_low: unknown key \"actve_low\" (did you mean \"active_low\"?)");
}

TEST(ConfigJson, WrongTypes) {
  EXPECT_EQ(error_of(R"({"display": {"rotation": "90"}})"),
            "dev.json: /display/rotation: expected one of 0, 90, 180, 270, got \"90\"");
  EXPECT_EQ(error_of(R"({"display": {"buffers": 2.5}})"),
            "dev.json: /display/buffers: expected an integer in 2..3, got a number 2.5");
  EXPECT_EQ(error_of(R"({"input": {"grab": "yes"}})"), "dev.json: /input/grab: expected true or false, got \"yes\"");
  EXPECT_EQ(error_of(R"({"input": {"devices": "/dev/input/event0"}})"),
            "dev.json: /input/devices: expected an array of strings, got \"/dev/input/event0\"");
  EXPECT_EQ(error_of(R"({"input": {"calibration": [1, 0, 0, 0, 1, "0"]}})"),
            "dev.json: /input/calibration/5: expected a number, got \"0\"");
  EXPECT_EQ(error_of(R"({"display": []})"), "dev.json: /display: expected an object, got an array []");
  EXPECT_EQ(error_of("[1]"), "dev.json: /: expected an object, got an array [1]");
  EXPECT_EQ(error_of(R"({"display": {"driver": "dmr"}})"),
            "dev.json: /display/driver: expected one of auto, drm, fbdev, window, headless, got \"dmr\" (did you "
            "mean \"drm\"?)");
  EXPECT_EQ(error_of(R"({"gpio": {"lines": [{"line": 4, "bias": "pullup"}]}})"),
            "dev.json: /gpio/lines/0/bias: expected one of as-is, disable, pull-up, pull-down, got \"pullup\" (did "
            "you mean \"pull-up\"?)");
}

TEST(ConfigJson, OutOfRange) {
  EXPECT_EQ(error_of(R"({"renderer": {"threads": 65}})"), "dev.json: /renderer/threads: 65 is outside 1..64");
  EXPECT_EQ(error_of(R"({"renderer": {"threads": 0}})"), "dev.json: /renderer/threads: 0 is outside 1..64");
  EXPECT_EQ(error_of(R"({"renderer": {"threads": 18446744073709551615}})"),
            "dev.json: /renderer/threads: 18446744073709551615 is outside 1..64");
  EXPECT_EQ(error_of(R"({"renderer": {"threads": -9223372036854775808}})"),
            "dev.json: /renderer/threads: -9223372036854775808 is outside 1..64");
  EXPECT_EQ(error_of(R"({"camera": {"format": "YUV"}})"),
            "dev.json: /camera/format: expected 4 characters, got \"YUV\"");
  EXPECT_EQ(error_of(R"({"display": {"mode": "0x480"}})"),
            "dev.json: /display/mode: expected preferred, current, WxH or WxH@Hz (sizes 1..8192, rates 1..1000), got "
            "\"0x480\"");
  EXPECT_EQ(error_of(R"({"gpio": {"lines": [{"line": 4, "debounce_ms": 5000}]}})"),
            "dev.json: /gpio/lines/0/debounce_ms: 5000 is outside 0..1000");
  EXPECT_EQ(error_of("{\"display\":\n {\"rotation\": 1e400}}"),
            "dev.json:2:15: invalid JSON: number overflow parsing '1e400'");
}

TEST(ConfigJson, GpioRolesNeedTheirLines) {
  EXPECT_EQ(error_of(R"({"gpio": {"lines": [{"role": "key"}]}})"), "dev.json: /gpio/lines/0: a key needs \"line\"");
  EXPECT_EQ(error_of(R"({"gpio": {"lines": [{"role": "encoder", "lines": [3, 4], "step": "quarter"}]}})"),
            "dev.json: /gpio/lines/0/step: expected one of full, half, got \"quarter\"");
  EXPECT_EQ(error_of(R"({"gpio": {"lines": [{"role": "encoder", "line": 3}]}})"),
            "dev.json: /gpio/lines/0/line: an encoder takes \"lines\", not \"line\"");
  EXPECT_EQ(error_of(R"({"gpio": {"lines": [{"role": "encoder", "lines": [3]}]}})"),
            "dev.json: /gpio/lines/0/lines: expected two lines (A, B), names or offsets, got an array [3]");
}

TEST(ConfigJson, DeepNestingIsRefusedBeforeParsing) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  EXPECT_EQ(error_of(deep), "dev.json:1:9: arrays and objects nest deeper than 8 levels");
  // Brackets inside strings do not count.
  EXPECT_EQ(error_of(R"({"display": {"device": "[[[[[[[[[[[[", "x": 1}})"), "dev.json: /display/x: unknown key \"x\"");
}

TEST(ConfigJson, FileThatCannotBeOpenedNamesFileAndReason) {
  ResolvedConfig resolved;
  const Status missing = apply_config_file(resolved, "/nonexistent/facet.json");
  EXPECT_EQ(missing.code(), ErrorCode::file_not_found);
  EXPECT_EQ(missing.message(), "/nonexistent/facet.json: cannot open: No such file or directory");
  const Status directory = apply_config_file(resolved, "/");
  EXPECT_EQ(directory.code(), ErrorCode::file_unreadable);
  EXPECT_EQ(directory.message(), "/: cannot read: Is a directory");
}

TEST(ConfigJson, FileOverTheSizeLimitIsRefused) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "facet_config_too_big.json";
  {
    std::ofstream out(path, std::ios::binary);
    out << "{\"display\": {\"device\": \"" << std::string(max_config_file_bytes, 'x') << "\"}}";
  }
  ResolvedConfig resolved;
  const Status status = apply_config_file(resolved, path.string());
  std::filesystem::remove(path);
  EXPECT_EQ(status.code(), ErrorCode::budget_exceeded);
  EXPECT_EQ(status.message(), path.string() + ": larger than 1048576 bytes, the limit of a configuration file");
}

TEST(ConfigJson, FileIsReadFromDisk) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "facet_config_read.json";
  {
    std::ofstream out(path);
    out << R"({"display": {"connector": "HDMI-A-2"}})";
  }
  ResolvedConfig resolved;
  const Status status = apply_config_file(resolved, path.string());
  std::filesystem::remove(path);
  ASSERT_TRUE(status.ok()) << status.message();
  EXPECT_EQ(resolved.config.display.connector, "HDMI-A-2");
  EXPECT_EQ(resolved.origin_of("display.connector").source, path.string());
}

}  // namespace
}  // namespace facet::config

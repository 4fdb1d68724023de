// DeviceConfig: how one device's program is set up, platform-free: which display
// and how it is driven, which renderer, which input devices and GPIO lines, the
// camera, the idle timers and the log levels. Plain data with defaults; the
// sources that fill it (a JSON file, FACET_* variables, command-line flags) are
// config_sources.h, the JSON it prints back is config_print.h, and the list of
// its keys (names, values, documentation) is config_keys.h. docs/CONFIG.md is the
// user's page. An empty string or an `automatic` value means "detect at start".
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "runtime/backend/pixel_format.h"
#include "runtime/backend/rotation.h"

namespace facet::config {

enum class DisplayDriver : std::uint8_t { automatic, drm, fbdev, window, headless };
enum class PresentMode : std::uint8_t { vsync, mailbox, immediate };

// "preferred" (the connector's preferred mode), "current" (whatever is set now:
// no modeset), "WxH" or "WxH@Hz".
struct DisplayMode {
  enum class Kind : std::uint8_t { preferred, current, size };
  Kind kind = Kind::preferred;
  std::int32_t width = 0, height = 0;  // Kind::size only
  std::int32_t refresh_hz = 0;         // Kind::size only; 0: any rate
  friend bool operator==(const DisplayMode&, const DisplayMode&) = default;
};

struct DisplayConfig {
  DisplayDriver driver = DisplayDriver::automatic;
  std::string device;     // a DRM card or /dev/fbN path; empty: the first that has a connected output
  std::string connector;  // a kernel connector name (HDMI-A-1, DSI-1); empty: the first connected
  DisplayMode mode;
  Rotation rotation = Rotation::none;
  PixelFormat format = PixelFormat::undefined;  // undefined: the output's own ("auto")
  PresentMode present = PresentMode::vsync;
  std::int32_t buffers = 2;       // 2 or 3
  bool panel_orientation = true;  // turn by the connector's "panel orientation" too (DRM)
  bool hotplug = true;            // follow the connector: headless while it is gone (DRM)
  bool power_black = false;       // powered off by a black frame, not DPMS (panels that ignore DPMS)
  bool vt = true;                 // take the console: KD_GRAPHICS, keyboard off, VT switching
  std::string backlight;          // a /sys/class/backlight name or folder; empty: the first there
  std::string spi_device;         // the spidev node of a MIPI-DBI panel (/dev/spidev0.0); empty: none
  friend bool operator==(const DisplayConfig&, const DisplayConfig&) = default;
};

enum class RendererBackend : std::uint8_t { automatic, soft, gles2 };

// The soft renderer's visibility mode: "full", "band:N", "scanline" or "scanline:N".
struct Visibility {
  enum class Mode : std::uint8_t { full, band, scanline };
  Mode mode = Mode::full;
  std::uint32_t band_lines = 16;  // band, scanline: rows a band (1..8192); "scanline" alone is 1; full: 16
  friend bool operator==(const Visibility&, const Visibility&) = default;
};

struct RendererConfig {
  RendererBackend backend = RendererBackend::automatic;
  Visibility visibility;
  std::int32_t threads = 1;  // 1..64
  friend bool operator==(const RendererConfig&, const RendererConfig&) = default;
};

struct InputConfig {
  std::vector<std::string> devices;  // evdev nodes; empty: discover them
  bool hotplug = true;
  // libinput's LIBINPUT_CALIBRATION_MATRIX: the first two rows of a 3x3 matrix
  // on normalised coordinates (x' = a x + b y + c, y' = d x + e y + f).
  std::array<double, 6> calibration = {1, 0, 0, 0, 1, 0};
  bool touch_follows_rotation = true;       // touch coordinates turned with display.rotation
  bool grab = false;                        // EVIOCGRAB: no other reader sees the events
  std::map<std::string, std::string> keys;  // evdev key name (KEY_ENTER) -> the application's action name
  friend bool operator==(const InputConfig&, const InputConfig&) = default;
};

enum class GpioRole : std::uint8_t { key, encoder, led };
// The line bias of the kernel's GPIO character device (GPIO_V2_LINE_FLAG_BIAS_*).
enum class GpioBias : std::uint8_t { as_is, disable, pull_up, pull_down };
// An encoder's detents: one a full quadrature cycle, or one a half cycle.
enum class GpioStep : std::uint8_t { full, half };

// A GPIO line by its name (non-empty) or its offset on the chip.
struct GpioLineRef {
  std::string name;
  std::int32_t offset = -1;  // used when name is empty
  friend bool operator==(const GpioLineRef&, const GpioLineRef&) = default;
};

struct GpioLine {
  GpioRole role = GpioRole::key;
  std::string chip = "gpiochip0";  // a chip name, a /dev/gpiochipN path or a chip label
  std::vector<GpioLineRef> lines;  // one for a key or a LED, two (A, B) for an encoder
  std::string action;              // key, encoder: the application's action name
  std::string name;                // led: the name the application drives it by
  bool active_low = false;
  GpioBias bias = GpioBias::as_is;
  std::int32_t debounce_ms = 0;    // 0..1000
  GpioStep step = GpioStep::full;  // encoder only
  friend bool operator==(const GpioLine&, const GpioLine&) = default;
};

struct GpioConfig {
  std::vector<GpioLine> lines;
  friend bool operator==(const GpioConfig&, const GpioConfig&) = default;
};

struct CameraConfig {
  std::string device;                      // a V4L2 capture node; empty: no camera
  std::string format = "YUYV";             // a V4L2 fourcc, four characters
  std::int32_t width = 640, height = 480;  // 1..8192
  std::int32_t fps = 30;                   // 1..240
  friend bool operator==(const CameraConfig&, const CameraConfig&) = default;
};

struct IdleConfig {
  std::int32_t dim_after_s = 0;  // 0: never; at most a day
  std::int32_t off_after_s = 0;  // 0: never; at most a day
  bool wake_on_touch = true;
  std::int32_t dim_percent = 30;  // the backlight's brightness when dimmed, a share of its maximum
  friend bool operator==(const IdleConfig&, const IdleConfig&) = default;
};

enum class LogLevel : std::uint8_t { off, error, warn, info, debug };

struct LogConfig {
  LogLevel display = LogLevel::info, drm = LogLevel::info, input = LogLevel::info, gpio = LogLevel::info,
           camera = LogLevel::info;
  friend bool operator==(const LogConfig&, const LogConfig&) = default;
};

struct DeviceConfig {
  DisplayConfig display;
  RendererConfig renderer;
  InputConfig input;
  GpioConfig gpio;
  CameraConfig camera;
  IdleConfig idle;
  LogConfig log;
  friend bool operator==(const DeviceConfig&, const DeviceConfig&) = default;
};

}  // namespace facet::config

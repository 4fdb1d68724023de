#include "runtime/config/config_keys.h"

#include <algorithm>
#include <array>
#include <cctype>

namespace facet::config {
namespace {

// The field of a key: FACET_FIELD(display.rotation) is a function returning
// config.display.rotation, so the table names each field once.
#define FACET_FIELD(member)             \
  +[](DeviceConfig & config) -> auto& { \
    return config.member;               \
  }

// For string keys, min and max bound the length; for lists and maps, the count.
constexpr std::int32_t max_path = 4095;
constexpr std::int32_t max_size = 8192;

const ConfigKey keys[] = {
    {"display.driver", FACET_FIELD(display.driver), "auto|drm|fbdev|window|headless",
     "how frames reach the screen; auto: DRM where a card has a connected output, else fbdev"},
    {"display.device", FACET_FIELD(display.device), "PATH",
     "the DRM card or framebuffer node (/dev/dri/by-path/...-card, /dev/fb1); unset: the first with an output", 0,
     max_path},
    {"display.connector", FACET_FIELD(display.connector), "NAME",
     "the kernel's connector name (HDMI-A-1, DSI-1; /sys/class/drm/card*-NAME); unset: the first connected", 0, 64},
    {"display.mode", FACET_FIELD(display.mode), "preferred|current|WxH|WxH@Hz",
     "current keeps the mode that is set (no modeset, no flicker)"},
    {"display.rotation", FACET_FIELD(display.rotation), "0|90|180|270", "degrees clockwise the output is turned"},
    {"display.format", FACET_FIELD(display.format), "auto|XRGB8888|ARGB8888|ABGR8888|RGB565|BGR565|RGB565_BE",
     "the scan-out pixel format; auto: the output's own"},
    {"display.present", FACET_FIELD(display.present), "vsync|mailbox|immediate",
     "vsync waits for the flip; mailbox replaces a queued frame; immediate may tear"},
    {"display.buffers", FACET_FIELD(display.buffers), "2|3", "scan-out buffers", 2, 3},
    {"display.panel_orientation", FACET_FIELD(display.panel_orientation), "true|false",
     "turn by the connector's panel orientation property too, before display.rotation"},
    {"display.hotplug", FACET_FIELD(display.hotplug), "true|false",
     "follow the connector (kernel uevents): headless while it is gone, a new mode when it returns"},
    {"display.power_black", FACET_FIELD(display.power_black), "true|false",
     "power off by a black frame instead of DPMS, for panels that ignore DPMS"},
    {"display.vt", FACET_FIELD(display.vt), "true|false",
     "take the console while running: KD_GRAPHICS, keyboard off, VT switching; restored on exit"},
    {"display.backlight", FACET_FIELD(display.backlight), "NAME|PATH",
     "the backlight (/sys/class/backlight/NAME, or its folder); unset: the first there", 0, max_path},
    {"display.spi_device", FACET_FIELD(display.spi_device), "PATH",
     "the spidev node of a MIPI-DBI panel (/dev/spidev0.0); unset: no SPI panel", 0, max_path},
    {"renderer.backend", FACET_FIELD(renderer.backend), "auto|soft|gles2",
     "the renderer; auto: gles2 where the build and the device have it, else soft"},
    {"renderer.visibility", FACET_FIELD(renderer.visibility), "full|band:N|scanline|scanline:N",
     "the soft renderer's visibility mode (docs/VISIBILITY.md)"},
    {"renderer.threads", FACET_FIELD(renderer.threads), "1..64", "rendering threads", 1, 64},
    {"input.devices", FACET_FIELD(input.devices), "PATH,...",
     "evdev nodes to read (/dev/input/by-path/...-event); empty: every input device", 0, 32},
    {"input.hotplug", FACET_FIELD(input.hotplug), "true|false", "open input devices that appear later"},
    {"input.calibration", FACET_FIELD(input.calibration), "A B C D E F",
     "libinput's calibration matrix (LIBINPUT_CALIBRATION_MATRIX), on normalised coordinates"},
    {"input.touch_follows_rotation", FACET_FIELD(input.touch_follows_rotation), "true|false",
     "turn touch coordinates with display.rotation"},
    {"input.grab", FACET_FIELD(input.grab), "true|false",
     "take the devices for this program alone (EVIOCGRAB): keys do not reach the console"},
    {"input.keys", FACET_FIELD(input.keys), "KEY_NAME=action,...", "evdev key names to the program's actions", 0, 256},
    {"gpio.lines", FACET_FIELD(gpio.lines), "ROLE:key=value:...,...", "GPIO lines as keys, rotary encoders or LEDs", 0,
     64},
    {"camera.device", FACET_FIELD(camera.device), "PATH", "the V4L2 capture node (/dev/video0); unset: no camera", 0,
     max_path},
    {"camera.format", FACET_FIELD(camera.format), "FOURCC", "the V4L2 pixel format (YUYV, MJPG, ...)", 4, 4},
    {"camera.width", FACET_FIELD(camera.width), "1..8192", "capture width in pixels", 1, max_size},
    {"camera.height", FACET_FIELD(camera.height), "1..8192", "capture height in pixels", 1, max_size},
    {"camera.fps", FACET_FIELD(camera.fps), "1..240", "capture frames a second", 1, 240},
    {"idle.dim_after_s", FACET_FIELD(idle.dim_after_s), "0..86400", "seconds without input before dimming; 0: never", 0,
     86400},
    {"idle.off_after_s", FACET_FIELD(idle.off_after_s), "0..86400",
     "seconds without input before the display goes off; 0: never", 0, 86400},
    {"idle.dim_percent", FACET_FIELD(idle.dim_percent), "0..100",
     "the backlight's brightness when dimmed, in percent of its maximum", 0, 100},
    {"idle.wake_on_touch", FACET_FIELD(idle.wake_on_touch), "true|false", "a touch wakes a dimmed or dark display"},
    {"log.display", FACET_FIELD(log.display), "off|error|warn|info|debug", "the display's log level"},
    {"log.drm", FACET_FIELD(log.drm), "off|error|warn|info|debug", "the DRM/KMS driver's log level"},
    {"log.input", FACET_FIELD(log.input), "off|error|warn|info|debug", "the input devices' log level"},
    {"log.gpio", FACET_FIELD(log.gpio), "off|error|warn|info|debug", "the GPIO lines' log level"},
    {"log.camera", FACET_FIELD(log.camera), "off|error|warn|info|debug", "the camera's log level"},
};

#undef FACET_FIELD

constexpr std::array<std::string_view, 7> sections = {"display", "renderer", "input", "gpio", "camera", "idle", "log"};

std::string upper_snake(std::string_view name) {
  std::string text;
  for (char c : name) text += c == '.' ? '_' : char(std::toupper(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

std::span<const ConfigKey> config_keys() { return keys; }

const ConfigKey* find_config_key(std::string_view name) {
  const auto found = std::find_if(std::begin(keys), std::end(keys), [&](const ConfigKey& k) { return k.name == name; });
  return found == std::end(keys) ? nullptr : &*found;
}

std::span<const std::string_view> config_sections() { return sections; }

std::string_view section_of(const ConfigKey& key) { return key.name.substr(0, key.name.find('.')); }

std::string_view short_name_of(const ConfigKey& key) { return key.name.substr(key.name.find('.') + 1); }

std::string environment_variable_of(const ConfigKey& key) { return "FACET_" + upper_snake(key.name); }

std::string environment_variable_of_section(std::string_view section) { return "FACET_" + upper_snake(section); }

}  // namespace facet::config

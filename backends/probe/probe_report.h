// facet::probe: what display, input, GPIO and camera devices a machine has, as
// plain structs (ProbeReport), for facet-probe and for a board profile to start
// from. Each device class has its own file (drm_probe, fbdev_probe,
// input_probe, gpio_probe, v4l2_probe). A device that cannot be opened or
// queried is still listed, with `error` saying why; its details then come from
// sysfs where sysfs has them (`source` says which), and probing goes on.
//
// ProbeRoots is the seam for tests: device nodes are found under `dev`, sysfs
// files under `sys`, udev's database under `run`, so a tree of plain files in a
// temporary folder stands in for a machine (docs/PROBE.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "runtime/core/error.h"

namespace facet::probe {

struct ProbeRoots {
  std::string sys = "/sys";
  std::string dev = "/dev";
  std::string run = "/run";
};

// Where a device's details came from: its ioctls, or sysfs when they failed.
inline constexpr const char* source_ioctl = "ioctl";
inline constexpr const char* source_sysfs = "sysfs";

struct DrmMode {
  std::string name;  // "1024x768"
  std::uint32_t width = 0, height = 0;
  std::uint32_t refresh_hz = 0;  // 0: unknown (sysfs lists no rates)
  bool preferred = false;
};

struct DrmConnector {
  std::string name;    // the kernel's name: "HDMI-A-1", "Virtual-1"
  std::string status;  // "connected", "disconnected", "unknown"
  std::vector<DrmMode> modes;
  std::string panel_orientation;  // the "panel orientation" property's value; "" when it has none
  std::string monitor_name;       // EDID display product name (descriptor 0xFC); "" when none
  std::uint32_t width_mm = 0, height_mm = 0;
  std::string dpms;  // the "DPMS" property's value ("On", "Off"); "" when unread (sysfs)
};

struct DrmCard {
  std::string path;     // "/dev/dri/card0" under the dev root
  std::string by_path;  // the /dev/dri/by-path link to it; "" when none
  std::string driver;   // "vkms", "vc4"; "" when unknown
  std::string source = source_ioctl;
  std::string error;  // why the ioctls could not be used; "" when they were
  std::vector<DrmConnector> connectors;
};

struct FbDevice {
  std::string path;
  std::string name;  // the driver's id: "simple-framebuffer"
  std::uint32_t width = 0, height = 0, bits_per_pixel = 0, line_length = 0;
  // What the fbdev display would pan in: the virtual height (two screens: double
  // buffering) and the pan step (0: no pan).
  std::uint32_t virtual_height = 0, pan_step = 0;
  std::string layout;  // the bit fields (ioctl only): "red 16/8, green 8/8, blue 0/8, transp 0/0"
  std::string source = source_ioctl;
  std::string error;
};

struct InputDevice {
  std::string path;
  std::string by_path;
  std::string name;
  std::string kind;  // "touchscreen", "touchpad", "mouse", "rotary", "keys", "other"
  bool can_open = false;
  std::string error;     // "cannot open: Permission denied" when it cannot be opened
  bool direct = false;   // INPUT_PROP_DIRECT: a touch screen or tablet on the display
  bool pointer = false;  // INPUT_PROP_POINTER: a touchpad, moves a pointer
  bool absolute_xy = false;
  bool multitouch = false;            // ABS_MT_SLOT: MT protocol B
  std::optional<int> mt_slots;        // the slot count; unknown from sysfs
  std::vector<std::string> keys;      // EV_KEY codes by libevdev's names
  std::vector<std::string> rel_axes;  // REL_X, REL_WHEEL, REL_DIAL...
  std::vector<double> calibration;    // udev's LIBINPUT_CALIBRATION_MATRIX (6 numbers); empty when none
  std::string source = source_ioctl;
};

struct GpioLine {
  unsigned int offset = 0;
  std::string name;       // "" when the line has none
  std::string consumer;   // who holds it; "" when free
  std::string direction;  // "input" or "output"
  bool active_low = false;
  bool used = false;
};

struct GpioChip {
  std::string path;
  std::string name;   // "gpiochip0"
  std::string label;  // the driver's label: "gpio-sim.0-node0", "pinctrl-bcm2835"
  unsigned int num_lines = 0;
  std::vector<GpioLine> lines;
  std::string error;
};

// One frame size of a format: a discrete size (max_width 0), or a range with its steps.
struct V4l2FrameSize {
  std::uint32_t width = 0, height = 0;
  std::uint32_t max_width = 0, max_height = 0, step_width = 0, step_height = 0;
};

struct V4l2Format {
  std::string fourcc;  // "YUYV"
  std::string description;
  std::vector<V4l2FrameSize> sizes;
};

struct V4l2Device {
  std::string path;
  std::string by_path;
  std::string name;  // the card name: "vivid-000"
  std::string driver;
  std::string bus_info;
  bool capture = false;  // V4L2_CAP_VIDEO_CAPTURE (or its multi-planar form)
  std::vector<V4l2Format> formats;
  std::string source = source_ioctl;
  std::string error;
};

struct ProbeReport {
  std::vector<DrmCard> drm_cards;
  std::vector<FbDevice> fbdev;
  std::vector<InputDevice> input;
  std::vector<GpioChip> gpio_chips;
  std::vector<V4l2Device> video;
};

// Probes every device class under the roots; an error only when a root is not
// a folder (a missing /dev/dri or /dev/input under it is "none found").
Result<ProbeReport> probe_machine(const ProbeRoots& roots);

}  // namespace facet::probe

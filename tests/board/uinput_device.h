// A virtual input device made through /dev/uinput by libevdev, and the same
// device opened again through its evdev node to read back what was written.
// No udev on the board: libevdev finds the node from the device's sysfs entry,
// and devtmpfs has made it.
#pragma once

#include "tests/board/board_device.h"

#include <libevdev/libevdev-uinput.h>
#include <libevdev/libevdev.h>

#include <memory>
#include <string>

namespace facet::board {

struct EvdevDeleter {
  void operator()(libevdev* device) const { libevdev_free(device); }
};
struct UinputDeleter {
  void operator()(libevdev_uinput* device) const { libevdev_uinput_destroy(device); }
};
using Evdev = std::unique_ptr<libevdev, EvdevDeleter>;
using Uinput = std::unique_ptr<libevdev_uinput, UinputDeleter>;

// The evdev side of a uinput device: its node opened and read by libevdev.
struct EvdevReader {
  UniqueFd fd;
  Evdev device;
};

// The touch screen of the board's tests: "facet board touchscreen", direct,
// 800x480, MT protocol B with kTouchscreenSlots slots.
inline constexpr int kTouchscreenWidth = 800, kTouchscreenHeight = 480, kTouchscreenSlots = 10;
Evdev touchscreen_description();

// A key device: "facet board keys" with KEY_POWER, KEY_VOLUMEUP,
// KEY_VOLUMEDOWN and KEY_ENTER.
Evdev keys_description();

// A rotary knob: "facet board knob" with REL_DIAL and a push button (KEY_ENTER).
Evdev rotary_description();

// One finger in a slot, MT protocol B: the slot, its tracking id (-1 lifts
// it) and, for a contact, its position; no SYN_REPORT. False when a write fails.
bool write_touch(libevdev_uinput& device, int slot, int tracking_id, int x, int y);

// Creates the device `description` describes; nullptr and `error` when
// /dev/uinput is missing or refuses it.
Uinput create_uinput(const libevdev& description, std::string& error);

// Opens the uinput device's event node for reading, waiting up to a second
// for devtmpfs to make it.
EvdevReader open_reader(libevdev_uinput& device, std::string& error);

// The next event from the reader, in libevdev's normal mode (slots tracked);
// false when none came within `timeout_ms`.
bool next_event(EvdevReader& reader, input_event& event, int timeout_ms);

}  // namespace facet::board

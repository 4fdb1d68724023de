// What kind of input device a node is, from its capabilities alone (the
// properties and event codes the kernel reports: EVIOCGPROP, EVIOCGBIT, or the
// same bitmaps in sysfs). One function for both readers: facet::evdev_input
// picks the devices it reads with it, and facet-probe prints the same kind.
// No udev is needed: the rules are udev's input_id's, on the same bits.
#pragma once

#include <functional>

namespace facet::evdev {

// The questions a classification asks, answered by libevdev on an open node or
// by sysfs's bitmaps for one that does not open.
struct DeviceCapabilities {
  std::function<bool(unsigned int property)> has_property;             // INPUT_PROP_*
  std::function<bool(unsigned int type, unsigned int code)> has_code;  // EV_KEY/EV_ABS/EV_REL and a code
};

enum class DeviceKind : unsigned char {
  touchscreen = 0,  // absolute x/y on the display: INPUT_PROP_DIRECT, or BTN_TOUCH without a pointer property
  touchpad,         // absolute x/y that moves a pointer: INPUT_PROP_POINTER, or a finger tool without a pen
  mouse,            // relative x/y, or absolute x/y with mouse buttons (a tablet such as QEMU's)
  rotary,           // REL_WHEEL or REL_DIAL without pointer motion: a knob or encoder
  keys,             // keys or buttons only
  other,            // none of these (an accelerometer, a lid switch)
};

struct DeviceClass {
  DeviceKind kind = DeviceKind::other;
  bool direct = false;       // INPUT_PROP_DIRECT
  bool pointer = false;      // INPUT_PROP_POINTER
  bool absolute_xy = false;  // ABS_X and ABS_Y, or ABS_MT_POSITION_X and _Y
  bool multitouch = false;   // ABS_MT_SLOT: MT protocol B
  bool has_keys = false;     // any EV_KEY code
  bool has_rotary = false;   // REL_WHEEL, REL_HWHEEL or REL_DIAL
};

DeviceClass classify_device(const DeviceCapabilities& has);

// "touchscreen", "touchpad", "mouse", "rotary", "keys", "other".
const char* device_kind_name(DeviceKind kind);

}  // namespace facet::evdev

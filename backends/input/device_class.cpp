// Device kinds by capabilities (device_class.h).
#include "backends/input/device_class.h"

#include <linux/input.h>

namespace facet::evdev {
namespace {

bool any_key(const DeviceCapabilities& has) {
  for (unsigned int code = 0; code <= KEY_MAX; ++code)
    if (has.has_code(EV_KEY, code)) return true;
  return false;
}

// An absolute device's kind, as udev's input_id tells them apart for libinput
// (systemd: src/udev/udev-builtin-input_id.c): INPUT_PROP_DIRECT is a touch
// screen; INPUT_PROP_POINTER, or a finger tool without a pen, a touchpad; a
// mouse button makes an absolute mouse (QEMU's USB tablet); without either
// property, BTN_TOUCH is a touch screen too (resistive panels such as ads7846
// set no property). Nothing of these: not an absolute kind at all.
bool absolute_kind(const DeviceClass& device, const DeviceCapabilities& has, DeviceKind& kind) {
  const bool finger_without_pen = has.has_code(EV_KEY, BTN_TOOL_FINGER) && !has.has_code(EV_KEY, BTN_TOOL_PEN);
  if (device.direct) {
    kind = DeviceKind::touchscreen;
  } else if (device.pointer || finger_without_pen) {
    kind = DeviceKind::touchpad;
  } else if (has.has_code(EV_KEY, BTN_LEFT)) {
    kind = DeviceKind::mouse;
  } else if (has.has_code(EV_KEY, BTN_TOUCH)) {
    kind = DeviceKind::touchscreen;
  } else {
    return false;
  }
  return true;
}

DeviceKind kind_of(const DeviceClass& device, const DeviceCapabilities& has) {
  DeviceKind kind = DeviceKind::other;
  if (device.absolute_xy && absolute_kind(device, has, kind)) return kind;
  if (has.has_code(EV_REL, REL_X)) return DeviceKind::mouse;
  if (device.has_rotary) return DeviceKind::rotary;
  if (device.has_keys) return DeviceKind::keys;
  return DeviceKind::other;
}

}  // namespace

DeviceClass classify_device(const DeviceCapabilities& has) {
  DeviceClass device;
  device.direct = has.has_property(INPUT_PROP_DIRECT);
  device.pointer = has.has_property(INPUT_PROP_POINTER);
  device.absolute_xy = (has.has_code(EV_ABS, ABS_X) && has.has_code(EV_ABS, ABS_Y)) ||
                       (has.has_code(EV_ABS, ABS_MT_POSITION_X) && has.has_code(EV_ABS, ABS_MT_POSITION_Y));
  device.multitouch = has.has_code(EV_ABS, ABS_MT_SLOT);
  device.has_keys = any_key(has);
  device.has_rotary =
      has.has_code(EV_REL, REL_WHEEL) || has.has_code(EV_REL, REL_HWHEEL) || has.has_code(EV_REL, REL_DIAL);
  device.kind = kind_of(device, has);
  return device;
}

const char* device_kind_name(DeviceKind kind) {
  switch (kind) {
    case DeviceKind::touchscreen: return "touchscreen";
    case DeviceKind::touchpad: return "touchpad";
    case DeviceKind::mouse: return "mouse";
    case DeviceKind::rotary: return "rotary";
    case DeviceKind::keys: return "keys";
    case DeviceKind::other: return "other";
  }
  return "other";
}

}  // namespace facet::evdev

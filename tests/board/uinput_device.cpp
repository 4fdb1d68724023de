// Making uinput devices and reading them back through evdev (uinput_device.h).
#include "tests/board/uinput_device.h"

#include <fcntl.h>
#include <linux/input.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace facet::board {

Evdev touchscreen_description() {
  Evdev device(libevdev_new());
  libevdev_set_name(device.get(), "facet board touchscreen");
  libevdev_set_id_bustype(device.get(), BUS_VIRTUAL);
  libevdev_enable_property(device.get(), INPUT_PROP_DIRECT);
  libevdev_enable_event_code(device.get(), EV_KEY, BTN_TOUCH, nullptr);
  const struct {
    unsigned int code;
    int maximum;
  } axes[] = {{ABS_X, kTouchscreenWidth - 1},
              {ABS_Y, kTouchscreenHeight - 1},
              {ABS_MT_SLOT, kTouchscreenSlots - 1},
              {ABS_MT_TRACKING_ID, 65535},
              {ABS_MT_POSITION_X, kTouchscreenWidth - 1},
              {ABS_MT_POSITION_Y, kTouchscreenHeight - 1}};
  for (const auto& axis : axes) {
    input_absinfo info{};
    info.maximum = axis.maximum;
    libevdev_enable_event_code(device.get(), EV_ABS, axis.code, &info);
  }
  return device;
}

Evdev keys_description() {
  Evdev device(libevdev_new());
  libevdev_set_name(device.get(), "facet board keys");
  libevdev_set_id_bustype(device.get(), BUS_VIRTUAL);
  for (const unsigned int key : {KEY_POWER, KEY_VOLUMEUP, KEY_VOLUMEDOWN, KEY_ENTER}) {
    libevdev_enable_event_code(device.get(), EV_KEY, key, nullptr);
  }
  return device;
}

Evdev rotary_description() {
  Evdev device(libevdev_new());
  libevdev_set_name(device.get(), "facet board knob");
  libevdev_set_id_bustype(device.get(), BUS_VIRTUAL);
  libevdev_enable_event_code(device.get(), EV_REL, REL_DIAL, nullptr);
  libevdev_enable_event_code(device.get(), EV_KEY, KEY_ENTER, nullptr);
  return device;
}

bool write_touch(libevdev_uinput& device, int slot, int tracking_id, int x, int y) {
  bool written = libevdev_uinput_write_event(&device, EV_ABS, ABS_MT_SLOT, slot) == 0 &&
                 libevdev_uinput_write_event(&device, EV_ABS, ABS_MT_TRACKING_ID, tracking_id) == 0;
  if (tracking_id >= 0) {
    written = written && libevdev_uinput_write_event(&device, EV_ABS, ABS_MT_POSITION_X, x) == 0 &&
              libevdev_uinput_write_event(&device, EV_ABS, ABS_MT_POSITION_Y, y) == 0;
  }
  return written;
}

Uinput create_uinput(const libevdev& description, std::string& error) {
  if (::access("/dev/uinput", W_OK) != 0) {
    error = errno_message("/dev/uinput");
    return nullptr;
  }
  libevdev_uinput* device = nullptr;
  // Managed: libevdev opens /dev/uinput and closes it with the device.
  const int status = libevdev_uinput_create_from_device(&description, LIBEVDEV_UINPUT_OPEN_MANAGED, &device);
  if (status != 0) {
    error = "/dev/uinput refused the device '" + std::string(libevdev_get_name(&description)) +
            "': " + std::strerror(-status);
    return nullptr;
  }
  return Uinput(device);
}

EvdevReader open_reader(libevdev_uinput& device, std::string& error) {
  EvdevReader reader;
  const char* node = libevdev_uinput_get_devnode(&device);
  if (node == nullptr) {
    error = "no event node under /dev/input for the uinput device (evdev not loaded?)";
    return reader;
  }
  for (int attempt = 0; attempt < 50 && !reader.fd.valid(); ++attempt) {
    reader.fd = UniqueFd(::open(node, O_RDONLY | O_NONBLOCK | O_CLOEXEC));
    if (!reader.fd.valid()) {
      ::usleep(20000);
    }
  }
  if (!reader.fd.valid()) {
    error = errno_message(std::string("open ") + node);
    return reader;
  }
  libevdev* evdev = nullptr;
  const int status = libevdev_new_from_fd(reader.fd.get(), &evdev);
  if (status != 0) {
    error = std::string("libevdev_new_from_fd ") + node + ": " + std::strerror(-status);
    return reader;
  }
  reader.device.reset(evdev);
  return reader;
}

bool next_event(EvdevReader& reader, input_event& event, int timeout_ms) {
  for (;;) {
    const int status = libevdev_next_event(reader.device.get(), LIBEVDEV_READ_FLAG_NORMAL, &event);
    if (status == LIBEVDEV_READ_STATUS_SUCCESS) {
      return true;
    }
    if (status != -EAGAIN) {
      return false;
    }
    pollfd ready{reader.fd.get(), POLLIN, 0};
    if (::poll(&ready, 1, timeout_ms) != 1) {
      return false;
    }
  }
}

}  // namespace facet::board

// Input devices (input_probe.h): one set of questions (has this property, this
// event code?) answered by libevdev or by sysfs's bitmaps.
#include "backends/probe/input_probe.h"

#include <fcntl.h>
#include <libevdev/libevdev.h>
#include <linux/input.h>

#include <cstdio>
#include <memory>
#include <string>

#include "backends/input/device_class.h"
#include "backends/input/udev_calibration.h"
#include "backends/probe/probe_files.h"
#include "backends/probe/sysfs_bitmap.h"

namespace facet::probe {

namespace {

struct EvdevDeleter {
  void operator()(libevdev* device) const { libevdev_free(device); }
};

using evdev::DeviceCapabilities;

std::string code_name(unsigned int type, unsigned int code) {
  const char* name = libevdev_event_code_get_name(type, code);
  return name != nullptr ? name : std::to_string(code);
}

// The kind by backends/input's rules (device_class.h), the ones the evdev
// input driver picks its devices by; the codes listed by name.
void fill_capabilities(InputDevice& device, const DeviceCapabilities& has) {
  const evdev::DeviceClass found = evdev::classify_device(has);
  device.direct = found.direct;
  device.pointer = found.pointer;
  device.absolute_xy = found.absolute_xy;
  device.multitouch = found.multitouch;
  device.kind = evdev::device_kind_name(found.kind);
  for (unsigned int code = 0; code <= KEY_MAX; ++code) {
    if (has.has_code(EV_KEY, code)) device.keys.push_back(code_name(EV_KEY, code));
  }
  for (unsigned int code = 0; code <= REL_MAX; ++code) {
    if (has.has_code(EV_REL, code)) device.rel_axes.push_back(code_name(EV_REL, code));
  }
}

bool probe_by_evdev(InputDevice& device) {
  const DeviceFd fd(device.path, O_RDONLY | O_NONBLOCK);
  if (!fd.valid()) {
    device.error = fd.error();
    return false;
  }
  device.can_open = true;
  libevdev* raw = nullptr;
  const int status = libevdev_new_from_fd(fd.get(), &raw);
  std::unique_ptr<libevdev, EvdevDeleter> evdev(raw);
  if (status != 0) {
    device.error = errno_text("libevdev_new_from_fd", -status);
    return false;
  }
  libevdev* handle = evdev.get();
  device.name = libevdev_get_name(handle);
  fill_capabilities(device, {[handle](unsigned int property) { return libevdev_has_property(handle, property) == 1; },
                             [handle](unsigned int type, unsigned int code) {
                               return libevdev_has_event_code(handle, type, code) == 1;
                             }});
  if (device.multitouch && libevdev_get_num_slots(handle) > 0) device.mt_slots = libevdev_get_num_slots(handle);
  return true;
}

std::vector<bool> bitmap(const std::string& path, unsigned int bit_count) {
  return parse_sysfs_bitmap(read_attribute(path).value_or(""), kernel_long_bits(), bit_count)
      .value_or(std::vector<bool>(bit_count, false));
}

void probe_by_sysfs(const std::string& folder, InputDevice& device) {
  device.source = source_sysfs;
  device.name = read_attribute(folder + "/name").value_or("");
  const auto properties = bitmap(folder + "/properties", INPUT_PROP_CNT);
  const auto keys = bitmap(folder + "/capabilities/key", KEY_CNT);
  const auto abs = bitmap(folder + "/capabilities/abs", ABS_CNT);
  const auto rel = bitmap(folder + "/capabilities/rel", REL_CNT);
  const auto bit = [](const std::vector<bool>& bits, unsigned int index) { return index < bits.size() && bits[index]; };
  fill_capabilities(device, {[&](unsigned int property) { return bit(properties, property); },
                             [&](unsigned int type, unsigned int code) {
                               switch (type) {
                                 case EV_KEY: return bit(keys, code);
                                 case EV_ABS: return bit(abs, code);
                                 case EV_REL: return bit(rel, code);
                                 default: return false;
                               }
                             }});
}

// udev's LIBINPUT_CALIBRATION_MATRIX (udev_calibration.h) for the node whose
// "major:minor" the class folder's dev attribute gives.
std::vector<double> udev_calibration(const ProbeRoots& roots, const std::string& class_folder) {
  const auto numbers = read_attribute(class_folder + "/dev", 64);
  unsigned int major = 0, minor = 0;
  char end = 0;
  if (!numbers || std::sscanf(numbers->c_str(), "%u:%u%c", &major, &minor, &end) != 2) return {};
  const auto matrix = evdev::udev_calibration(evdev::udev_database_path(roots.run + "/udev/data", major, minor));
  if (!matrix) return {};
  return std::vector<double>(matrix->begin(), matrix->end());
}

}  // namespace

std::vector<InputDevice> probe_input(const ProbeRoots& roots) {
  std::vector<InputDevice> devices;
  for (const DeviceNode& node : device_nodes(roots.dev + "/input", "event", roots.dev + "/input/by-path")) {
    InputDevice device;
    device.path = node.path;
    device.by_path = node.by_path;
    const std::string class_folder = roots.sys + "/class/input/" + base_name(node.path);
    if (!probe_by_evdev(device)) probe_by_sysfs(class_folder + "/device", device);
    device.calibration = udev_calibration(roots, class_folder);
    devices.push_back(std::move(device));
  }
  return devices;
}

}  // namespace facet::probe

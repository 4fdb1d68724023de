// EvdevDevice: one open /dev/input/eventN node read through libevdev: its
// class by capabilities (device_class.h), its touch transform (the device's
// abs ranges, the calibration, the display's rotation and size), and its
// events read without blocking into its EvdevTranslator. The fd goes into
// the frame loop's poll set (evdev_input.h does that); read() is called on
// the frame thread when it is readable.
//
// Calibration: the configuration's matrix where it gives one, else udev's
// LIBINPUT_CALIBRATION_MATRIX for the node (udev_calibration.h) where udev's
// database has it, else none (identity). Times are CLOCK_MONOTONIC
// (EVIOCSCLOCKID through libevdev_set_clock_id; evdev's own default is
// CLOCK_REALTIME).
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "backends/input/device_class.h"
#include "backends/input/evdev_reader.h"
#include "backends/input/evdev_translator.h"
#include "backends/input/udev_calibration.h"
#include "runtime/backend/rotation.h"
#include "runtime/core/error.h"

struct libevdev;

namespace facet::evdev {

// Where touches land: the display's logical image and turn.
struct TouchTarget {
  Rotation rotation = Rotation::none;
  bool follows_rotation = true;  // false: the touch controller already reports in the logical orientation
  std::int32_t logical_width = 0, logical_height = 0;
  std::optional<CalibrationMatrix> calibration;  // the configuration's; nullopt: udev's, else identity
};

struct EvdevDeviceDesc {
  std::string path;
  std::uint8_t index = 0;  // InputEvent::device
  bool grab = false;       // EVIOCGRAB: no other reader (the console) sees its events
  TouchTarget touch;
  std::string udev_data_dir = "/run/udev/data";
  const input::ActionMap* actions = nullptr;
};

// Whether facet reads a device of this kind: touch screens, keys and rotary
// knobs; pointers (mice, touchpads, a touch panel's mouse twin) and others are
// left to whoever moves a pointer.
bool kind_is_read(DeviceKind kind);

class EvdevDevice {
 public:
  // Opens and classifies the node. open_input_node()'s errors;
  // bad_format for a file that is not a character device or that libevdev
  // cannot read (not an evdev node);
  // unsupported for a kind that is not read (the message names the kind).
  static Result<std::unique_ptr<EvdevDevice>> open(const EvdevDeviceDesc& desc, input::InputQueue& queue);
  ~EvdevDevice();
  EvdevDevice(const EvdevDevice&) = delete;
  EvdevDevice& operator=(const EvdevDevice&) = delete;

  // Reads what is there, at most `budget` events, on the frame thread.
  PumpResult read(std::size_t budget);
  // The display turned or changed size: touches map to the new image.
  Status retarget(const TouchTarget& target);
  // Closes the node; the translator stays for ends the queue has yet to take.
  void close();
  bool closed() const { return fd_ < 0; }

  int fd() const { return fd_; }
  dev_t node() const { return node_; }
  const std::string& path() const { return desc_.path; }
  const std::string& name() const { return name_; }
  const DeviceClass& device_class() const { return class_; }
  EvdevTranslator& translator() { return *translator_; }
  // One line for the log: what the device is and how it is read.
  const std::string& summary() const { return summary_; }

 private:
  EvdevDevice() = default;
  Status classify();
  Status set_up_translator(input::InputQueue& queue);
  Result<input::TouchTransform> make_transform(const TouchTarget& target, std::string& calibration_source) const;
  void set_up_options();

  EvdevDeviceDesc desc_;
  int fd_ = -1;
  dev_t node_ = 0;
  libevdev* evdev_ = nullptr;
  std::unique_ptr<EventReader> reader_;
  std::unique_ptr<EvdevTranslator> translator_;
  DeviceClass class_;
  std::string name_, summary_;
};

}  // namespace facet::evdev

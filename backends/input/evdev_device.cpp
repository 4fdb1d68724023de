// One evdev node through libevdev (evdev_device.h).
#include "backends/input/evdev_device.h"

#include <libevdev/libevdev.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "backends/input/node_access.h"

namespace facet::evdev {
namespace {

// libevdev_next_event's answers as the seam's (evdev_reader.h).
class LibevdevReader final : public EventReader {
 public:
  explicit LibevdevReader(libevdev* device) : device_(device) {}
  ReadStatus next(bool sync, input_event& event, int& error) override {
    const int status = libevdev_next_event(device_, sync ? LIBEVDEV_READ_FLAG_SYNC : LIBEVDEV_READ_FLAG_NORMAL, &event);
    error = status < 0 ? -status : 0;
    if (status == LIBEVDEV_READ_STATUS_SUCCESS) return ReadStatus::event;
    if (status == LIBEVDEV_READ_STATUS_SYNC) return ReadStatus::sync;
    if (status == -EAGAIN) return ReadStatus::again;
    if (status == -ENODEV) return ReadStatus::gone;
    return ReadStatus::failed;
  }

 private:
  libevdev* device_;
};

std::string range_text(const input::AbsRange& x, const input::AbsRange& y) {
  return "x " + std::to_string(x.minimum) + ".." + std::to_string(x.maximum) + ", y " + std::to_string(y.minimum) +
         ".." + std::to_string(y.maximum);
}

}  // namespace

bool kind_is_read(DeviceKind kind) {
  return kind == DeviceKind::touchscreen || kind == DeviceKind::keys || kind == DeviceKind::rotary;
}

Result<std::unique_ptr<EvdevDevice>> EvdevDevice::open(const EvdevDeviceDesc& desc, input::InputQueue& queue) {
  auto fd = open_input_node(desc.path);
  if (!fd) return fd.error();
  std::unique_ptr<EvdevDevice> device(new EvdevDevice());
  device->desc_ = desc;
  device->fd_ = *fd;
  struct stat node {};
  if (::fstat(device->fd_, &node) != 0 || !S_ISCHR(node.st_mode))
    return Error{ErrorCode::bad_format, desc.path + " is not a character device"};
  device->node_ = node.st_rdev;
  const int status = libevdev_new_from_fd(device->fd_, &device->evdev_);
  if (status != 0)
    return Error{ErrorCode::bad_format,
                 desc.path + " is not an evdev node (libevdev_new_from_fd: " + std::strerror(-status) + ")"};
  device->name_ = libevdev_get_name(device->evdev_);
  if (Status classified = device->classify(); !classified) return classified.error();
  if (Status ready = device->set_up_translator(queue); !ready) return ready.error();
  device->set_up_options();
  device->reader_ = std::make_unique<LibevdevReader>(device->evdev_);
  return device;
}

EvdevDevice::~EvdevDevice() { close(); }

void EvdevDevice::close() {
  reader_.reset();
  if (evdev_ != nullptr) libevdev_free(evdev_);
  evdev_ = nullptr;
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

Status EvdevDevice::classify() {
  libevdev* handle = evdev_;
  class_ = classify_device(
      {[handle](unsigned int property) { return libevdev_has_property(handle, property) == 1; },
       [handle](unsigned int type, unsigned int code) { return libevdev_has_event_code(handle, type, code) == 1; }});
  summary_ = desc_.path + ": '" + name_ + "', " + device_kind_name(class_.kind);
  if (!kind_is_read(class_.kind))
    return Error{ErrorCode::unsupported, summary_ + ": not read (facet reads touch screens, keys and rotary knobs)"};
  return {};
}

// The touch transform from the device's ranges (EVIOCGABS through libevdev)
// and the target; the calibration's source is named for the log.
Result<input::TouchTransform> EvdevDevice::make_transform(const TouchTarget& target,
                                                          std::string& calibration_source) const {
  const unsigned int x_code = class_.multitouch ? ABS_MT_POSITION_X : ABS_X;
  const unsigned int y_code = class_.multitouch ? ABS_MT_POSITION_Y : ABS_Y;
  const input_absinfo* x = libevdev_get_abs_info(evdev_, x_code);
  const input_absinfo* y = libevdev_get_abs_info(evdev_, y_code);
  if (x == nullptr || y == nullptr)
    return Error{ErrorCode::unsupported, desc_.path + ": a touch screen without its x and y axes"};
  input::TouchTransformDesc transform;
  transform.x = {x->minimum, x->maximum};
  transform.y = {y->minimum, y->maximum};
  transform.rotation = target.rotation;
  transform.follows_rotation = target.follows_rotation;
  transform.logical_width = target.logical_width;
  transform.logical_height = target.logical_height;
  calibration_source = "none";
  if (!std::filesystem::is_directory(desc_.udev_data_dir))
    calibration_source = "none (no udev database in " + desc_.udev_data_dir + "; input.calibration gives one)";
  if (target.calibration) {
    transform.calibration = *target.calibration;
    calibration_source = "the configuration's";
  } else if (auto udev = udev_calibration(udev_database_path(desc_.udev_data_dir, major(node_), minor(node_)))) {
    transform.calibration = *udev;
    calibration_source = "udev's LIBINPUT_CALIBRATION_MATRIX";
  }
  auto made = input::TouchTransform::make(transform);
  if (!made)
    return Error{made.code(),
                 desc_.path + ": " + made.error().message + " (" + range_text(transform.x, transform.y) + ")"};
  return made;
}

Status EvdevDevice::set_up_translator(input::InputQueue& queue) {
  TranslatorDesc translator;
  translator.device = desc_.index;
  translator.actions = desc_.actions;
  if (class_.kind == DeviceKind::touchscreen) {
    std::string calibration_source;
    auto transform = make_transform(desc_.touch, calibration_source);
    if (!transform) return transform.error();
    translator.touch = true;
    translator.multitouch = class_.multitouch && libevdev_get_num_slots(evdev_) > 0;
    translator.slots = translator.multitouch ? libevdev_get_num_slots(evdev_) : 1;
    translator.first_slot = translator.multitouch ? libevdev_get_current_slot(evdev_) : 0;
    summary_ +=
        translator.multitouch ? ", MT protocol B, " + std::to_string(translator.slots) + " slots" : ", single touch";
    summary_ += ", " + range_text(transform->desc().x, transform->desc().y) + ", calibration " + calibration_source;
    translator.transform = *transform;
  }
  translator_ = std::make_unique<EvdevTranslator>(translator, queue);
  return {};
}

// Monotonic stamps and the grab: a failure of either is reported in the
// summary, and the device is read all the same.
void EvdevDevice::set_up_options() {
  if (const int status = libevdev_set_clock_id(evdev_, CLOCK_MONOTONIC); status != 0)
    summary_ += ", event times CLOCK_REALTIME (EVIOCSCLOCKID: " + std::string(std::strerror(-status)) + ")";
  if (desc_.grab) {
    const int status = libevdev_grab(evdev_, LIBEVDEV_GRAB);
    summary_ += status == 0 ? ", grabbed" : ", not grabbed (EVIOCGRAB: " + std::string(std::strerror(-status)) + ")";
  }
}

PumpResult EvdevDevice::read(std::size_t budget) {
  if (closed()) return PumpResult{0, true, ENODEV, false};
  return pump_events(*reader_, *translator_, budget);
}

Status EvdevDevice::retarget(const TouchTarget& target) {
  desc_.touch = target;
  if (class_.kind != DeviceKind::touchscreen || closed()) return {};
  std::string calibration_source;
  auto transform = make_transform(target, calibration_source);
  if (!transform) return transform.error();
  translator_->set_transform(*transform);
  return {};
}

}  // namespace facet::evdev

// The sysfs backlight (backlight.h).
#include "backends/display/backlight/backlight.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

namespace facet::backlight {
namespace {

constexpr std::uint32_t max_level = 0x7FFFFFFF;  // the kernel's brightness is an int
constexpr std::size_t max_attribute = 64;

Error read_failure(const std::string& file, int error) {
  return make_error(ErrorCode::file_unreadable, "backlight: " + file + ": " + std::strerror(error));
}

Result<std::string> read_attribute(const std::string& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return read_failure(file, errno);
  char text[max_attribute] = {};
  const ssize_t got = ::read(fd, text, sizeof text - 1);
  const int error = errno;
  ::close(fd);
  if (got < 0) return read_failure(file, error);
  return std::string(text, std::size_t(got));
}

// A decimal level 0..2^31-1 with the newline sysfs adds.
Result<std::uint32_t> read_level(const std::string& file) {
  Result<std::string> text = read_attribute(file);
  if (!text) return text.error();
  std::string_view digits = *text;
  while (!digits.empty() && (digits.back() == '\n' || digits.back() == ' ')) digits.remove_suffix(1);
  std::uint32_t value = 0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (digits.empty() || error != std::errc() || end != digits.data() + digits.size() || value > max_level)
    return make_error(ErrorCode::bad_format,
                      "backlight: " + file + ": \"" + std::string(digits) + "\" is not a level 0..2147483647");
  return value;
}

Status write_attribute(const std::string& file, std::uint32_t value) {
  const std::string text = std::to_string(value) + "\n";
  // O_TRUNC as a shell's redirection does: sysfs ignores it, a test's plain file needs it.
  const int fd = ::open(file.c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) return make_error(ErrorCode::file_unwritable, write_failure(file, errno));
  // One write(2): a sysfs store takes the value in one call.
  const ssize_t wrote = ::write(fd, text.data(), text.size());
  const int error = errno;
  ::close(fd);
  if (wrote != ssize_t(text.size()))
    return make_error(ErrorCode::file_unwritable, write_failure(file, wrote < 0 ? error : EIO));
  return {};
}

std::string list_or_none(const std::vector<std::string>& names) {
  if (names.empty()) return "none";
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text;
}

// The folder of desc.name: a path as it is, a name under the class folder, or
// the first name there.
Result<std::pair<std::string, std::string>> find_device(const BacklightDesc& desc) {
  const std::string class_folder = desc.sys_root + "/class/backlight";
  if (desc.name.find('/') != std::string::npos) {
    std::error_code error;
    if (!std::filesystem::is_directory(desc.name, error))
      return make_error(ErrorCode::device_unavailable, "backlight: " + desc.name + " is not a folder");
    return std::pair{std::filesystem::path(desc.name).filename().string(), desc.name};
  }
  const std::vector<std::string> names = backlight_names(desc.sys_root);
  if (desc.name.empty()) {
    if (names.empty())
      return make_error(ErrorCode::device_unavailable, "backlight: " + class_folder + " lists no backlight");
    return std::pair{names.front(), class_folder + "/" + names.front()};
  }
  if (std::find(names.begin(), names.end(), desc.name) == names.end())
    return make_error(ErrorCode::device_unavailable,
                      "backlight: no " + desc.name + " in " + class_folder + " (there: " + list_or_none(names) + ")");
  return std::pair{desc.name, class_folder + "/" + desc.name};
}

}  // namespace

std::string write_failure(const std::string& file, int error) {
  std::string message = "backlight: " + file + ": " + std::strerror(error);
  if (error == EACCES || error == EPERM)
    message +=
        " (sysfs attributes belong to root: run as root, or add a udev rule giving them to a group, "
        "SUBSYSTEM==\"backlight\", RUN+=\"/bin/chgrp video /sys%p/brightness /sys%p/bl_power\", "
        "RUN+=\"/bin/chmod g+w /sys%p/brightness /sys%p/bl_power\")";
  return message;
}

std::vector<std::string> backlight_names(const std::string& sys_root) {
  std::vector<std::string> names;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator(sys_root + "/class/backlight", error))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

Result<std::unique_ptr<Backlight>> Backlight::open(const BacklightDesc& desc) {
  Result<std::pair<std::string, std::string>> device = find_device(desc);
  if (!device) return device.error();
  std::unique_ptr<Backlight> backlight(new Backlight(device->first, device->second));
  backlight->restore_on_close_ = desc.restore_on_close;
  if (Status found = backlight->read_found(); !found) return found.error();
  return backlight;
}

Status Backlight::read_found() {
  Result<std::uint32_t> max = read_level(folder_ + "/max_brightness");
  if (!max) return max.error();
  if (*max == 0) return make_error(ErrorCode::bad_format, "backlight: " + folder_ + "/max_brightness is 0");
  max_ = *max;
  Result<std::uint32_t> level = read_level(folder_ + "/brightness");
  if (!level) return level.error();
  found_ = std::min(*level, max_);
  Result<std::uint32_t> power = read_level(folder_ + "/bl_power");
  found_power_ = power ? int(*power) : -1;
  return {};
}

Backlight::~Backlight() {
  if (restore_on_close_ && changed_) (void)restore();
}

Result<std::uint32_t> Backlight::brightness() const {
  Result<std::uint32_t> actual = read_level(folder_ + "/actual_brightness");
  if (actual || actual.code() == ErrorCode::bad_format) return actual;
  return read_level(folder_ + "/brightness");
}

Status Backlight::set_brightness(std::uint32_t level) {
  if (level > max_)
    return make_error(ErrorCode::invalid_argument, "backlight " + name_ + ": brightness " + std::to_string(level) +
                                                       " is above its max_brightness " + std::to_string(max_));
  changed_ = true;
  return write_attribute(folder_ + "/brightness", level);
}

Status Backlight::dim_to_percent(int percent) {
  if (percent < 0 || percent > 100)
    return make_error(ErrorCode::invalid_argument,
                      "backlight " + name_ + ": " + std::to_string(percent) + "%: expected 0..100");
  std::uint32_t level = std::uint32_t((std::uint64_t(max_) * std::uint64_t(percent) + 50) / 100);
  if (percent > 0 && level == 0) level = 1;
  return set_brightness(level);
}

Status Backlight::set_power(bool on) {
  if (found_power_ < 0)
    return make_error(ErrorCode::unsupported, "backlight " + name_ + ": " + folder_ + " has no bl_power");
  changed_ = true;
  return write_attribute(folder_ + "/bl_power", on ? 0 : 4);  // FB_BLANK_UNBLANK, FB_BLANK_POWERDOWN
}

Status Backlight::restore() {
  if (found_power_ >= 0)
    if (Status power = write_attribute(folder_ + "/bl_power", std::uint32_t(found_power_)); !power) return power;
  return write_attribute(folder_ + "/brightness", found_);
}

}  // namespace facet::backlight

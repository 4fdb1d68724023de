// facet::backlight: a panel's backlight through the kernel's backlight class
// (Documentation/ABI/stable/sysfs-class-backlight): <sys>/class/backlight/<name>/
// brightness (what is asked, 0..max_brightness, written), actual_brightness
// (what the hardware reports), max_brightness, and bl_power (0 on, 4 off: the
// FB_BLANK_* values). The sysfs root is a parameter, so host tests run on a
// tree of plain files. It dims to a share of the maximum on request and puts
// the brightness it found back when it is closed, so a program that dimmed
// the panel does not leave it dark. sysfs attributes belong to root: without
// a udev rule that gives them to a group, writing needs root, and the error
// says so, naming the file.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/core/error.h"

namespace facet::backlight {

struct BacklightDesc {
  // A device's name under <sys_root>/class/backlight ("intel_backlight",
  // "rpi_backlight", "10-0045"), or the path of its folder; empty: the first
  // there, by name.
  std::string name;
  std::string sys_root = "/sys";
  bool restore_on_close = true;  // put the brightness and bl_power found back
};

class Backlight {
 public:
  // device_unavailable naming the folder and what is there when none fits;
  // bad_format naming the attribute that is not a number in range.
  static Result<std::unique_ptr<Backlight>> open(const BacklightDesc& desc);
  Backlight(const Backlight&) = delete;
  Backlight& operator=(const Backlight&) = delete;
  ~Backlight();

  const std::string& name() const { return name_; }
  const std::string& folder() const { return folder_; }
  std::uint32_t max_brightness() const { return max_; }
  std::uint32_t found_brightness() const { return found_; }

  // actual_brightness where the driver has it, else brightness.
  Result<std::uint32_t> brightness() const;
  // 0..max_brightness; invalid_argument above it.
  Status set_brightness(std::uint32_t level);
  // `percent` (0..100) of max_brightness, rounded to the nearest level; a
  // share above 0 is at least level 1, so that dimmed is never off.
  Status dim_to_percent(int percent);
  // bl_power: on (0) or off (4); unsupported where the driver has no bl_power.
  Status set_power(bool on);
  // The brightness (and bl_power) found at open.
  Status restore();

 private:
  Backlight(std::string name, std::string folder) : name_(std::move(name)), folder_(std::move(folder)) {}
  Status read_found();

  std::string name_, folder_;
  std::uint32_t max_ = 0, found_ = 0;
  int found_power_ = -1;  // -1: no bl_power
  bool restore_on_close_ = true;
  bool changed_ = false;
};

// The names under <sys_root>/class/backlight, sorted.
std::vector<std::string> backlight_names(const std::string& sys_root);

// The message for a sysfs attribute that could not be written: the file, the
// reason, and for EACCES and EPERM what to do (run as root, or a udev rule).
std::string write_failure(const std::string& file, int error);

}  // namespace facet::backlight

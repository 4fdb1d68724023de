// libinput's LIBINPUT_CALIBRATION_MATRIX for an input device, from udev's
// database where udev runs: /run/udev/data/c<major>:<minor> holds a device's
// properties as "E:NAME=value" lines (systemd: src/libudev/libudev-device.c,
// the database format). A board without udev has no such file: then the
// configuration's input.calibration, or none, applies. Plain file reads, no
// libudev.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

namespace facet::evdev {

using CalibrationMatrix = std::array<double, 6>;

// Six finite numbers between spaces, as udev's hwdb and rules write the
// property ("0 -1 1 1 0 0"); nullopt for anything else.
std::optional<CalibrationMatrix> parse_calibration_matrix(std::string_view text);

// The database file of the character device major:minor under `data_dir`
// (normally /run/udev/data).
std::string udev_database_path(const std::string& data_dir, unsigned int major, unsigned int minor);

// The matrix from a database file; nullopt when the file is not there, is
// larger than a database entry can be (64 KiB), or has no valid property.
std::optional<CalibrationMatrix> udev_calibration(const std::string& database_path);

}  // namespace facet::evdev

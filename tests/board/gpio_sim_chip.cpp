// Setting up and removing a gpio-sim chip through configfs (gpio_sim_chip.h).
#include "tests/board/gpio_sim_chip.h"

#include "tests/board/board_device.h"

#include <sys/stat.h>
#include <unistd.h>

namespace facet::board {

namespace {

const std::string kConfigfs = "/sys/kernel/config/gpio-sim";

std::string make_dir(const std::string& path) {
  return ::mkdir(path.c_str(), 0755) == 0 ? "" : errno_message("mkdir " + path);
}

}  // namespace

bool GpioSimChip::step(const std::string& result) {
  if (error_.empty() && !result.empty()) {
    error_ = result;
  }
  return error_.empty();
}

GpioSimChip::GpioSimChip(const std::string& name, const std::string& label,
                         const std::vector<std::string>& line_names) {
  device_dir_ = kConfigfs + "/" + name;
  const std::string bank = device_dir_ + "/bank0";
  if (!step(::access(kConfigfs.c_str(), F_OK) == 0
                ? ""
                : errno_message(kConfigfs + " (gpio-sim loaded, configfs mounted?)"))) {
    return;
  }
  for (const std::string& dir : {device_dir_, bank}) {
    if (!step(make_dir(dir))) {
      return;
    }
    made_.push_back(dir);
  }
  step(write_text(bank + "/num_lines", std::to_string(line_names.size())));
  step(write_text(bank + "/label", label));
  for (std::size_t offset = 0; offset < line_names.size() && error_.empty(); ++offset) {
    const std::string line = bank + "/line" + std::to_string(offset);
    if (step(make_dir(line))) {
      made_.push_back(line);
      step(write_text(line + "/name", line_names[offset]));
    }
  }
  if (!step(write_text(device_dir_ + "/live", "1"))) {
    return;
  }
  live_ = true;
  const auto device = read_text(device_dir_ + "/dev_name");
  const auto chip = read_text(bank + "/chip_name");
  if (!step(device && chip ? "" : "gpio-sim is live but names no device or chip under " + device_dir_)) {
    return;
  }
  chip_name_ = *chip;
  sysfs_dir_ = "/sys/devices/platform/" + *device + "/" + *chip;
}

GpioSimChip::~GpioSimChip() {
  if (live_) {
    write_text(device_dir_ + "/live", "0");
  }
  for (auto dir = made_.rbegin(); dir != made_.rend(); ++dir) {
    ::rmdir(dir->c_str());
  }
}

std::string GpioSimChip::line_file(unsigned int offset, const std::string& file) const {
  return sysfs_dir_ + "/sim_gpio" + std::to_string(offset) + "/" + file;
}

std::string GpioSimChip::pull(unsigned int offset, const std::string& direction) const {
  return write_text(line_file(offset, "pull"), direction);
}

std::string GpioSimChip::value(unsigned int offset) const {
  return read_text(line_file(offset, "value")).value_or("unreadable: " + line_file(offset, "value"));
}

}  // namespace facet::board

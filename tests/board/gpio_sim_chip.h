// A simulated GPIO chip made through gpio-sim's configfs interface: one bank
// with named lines, brought live, and the sysfs files through which the
// "outside world" pulls its lines and sees what they are driven to. Removed
// again (live = 0, folders removed) when the object goes.
#pragma once

#include <string>
#include <vector>

namespace facet::board {

class GpioSimChip {
 public:
  // Makes /sys/kernel/config/gpio-sim/<name> with `line_names.size()` named
  // lines and sets it live; error() says which step failed.
  GpioSimChip(const std::string& name, const std::string& label, const std::vector<std::string>& line_names);
  GpioSimChip(const GpioSimChip&) = delete;
  GpioSimChip& operator=(const GpioSimChip&) = delete;
  ~GpioSimChip();

  const std::string& error() const { return error_; }
  // The chip's name under /dev, "gpiochipN", as libgpiod opens it.
  const std::string& chip_name() const { return chip_name_; }
  // Pulls a line from outside: "pull-up" or "pull-down".
  std::string pull(unsigned int offset, const std::string& direction) const;
  // The value a line is driven to, as the simulator sees it ("0" or "1").
  std::string value(unsigned int offset) const;

 private:
  std::string line_file(unsigned int offset, const std::string& file) const;
  bool step(const std::string& result);

  std::string device_dir_;
  std::vector<std::string> made_;  // configfs folders made, removed in reverse
  std::string error_;
  std::string chip_name_;
  std::string sysfs_dir_;  // /sys/devices/platform/<dev_name>/<chip_name>
  bool live_ = false;
};

}  // namespace facet::board

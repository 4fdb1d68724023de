// ChipWatch: gpiochip nodes appearing in and disappearing from /dev, through
// inotify(7) on the folder (devtmpfs and udev both create and delete the nodes
// there; IN_ATTRIB too, for udev's change of a node's mode after it made it).
// The fd goes into the loop's poll set; read_changes() drains it.
#pragma once

#include <string>
#include <vector>

#include "backends/gpio/unique_fd.h"
#include "runtime/core/error.h"

namespace facet::gpio {

struct ChipNodeChange {
  std::string name;      // "gpiochip3"
  bool removed = false;  // deleted; otherwise made, or its mode changed
};

class ChipWatch {
 public:
  // device_unavailable naming the folder when inotify cannot watch it.
  static Result<ChipWatch> create(const std::string& dev_dir);
  int fd() const { return fd_.get(); }
  // The changes to gpiochip nodes since the last call, without blocking.
  std::vector<ChipNodeChange> read_changes();

 private:
  explicit ChipWatch(UniqueFd fd) : fd_(std::move(fd)) {}
  UniqueFd fd_;
};

}  // namespace facet::gpio

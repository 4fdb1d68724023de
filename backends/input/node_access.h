// Opening an input node, and what to tell the user when it does not open. A
// node that exists but refuses this user (EACCES) is the usual kiosk failure:
// the program must say which node and which group to join, not stay silent
// (SDL and LVGL users' reports), and go on without it.
#pragma once

#include <string>

#include "runtime/core/error.h"

namespace facet::evdev {

// "cannot open /dev/input/event3: Permission denied; it belongs to group
// 'input' (mode 0660): add the user to that group (usermod -aG input USER),
// then log in again". From the node's stat(2); the group by getgrgid_r,
// its number where it has no name.
std::string permission_message(const std::string& path, int error);

// The node opened O_RDONLY | O_NONBLOCK | O_CLOEXEC: its fd, or
// - device_unavailable with permission_message() for EACCES and EPERM,
// - file_not_found when it is not there (yet),
// - device_unavailable naming the node and strerror otherwise.
Result<int> open_input_node(const std::string& path);

}  // namespace facet::evdev

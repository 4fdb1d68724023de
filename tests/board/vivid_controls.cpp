// vivid's controls by name (vivid_controls.h).
#include "tests/board/vivid_controls.h"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/ioctl.h>

#include <cstring>

#include "tests/board/board_device.h"

namespace facet::board {
namespace {

// The id of the control named `name`, or 0.
std::uint32_t find_control(int fd, const std::string& name, v4l2_queryctrl& found) {
  found = {};
  found.id = V4L2_CTRL_FLAG_NEXT_CTRL;
  while (::ioctl(fd, VIDIOC_QUERYCTRL, &found) == 0) {
    if (name == reinterpret_cast<const char*>(found.name)) return found.id;
    found.id |= V4L2_CTRL_FLAG_NEXT_CTRL;
  }
  return 0;
}

std::string set_control(int fd, std::uint32_t id, std::int32_t value, const std::string& what) {
  v4l2_control control{id, value};
  return ::ioctl(fd, VIDIOC_S_CTRL, &control) == 0 ? "" : errno_message("VIDIOC_S_CTRL " + what);
}

}  // namespace

std::string set_menu_control(const std::string& path, const std::string& control, const std::string& item) {
  UniqueFd fd(::open(path.c_str(), O_RDWR | O_CLOEXEC));
  if (!fd.valid()) return errno_message(path);
  v4l2_queryctrl query;
  if (find_control(fd.get(), control, query) == 0 || query.type != V4L2_CTRL_TYPE_MENU)
    return path + ": no menu control '" + control + "'";
  for (std::int32_t index = query.minimum; index <= query.maximum; ++index) {
    v4l2_querymenu menu{};
    menu.id = query.id;
    menu.index = std::uint32_t(index);
    if (::ioctl(fd.get(), VIDIOC_QUERYMENU, &menu) == 0 && item == reinterpret_cast<const char*>(menu.name))
      return set_control(fd.get(), query.id, index, control);
  }
  return path + ": control '" + control + "' has no item '" + item + "'";
}

std::string press_button_control(const std::string& path, const std::string& control) {
  UniqueFd fd(::open(path.c_str(), O_RDWR | O_CLOEXEC));
  if (!fd.valid()) return errno_message(path);
  v4l2_queryctrl query;
  if (find_control(fd.get(), control, query) == 0 || query.type != V4L2_CTRL_TYPE_BUTTON)
    return path + ": no button control '" + control + "'";
  return set_control(fd.get(), query.id, 1, control);
}

}  // namespace facet::board

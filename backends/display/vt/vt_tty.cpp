// Which VT a program draws over (vt_tty.h).
#include "backends/display/vt/vt_tty.h"

namespace facet::vt {

namespace {

constexpr std::uint32_t tty_major = 4;      // include/uapi/linux/major.h: TTY_MAJOR
constexpr std::uint32_t max_consoles = 63;  // include/uapi/linux/vt.h: MAX_NR_CONSOLES

}  // namespace

bool is_vt_device(std::uint32_t major, std::uint32_t minor) {
  return major == tty_major && minor >= 1 && minor <= max_consoles;
}

std::string vt_path(int number) { return "/dev/tty" + std::to_string(number); }

}  // namespace facet::vt

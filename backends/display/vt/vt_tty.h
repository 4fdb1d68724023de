// Which virtual terminal a program draws over, as plain functions of what
// stat(2) and the VT ioctls answer, so that the choice is tested without a
// console. A VT is a character device of major 4 (TTY_MAJOR), minors 1..63
// (MAX_NR_CONSOLES; Documentation/admin-guide/devices.txt): /dev/tty1..63.
// /dev/tty0 (minor 0) is whichever VT is in front; serial lines, ptys and
// /dev/console are not VTs.
#pragma once

#include <cstdint>
#include <string>

namespace facet::vt {

// Whether a character device of this major and minor is a VT, /dev/ttyN.
bool is_vt_device(std::uint32_t major, std::uint32_t minor);

// How the VT was found: the process's own (its stdin, where switching is
// the process's to handle), the one in front (through /dev/tty0: the
// console mode only, no switching), or none.
enum class VtOwner : std::uint8_t { none = 0, own, foreground };

// "/dev/tty3" for 3.
std::string vt_path(int number);

}  // namespace facet::vt

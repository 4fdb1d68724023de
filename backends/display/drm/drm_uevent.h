// Connector changes as the kernel announces them: uevents on a
// NETLINK_KOBJECT_UEVENT socket bound to the kernel's own broadcast group
// (group 1; no udev is needed, nor its group 2), read without blocking from
// the frame loop's poll set. A kernel uevent is one datagram,
// "ACTION@DEVPATH\0" then "KEY=VALUE\0" fields (lib/kobject_uevent.c); a DRM
// card's hotplug is ACTION=change, SUBSYSTEM=drm, DEVNAME=dri/cardN with
// HOTPLUG=1 (drm_sysfs_hotplug_event), and CONNECTOR=<id> where the kernel
// names the one connector (drm_sysfs_connector_hotplug_event). The parser
// works on plain bytes, so that it is tested with recorded messages.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "backends/display/drm/drm_card.h"
#include "runtime/core/error.h"

namespace facet::drm {

// The fields of one uevent the display looks at; the views point into the
// message, valid while it is.
struct Uevent {
  std::string_view action, devpath, subsystem, devname;
  bool hotplug = false;    // HOTPLUG=1
  bool synthetic = false;  // SYNTH_UUID: a "change" written to the device's uevent file (udevadm trigger)
  std::optional<std::uint32_t> connector;  // CONNECTOR=<id>
};

// bad_format naming what is wrong: no "ACTION@DEVPATH" header, a field
// without '=', a message not ending in NUL (truncated), more than
// max_uevent_bytes, a libudev message ("libudev" header, which only group 2
// carries), an ACTION field other than the header's, a CONNECTOR that is not
// a number.
constexpr std::size_t max_uevent_bytes = 8192;
Result<Uevent> parse_uevent(std::span<const char> message);

// Whether the uevent says that the connectors of the card at `node`
// (/dev/dri/card0) may have changed: a change of that card with HOTPLUG=1 or
// a synthetic one.
bool is_card_hotplug(const Uevent& event, std::string_view node);

// The socket, non-blocking, close-on-exec.
class UeventSocket {
 public:
  // device_unavailable naming socket(2) or bind(2) and errno.
  static Result<UeventSocket> open();
  int fd() const { return fd_.get(); }

  // The next datagram from the kernel (a sender other than the kernel's port
  // 0 is skipped); nullopt when none is queued. `overflowed` is set when the
  // kernel dropped messages (ENOBUFS) or one was longer than the buffer:
  // something may have changed unseen.
  std::optional<std::span<const char>> receive(bool& overflowed);

 private:
  explicit UeventSocket(int fd) : fd_(fd) {}
  CardFd fd_;
  std::array<char, max_uevent_bytes> buffer_{};
};

}  // namespace facet::drm

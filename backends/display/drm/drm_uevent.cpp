// Kernel uevents: the parser and the netlink socket (drm_uevent.h).
#include "backends/display/drm/drm_uevent.h"

#include <linux/netlink.h>
#include <sys/socket.h>

#include <cerrno>
#include <charconv>
#include <cstring>

namespace facet::drm {

namespace {

// The kernel's broadcast group of NETLINK_KOBJECT_UEVENT (udev re-sends on group 2).
constexpr std::uint32_t kernel_group = 1;

Error bad_uevent(const std::string& why) { return make_error(ErrorCode::bad_format, "uevent: " + why); }

// Applies one KEY=VALUE field to `event`.
Status read_field(std::string_view field, Uevent& event) {
  const std::size_t equals = field.find('=');
  if (equals == std::string_view::npos || equals == 0) {
    return bad_uevent("field \"" + std::string(field.substr(0, 64)) + "\" is not KEY=VALUE");
  }
  const std::string_view key = field.substr(0, equals), value = field.substr(equals + 1);
  if (key == "ACTION" && value != event.action) {
    return bad_uevent("ACTION=" + std::string(value.substr(0, 64)) + " differs from the header's");
  }
  if (key == "DEVPATH") event.devpath = value;
  if (key == "SUBSYSTEM") event.subsystem = value;
  if (key == "DEVNAME") event.devname = value;
  if (key == "HOTPLUG") event.hotplug = value == "1";
  if (key == "SYNTH_UUID") event.synthetic = true;
  if (key == "CONNECTOR") {
    std::uint32_t id = 0;
    const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), id);
    if (error != std::errc{} || end != value.data() + value.size()) {
      return bad_uevent("CONNECTOR=" + std::string(value.substr(0, 64)) + " is not a number");
    }
    event.connector = id;
  }
  return Status::success();
}

}  // namespace

Result<Uevent> parse_uevent(std::span<const char> message) {
  if (message.empty()) return bad_uevent("empty message");
  if (message.size() > max_uevent_bytes) {
    return bad_uevent(std::to_string(message.size()) + " bytes, more than " + std::to_string(max_uevent_bytes));
  }
  if (message.back() != '\0') return bad_uevent("not ending in NUL: truncated");
  const std::string_view text(message.data(), message.size() - 1);
  std::size_t end = text.find('\0');
  const std::string_view header = text.substr(0, end);
  if (header == "libudev") return bad_uevent("a libudev message, not the kernel's");
  const std::size_t at = header.find('@');
  if (at == std::string_view::npos || at == 0 || at + 1 == header.size()) {
    return bad_uevent("header \"" + std::string(header.substr(0, 64)) + "\" is not ACTION@DEVPATH");
  }
  Uevent event;
  event.action = header.substr(0, at);
  event.devpath = header.substr(at + 1);
  while (end != std::string_view::npos) {
    const std::size_t start = end + 1;
    end = text.find('\0', start);
    const std::string_view field = text.substr(start, end == std::string_view::npos ? text.npos : end - start);
    if (Status read = read_field(field, event); !read) return read.error();
  }
  return event;
}

bool is_card_hotplug(const Uevent& event, std::string_view node) {
  constexpr std::string_view dev = "/dev/";
  return event.action == "change" && event.subsystem == "drm" && (event.hotplug || event.synthetic) &&
         node.size() == dev.size() + event.devname.size() && node.substr(0, dev.size()) == dev &&
         node.substr(dev.size()) == event.devname;
}

Result<UeventSocket> UeventSocket::open() {
  const int fd = ::socket(AF_NETLINK, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, NETLINK_KOBJECT_UEVENT);
  if (fd < 0) {
    return make_error(ErrorCode::device_unavailable,
                      std::string("uevents: socket(NETLINK_KOBJECT_UEVENT): ") + std::strerror(errno));
  }
  UeventSocket socket(fd);
  sockaddr_nl address{};
  address.nl_family = AF_NETLINK;
  address.nl_groups = kernel_group;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    return make_error(ErrorCode::device_unavailable,
                      std::string("uevents: bind to the kernel's group: ") + std::strerror(errno));
  }
  return socket;
}

std::optional<std::span<const char>> UeventSocket::receive(bool& overflowed) {
  for (;;) {
    sockaddr_nl sender{};
    iovec part{buffer_.data(), buffer_.size()};
    msghdr header{};
    header.msg_name = &sender;
    header.msg_namelen = sizeof sender;
    header.msg_iov = &part;
    header.msg_iovlen = 1;
    const ssize_t size = ::recvmsg(fd_.get(), &header, 0);
    if (size < 0 && errno == ENOBUFS) {
      overflowed = true;
      continue;
    }
    if (size < 0) return std::nullopt;  // EAGAIN: none queued
    // Only the kernel (port 0) sends on its group; anything else is not to be believed.
    if (sender.nl_pid != 0) continue;
    // A datagram longer than the buffer arrives cut (MSG_TRUNC): unread, like a dropped one.
    if ((header.msg_flags & MSG_TRUNC) != 0) {
      overflowed = true;
      continue;
    }
    return std::span<const char>(buffer_.data(), static_cast<std::size_t>(size));
  }
}

}  // namespace facet::drm

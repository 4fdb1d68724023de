// gpiochip nodes by inotify (chip_watch.h).
#include "backends/gpio/chip_watch.h"

#include <sys/inotify.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string_view>

namespace facet::gpio {

Result<ChipWatch> ChipWatch::create(const std::string& dev_dir) {
  UniqueFd fd(::inotify_init1(IN_NONBLOCK | IN_CLOEXEC));
  if (!fd) return make_error(ErrorCode::device_unavailable, std::string("inotify_init1: ") + std::strerror(errno));
  if (::inotify_add_watch(fd.get(), dev_dir.c_str(), IN_CREATE | IN_DELETE | IN_ATTRIB) < 0)
    return make_error(ErrorCode::device_unavailable, "inotify on " + dev_dir + ": " + std::strerror(errno));
  return ChipWatch(std::move(fd));
}

std::vector<ChipNodeChange> ChipWatch::read_changes() {
  std::vector<ChipNodeChange> changes;
  // Aligned for struct inotify_event, as inotify(7)'s example.
  alignas(inotify_event) char buffer[4096];
  for (;;) {
    const ssize_t got = ::read(fd_.get(), buffer, sizeof buffer);
    if (got <= 0) return changes;  // EAGAIN: drained
    for (ssize_t at = 0; at + ssize_t(sizeof(inotify_event)) <= got;) {
      inotify_event header;
      std::memcpy(&header, buffer + at, sizeof header);
      const char* name = buffer + at + sizeof(inotify_event);
      at += ssize_t(sizeof(inotify_event) + header.len);
      if (header.len == 0 || at > got) continue;
      const std::string_view node(name, strnlen(name, header.len));
      if (node.starts_with("gpiochip")) changes.push_back({std::string(node), (header.mask & IN_DELETE) != 0});
    }
  }
}

}  // namespace facet::gpio

// inotify on the input folder, and the retries' table and timer (hotplug_watch.h).
#include "backends/input/hotplug_watch.h"

#include <sys/inotify.h>
#include <sys/timerfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>
#include <utility>

namespace facet::evdev {
namespace {

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

NodeChange change_of(std::uint32_t mask) {
  if ((mask & (IN_CREATE | IN_MOVED_TO)) != 0) return NodeChange::appeared;
  if ((mask & (IN_DELETE | IN_MOVED_FROM)) != 0) return NodeChange::removed;
  return NodeChange::changed;
}

}  // namespace

std::int64_t monotonic_now_ns() {
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  return std::int64_t(now.tv_sec) * 1000000000 + now.tv_nsec;
}

Result<HotplugWatch> HotplugWatch::open(const std::string& folder) {
  HotplugWatch watch;
  watch.fd_ = ::inotify_init1(IN_NONBLOCK | IN_CLOEXEC);
  if (watch.fd_ < 0)
    return Error{ErrorCode::device_unavailable, "inotify_init1 for " + folder + ": " + std::strerror(errno)};
  const std::uint32_t mask = IN_CREATE | IN_ATTRIB | IN_DELETE | IN_MOVED_TO | IN_MOVED_FROM;
  if (::inotify_add_watch(watch.fd_, folder.c_str(), mask) < 0)
    return Error{ErrorCode::device_unavailable, "inotify_add_watch " + folder + ": " + std::strerror(errno)};
  return watch;
}

HotplugWatch::HotplugWatch(HotplugWatch&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
HotplugWatch& HotplugWatch::operator=(HotplugWatch&& other) noexcept {
  if (this != &other) {
    close_fd(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}
HotplugWatch::~HotplugWatch() { close_fd(fd_); }

// inotify(7): a read returns whole events, each a struct inotify_event and
// `len` bytes of name (NUL-padded); a buffer of 4 KiB holds at least one.
void HotplugWatch::read(NodeChangeCallback callback, void* user) {
  alignas(inotify_event) char buffer[4096];
  for (;;) {
    const ssize_t got = ::read(fd_, buffer, sizeof buffer);
    if (got <= 0) return;  // EAGAIN: all read
    for (std::size_t at = 0; at + sizeof(inotify_event) <= std::size_t(got);) {
      inotify_event event;
      std::memcpy(&event, buffer + at, sizeof event);
      const std::size_t end = at + sizeof event + event.len;
      if (end > std::size_t(got)) return;
      if ((event.mask & IN_Q_OVERFLOW) != 0) {
        callback(NodeChange::changed, "", user);
      } else if (event.len > 0) {
        // The name is NUL-terminated within len (inotify(7)).
        const char* name = buffer + at + sizeof event;
        if (::memchr(name, '\0', event.len) != nullptr) callback(change_of(event.mask), name, user);
      }
      at = end;
    }
  }
}

RetryBackoff::Entry* RetryBackoff::find(const std::string& path) {
  for (Entry& entry : entries_)
    if (entry.path == path) return &entry;
  return nullptr;
}

bool RetryBackoff::schedule(const std::string& path, std::int64_t now_ns) {
  if (find(path) != nullptr) return true;
  Entry* free_entry = find("");
  if (free_entry == nullptr) return false;
  *free_entry = Entry{path, now_ns + first_delay_ns, 0};
  return true;
}

void RetryBackoff::hurry(const std::string& path, std::int64_t now_ns) {
  if (Entry* entry = find(path)) entry->due_ns = now_ns;
}

void RetryBackoff::cancel(const std::string& path) {
  if (Entry* entry = find(path); entry != nullptr && !path.empty()) *entry = Entry{};
}

bool RetryBackoff::waiting(const std::string& path) const {
  for (const Entry& entry : entries_)
    if (!path.empty() && entry.path == path) return true;
  return false;
}

std::optional<std::string> RetryBackoff::take_due(std::int64_t now_ns, bool& last) {
  for (Entry& entry : entries_) {
    if (entry.path.empty() || entry.due_ns > now_ns) continue;
    std::string path = entry.path;
    ++entry.attempts;
    last = entry.attempts >= max_attempts;
    if (last) {
      entry = Entry{};
    } else {
      entry.due_ns = now_ns + (first_delay_ns << entry.attempts);
    }
    return path;
  }
  return std::nullopt;
}

std::optional<std::int64_t> RetryBackoff::next_due() const {
  std::optional<std::int64_t> earliest;
  for (const Entry& entry : entries_)
    if (!entry.path.empty() && (!earliest || entry.due_ns < *earliest)) earliest = entry.due_ns;
  return earliest;
}

Result<RetryTimer> RetryTimer::open() {
  RetryTimer timer;
  timer.fd_ = ::timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC);
  if (timer.fd_ < 0)
    return Error{ErrorCode::device_unavailable,
                 std::string("timerfd_create for input retries: ") + std::strerror(errno)};
  return timer;
}

RetryTimer::RetryTimer(RetryTimer&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}
RetryTimer& RetryTimer::operator=(RetryTimer&& other) noexcept {
  if (this != &other) {
    close_fd(fd_);
    fd_ = std::exchange(other.fd_, -1);
  }
  return *this;
}
RetryTimer::~RetryTimer() { close_fd(fd_); }

void RetryTimer::arm(std::optional<std::int64_t> time_ns) {
  itimerspec spec{};
  if (time_ns) {
    // 0 would disarm: a time already past still fires, at once.
    const std::int64_t at = *time_ns > 0 ? *time_ns : 1;
    spec.it_value.tv_sec = time_t(at / 1000000000);
    spec.it_value.tv_nsec = long(at % 1000000000);
  }
  ::timerfd_settime(fd_, TFD_TIMER_ABSTIME, &spec, nullptr);
}

void RetryTimer::acknowledge() {
  std::uint64_t expirations = 0;
  [[maybe_unused]] const ssize_t got = ::read(fd_, &expirations, sizeof expirations);
}

}  // namespace facet::evdev

// A chip through libgpiod 1.6 (libgpiod_chip.h).
#include "backends/gpio/libgpiod_chip.h"

#include <fcntl.h>
#include <gpiod.h>
#include <sys/epoll.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstring>

#include "backends/gpio/unique_fd.h"

namespace facet::gpio {
namespace {

// shared_ptr calls its deleter for a null pointer too, which gpiod_chip_close does not take.
struct ChipCloser {
  void operator()(gpiod_chip* chip) const {
    if (chip != nullptr) gpiod_chip_close(chip);
  }
};
using SharedChip = std::shared_ptr<gpiod_chip>;

Error errno_error(const std::string& what, int error) {
  const ErrorCode code = error == ENODEV ? ErrorCode::device_lost : ErrorCode::device_unavailable;
  return make_error(code, what + ": " + std::strerror(error));
}

int request_type(const LineSettings& settings) {
  switch (settings.direction) {
    case LineDirection::input:
      return settings.edge_events ? GPIOD_LINE_REQUEST_EVENT_BOTH_EDGES : GPIOD_LINE_REQUEST_DIRECTION_INPUT;
    case LineDirection::output: return GPIOD_LINE_REQUEST_DIRECTION_OUTPUT;
    case LineDirection::as_is: break;
  }
  return GPIOD_LINE_REQUEST_DIRECTION_AS_IS;
}

int request_flags(const LineSettings& settings) {
  int flags = settings.active_low ? GPIOD_LINE_REQUEST_FLAG_ACTIVE_LOW : 0;
  if (settings.direction == LineDirection::as_is) return flags;
  switch (settings.bias) {
    case LineBias::disabled: return flags | GPIOD_LINE_REQUEST_FLAG_BIAS_DISABLE;
    case LineBias::pull_up: return flags | GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_UP;
    case LineBias::pull_down: return flags | GPIOD_LINE_REQUEST_FLAG_BIAS_PULL_DOWN;
    case LineBias::as_is: break;
  }
  return flags;
}

class LibgpiodRequest final : public LineRequest {
 public:
  LibgpiodRequest(SharedChip chip, std::string path) : chip_(std::move(chip)), path_(std::move(path)) {}
  ~LibgpiodRequest() override {
    for (gpiod_line* line : lines_) gpiod_line_release(line);
  }

  Status add(const LineConfig& config, const std::string& consumer) {
    gpiod_line* line = gpiod_chip_get_line(chip_.get(), config.offset);
    if (line == nullptr) return errno_error(where(config.offset) + ": gpiod_chip_get_line", errno);
    const gpiod_line_request_config request{consumer.c_str(), request_type(config.settings),
                                            request_flags(config.settings)};
    if (gpiod_line_request(line, &request, config.settings.output_value ? 1 : 0) != 0)
      return errno_error(where(config.offset) + ": gpiod_line_request", errno);
    lines_.push_back(line);
    if (config.settings.edge_events) return watch(line, config.offset);
    return {};
  }

  int fd() const override { return epoll_ ? epoll_.get() : -1; }
  bool kernel_debounce() const override { return false; }

  Result<std::size_t> read_edge_events(std::span<EdgeEvent> out) override {
    std::array<epoll_event, 16> ready{};
    const int count = ::epoll_wait(epoll_.get(), ready.data(), static_cast<int>(ready.size()), 0);
    if (count < 0)
      return errno == EINTR ? Result<std::size_t>(std::size_t{0}) : errno_error(path_ + ": epoll_wait", errno);
    std::size_t filled = 0;
    for (int i = 0; i < count && filled < out.size(); ++i) {
      auto* line = static_cast<gpiod_line*>(ready[i].data.ptr);
      // A line fd that hung up or failed (its chip removed) stays ready without events.
      if ((ready[i].events & (EPOLLHUP | EPOLLERR)) != 0 && (ready[i].events & EPOLLIN) == 0)
        return make_error(ErrorCode::device_lost, where(gpiod_line_offset(line)) + ": the line's event fd hung up");
      auto read = read_line(line, out.subspan(filled));
      if (!read) return read.error();
      filled += *read;
    }
    // Events read in one go come out in the order they happened.
    std::sort(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(filled),
              [](const EdgeEvent& a, const EdgeEvent& b) { return a.time_ns < b.time_ns; });
    return filled;
  }

  Result<bool> get_value(std::uint32_t offset) override {
    gpiod_line* line = find(offset);
    if (line == nullptr) return not_requested(offset);
    const int value = gpiod_line_get_value(line);
    if (value < 0) return errno_error(where(offset) + ": gpiod_line_get_value", errno);
    return value == 1;
  }

  Status set_value(std::uint32_t offset, bool active) override {
    gpiod_line* line = find(offset);
    if (line == nullptr) return not_requested(offset);
    if (gpiod_line_set_value(line, active ? 1 : 0) != 0)
      return errno_error(where(offset) + ": gpiod_line_set_value", errno);
    return {};
  }

 private:
  std::string where(std::uint32_t offset) const { return path_ + ": line " + std::to_string(offset); }
  Error not_requested(std::uint32_t offset) const {
    return make_error(ErrorCode::invalid_argument, where(offset) + " is not requested");
  }
  gpiod_line* find(std::uint32_t offset) const {
    for (gpiod_line* line : lines_)
      if (gpiod_line_offset(line) == offset) return line;
    return nullptr;
  }

  // The line's event fd into the request's epoll set, non-blocking, so that a
  // read after epoll_wait never waits.
  Status watch(gpiod_line* line, std::uint32_t offset) {
    if (!epoll_) epoll_.reset(::epoll_create1(EPOLL_CLOEXEC));
    if (!epoll_) return errno_error(path_ + ": epoll_create1", errno);
    const int fd = gpiod_line_event_get_fd(line);
    const int status = ::fcntl(fd, F_GETFL);
    if (status < 0 || ::fcntl(fd, F_SETFL, status | O_NONBLOCK) != 0)
      return errno_error(where(offset) + ": fcntl O_NONBLOCK", errno);
    epoll_event watched{};
    watched.events = EPOLLIN;
    watched.data.ptr = line;
    if (::epoll_ctl(epoll_.get(), EPOLL_CTL_ADD, fd, &watched) != 0)
      return errno_error(where(offset) + ": epoll_ctl", errno);
    return {};
  }

  Result<std::size_t> read_line(gpiod_line* line, std::span<EdgeEvent> out) {
    std::array<gpiod_line_event, 16> raw{};
    const unsigned int wanted = static_cast<unsigned int>(std::min(out.size(), raw.size()));
    const int got = gpiod_line_event_read_multiple(line, raw.data(), wanted);
    if (got < 0) {
      if (errno == EAGAIN) return std::size_t{0};
      return errno_error(where(gpiod_line_offset(line)) + ": gpiod_line_event_read_multiple", errno);
    }
    for (int i = 0; i < got; ++i)
      out[static_cast<std::size_t>(i)] =
          EdgeEvent{std::int64_t{raw[i].ts.tv_sec} * 1000000000 + raw[i].ts.tv_nsec, gpiod_line_offset(line),
                    raw[i].event_type == GPIOD_LINE_EVENT_RISING_EDGE ? EdgeKind::rising : EdgeKind::falling};
    return static_cast<std::size_t>(got);
  }

  SharedChip chip_;
  std::string path_;
  std::vector<gpiod_line*> lines_;
  UniqueFd epoll_;
};

class LibgpiodChip final : public Chip {
 public:
  LibgpiodChip(SharedChip chip, ChipInfo info) : chip_(std::move(chip)), info_(std::move(info)) {}
  const ChipInfo& info() const override { return info_; }

  Result<std::uint32_t> find_line(std::string_view name) override {
    const std::string wanted(name);
    gpiod_line* line = gpiod_chip_find_line(chip_.get(), wanted.c_str());
    if (line != nullptr) return gpiod_line_offset(line);
    if (errno == ENOENT)
      return make_error(ErrorCode::file_not_found,
                        info_.path + " (" + info_.label + ") has no line named \"" + wanted + "\"");
    return errno_error(info_.path + ": gpiod_chip_find_line " + wanted, errno);
  }

  Result<std::unique_ptr<LineRequest>> request_lines(const LineRequestDesc& desc) override {
    if (desc.lines.empty()) return make_error(ErrorCode::invalid_argument, info_.path + ": a request with no lines");
    auto request = std::make_unique<LibgpiodRequest>(chip_, info_.path);
    for (const LineConfig& line : desc.lines) {
      if (line.offset >= info_.num_lines)
        return make_error(ErrorCode::out_of_range, info_.path + ": line " + std::to_string(line.offset) +
                                                       " (the chip has " + std::to_string(info_.num_lines) + ")");
      if (Status added = request->add(line, desc.consumer); !added) return added.error();
    }
    return std::unique_ptr<LineRequest>(std::move(request));
  }

 private:
  SharedChip chip_;
  ChipInfo info_;
};

}  // namespace

Result<std::unique_ptr<Chip>> open_libgpiod_chip(std::string_view chip) {
  const std::string wanted(chip);
  SharedChip handle(gpiod_chip_open_lookup(wanted.c_str()), ChipCloser{});
  if (!handle) {
    if (errno == ENOENT)
      return make_error(ErrorCode::file_not_found, "no GPIO chip named or labelled \"" + wanted + "\"");
    return errno_error("gpiod_chip_open_lookup " + wanted, errno);
  }
  ChipInfo info{std::string("/dev/") + gpiod_chip_name(handle.get()), gpiod_chip_name(handle.get()),
                gpiod_chip_label(handle.get()), gpiod_chip_num_lines(handle.get())};
  return std::unique_ptr<Chip>(new LibgpiodChip(std::move(handle), std::move(info)));
}

}  // namespace facet::gpio

// Line requests through the uAPI v2 (uapi2_request.h).
#include "backends/gpio/uapi2_request.h"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

#include "backends/gpio/unique_fd.h"

namespace facet::gpio {
namespace {

std::uint64_t direction_flags(const LineSettings& settings) {
  switch (settings.direction) {
    case LineDirection::input:
      return GPIO_V2_LINE_FLAG_INPUT |
             (settings.edge_events ? GPIO_V2_LINE_FLAG_EDGE_RISING | GPIO_V2_LINE_FLAG_EDGE_FALLING : 0);
    case LineDirection::output: return GPIO_V2_LINE_FLAG_OUTPUT;
    case LineDirection::as_is: break;
  }
  return 0;
}

// The kernel takes a bias only with a direction (gpiolib-cdev.c, gpio_v2_line_flags_validate).
std::uint64_t bias_flags(const LineSettings& settings) {
  if (settings.direction == LineDirection::as_is) return 0;
  switch (settings.bias) {
    case LineBias::disabled: return GPIO_V2_LINE_FLAG_BIAS_DISABLED;
    case LineBias::pull_up: return GPIO_V2_LINE_FLAG_BIAS_PULL_UP;
    case LineBias::pull_down: return GPIO_V2_LINE_FLAG_BIAS_PULL_DOWN;
    case LineBias::as_is: break;
  }
  return 0;
}

// Adds an attribute for the lines of `mask`; false when the request has no room.
bool add_attribute(gpio_v2_line_config& config, const gpio_v2_line_attribute& attr, std::uint64_t mask) {
  if (config.num_attrs >= GPIO_V2_LINE_NUM_ATTRS_MAX) return false;
  config.attrs[config.num_attrs].attr = attr;
  config.attrs[config.num_attrs].mask = mask;
  ++config.num_attrs;
  return true;
}

// The mask of the lines (by their index in the request) whose `key` is `value`.
template <class Key>
std::uint64_t mask_of(const LineRequestDesc& desc, Key key, std::uint64_t value) {
  std::uint64_t mask = 0;
  for (std::size_t i = 0; i < desc.lines.size(); ++i)
    if (key(desc.lines[i].settings) == value) mask |= std::uint64_t{1} << i;
  return mask;
}

// One attribute for each distinct value of `key` the first line does not have
// (flags), or that is not zero (debounce).
template <class Key>
bool add_attributes(gpio_v2_line_config& config, const LineRequestDesc& desc, Key key, std::uint32_t id,
                    std::uint64_t skip) {
  std::uint64_t covered = 0;
  for (std::size_t i = 0; i < desc.lines.size(); ++i) {
    const std::uint64_t value = key(desc.lines[i].settings);
    if (value == skip || (covered >> i & 1) != 0) continue;
    const std::uint64_t mask = mask_of(desc, key, value);
    covered |= mask;
    gpio_v2_line_attribute attr{};
    attr.id = id;
    if (id == GPIO_V2_LINE_ATTR_ID_FLAGS) attr.flags = value;
    else attr.debounce_period_us = static_cast<std::uint32_t>(value);
    if (!add_attribute(config, attr, mask)) return false;
  }
  return true;
}

bool add_output_values(gpio_v2_line_config& config, const LineRequestDesc& desc) {
  gpio_v2_line_attribute attr{};
  attr.id = GPIO_V2_LINE_ATTR_ID_OUTPUT_VALUES;
  std::uint64_t mask = 0;
  for (std::size_t i = 0; i < desc.lines.size(); ++i) {
    if (desc.lines[i].settings.direction != LineDirection::output) continue;
    mask |= std::uint64_t{1} << i;
    if (desc.lines[i].settings.output_value) attr.values |= std::uint64_t{1} << i;
  }
  return mask == 0 || add_attribute(config, attr, mask);
}

Status check_offsets(const ChipInfo& chip, const LineRequestDesc& desc) {
  if (desc.lines.empty()) return make_error(ErrorCode::invalid_argument, chip.path + ": a request with no lines");
  if (desc.lines.size() > GPIO_V2_LINES_MAX)
    return make_error(ErrorCode::unsupported,
                      chip.path + ": more than " + std::to_string(GPIO_V2_LINES_MAX) + " lines in one request");
  for (std::size_t i = 0; i < desc.lines.size(); ++i) {
    const std::uint32_t offset = desc.lines[i].offset;
    if (offset >= chip.num_lines)
      return make_error(ErrorCode::out_of_range, chip.path + ": line " + std::to_string(offset) + " (the chip has " +
                                                     std::to_string(chip.num_lines) + ")");
    for (std::size_t j = 0; j < i; ++j)
      if (desc.lines[j].offset == offset)
        return make_error(ErrorCode::invalid_argument,
                          chip.path + ": line " + std::to_string(offset) + " requested twice");
  }
  return {};
}

class Uapi2Request final : public LineRequest {
 public:
  Uapi2Request(UniqueFd fd, std::string path, std::vector<std::uint32_t> offsets, bool events)
      : fd_(std::move(fd)), path_(std::move(path)), offsets_(std::move(offsets)), events_(events) {}

  int fd() const override { return events_ ? fd_.get() : -1; }
  bool kernel_debounce() const override { return true; }

  Result<std::size_t> read_edge_events(std::span<EdgeEvent> out) override {
    std::array<gpio_v2_line_event, 16> raw{};
    const std::size_t wanted = std::min(out.size(), raw.size());
    const ssize_t got = ::read(fd_.get(), raw.data(), wanted * sizeof(gpio_v2_line_event));
    if (got < 0) {
      if (errno == EAGAIN || errno == EINTR) return std::size_t{0};
      const ErrorCode code = errno == ENODEV ? ErrorCode::device_lost : ErrorCode::device_unavailable;
      return make_error(code, path_ + ": reading line events: " + std::strerror(errno));
    }
    // The kernel writes whole events only (linereq_read).
    const std::size_t count = static_cast<std::size_t>(got) / sizeof(gpio_v2_line_event);
    for (std::size_t i = 0; i < count; ++i)
      out[i] = EdgeEvent{static_cast<std::int64_t>(raw[i].timestamp_ns), raw[i].offset,
                         raw[i].id == GPIO_V2_LINE_EVENT_RISING_EDGE ? EdgeKind::rising : EdgeKind::falling};
    return count;
  }

  Result<bool> get_value(std::uint32_t offset) override {
    gpio_v2_line_values values{};
    auto bit = bit_of(offset);
    if (!bit) return bit.error();
    values.mask = *bit;
    if (::ioctl(fd_.get(), GPIO_V2_LINE_GET_VALUES_IOCTL, &values) != 0) return ioctl_error("GET_VALUES", offset);
    return (values.bits & *bit) != 0;
  }

  Status set_value(std::uint32_t offset, bool active) override {
    gpio_v2_line_values values{};
    auto bit = bit_of(offset);
    if (!bit) return bit.error();
    values.mask = *bit;
    values.bits = active ? *bit : 0;
    if (::ioctl(fd_.get(), GPIO_V2_LINE_SET_VALUES_IOCTL, &values) != 0) return ioctl_error("SET_VALUES", offset);
    return {};
  }

 private:
  Result<std::uint64_t> bit_of(std::uint32_t offset) const {
    for (std::size_t i = 0; i < offsets_.size(); ++i)
      if (offsets_[i] == offset) return std::uint64_t{1} << i;
    return make_error(ErrorCode::invalid_argument, path_ + ": line " + std::to_string(offset) + " is not requested");
  }
  Error ioctl_error(const char* what, std::uint32_t offset) const {
    const ErrorCode code = errno == ENODEV ? ErrorCode::device_lost : ErrorCode::device_unavailable;
    return make_error(code, path_ + ": line " + std::to_string(offset) + ": GPIO_V2_LINE_" + what +
                                "_IOCTL: " + std::strerror(errno));
  }

  UniqueFd fd_;
  std::string path_;
  std::vector<std::uint32_t> offsets_;
  bool events_;
};

}  // namespace

std::uint64_t uapi2_flags(const LineSettings& settings) {
  return direction_flags(settings) | bias_flags(settings) | (settings.active_low ? GPIO_V2_LINE_FLAG_ACTIVE_LOW : 0);
}

Result<gpio_v2_line_request> build_uapi2_request(const ChipInfo& chip, const LineRequestDesc& desc) {
  if (Status bad = check_offsets(chip, desc); !bad) return bad.error();
  gpio_v2_line_request request{};
  for (std::size_t i = 0; i < desc.lines.size(); ++i) request.offsets[i] = desc.lines[i].offset;
  request.num_lines = static_cast<std::uint32_t>(desc.lines.size());
  std::strncpy(request.consumer, desc.consumer.c_str(), sizeof request.consumer - 1);
  request.config.flags = uapi2_flags(desc.lines.front().settings);
  const auto flags = [](const LineSettings& s) { return uapi2_flags(s); };
  const auto debounce = [](const LineSettings& s) {
    return s.direction == LineDirection::input ? std::uint64_t{s.debounce_us} : 0;
  };
  if (!add_attributes(request.config, desc, flags, GPIO_V2_LINE_ATTR_ID_FLAGS, request.config.flags) ||
      !add_attributes(request.config, desc, debounce, GPIO_V2_LINE_ATTR_ID_DEBOUNCE, 0) ||
      !add_output_values(request.config, desc))
    return make_error(ErrorCode::unsupported, chip.path + ": the lines' settings need more than " +
                                                  std::to_string(GPIO_V2_LINE_NUM_ATTRS_MAX) +
                                                  " attributes in one request");
  return request;
}

Result<std::unique_ptr<LineRequest>> request_uapi2_lines(int chip_fd, const ChipInfo& chip,
                                                         const LineRequestDesc& desc) {
  auto request = build_uapi2_request(chip, desc);
  if (!request) return request.error();
  if (::ioctl(chip_fd, GPIO_V2_GET_LINE_IOCTL, &*request) != 0)
    return make_error(errno == ENODEV ? ErrorCode::device_lost : ErrorCode::device_unavailable,
                      chip.path + ": GPIO_V2_GET_LINE_IOCTL for " + std::to_string(desc.lines.size()) +
                          " lines: " + std::strerror(errno));
  UniqueFd fd(request->fd);
  // Reads never block: the loop reads when poll() says readable, until none wait.
  const int status = ::fcntl(fd.get(), F_GETFL);
  if (status < 0 || ::fcntl(fd.get(), F_SETFL, status | O_NONBLOCK) != 0)
    return make_error(ErrorCode::device_unavailable, chip.path + ": fcntl O_NONBLOCK: " + std::strerror(errno));
  std::vector<std::uint32_t> offsets;
  bool events = false;
  for (const LineConfig& line : desc.lines) {
    offsets.push_back(line.offset);
    events = events || line.settings.edge_events;
  }
  return std::unique_ptr<LineRequest>(new Uapi2Request(std::move(fd), chip.path, std::move(offsets), events));
}

}  // namespace facet::gpio

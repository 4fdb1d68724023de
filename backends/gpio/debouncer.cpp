// Software debounce from edge timestamps (debouncer.h).
#include "backends/gpio/debouncer.h"

namespace facet::gpio {

void Debouncer::reset(bool level) {
  reported_ = raw_ = level;
  quiet_at_.reset();
}

std::optional<DebouncedChange> Debouncer::edge(std::int64_t time_ns, bool level) {
  raw_ = level;
  raw_time_ns_ = time_ns;
  if (quiet_at_ && time_ns < *quiet_at_) return std::nullopt;  // a bounce inside the period
  quiet_at_.reset();
  if (level == reported_) return std::nullopt;
  reported_ = level;
  quiet_at_ = time_ns + period_ns_;
  return DebouncedChange{level, time_ns};
}

std::optional<std::int64_t> Debouncer::deadline() const {
  if (quiet_at_ && raw_ != reported_) return quiet_at_;
  return std::nullopt;
}

std::optional<DebouncedChange> Debouncer::expire(std::int64_t now_ns) {
  if (!quiet_at_ || now_ns < *quiet_at_) return std::nullopt;
  const std::int64_t ended = *quiet_at_;
  quiet_at_.reset();
  if (raw_ == reported_) return std::nullopt;
  reported_ = raw_;
  quiet_at_ = ended + period_ns_;
  return DebouncedChange{raw_, raw_time_ns_};
}

}  // namespace facet::gpio

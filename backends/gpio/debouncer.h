// Debouncer: a key line's edges, with their timestamps, to clean presses and
// releases, for the implementations whose kernel interface has no debounce
// (libgpiod 1.6, the v1 uAPI). Platform-free and pure: the caller gives it the
// edges' CLOCK_MONOTONIC times and arms a timer for deadline().
//
// The first change after a quiet period is reported at once (no added
// latency); the line is then ignored for the debounce period, and if at the
// end of it the line stands at the other level (the contact bounced back, or
// was released meanwhile), that level is reported and another period starts.
// So reported changes are at least one period apart, and the reported level
// always ends at the line's own.
#pragma once

#include <cstdint>
#include <optional>

namespace facet::gpio {

struct DebouncedChange {
  bool level = false;        // the logical level now reported
  std::int64_t time_ns = 0;  // when the line took it (its edge's timestamp)
};

class Debouncer {
 public:
  explicit Debouncer(std::int64_t period_ns = 0) : period_ns_(period_ns) {}

  // The line's level when it was requested; nothing pending.
  void reset(bool level);
  // An edge to `level` at time_ns: the change to report, if any. Call
  // expire(time_ns) first, so that a change pending from a period that has
  // ended is reported before this edge's.
  std::optional<DebouncedChange> edge(std::int64_t time_ns, bool level);
  // When expire() must be called (the end of the ignored period, while the
  // line stands at a level not reported); nullopt: no timer needed.
  std::optional<std::int64_t> deadline() const;
  // The time is now_ns: the change the end of the period reports, if any.
  std::optional<DebouncedChange> expire(std::int64_t now_ns);

  bool level() const { return reported_; }

 private:
  std::int64_t period_ns_;
  bool reported_ = false;                 // the level reported last
  bool raw_ = false;                      // the line's level after its last edge
  std::int64_t raw_time_ns_ = 0;          // that edge's time
  std::optional<std::int64_t> quiet_at_;  // the end of the ignored period
};

}  // namespace facet::gpio

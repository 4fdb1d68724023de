// ScriptedReader: an EventReader over a recorded event stream in memory, for
// the host tests and the fuzz target (evdev_reader.h's seam). It keeps
// libevdev's contract: a SYN_DROPPED comes back as ReadStatus::sync; asked for
// the resync then, it hands over the events after it up to and including the
// next SYN_REPORT (what libevdev would have computed from the device's state)
// and then `again`. Past the end: `again`, or `gone` once end_with_removal()
// was asked.
#pragma once

#include <cstddef>
#include <vector>

#include "backends/input/evdev_reader.h"

namespace facet::evdev {

class ScriptedReader final : public EventReader {
 public:
  explicit ScriptedReader(std::vector<input_event> events) : events_(std::move(events)) {}
  void append(const input_event& event) { events_.push_back(event); }
  void end_with_removal() { removed_ = true; }
  ReadStatus next(bool sync, input_event& event, int& error) override;
  bool finished() const { return position_ == events_.size(); }

 private:
  std::vector<input_event> events_;
  std::size_t position_ = 0;
  bool in_resync_ = false;
  bool removed_ = false;
};

// An input_event at `time_us` microseconds.
input_event make_event(std::int64_t time_us, unsigned int type, unsigned int code, std::int32_t value);

}  // namespace facet::evdev

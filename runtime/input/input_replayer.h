// InputReplayer: feeds a recording's events (input_record.h) into the frame's
// InputQueue at the ticks they were consumed at, so that the loop's input
// stage pops them in the frame of the same tick. With the fake clock
// (runtime/loop/clock.h's FakeClock) and the same display and pacing, every
// frame then sees what the recorded one saw, and draws the same bytes.
// Events keep their recorded source; their times move with the loop's start
// (time + this run's start - the recording's start), so that deadlines
// (a long press) fall at the same ticks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "runtime/input/input_queue.h"
#include "runtime/input/input_record.h"

namespace facet::input {

class InputReplayer {
 public:
  explicit InputReplayer(Recording recording) : recording_(std::move(recording)) {}

  // This run's loop start, on its clock.
  void start(std::int64_t start_ns) { shift_ns_ = start_ns - recording_.start_ns; }
  // Pushes the events of ticks up to `tick`, in order; an event the queue
  // refuses stays, first in line for the next frame. The count pushed.
  std::size_t feed(std::int64_t tick, InputQueue& queue);
  // The tick of the next event to feed; nullopt once all are fed.
  std::optional<std::int64_t> next_tick() const;

  std::size_t fed() const { return next_; }
  const Recording& recording() const { return recording_; }

 private:
  Recording recording_;
  std::size_t next_ = 0;
  std::int64_t shift_ns_ = 0;
};

}  // namespace facet::input

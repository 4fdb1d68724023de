// InputQueue: the fixed-capacity queue between input producers and the frame.
// Producers push on the frame thread as their fds become readable; the frame
// pops everything at the top of its update. It never allocates after
// construction. When it is full, the event that is least needed goes: a new
// touch_move replaces the slot's last queued move (the contact ends up where it
// is), and otherwise the push is refused and counted, so that a flood (a
// SYN_DROPPED storm, thousands of events in a frame) costs bounded memory.
// The producer of a refused touch_up must remember it and push it later, or
// a touch would stay down.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "runtime/input/input_event.h"

namespace facet::input {

struct InputQueueStats {
  std::uint64_t pushed = 0;     // events accepted
  std::uint64_t coalesced = 0;  // touch_move events merged into a queued one
  std::uint64_t refused = 0;    // pushes refused: the queue was full
};

class InputQueue {
 public:
  static constexpr std::size_t default_capacity = 1024;
  explicit InputQueue(std::size_t capacity = default_capacity);

  // False when the event was refused (full, and not a move that coalesces).
  bool push(const InputEvent& event);
  // The oldest event, into `out`; false when empty.
  bool pop(InputEvent& out);

  std::size_t size() const { return count_; }
  std::size_t capacity() const { return ring_.size(); }
  bool empty() const { return count_ == 0; }
  const InputQueueStats& stats() const { return stats_; }
  // The queue's storage, for memory reports.
  std::size_t bytes() const { return ring_.size() * sizeof(InputEvent); }

 private:
  bool coalesce_move(const InputEvent& event);
  InputEvent& at(std::size_t index) { return ring_[(head_ + index) % ring_.size()]; }

  std::vector<InputEvent> ring_;
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  InputQueueStats stats_;
};

}  // namespace facet::input

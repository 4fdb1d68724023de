#include "runtime/input/input_replayer.h"

namespace facet::input {

std::size_t InputReplayer::feed(std::int64_t tick, InputQueue& queue) {
  std::size_t pushed = 0;
  while (next_ < recording_.events.size() && recording_.events[next_].tick <= tick) {
    InputEvent event = recording_.events[next_].event;
    event.time_ns += shift_ns_;
    if (!queue.push(event)) break;
    ++next_;
    ++pushed;
  }
  return pushed;
}

std::optional<std::int64_t> InputReplayer::next_tick() const {
  if (next_ == recording_.events.size()) return std::nullopt;
  return recording_.events[next_].tick;
}

}  // namespace facet::input

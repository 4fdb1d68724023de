#include "runtime/input/input_queue.h"

#include "runtime/core/check.h"

namespace facet::input {

const char* event_kind_name(EventKind kind) {
  switch (kind) {
    case EventKind::touch_down: return "touch_down";
    case EventKind::touch_move: return "touch_move";
    case EventKind::touch_up: return "touch_up";
    case EventKind::touch_cancel: return "touch_cancel";
    case EventKind::key: return "key";
    case EventKind::rotary: return "rotary";
  }
  return "unknown";
}

const char* source_kind_name(SourceKind kind) {
  switch (kind) {
    case SourceKind::evdev: return "evdev";
    case SourceKind::window: return "window";
    case SourceKind::gpio: return "gpio";
    case SourceKind::replay: return "replay";
  }
  return "unknown";
}

InputQueue::InputQueue(std::size_t capacity) : ring_(capacity) {
  FACET_CHECK(capacity > 0, "an InputQueue holds at least one event");
}

bool InputQueue::push(const InputEvent& event) {
  if (count_ == ring_.size()) {
    if (event.kind == EventKind::touch_move && coalesce_move(event)) return true;
    ++stats_.refused;
    return false;
  }
  at(count_) = event;
  ++count_;
  ++stats_.pushed;
  return true;
}

// The newest queued event of the same contact, if it is a move, takes the new
// position: nothing of that contact happened in between, so no order changes.
bool InputQueue::coalesce_move(const InputEvent& event) {
  for (std::size_t i = count_; i-- > 0;) {
    InputEvent& queued = at(i);
    if (queued.source != event.source || queued.device != event.device || queued.slot != event.slot) continue;
    if (queued.kind != EventKind::touch_move) return false;
    queued = event;
    ++stats_.coalesced;
    return true;
  }
  return false;
}

bool InputQueue::pop(InputEvent& out) {
  if (count_ == 0) return false;
  out = ring_[head_];
  head_ = (head_ + 1) % ring_.size();
  --count_;
  return true;
}

}  // namespace facet::input

// One device's events to InputEvents (evdev_translator.h).
#include "backends/input/evdev_translator.h"

#include <algorithm>

#include "runtime/core/check.h"

namespace facet::evdev {
namespace {

using input::EventKind;
using input::InputEvent;

// BTN_TOOL_PEN..BTN_TOOL_QUADTAP, BTN_TOUCH among them: on a touch device
// they say what touches, not a key (event-codes.rst, EV_KEY).
bool is_touch_tool(unsigned int code) { return code >= BTN_DIGI && code <= BTN_TOOL_QUADTAP; }

bool is_rotary(unsigned int code) { return code == REL_WHEEL || code == REL_HWHEEL || code == REL_DIAL; }

}  // namespace

std::int64_t event_time_ns(const input_event& event) {
  return std::int64_t(event.input_event_sec) * 1000000000 + std::int64_t(event.input_event_usec) * 1000;
}

EvdevTranslator::EvdevTranslator(const TranslatorDesc& desc, input::InputQueue& queue) : desc_(desc), queue_(queue) {
  FACET_CHECK(!desc_.touch || desc_.transform.has_value(), "a touch device's translator needs its TouchTransform");
  slot_ = desc_.first_slot >= 0 && std::size_t(desc_.first_slot) < slot_count() ? desc_.first_slot : -1;
}

std::size_t EvdevTranslator::slot_count() const {
  if (!desc_.multitouch) return 1;
  return std::size_t(std::clamp(desc_.slots, 0, input::max_touch_slots));
}

void EvdevTranslator::feed(const input_event& event) {
  time_ns_ = event_time_ns(event);
  switch (event.type) {
    case EV_SYN:
      if (event.code == SYN_REPORT) {
        commit();
      } else if (event.code == SYN_DROPPED) {
        begin_resync();
      } else {
        ++stats_.ignored;  // SYN_CONFIG; SYN_MT_REPORT (protocol A) is not read
      }
      break;
    case EV_ABS: handle_abs(event); break;
    case EV_KEY: handle_key(event); break;
    case EV_REL: handle_rel(event); break;
    default: ++stats_.ignored; break;
  }
}

void EvdevTranslator::handle_abs(const input_event& event) {
  if (!desc_.touch) {
    ++stats_.ignored;
    return;
  }
  if (!desc_.multitouch) {
    if (event.code == ABS_X) {
      next_[0].x = event.value;
    } else if (event.code == ABS_Y) {
      next_[0].y = event.value;
    } else {
      ++stats_.ignored;
    }
    return;
  }
  if (event.code == ABS_MT_SLOT) {
    slot_ = event.value >= 0 && std::size_t(event.value) < slot_count() ? event.value : -1;
    return;
  }
  const bool slotted =
      event.code == ABS_MT_TRACKING_ID || event.code == ABS_MT_POSITION_X || event.code == ABS_MT_POSITION_Y;
  if (!slotted || slot_ < 0) {
    ++stats_.ignored;  // ABS_X/ABS_Y (the pointer emulation), pressure, touch size; or a slot out of range
    return;
  }
  SlotValues& values = next_[std::size_t(slot_)];
  if (event.code == ABS_MT_TRACKING_ID) {
    values.tracking = event.value < 0 ? -1 : event.value;
  } else if (event.code == ABS_MT_POSITION_X) {
    values.x = event.value;
  } else {
    values.y = event.value;
  }
}

void EvdevTranslator::handle_key(const input_event& event) {
  if (desc_.touch && is_touch_tool(event.code)) {
    if (!desc_.multitouch && event.code == BTN_TOUCH) {
      handle_touch_button(event.value);
    }
    return;
  }
  if (event.code > KEY_MAX || event.value < 0 || event.value > 2) {
    ++stats_.ignored;
    return;
  }
  add_frame_event(EventKind::key, event.code, event.value);
}

// A single-touch device's contact: BTN_TOUCH 1 starts one, 0 ends it. Each
// gets a tracking id of its own, so that a release and a new touch in one
// frame read as two contacts.
void EvdevTranslator::handle_touch_button(std::int32_t value) {
  SlotValues& values = next_[0];
  if (value == 0) {
    values.tracking = -1;
  } else if (values.tracking < 0) {
    values.tracking = single_touch_sequence_;
    single_touch_sequence_ = (single_touch_sequence_ + 1) & 0x7fffffff;
  }
}

void EvdevTranslator::handle_rel(const input_event& event) {
  if (!is_rotary(event.code) || event.value == 0) {
    ++stats_.ignored;  // REL_X/REL_Y (pointer motion), the _HI_RES twins of the wheels
    return;
  }
  add_frame_event(EventKind::rotary, event.code, event.value);
}

void EvdevTranslator::add_frame_event(EventKind kind, std::uint16_t code, std::int32_t value) {
  if (frame_event_count_ == frame_events_.size()) {
    ++stats_.overflowed;
    return;
  }
  InputEvent& event = frame_events_[frame_event_count_++];
  event = InputEvent{};
  event.time_ns = time_ns_;
  event.kind = kind;
  event.source = input::SourceKind::evdev;
  event.device = desc_.device;
  event.code = code;
  event.value = value;
  if (desc_.actions != nullptr) desc_.actions->apply(event);
}

// What was collected since the last SYN_REPORT is lost; the resync's events
// rebuild the state from what was committed.
void EvdevTranslator::begin_resync() {
  next_ = committed_;
  frame_event_count_ = 0;
  resyncing_ = true;
  ++stats_.resyncs;
}

void EvdevTranslator::end_resync() {
  commit();
  resyncing_ = false;
}

void EvdevTranslator::commit() {
  ++stats_.frames;
  flush_pending();
  for (std::size_t slot = 0; slot < slot_count(); ++slot) commit_slot(slot);
  for (std::size_t i = 0; i < frame_event_count_; ++i) {
    const InputEvent& event = frame_events_[i];
    if (event.kind == EventKind::key) held_keys_[event.code] = event.value != 0;
    queue_.push(event);  // a refusal is counted by the queue
  }
  frame_event_count_ = 0;
}

void EvdevTranslator::commit_slot(std::size_t slot) {
  const SlotValues was = committed_[slot], now = next_[slot];
  committed_[slot] = now;
  if (was.tracking >= 0 && now.tracking != was.tracking)
    end_contact(slot, resyncing_ ? EventKind::touch_cancel : EventKind::touch_up, was);
  if (now.tracking < 0) return;
  Contact& contact = contacts_[slot];
  if (!contact.delivered) {
    start_contact(slot);
    return;
  }
  const input::TouchPoint point = map(now);
  if (point == contact.point) return;
  if (queue_.push(touch_event(EventKind::touch_move, slot, point))) contact.point = point;
}

// A contact the queue never heard of ends unheard. One the queue refuses to
// end waits for flush_pending(); nothing starts in its slot before it goes.
void EvdevTranslator::end_contact(std::size_t slot, EventKind kind, const SlotValues& last) {
  Contact& contact = contacts_[slot];
  if (!contact.delivered) return;
  contact.delivered = false;
  if (kind == EventKind::touch_cancel) ++stats_.cancelled;
  const InputEvent end = touch_event(kind, slot, map(last));
  if (!queue_.push(end)) {
    contact.end_waiting = true;
    contact.end = end;
  }
}

void EvdevTranslator::start_contact(std::size_t slot) {
  Contact& contact = contacts_[slot];
  if (contact.end_waiting) return;
  const input::TouchPoint point = map(committed_[slot]);
  if (queue_.push(touch_event(EventKind::touch_down, slot, point))) {
    contact.delivered = true;
    contact.point = point;
  }
}

bool EvdevTranslator::flush_pending() {
  bool clear = true;
  for (std::size_t slot = 0; slot < contacts_.size(); ++slot) {
    Contact& contact = contacts_[slot];
    if (contact.end_waiting) contact.end_waiting = !queue_.push(contact.end);
    if (!contact.end_waiting && !contact.delivered && committed_[slot].tracking >= 0) start_contact(slot);
    clear = clear && !contact.end_waiting && (contact.delivered || committed_[slot].tracking < 0);
  }
  return clear;
}

void EvdevTranslator::cancel_all() {
  for (std::size_t slot = 0; slot < contacts_.size(); ++slot) {
    if (committed_[slot].tracking >= 0) end_contact(slot, EventKind::touch_cancel, committed_[slot]);
    committed_[slot].tracking = next_[slot].tracking = -1;
  }
  frame_event_count_ = 0;
  for (std::size_t code = 0; code < held_keys_.size(); ++code) {
    if (!held_keys_[code]) continue;
    add_frame_event(EventKind::key, std::uint16_t(code), 0);
    if (frame_event_count_ == frame_events_.size()) commit();
  }
  commit();
}

bool EvdevTranslator::touching() const {
  for (std::size_t slot = 0; slot < contacts_.size(); ++slot)
    if (committed_[slot].tracking >= 0 || contacts_[slot].end_waiting) return true;
  return false;
}

InputEvent EvdevTranslator::touch_event(EventKind kind, std::size_t slot, input::TouchPoint point) const {
  InputEvent event;
  event.time_ns = time_ns_;
  event.kind = kind;
  event.source = input::SourceKind::evdev;
  event.device = desc_.device;
  event.slot = std::int8_t(slot);
  event.x = point.x;
  event.y = point.y;
  return event;
}

input::TouchPoint EvdevTranslator::map(const SlotValues& values) const {
  return desc_.transform->map(values.x, values.y);
}

}  // namespace facet::evdev

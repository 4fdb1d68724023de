// EvdevTranslator: one device's evdev event stream (struct input_event, as
// libevdev hands it over) to InputEvents in the frame thread's InputQueue. It
// is the device's state machine and knows nothing of file descriptors or
// libevdev, so host tests and the fuzz target feed it recorded streams
// (evdev_reader.h is the seam; evdev_device.h the real device).
//
// The kernel's evdev protocol (Documentation/input/event-codes.rst,
// multi-touch-protocol.rst):
// - events come in frames closed by SYN_REPORT; nothing is pushed before the
//   frame closes, so a frame cut by SYN_DROPPED is dropped whole;
// - MT protocol B: ABS_MT_SLOT selects a slot, ABS_MT_TRACKING_ID >= 0 starts
//   a contact in it, -1 ends it, ABS_MT_POSITION_X/Y move it. Single-touch
//   devices (ABS_X/ABS_Y with BTN_TOUCH) are slot 0 of the same pipeline;
// - SYN_DROPPED: the client lost events; libevdev then hands over the
//   difference between what the client saw and the device's state
//   (LIBEVDEV_READ_FLAG_SYNC). A contact that ended in that gap is ended with
//   touch_cancel, not touch_up: where and whether it was released is unknown.
// Touch positions go through the device's TouchTransform; keys and buttons
// become key events with their evdev code (the ActionMap adds the action);
// REL_WHEEL, REL_HWHEEL and REL_DIAL become rotary events in detents.
//
// Bounded whatever comes: fixed arrays, slots beyond the device's (or
// max_touch_slots) ignored, at most max_frame_events key and rotary events a
// frame. A touch_up or touch_cancel the full queue refuses is kept and pushed
// by flush_pending(), as InputQueue asks, so no touch stays down.
#pragma once

#include <linux/input.h>

#include <array>
#include <bitset>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "runtime/input/action_map.h"
#include "runtime/input/input_event.h"
#include "runtime/input/input_queue.h"
#include "runtime/input/touch_transform.h"

namespace facet::evdev {

struct TranslatorDesc {
  std::uint8_t device = 0;  // InputEvent::device
  // A touch screen: its absolute axes become touches through `transform`
  // (which it then needs); otherwise they are ignored.
  bool touch = false;
  bool multitouch = false;      // MT protocol B (ABS_MT_SLOT); false: ABS_X/ABS_Y and BTN_TOUCH in slot 0
  std::int32_t slots = 1;       // the device's slot count; those past max_touch_slots are ignored
  std::int32_t first_slot = 0;  // the slot the device's next ABS_MT_* events are for (libevdev_get_current_slot)
  std::optional<input::TouchTransform> transform;
  const input::ActionMap* actions = nullptr;  // key codes to actions; nullptr: none
};

struct TranslatorStats {
  std::uint64_t frames = 0;      // SYN_REPORTs
  std::uint64_t resyncs = 0;     // SYN_DROPPEDs
  std::uint64_t ignored = 0;     // events that mean nothing here: other types, codes, bad values, slots out of range
  std::uint64_t cancelled = 0;   // contacts ended by touch_cancel
  std::uint64_t overflowed = 0;  // key and rotary events past max_frame_events in one frame
};

class EvdevTranslator {
 public:
  static constexpr std::size_t max_frame_events = 32;

  EvdevTranslator(const TranslatorDesc& desc, input::InputQueue& queue);

  // One event of the stream, normal or part of a resync. SYN_DROPPED starts a resync.
  void feed(const input_event& event);
  // The resync's events are all fed (libevdev answered -EAGAIN in sync mode).
  void end_resync();
  // The device went away: every contact ends with touch_cancel and every held
  // key is released.
  void cancel_all();
  // Pushes the ends, and the starts behind them, that a full queue refused;
  // true when nothing is left waiting.
  bool flush_pending();
  // A new display rotation or size for a touch device (its contacts keep going).
  void set_transform(const input::TouchTransform& transform) { desc_.transform = transform; }
  bool resyncing() const { return resyncing_; }
  bool touching() const;  // a contact is down, reported or waiting to be
  const TranslatorStats& stats() const { return stats_; }

 private:
  struct SlotValues {
    std::int32_t tracking = -1, x = 0, y = 0;  // tracking -1: no contact
  };
  struct Contact {
    bool delivered = false;    // its touch_down reached the queue
    input::TouchPoint point;   // where the queue last heard it was
    bool end_waiting = false;  // an end the queue refused, pushed by flush_pending
    input::InputEvent end;
  };

  void handle_abs(const input_event& event);
  void handle_key(const input_event& event);
  void handle_touch_button(std::int32_t value);
  void handle_rel(const input_event& event);
  void add_frame_event(input::EventKind kind, std::uint16_t code, std::int32_t value);
  void begin_resync();
  void commit();
  void commit_slot(std::size_t slot);
  void end_contact(std::size_t slot, input::EventKind kind, const SlotValues& last);
  void start_contact(std::size_t slot);
  input::InputEvent touch_event(input::EventKind kind, std::size_t slot, input::TouchPoint point) const;
  input::TouchPoint map(const SlotValues& values) const;
  std::size_t slot_count() const;

  TranslatorDesc desc_;
  input::InputQueue& queue_;
  std::array<SlotValues, input::max_touch_slots> committed_{}, next_{};
  std::array<Contact, input::max_touch_slots> contacts_{};
  std::int32_t slot_ = 0;                   // the slot ABS_MT_* events go to; -1: one out of range
  std::int32_t single_touch_sequence_ = 0;  // tracking ids of a single-touch device's contacts
  std::array<input::InputEvent, max_frame_events> frame_events_{};
  std::size_t frame_event_count_ = 0;
  std::bitset<KEY_CNT> held_keys_;
  std::int64_t time_ns_ = 0;  // the newest event's
  bool resyncing_ = false;
  TranslatorStats stats_;
};

// An input_event's time in nanoseconds.
std::int64_t event_time_ns(const input_event& event);

}  // namespace facet::evdev

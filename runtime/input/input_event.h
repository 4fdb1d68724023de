// facet::input: the events every input source produces, in one form, for one
// queue. An evdev touch screen, an evdev keyboard or rotary knob, a GPIO
// button or encoder, the desktop window's mouse and keys and a replayed
// recording all push InputEvents into the frame thread's InputQueue
// (input_queue.h); gestures, key-to-action mapping and record/replay read
// only from there, so they treat every source alike. Reader code runs on the
// frame thread (fds in the loop's poll set), never on a thread of its own.
//
// Touch coordinates are the display's logical pixels (after normalising,
// calibration and rotation), in 1/256 of a pixel, so that a recording replays
// to the same bytes on every CPU. Times are CLOCK_MONOTONIC nanoseconds, the
// kernel's event stamp where the device gives one.
#pragma once

#include <cstdint>

namespace facet::input {

// Which kind of producer an event came from; with InputEvent::device it names
// the producer (several devices of each kind are kept).
enum class SourceKind : std::uint8_t { evdev = 0, window, gpio, replay };

enum class EventKind : std::uint8_t {
  touch_down = 0,  // a contact starts at (x, y) in slot
  touch_move,      // the contact in slot moved to (x, y)
  touch_up,        // the contact in slot ended (x, y: where it was last)
  touch_cancel,    // the contact in slot ended without a release: its device went away, or a resync lost it
  key,             // a key or button: value 1 pressed, 0 released, 2 autorepeat
  rotary,          // a wheel, dial or encoder turned: value detents, positive clockwise
};

// Touch coordinates: logical pixels in Q24.8.
inline constexpr std::int32_t touch_subpixels = 256;
// The contacts a touch device reports at once; slots 0..max_touch_slots-1.
inline constexpr std::int32_t max_touch_slots = 10;
// An event that carries no action (its key or line maps to none).
inline constexpr std::int16_t no_action = -1;

struct InputEvent {
  std::int64_t time_ns = 0;  // CLOCK_MONOTONIC when it happened
  EventKind kind = EventKind::key;
  SourceKind source = SourceKind::evdev;
  std::uint8_t device = 0;          // the producer's index among its kind's open devices
  std::int8_t slot = 0;             // touch: the contact, 0..max_touch_slots-1
  std::uint16_t code = 0;           // key, rotary: the evdev code (KEY_*, BTN_*, REL_*); 0 where there is none (GPIO)
  std::int16_t action = no_action;  // the application's action index, where the producer or the key map knows it
  std::int32_t value = 0;           // key: 1, 0 or 2; rotary: detents
  std::int32_t x = 0, y = 0;        // touch: logical pixels x touch_subpixels
  friend bool operator==(const InputEvent&, const InputEvent&) = default;
};

const char* event_kind_name(EventKind kind);
const char* source_kind_name(SourceKind kind);

}  // namespace facet::input

// Gestures: what the recognisers (gesture_recogniser.h) make of the touch
// events the frame pops from its InputQueue, and the thresholds they use.
// Everything is integer and follows from the events' timestamps and Q24.8
// logical coordinates alone, so a recording replays to the same gestures on
// every CPU. The thresholds are distances on the panel: in micrometres where
// its size is known (DRM reports the connector's width and height in mm), else
// in logical pixels.
#pragma once

#include <cstdint>

#include "runtime/backend/rotation.h"
#include "runtime/core/error.h"
#include "runtime/input/input_event.h"

namespace facet::input {

enum class GestureKind : std::uint8_t {
  tap = 0,     // one short touch; reported when the double-tap window has closed without a second
  double_tap,  // a second tap near the first within the double-tap window
  long_press,  // one contact held still for long_press_ns (reported at that deadline)
  drag,        // one contact moved past drag_slop: began, changed, ended or cancelled
  swipe,       // a drag that ended fast: direction and speed
  pinch,       // two contacts: their distance against the distance at the start (scale)
  rotate,      // two contacts: the turn of the line between them since the start (angle)
};

enum class GesturePhase : std::uint8_t {
  began = 0,  // drag, pinch, rotate: the first report; every other kind is only `ended`
  changed,
  ended,
  cancelled,  // a touch_cancel, or a second contact, ended it without a release
};

enum class SwipeDirection : std::uint8_t { none = 0, left, right, up, down };

// Angles in 1/1000 degree, clockwise on the screen positive (y grows down).
inline constexpr std::int32_t millidegrees_per_turn = 360'000;
// Pinch scale: Q16.16, 65536 the distance at the start.
inline constexpr std::int32_t scale_one = 65536;

struct Gesture {
  std::int64_t time_ns = 0;  // the event that made it, or the deadline that did
  GestureKind kind = GestureKind::tap;
  GesturePhase phase = GesturePhase::ended;
  SourceKind source = SourceKind::evdev;
  std::uint8_t device = 0;
  SwipeDirection direction = SwipeDirection::none;  // swipe
  std::int32_t x = 0, y = 0;       // Q24.8 logical: the tap, press or drag point; the two contacts' midpoint
  std::int32_t dx = 0, dy = 0;     // drag, swipe: since the contact went down (Q24.8)
  std::int32_t speed = 0;          // swipe: logical pixels a second
  std::int32_t scale = scale_one;  // pinch: Q16.16
  std::int32_t angle = 0;          // rotate: millidegrees since the start, in (-180000, 180000]
  friend bool operator==(const Gesture&, const Gesture&) = default;
};

const char* gesture_kind_name(GestureKind kind);
const char* gesture_phase_name(GesturePhase phase);
const char* swipe_direction_name(SwipeDirection direction);

// A distance: micrometres on the panel where its size is known, else logical pixels.
struct GestureDistance {
  std::int32_t um = 0;
  std::int32_t px = 0;
};

// The panel the touches land on: its logical image in pixels, and the size
// the display reports in millimetres for its scan-out (DRM's mmWidth and
// mmHeight: the panel unturned), 0 where unknown.
struct GesturePanel {
  std::int32_t logical_width = 0, logical_height = 0;
  std::int32_t width_mm = 0, height_mm = 0;
  Rotation rotation = Rotation::none;  // the display's: a turned panel's mm swap sides
};

struct GestureDesc {
  GesturePanel panel;
  GestureDistance tap_slop{4000, 16};          // a tap, a long press move less than this from the down point
  GestureDistance double_tap_slop{10000, 40};  // the second tap this near the first
  GestureDistance drag_slop{4000, 16};         // a drag begins past this
  GestureDistance swipe_min_distance{12000, 48};
  GestureDistance swipe_min_speed{120000, 480};  // per second, over the whole drag
  GestureDistance pinch_slop{6000, 24};          // the distance between the contacts changes by this
  std::int32_t rotate_slop_millidegrees = 10'000;
  std::int64_t long_press_ns = 500'000'000;
  std::int64_t double_tap_ns = 300'000'000;  // 0: no double taps, a tap is reported at its release
  std::int64_t swipe_max_ns = 400'000'000;   // a swipe's drag lasts at most this
};

// The thresholds in Q24.8 logical pixels, as the recognisers compare them.
struct GestureThresholds {
  std::int64_t tap_slop = 0, double_tap_slop = 0, drag_slop = 0, swipe_min_distance = 0;
  std::int64_t swipe_min_speed = 0;  // Q24.8 pixels a second
  std::int64_t pinch_slop = 0;
  std::int32_t rotate_slop_millidegrees = 0;
  std::int64_t long_press_ns = 0, double_tap_ns = 0, swipe_max_ns = 0;
  bool millimetres = false;  // whether the panel's size gave them
};

// invalid_argument naming the field for a negative distance or time, or a
// panel without a logical size where millimetres are given.
Result<GestureThresholds> resolve_gesture_thresholds(const GestureDesc& desc);

}  // namespace facet::input

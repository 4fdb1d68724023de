// The desktop window's mouse as a touch screen: the left button is a finger
// (slot 0) that goes down, moves and comes up where the pointer is, and with
// Ctrl held a second finger (slot 1) mirrors it about the centre of the image,
// so that dragging pinches (towards or away from the centre) or rotates
// (around it), the two gestures a single pointer cannot make. Ctrl pressed
// during a drag puts the second finger down, released lifts it; the window
// losing the pointer's focus cancels both (touch_cancel), as a device that went
// away would.
//
// Window pixels become the display's logical pixels as a touch foil's points
// do (touch_transform.h): the centre of the window pixel, divided by the
// integer scale, is a point on the turned scan-out image, which
// logical_point() (runtime/backend/rotation.h) turns back onto the logical
// image; the result is clamped to it, in Q24.8 (input_event.h). Plain state
// and arithmetic, no SDL: the display feeds it SDL's mouse events.
#pragma once

#include <array>
#include <cstdint>

#include "runtime/backend/rotation.h"
#include "runtime/input/input_event.h"

namespace facet::window {

struct PointerGeometry {
  Rotation rotation = Rotation::none;
  std::int32_t width = 0, height = 0;  // the logical image
  std::int32_t scale = 1;              // window pixels per scan-out pixel
};

// What one mouse or modifier change makes: at most one event per finger.
struct PointerEvents {
  std::array<input::InputEvent, 2> events{};
  std::int32_t count = 0;
};

class WindowPointer {
 public:
  explicit WindowPointer(const PointerGeometry& geometry) : geometry_(geometry) {}

  // The logical point, Q24.8 and clamped, of window pixel (x, y).
  input::InputEvent touch_at(std::int32_t x, std::int32_t y) const;

  // The left button went down at window pixel (x, y), with Ctrl held or not.
  PointerEvents press(std::int32_t x, std::int32_t y, bool ctrl);
  // The pointer moved to (x, y); nothing while the button is up.
  PointerEvents move(std::int32_t x, std::int32_t y);
  // The left button came up at (x, y).
  PointerEvents release(std::int32_t x, std::int32_t y);
  // Ctrl was pressed or released: the second finger goes down or up mid-drag.
  PointerEvents ctrl_changed(bool ctrl);
  // The window lost the pointer's or the keyboard's focus with the button down.
  PointerEvents cancel();

  bool down() const { return down_; }

 private:
  input::InputEvent mirrored(const input::InputEvent& touch) const;
  static void add(PointerEvents& out, input::InputEvent event, input::EventKind kind, std::int8_t slot);

  PointerGeometry geometry_;
  bool down_ = false;
  bool second_ = false;
  input::InputEvent last_{};  // slot 0's latest point while down
};

}  // namespace facet::window

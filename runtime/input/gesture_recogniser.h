// GestureRecogniser: the gestures of the touch events the frame pops, on the
// frame thread (never on a reader thread: the producers only queue). It keeps
// the contacts that are down (touch_contacts.h) and hands them to the small
// recognisers: one contact to TapRecogniser (tap, double tap, long press) and
// DragRecogniser (drag, swipe), two to TwoFingerRecogniser (pinch, rotate).
// A second contact ends the single-contact gestures (a drag is cancelled);
// after a two-finger gesture the contact left down starts nothing until every
// contact is up. touch_cancel ends what its contact was part of, cancelled,
// and the contact is gone: nothing stays down.
//
// Time comes only from the events' timestamps and from advance(now), which
// the frame loop calls once a frame with its clock: deadlines (a long press,
// the end of a double-tap window) are next_deadline(), which the loop's wait
// takes as a deadline so that it wakes for them. Allocates nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>

#include "runtime/core/error.h"
#include "runtime/input/drag_recogniser.h"
#include "runtime/input/gesture.h"
#include "runtime/input/gesture_list.h"
#include "runtime/input/input_event.h"
#include "runtime/input/tap_recogniser.h"
#include "runtime/input/touch_contacts.h"
#include "runtime/input/two_finger_recogniser.h"

namespace facet::input {

class GestureRecogniser {
 public:
  // resolve_gesture_thresholds' error for a bad description.
  static Result<GestureRecogniser> create(const GestureDesc& desc);

  // One event, in the order popped; only touch events are read. Deadlines
  // due by the event's time are reported first.
  void feed(const InputEvent& event, GestureList& out);
  // The deadlines at or before now.
  void advance(std::int64_t now_ns, GestureList& out);
  // Every contact up, what they were part of cancelled (a device gone, the app
  // losing the screen).
  void cancel_all(std::int64_t time_ns, GestureList& out);
  // The earliest deadline still to come; nullopt: none.
  std::optional<std::int64_t> next_deadline() const { return taps_.next_deadline(); }

  std::size_t contacts_down() const { return contacts_.count(); }
  const GestureThresholds& thresholds() const { return thresholds_; }

 private:
  enum class Mode : std::uint8_t { none = 0, single, two, spent };
  explicit GestureRecogniser(const GestureThresholds& t) : thresholds_(t), taps_(t), drags_(t), pairs_(t) {}
  GestureSink sink(GestureList& out) const { return {out, contacts_.source(), contacts_.device()}; }
  void press(const InputEvent& event, GestureList& out);
  void move(const InputEvent& event, GestureSink& sink);
  void release(const InputEvent& event, GestureSink& sink);

  GestureThresholds thresholds_;
  TouchContacts contacts_;
  TapRecogniser taps_;
  DragRecogniser drags_;
  TwoFingerRecogniser pairs_;
  Mode mode_ = Mode::none;
  std::size_t first_ = 0, second_ = 0;  // the contacts of the single or two-finger gesture
};

}  // namespace facet::input

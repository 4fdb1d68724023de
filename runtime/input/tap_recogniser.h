// TapRecogniser: tap, double tap and long press, of a single contact that
// stays within tap_slop of where it went down.
// - long press: the contact is still down long_press_ns after it went down;
//   began at that deadline, ended at the release (cancelled by touch_cancel);
// - tap: released before that; reported when the double-tap window
//   (double_tap_ns after the release) closes without a second tap, or at once
//   when double taps are off (double_tap_ns 0) or another touch begins far away;
// - double tap: a second tap that goes down within the window and within
//   double_tap_slop of the first; reported at its release, with no tap.
// Its deadlines (the long press, the end of the window) are next_deadline();
// expire() reports what is due, stamped with the deadline's time.
#pragma once

#include <cstdint>
#include <optional>

#include "runtime/input/gesture.h"
#include "runtime/input/gesture_list.h"
#include "runtime/input/touch_contacts.h"

namespace facet::input {

class TapRecogniser {
 public:
  explicit TapRecogniser(const GestureThresholds& thresholds) : t_(thresholds) {}

  void down(const Contact& contact, GestureSink& sink);
  void move(const Contact& contact, GestureSink& sink);
  void up(const Contact& contact, GestureSink& sink);
  // The contact ended without a release, or another gesture took it (a
  // second contact): no tap, a long press cancelled.
  void abandon(std::int64_t time_ns, GestureSink& sink);
  // Reports the deadlines at or before now.
  void expire(std::int64_t now_ns, GestureSink& sink);
  std::optional<std::int64_t> next_deadline() const;

 private:
  struct Press {
    Point start;
    std::int64_t start_ns = 0;
    bool second = false;      // it may be a double tap's second
    bool long_press = false;  // the long press was reported
  };
  struct Released {
    Point at;
    std::int64_t up_ns = 0;
  };
  void report_pending_tap(GestureSink& sink);
  void lose_press(GestureSink& sink);

  GestureThresholds t_;
  std::optional<Press> press_;
  std::optional<Released> pending_tap_;  // a tap waiting for the window to close
};

}  // namespace facet::input

// TwoFingerRecogniser: pinch and rotate, of the first two contacts down.
// - pinch: began when the distance between them differs from the distance
//   when the second went down by more than pinch_slop; scale = distance /
//   that distance (Q16.16);
// - rotate: began when the line between them has turned by more than
//   rotate_slop_millidegrees; angle = the turn since the start, summed move
//   by move, so it goes past a half turn.
// Both changed at every move after, ended when either contact lifts,
// cancelled by touch_cancel; x, y are the contacts' midpoint.
#pragma once

#include <cstdint>

#include "runtime/input/gesture.h"
#include "runtime/input/gesture_list.h"
#include "runtime/input/touch_contacts.h"

namespace facet::input {

class TwoFingerRecogniser {
 public:
  explicit TwoFingerRecogniser(const GestureThresholds& thresholds) : t_(thresholds) {}

  void begin(const Contact& a, const Contact& b);
  void move(const Contact& a, const Contact& b, std::int64_t time_ns, GestureSink& sink);
  // ended or cancelled, of whatever has begun.
  void end(GesturePhase phase, std::int64_t time_ns, GestureSink& sink);
  bool active() const { return active_; }

 private:
  Gesture report(GestureKind kind, GesturePhase phase, std::int64_t time_ns) const;
  void move_pinch(std::int64_t time_ns, GestureSink& sink);
  void move_rotate(std::int32_t direction, std::int64_t time_ns, GestureSink& sink);

  GestureThresholds t_;
  bool active_ = false;
  bool pinching_ = false, rotating_ = false;
  std::int64_t start_distance_ = 1, distance_ = 1;  // Q24.8; at least 1
  std::int32_t direction_ = 0;                      // the line's, at the last move
  std::int64_t turn_ = 0;                           // millidegrees since the start
  Point midpoint_;
};

}  // namespace facet::input

// DragRecogniser: drag and swipe, of a single contact.
// - drag: began when the contact is first more than drag_slop from where it
//   went down, changed at each move after, ended at the release, cancelled by
//   touch_cancel or a second contact; x, y where the contact is, dx, dy since
//   it went down;
// - swipe: a drag that ends at least swipe_min_distance from its start, at
//   least swipe_min_speed fast over the whole drag and within swipe_max_ns;
//   its direction is the larger of |dx| and |dy| (x on a tie), its speed in
//   logical pixels a second. Reported after the drag's end.
#pragma once

#include <cstdint>

#include "runtime/input/gesture.h"
#include "runtime/input/gesture_list.h"
#include "runtime/input/touch_contacts.h"

namespace facet::input {

class DragRecogniser {
 public:
  explicit DragRecogniser(const GestureThresholds& thresholds) : t_(thresholds) {}

  void down(const Contact& contact);
  // True when this move began the drag or changed it.
  bool move(const Contact& contact, GestureSink& sink);
  void up(const Contact& contact, GestureSink& sink);
  void abandon(std::int64_t time_ns, GestureSink& sink);
  bool dragging() const { return tracking_ && began_; }

 private:
  Gesture report(GesturePhase phase, const Contact& contact) const;
  void report_swipe(const Contact& contact, GestureSink& sink) const;

  GestureThresholds t_;
  bool tracking_ = false;
  bool began_ = false;
  Contact last_;  // the contact as last seen
};

}  // namespace facet::input

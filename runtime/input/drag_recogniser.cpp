#include "runtime/input/drag_recogniser.h"

#include <cstdlib>
#include <limits>

namespace facet::input {

void DragRecogniser::down(const Contact& contact) {
  tracking_ = true;
  began_ = false;
  last_ = contact;
}

Gesture DragRecogniser::report(GesturePhase phase, const Contact& contact) const {
  Gesture g;
  g.kind = GestureKind::drag;
  g.phase = phase;
  g.time_ns = contact.at_ns;
  g.x = contact.at.x;
  g.y = contact.at.y;
  g.dx = contact.at.x - contact.start.x;
  g.dy = contact.at.y - contact.start.y;
  return g;
}

bool DragRecogniser::move(const Contact& contact, GestureSink& sink) {
  if (!tracking_) return false;
  last_ = contact;
  if (!began_) {
    const std::uint64_t slop = std::uint64_t(t_.drag_slop);
    if (distance_squared(contact.start, contact.at) <= slop * slop) return false;
    began_ = true;
    sink.report(report(GesturePhase::began, contact));
    return true;
  }
  sink.report(report(GesturePhase::changed, contact));
  return true;
}

// speed = distance / duration, both over the whole drag; integer, in Q24.8
// pixels a second, then whole pixels for the report.
void DragRecogniser::report_swipe(const Contact& contact, GestureSink& sink) const {
  const std::int64_t duration_ns = contact.at_ns - contact.start_ns;
  if (duration_ns <= 0 || duration_ns > t_.swipe_max_ns) return;
  const std::int64_t length = distance(contact.start, contact.at);
  if (length < t_.swipe_min_distance) return;
  // length < 2^33 and a second's 2^30 ns: the product fits.
  const std::int64_t speed = length * 1'000'000'000 / duration_ns;
  if (speed < t_.swipe_min_speed) return;
  Gesture g = report(GesturePhase::ended, contact);
  g.kind = GestureKind::swipe;
  if (std::llabs(g.dx) >= std::llabs(g.dy)) g.direction = g.dx < 0 ? SwipeDirection::left : SwipeDirection::right;
  else g.direction = g.dy < 0 ? SwipeDirection::up : SwipeDirection::down;
  const std::int64_t pixels = speed / touch_subpixels;
  g.speed = pixels > std::numeric_limits<std::int32_t>::max() ? std::numeric_limits<std::int32_t>::max()
                                                              : std::int32_t(pixels);
  sink.report(g);
}

void DragRecogniser::up(const Contact& contact, GestureSink& sink) {
  if (!tracking_) return;
  tracking_ = false;
  if (!began_) return;
  sink.report(report(GesturePhase::ended, contact));
  report_swipe(contact, sink);
}

void DragRecogniser::abandon(std::int64_t time_ns, GestureSink& sink) {
  if (!tracking_) return;
  tracking_ = false;
  if (!began_) return;
  Gesture g = report(GesturePhase::cancelled, last_);
  g.time_ns = time_ns;
  sink.report(g);
}

}  // namespace facet::input

#include "runtime/input/two_finger_recogniser.h"

#include <algorithm>
#include <cstdlib>
#include <limits>

namespace facet::input {
namespace {

Point midpoint(const Contact& a, const Contact& b) {
  return {std::int32_t((std::int64_t(a.at.x) + b.at.x) / 2), std::int32_t((std::int64_t(a.at.y) + b.at.y) / 2)};
}

std::int32_t saturated(std::int64_t value) {
  return std::int32_t(std::clamp<std::int64_t>(value, std::numeric_limits<std::int32_t>::min(),
                                               std::numeric_limits<std::int32_t>::max()));
}

}  // namespace

void TwoFingerRecogniser::begin(const Contact& a, const Contact& b) {
  active_ = true;
  pinching_ = rotating_ = false;
  start_distance_ = distance_ = std::max<std::int64_t>(distance(a.at, b.at), 1);
  direction_ = direction_millidegrees(a.at, b.at);
  turn_ = 0;
  midpoint_ = midpoint(a, b);
}

Gesture TwoFingerRecogniser::report(GestureKind kind, GesturePhase phase, std::int64_t time_ns) const {
  Gesture g;
  g.kind = kind;
  g.phase = phase;
  g.time_ns = time_ns;
  g.x = midpoint_.x;
  g.y = midpoint_.y;
  g.scale = saturated(distance_ * scale_one / start_distance_);
  g.angle = saturated(turn_);
  return g;
}

void TwoFingerRecogniser::move_pinch(std::int64_t time_ns, GestureSink& sink) {
  if (!pinching_) {
    if (std::llabs(distance_ - start_distance_) <= t_.pinch_slop) return;
    pinching_ = true;
    sink.report(report(GestureKind::pinch, GesturePhase::began, time_ns));
    return;
  }
  sink.report(report(GestureKind::pinch, GesturePhase::changed, time_ns));
}

void TwoFingerRecogniser::move_rotate(std::int32_t direction, std::int64_t time_ns, GestureSink& sink) {
  turn_ += turn_millidegrees(direction_, direction);
  direction_ = direction;
  if (!rotating_) {
    if (std::llabs(turn_) <= t_.rotate_slop_millidegrees) return;
    rotating_ = true;
    sink.report(report(GestureKind::rotate, GesturePhase::began, time_ns));
    return;
  }
  sink.report(report(GestureKind::rotate, GesturePhase::changed, time_ns));
}

void TwoFingerRecogniser::move(const Contact& a, const Contact& b, std::int64_t time_ns, GestureSink& sink) {
  if (!active_) return;
  distance_ = std::max<std::int64_t>(distance(a.at, b.at), 1);
  midpoint_ = midpoint(a, b);
  move_pinch(time_ns, sink);
  // Coincident contacts have no line to turn.
  if (a.at.x != b.at.x || a.at.y != b.at.y) move_rotate(direction_millidegrees(a.at, b.at), time_ns, sink);
}

void TwoFingerRecogniser::end(GesturePhase phase, std::int64_t time_ns, GestureSink& sink) {
  if (!active_) return;
  active_ = false;
  if (pinching_) sink.report(report(GestureKind::pinch, phase, time_ns));
  if (rotating_) sink.report(report(GestureKind::rotate, phase, time_ns));
  pinching_ = rotating_ = false;
}

}  // namespace facet::input

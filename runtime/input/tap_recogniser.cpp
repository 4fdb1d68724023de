#include "runtime/input/tap_recogniser.h"

#include <algorithm>

namespace facet::input {
namespace {

bool within(Point a, Point b, std::int64_t slop) {
  return distance_squared(a, b) <= std::uint64_t(slop) * std::uint64_t(slop);
}

Gesture gesture(GestureKind kind, GesturePhase phase, std::int64_t time_ns, Point at) {
  Gesture g;
  g.kind = kind;
  g.phase = phase;
  g.time_ns = time_ns;
  g.x = at.x;
  g.y = at.y;
  return g;
}

}  // namespace

void TapRecogniser::report_pending_tap(GestureSink& sink) {
  if (!pending_tap_) return;
  sink.report(gesture(GestureKind::tap, GesturePhase::ended, pending_tap_->up_ns, pending_tap_->at));
  pending_tap_.reset();
}

void TapRecogniser::down(const Contact& contact, GestureSink& sink) {
  const bool second = pending_tap_ && contact.start_ns - pending_tap_->up_ns <= t_.double_tap_ns &&
                      within(contact.start, pending_tap_->at, t_.double_tap_slop);
  if (!second) report_pending_tap(sink);
  press_ = Press{contact.start, contact.start_ns, second, false};
}

// A press that moved or was taken is no tap; the first tap of a double it
// might have been is a tap after all.
void TapRecogniser::lose_press(GestureSink& sink) {
  if (press_ && press_->second) report_pending_tap(sink);
  press_.reset();
}

void TapRecogniser::move(const Contact& contact, GestureSink& sink) {
  if (!press_ || press_->long_press) return;
  if (!within(contact.at, press_->start, t_.tap_slop)) lose_press(sink);
}

void TapRecogniser::up(const Contact& contact, GestureSink& sink) {
  if (!press_) return;
  const Press press = *press_;
  press_.reset();
  if (press.long_press) {
    sink.report(gesture(GestureKind::long_press, GesturePhase::ended, contact.at_ns, contact.at));
    return;
  }
  if (press.second) {
    pending_tap_.reset();
    sink.report(gesture(GestureKind::double_tap, GesturePhase::ended, contact.at_ns, contact.at));
    return;
  }
  pending_tap_ = Released{contact.at, contact.at_ns};
  if (t_.double_tap_ns == 0) report_pending_tap(sink);
}

void TapRecogniser::abandon(std::int64_t time_ns, GestureSink& sink) {
  if (press_ && press_->long_press)
    sink.report(gesture(GestureKind::long_press, GesturePhase::cancelled, time_ns, press_->start));
  lose_press(sink);
}

void TapRecogniser::expire(std::int64_t now_ns, GestureSink& sink) {
  if (pending_tap_ && now_ns - pending_tap_->up_ns >= t_.double_tap_ns && !(press_ && press_->second))
    report_pending_tap(sink);
  if (press_ && !press_->long_press && now_ns - press_->start_ns >= t_.long_press_ns) {
    // A long press is no double tap's second: the first is a tap.
    if (press_->second) report_pending_tap(sink);
    press_->second = false;
    press_->long_press = true;
    sink.report(
        gesture(GestureKind::long_press, GesturePhase::began, press_->start_ns + t_.long_press_ns, press_->start));
  }
}

std::optional<std::int64_t> TapRecogniser::next_deadline() const {
  std::optional<std::int64_t> deadline;
  if (pending_tap_ && !(press_ && press_->second)) deadline = pending_tap_->up_ns + t_.double_tap_ns;
  if (press_ && !press_->long_press) {
    const std::int64_t long_press = press_->start_ns + t_.long_press_ns;
    deadline = deadline ? std::min(*deadline, long_press) : long_press;
  }
  return deadline;
}

}  // namespace facet::input

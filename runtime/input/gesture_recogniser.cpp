#include "runtime/input/gesture_recogniser.h"

namespace facet::input {

Result<GestureRecogniser> GestureRecogniser::create(const GestureDesc& desc) {
  const Result<GestureThresholds> thresholds = resolve_gesture_thresholds(desc);
  if (!thresholds) return thresholds.error();
  return GestureRecogniser(*thresholds);
}

void GestureRecogniser::advance(std::int64_t now_ns, GestureList& out) {
  GestureSink to = sink(out);
  taps_.expire(now_ns, to);
}

void GestureRecogniser::feed(const InputEvent& event, GestureList& out) {
  if (event.kind != EventKind::touch_down && event.kind != EventKind::touch_move && event.kind != EventKind::touch_up &&
      event.kind != EventKind::touch_cancel)
    return;
  advance(event.time_ns, out);
  if (event.kind == EventKind::touch_down) {
    press(event, out);
    return;
  }
  GestureSink to = sink(out);
  if (event.kind == EventKind::touch_move) move(event, to);
  else release(event, to);
}

void GestureRecogniser::press(const InputEvent& event, GestureList& out) {
  const std::optional<std::size_t> id = contacts_.press(event);
  if (!id) return;
  GestureSink to = sink(out);  // after press(): the first contact names the surface
  if (mode_ == Mode::none) {
    mode_ = Mode::single;
    first_ = *id;
    taps_.down(contacts_[*id], to);
    drags_.down(contacts_[*id]);
  } else if (mode_ == Mode::single) {
    // A second finger: the single-contact gestures give way to the pair's.
    taps_.abandon(event.time_ns, to);
    drags_.abandon(event.time_ns, to);
    mode_ = Mode::two;
    second_ = *id;
    pairs_.begin(contacts_[first_], contacts_[second_]);
  }
}

void GestureRecogniser::move(const InputEvent& event, GestureSink& sink) {
  const std::optional<std::size_t> id = contacts_.find(event);
  if (!id) return;
  contacts_.move(*id, event);
  if (mode_ == Mode::single && *id == first_) {
    taps_.move(contacts_[*id], sink);
    if (drags_.move(contacts_[*id], sink)) taps_.abandon(event.time_ns, sink);
  } else if (mode_ == Mode::two && (*id == first_ || *id == second_)) {
    pairs_.move(contacts_[first_], contacts_[second_], event.time_ns, sink);
  }
}

void GestureRecogniser::release(const InputEvent& event, GestureSink& sink) {
  const std::optional<std::size_t> id = contacts_.find(event);
  if (!id) return;
  const bool cancelled = event.kind == EventKind::touch_cancel;
  if (!cancelled) contacts_.move(*id, event);
  if (mode_ == Mode::single && *id == first_) {
    if (cancelled) {
      taps_.abandon(event.time_ns, sink);
      drags_.abandon(event.time_ns, sink);
    } else {
      taps_.up(contacts_[*id], sink);
      drags_.up(contacts_[*id], sink);
    }
    mode_ = Mode::spent;
  } else if (mode_ == Mode::two && (*id == first_ || *id == second_)) {
    pairs_.end(cancelled ? GesturePhase::cancelled : GesturePhase::ended, event.time_ns, sink);
    mode_ = Mode::spent;
  }
  contacts_.release(*id);
  if (contacts_.count() == 0) mode_ = Mode::none;
}

void GestureRecogniser::cancel_all(std::int64_t time_ns, GestureList& out) {
  GestureSink to = sink(out);
  taps_.abandon(time_ns, to);
  drags_.abandon(time_ns, to);
  pairs_.end(GesturePhase::cancelled, time_ns, to);
  contacts_.release_all();
  mode_ = Mode::none;
}

}  // namespace facet::input

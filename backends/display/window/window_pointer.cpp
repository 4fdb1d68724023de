#include "backends/display/window/window_pointer.h"

#include <algorithm>
#include <cmath>

namespace facet::window {
namespace {

using input::EventKind;
using input::InputEvent;
using input::touch_subpixels;

// A logical coordinate in Q24.8, inside [0, side) as TouchTransform clamps.
std::int32_t to_subpixels(float value, std::int32_t side) {
  const auto q = std::int32_t(std::lround(double(value) * touch_subpixels));
  return std::clamp(q, 0, side * touch_subpixels - 1);
}

}  // namespace

InputEvent WindowPointer::touch_at(std::int32_t x, std::int32_t y) const {
  const float scale = float(geometry_.scale);
  const PixelPoint output{(float(x) + 0.5f) / scale, (float(y) + 0.5f) / scale};
  const PixelPoint logical = logical_point(geometry_.rotation, geometry_.width, geometry_.height, output);
  InputEvent event;
  event.source = input::SourceKind::window;
  event.x = to_subpixels(logical.x, geometry_.width);
  event.y = to_subpixels(logical.y, geometry_.height);
  return event;
}

// About the image's centre: a pixel's centre c goes to the centre of the
// pixel opposite, side - c.
InputEvent WindowPointer::mirrored(const InputEvent& touch) const {
  InputEvent event = touch;
  event.x = std::clamp(geometry_.width * touch_subpixels - touch.x, 0, geometry_.width * touch_subpixels - 1);
  event.y = std::clamp(geometry_.height * touch_subpixels - touch.y, 0, geometry_.height * touch_subpixels - 1);
  return event;
}

void WindowPointer::add(PointerEvents& out, InputEvent event, EventKind kind, std::int8_t slot) {
  event.kind = kind;
  event.slot = slot;
  out.events[std::size_t(out.count++)] = event;
}

PointerEvents WindowPointer::press(std::int32_t x, std::int32_t y, bool ctrl) {
  PointerEvents out;
  if (down_) return out;
  down_ = true;
  last_ = touch_at(x, y);
  add(out, last_, EventKind::touch_down, 0);
  if (ctrl) {
    second_ = true;
    add(out, mirrored(last_), EventKind::touch_down, 1);
  }
  return out;
}

PointerEvents WindowPointer::move(std::int32_t x, std::int32_t y) {
  PointerEvents out;
  if (!down_) return out;
  const InputEvent now = touch_at(x, y);
  if (now.x == last_.x && now.y == last_.y) return out;  // within one logical pixel's scaled block
  last_ = now;
  add(out, last_, EventKind::touch_move, 0);
  if (second_) add(out, mirrored(last_), EventKind::touch_move, 1);
  return out;
}

PointerEvents WindowPointer::release(std::int32_t x, std::int32_t y) {
  PointerEvents out;
  if (!down_) return out;
  last_ = touch_at(x, y);
  add(out, last_, EventKind::touch_up, 0);
  if (second_) add(out, mirrored(last_), EventKind::touch_up, 1);
  down_ = second_ = false;
  return out;
}

PointerEvents WindowPointer::ctrl_changed(bool ctrl) {
  PointerEvents out;
  if (!down_ || ctrl == second_) return out;
  second_ = ctrl;
  add(out, mirrored(last_), ctrl ? EventKind::touch_down : EventKind::touch_up, 1);
  return out;
}

PointerEvents WindowPointer::cancel() {
  PointerEvents out;
  if (!down_) return out;
  add(out, last_, EventKind::touch_cancel, 0);
  if (second_) add(out, mirrored(last_), EventKind::touch_cancel, 1);
  down_ = second_ = false;
  return out;
}

}  // namespace facet::window

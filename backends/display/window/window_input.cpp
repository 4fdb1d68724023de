#include "backends/display/window/window_input.h"

#include "backends/display/window/window_keys.h"

namespace facet::window {
namespace {

using input::EventKind;
using input::InputEvent;

bool is_ctrl(SDL_Scancode scancode) { return scancode == SDL_SCANCODE_LCTRL || scancode == SDL_SCANCODE_RCTRL; }

bool ends_touch(EventKind kind) { return kind == EventKind::touch_up || kind == EventKind::touch_cancel; }

}  // namespace

WindowEventResult WindowInput::handle(const SDL_Event& event, std::int64_t time_ns) {
  push_held_back();
  switch (event.type) {
    case SDL_QUIT: return WindowEventResult::close;
    case SDL_MOUSEBUTTONDOWN:
      if (ours(event.button.windowID) && event.button.button == SDL_BUTTON_LEFT)
        push_touches(pointer_.press(event.button.x, event.button.y, ctrl_), time_ns);
      break;
    case SDL_MOUSEBUTTONUP:
      if (ours(event.button.windowID) && event.button.button == SDL_BUTTON_LEFT)
        push_touches(pointer_.release(event.button.x, event.button.y), time_ns);
      break;
    case SDL_MOUSEMOTION:
      if (ours(event.motion.windowID)) push_touches(pointer_.move(event.motion.x, event.motion.y), time_ns);
      break;
    case SDL_KEYDOWN:
    case SDL_KEYUP:
      if (ours(event.key.windowID)) handle_key(event.key, time_ns);
      break;
    case SDL_WINDOWEVENT:
      if (!ours(event.window.windowID)) break;
      if (event.window.event == SDL_WINDOWEVENT_CLOSE) return WindowEventResult::close;
      handle_window(event.window, time_ns);
      break;
    default: break;
  }
  return WindowEventResult::handled;
}

void WindowInput::handle_key(const SDL_KeyboardEvent& key, std::int64_t time_ns) {
  if (is_ctrl(key.keysym.scancode) && !key.repeat) {
    ctrl_ = key.state == SDL_PRESSED;
    push_touches(pointer_.ctrl_changed(ctrl_), time_ns);
  }
  const std::uint16_t code = evdev_key_for(key.keysym.scancode);
  if (code == 0) return;
  InputEvent event;
  event.time_ns = time_ns;
  event.kind = EventKind::key;
  event.source = input::SourceKind::window;
  event.code = code;
  event.value = key.state == SDL_PRESSED ? (key.repeat ? 2 : 1) : 0;
  if (desc_.actions) desc_.actions->apply(event);
  push(event);
}

// Focus gone with the button down: SDL sees no button-up from another
// window, so the contact would stay down.
void WindowInput::handle_window(const SDL_WindowEvent& window, std::int64_t time_ns) {
  if (window.event == SDL_WINDOWEVENT_FOCUS_LOST) {
    ctrl_ = false;
    push_touches(pointer_.cancel(), time_ns);
  }
}

void WindowInput::push_touches(const PointerEvents& touches, std::int64_t time_ns) {
  for (std::int32_t i = 0; i < touches.count; ++i) {
    InputEvent event = touches.events[std::size_t(i)];
    event.time_ns = time_ns;
    push(event);
  }
}

void WindowInput::push(InputEvent event) {
  if (!desc_.queue) return;
  if (held_count_ > 0 && !push_held_back()) {
    if (ends_touch(event.kind) && held_count_ < std::int32_t(held_.size())) held_[std::size_t(held_count_++)] = event;
    return;  // the queue is still full: the event would be refused anyway
  }
  if (!desc_.queue->push(event) && ends_touch(event.kind) && held_count_ < std::int32_t(held_.size()))
    held_[std::size_t(held_count_++)] = event;
}

bool WindowInput::push_held_back() {
  std::int32_t pushed = 0;
  while (pushed < held_count_ && desc_.queue->push(held_[std::size_t(pushed)])) ++pushed;
  for (std::int32_t i = pushed; i < held_count_; ++i) held_[std::size_t(i - pushed)] = held_[std::size_t(i)];
  held_count_ -= pushed;
  return held_count_ == 0;
}

}  // namespace facet::window

// The desktop window's events into the frame thread's InputQueue, in the same
// form as a board's devices give them (input_event.h, SourceKind::window,
// device 0): the mouse as touches (window_pointer.h), keys as evdev codes
// (window_keys.h; value 1 pressed, 0 released, 2 autorepeat) with the action
// the ActionMap binds to the code, where one was given. A close request (the
// window's close button, SDL_QUIT) is reported to the caller, which turns it
// into the loop's quit.
//
// A refused touch_up or touch_cancel (the queue full) is kept and pushed
// before anything else at the next event, as input_queue.h asks of a producer,
// so that no finger stays down.
#pragma once

#include <SDL2/SDL_events.h>

#include <array>
#include <cstdint>

#include "backends/display/window/window_pointer.h"
#include "runtime/input/action_map.h"
#include "runtime/input/input_queue.h"

namespace facet::window {

struct WindowInputDesc {
  PointerGeometry geometry;
  input::InputQueue* queue = nullptr;         // null: events are read and dropped
  const input::ActionMap* actions = nullptr;  // null: key events carry no action
  std::uint32_t window_id = 0;                // SDL_GetWindowID: events of other windows are not this one's
};

enum class WindowEventResult : std::uint8_t { handled = 0, close };

class WindowInput {
 public:
  explicit WindowInput(const WindowInputDesc& desc) : desc_(desc), pointer_(desc.geometry) {}

  // One SDL event, stamped `time_ns` (CLOCK_MONOTONIC, as input_event.h
  // asks; SDL's own stamps count milliseconds from SDL_Init).
  WindowEventResult handle(const SDL_Event& event, std::int64_t time_ns);

  std::int32_t held_back() const { return held_count_; }  // refused ups waiting to be pushed

 private:
  void handle_key(const SDL_KeyboardEvent& key, std::int64_t time_ns);
  void handle_window(const SDL_WindowEvent& window, std::int64_t time_ns);
  void push_touches(const PointerEvents& touches, std::int64_t time_ns);
  void push(input::InputEvent event);
  bool push_held_back();
  bool ours(std::uint32_t window_id) const { return desc_.window_id == 0 || window_id == desc_.window_id; }

  WindowInputDesc desc_;
  WindowPointer pointer_;
  bool ctrl_ = false;
  std::array<input::InputEvent, 4> held_{};  // refused touch ends, oldest first
  std::int32_t held_count_ = 0;
};

}  // namespace facet::window

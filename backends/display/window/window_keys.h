// The desktop window's keys as the evdev key codes a board's keys have
// (linux/input-event-codes.h), so that the configuration's input.keys
// (KEY_ENTER=select, ...) bind a desktop keyboard as they bind the board's
// buttons. The map goes by SDL scancode, the key's place on a USB HID keyboard,
// which is what an evdev KEY_* code names too: a layout (AZERTY, Dvorak) moves
// letters, not codes. The D-pad and the usual buttons (arrows, Enter, Escape,
// Space, Backspace, Tab), letters, digits, F1..F12, the modifiers and the
// navigation block are mapped; other keys give 0 and are not reported.
#pragma once

#include <SDL2/SDL_scancode.h>

#include <cstdint>

namespace facet::window {

// The evdev KEY_* code of an SDL scancode; 0 for one facet does not map.
std::uint16_t evdev_key_for(SDL_Scancode scancode);

}  // namespace facet::window

// The configuration's input.keys (evdev key names to action names: KEY_ENTER
// = select) bound in an ActionMap, the names turned into codes by libevdev's
// own table (libevdev_event_code_from_name), so every name the kernel's
// input-event-codes.h has is accepted, BTN_* included.
#pragma once

#include <map>
#include <string>

#include "runtime/core/error.h"
#include "runtime/input/action_map.h"

namespace facet::evdev {

// Interns each action and binds its key. invalid_argument naming the key for
// a name that is not an EV_KEY code; ActionMap's errors otherwise. Nothing is
// bound past the first error.
Status bind_key_names(const std::map<std::string, std::string>& keys, input::ActionMap& actions);

}  // namespace facet::evdev

// ActionMap: the application's actions by name ("next", "select", "back") and
// the key codes bound to them. The configuration names them: input.keys binds
// evdev key names (KEY_ENTER=select; backends/input turns the names into codes
// with libevdev), gpio.lines gives a line's action by name, and the desktop
// window maps its keys to evdev codes first. The frame reads event.action and
// never a device's own codes, so a board's buttons and a desktop keyboard drive
// the same app. Set up before the loop runs; lookups allocate nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/core/error.h"
#include "runtime/input/input_event.h"

namespace facet::input {

class ActionMap {
 public:
  static constexpr std::size_t max_actions = 64;
  static constexpr std::size_t max_key_bindings = 256;

  // The index of the action called `name`, added when new. invalid_argument for
  // an empty name, pool_full past max_actions.
  Result<std::int16_t> intern(std::string_view name);
  std::optional<std::int16_t> find(std::string_view name) const;
  // The name of an action index intern() returned; empty for any other.
  std::string_view name(std::int16_t action) const;
  std::size_t size() const { return names_.size(); }

  // Key `code` (an evdev KEY_* or BTN_* code) triggers `action`; a code bound
  // again takes the new action. invalid_handle for an action intern() did not
  // return, pool_full past max_key_bindings.
  Status bind_key(std::uint16_t code, std::int16_t action);
  std::int16_t action_for_key(std::uint16_t code) const;  // no_action when unbound

  // A key event whose producer gave no action gets its code's.
  void apply(InputEvent& event) const;

 private:
  struct KeyBinding {
    std::uint16_t code;
    std::int16_t action;
  };
  std::vector<std::string> names_;
  std::vector<KeyBinding> keys_;
};

}  // namespace facet::input

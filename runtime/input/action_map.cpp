#include "runtime/input/action_map.h"

namespace facet::input {

Result<std::int16_t> ActionMap::intern(std::string_view name) {
  if (name.empty()) return Error{ErrorCode::invalid_argument, "an action needs a name"};
  if (auto found = find(name)) return *found;
  if (names_.size() == max_actions)
    return Error{ErrorCode::pool_full,
                 "too many actions (at most " + std::to_string(max_actions) + "): '" + std::string(name) + "'"};
  names_.emplace_back(name);
  return std::int16_t(names_.size() - 1);
}

std::optional<std::int16_t> ActionMap::find(std::string_view name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return std::int16_t(i);
  return std::nullopt;
}

std::string_view ActionMap::name(std::int16_t action) const {
  if (action < 0 || std::size_t(action) >= names_.size()) return {};
  return names_[std::size_t(action)];
}

Status ActionMap::bind_key(std::uint16_t code, std::int16_t action) {
  if (action < 0 || std::size_t(action) >= names_.size())
    return Error{ErrorCode::invalid_handle, "key " + std::to_string(code) + " bound to an unknown action"};
  for (KeyBinding& binding : keys_)
    if (binding.code == code) {
      binding.action = action;
      return {};
    }
  if (keys_.size() == max_key_bindings)
    return Error{ErrorCode::pool_full, "too many key bindings (at most " + std::to_string(max_key_bindings) + ")"};
  keys_.push_back({code, action});
  return {};
}

std::int16_t ActionMap::action_for_key(std::uint16_t code) const {
  for (const KeyBinding& binding : keys_)
    if (binding.code == code) return binding.action;
  return no_action;
}

void ActionMap::apply(InputEvent& event) const {
  if ((event.kind == EventKind::key || event.kind == EventKind::rotary) && event.action == no_action)
    event.action = action_for_key(event.code);
}

}  // namespace facet::input

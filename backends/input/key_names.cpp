// input.keys into an ActionMap (key_names.h).
#include "backends/input/key_names.h"

#include <libevdev/libevdev.h>
#include <linux/input.h>

namespace facet::evdev {

Status bind_key_names(const std::map<std::string, std::string>& keys, input::ActionMap& actions) {
  for (const auto& [key, action] : keys) {
    const int code = libevdev_event_code_from_name(EV_KEY, key.c_str());
    if (code < 0)
      return Error{
          ErrorCode::invalid_argument,
          "input.keys: '" + key + "' is not an evdev key name (KEY_ENTER, BTN_SOUTH: linux/input-event-codes.h)"};
    auto index = actions.intern(action);
    if (!index) return Error{index.code(), "input.keys: " + key + ": " + index.error().message};
    if (Status bound = actions.bind_key(std::uint16_t(code), *index); !bound) return bound;
  }
  return {};
}

}  // namespace facet::evdev

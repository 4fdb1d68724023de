#include "runtime/input/touch_contacts.h"

namespace facet::input {

bool TouchContacts::of_surface(const InputEvent& event) const {
  if (event.slot < 0 || event.slot >= max_touch_slots) return false;
  return count_ == 0 || (event.source == source_ && event.device == device_);
}

std::optional<std::size_t> TouchContacts::press(const InputEvent& event) {
  if (!of_surface(event)) return std::nullopt;
  Contact& contact = contacts_[std::size_t(event.slot)];
  if (contact.down) return std::nullopt;
  if (count_ == 0) {
    source_ = event.source;
    device_ = event.device;
  }
  const Point at{event.x, event.y};
  contact = {true, event.slot, at, event.time_ns, at, event.time_ns};
  ++count_;
  return std::size_t(event.slot);
}

std::optional<std::size_t> TouchContacts::find(const InputEvent& event) const {
  if (count_ == 0 || !of_surface(event) || !contacts_[std::size_t(event.slot)].down) return std::nullopt;
  return std::size_t(event.slot);
}

void TouchContacts::move(std::size_t id, const InputEvent& event) {
  contacts_[id].at = {event.x, event.y};
  contacts_[id].at_ns = event.time_ns;
}

void TouchContacts::release(std::size_t id) {
  if (!contacts_[id].down) return;
  contacts_[id].down = false;
  --count_;
}

void TouchContacts::release_all() {
  for (Contact& contact : contacts_) contact.down = false;
  count_ = 0;
}

}  // namespace facet::input

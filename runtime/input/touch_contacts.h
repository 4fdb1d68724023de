// TouchContacts: the contacts that are down on the touch surface gestures
// are read from, by (source, device, slot), in a fixed array. The surface is
// the device of the first contact down; events of other devices are left out
// until every contact of it is up, so two touch screens never make one pinch.
// An event of a contact that is not down (a move or release without its
// down, as after a resync) changes nothing.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "runtime/input/gesture_math.h"
#include "runtime/input/input_event.h"

namespace facet::input {

struct Contact {
  bool down = false;
  std::int8_t slot = 0;
  Point start;  // where it went down
  std::int64_t start_ns = 0;
  Point at;  // where it is
  std::int64_t at_ns = 0;
};

class TouchContacts {
 public:
  static constexpr std::size_t capacity = std::size_t(max_touch_slots);

  // The contact the event is about: added for a touch_down (nullopt when the
  // event is of another surface, its slot is out of range, or the contact is
  // already down), found for the others (nullopt when it is not down).
  std::optional<std::size_t> press(const InputEvent& event);
  std::optional<std::size_t> find(const InputEvent& event) const;
  void move(std::size_t id, const InputEvent& event);
  void release(std::size_t id);
  void release_all();

  const Contact& operator[](std::size_t id) const { return contacts_[id]; }
  std::size_t count() const { return count_; }
  SourceKind source() const { return source_; }
  std::uint8_t device() const { return device_; }

 private:
  bool of_surface(const InputEvent& event) const;

  std::array<Contact, capacity> contacts_{};  // indexed by slot
  std::size_t count_ = 0;
  SourceKind source_ = SourceKind::evdev;
  std::uint8_t device_ = 0;
};

}  // namespace facet::input

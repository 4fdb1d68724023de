// GestureList: the gestures of one frame, in a fixed array. A flood of moves
// cannot overflow it: a `changed` report replaces the same gesture's earlier
// `changed` report while nothing but `changed` reports came after it (the app
// sees where the drag or pinch is now, as InputQueue does with moves), and
// whatever still does not fit is dropped and counted.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "runtime/input/gesture.h"

namespace facet::input {

class GestureList {
 public:
  static constexpr std::size_t capacity = 64;

  void push(const Gesture& gesture);
  void clear() { count_ = 0; }

  std::span<const Gesture> gestures() const { return {items_.data(), count_}; }
  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  std::uint64_t coalesced() const { return coalesced_; }  // since construction
  std::uint64_t dropped() const { return dropped_; }

 private:
  bool coalesce(const Gesture& gesture);

  std::array<Gesture, capacity> items_{};
  std::size_t count_ = 0;
  std::uint64_t coalesced_ = 0;
  std::uint64_t dropped_ = 0;
};

// Where a recogniser reports: the frame's list, and the surface the contacts
// are on (TouchContacts), which every gesture names.
struct GestureSink {
  GestureList& list;
  SourceKind source = SourceKind::evdev;
  std::uint8_t device = 0;

  void report(Gesture gesture) {
    gesture.source = source;
    gesture.device = device;
    list.push(gesture);
  }
};

}  // namespace facet::input

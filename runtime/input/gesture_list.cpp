#include "runtime/input/gesture_list.h"

namespace facet::input {

bool GestureList::coalesce(const Gesture& gesture) {
  if (gesture.phase != GesturePhase::changed) return false;
  for (std::size_t i = count_; i-- > 0;) {
    Gesture& listed = items_[i];
    if (listed.phase != GesturePhase::changed) return false;
    if (listed.kind == gesture.kind) {
      listed = gesture;
      ++coalesced_;
      return true;
    }
  }
  return false;
}

void GestureList::push(const Gesture& gesture) {
  if (coalesce(gesture)) return;
  if (count_ == capacity) {
    ++dropped_;
    return;
  }
  items_[count_++] = gesture;
}

}  // namespace facet::input

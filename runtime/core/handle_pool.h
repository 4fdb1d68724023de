// A fixed-capacity pool of T addressed by 32-bit handles: the low 16 bits are the
// slot + 1 (so 0 is never valid), the high 16 bits a generation that changes on
// every release, so a stale handle is detected instead of aliasing a new object.
// Storage is allocated once, at construction; insert and erase never allocate.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "runtime/core/error.h"

namespace facet {

template <class T>
class HandlePool {
 public:
  static constexpr std::uint32_t max_capacity = 0xFFFF;

  explicit HandlePool(std::uint32_t capacity) : slots_(capacity <= max_capacity ? capacity : max_capacity) {
    free_.reserve(slots_.size());
    for (std::uint32_t i = static_cast<std::uint32_t>(slots_.size()); i > 0; --i) free_.push_back(i - 1);
  }

  std::uint32_t capacity() const { return static_cast<std::uint32_t>(slots_.size()); }
  std::uint32_t size() const { return capacity() - static_cast<std::uint32_t>(free_.size()); }

  Result<std::uint32_t> insert(T value) {
    if (free_.empty()) return make_error(ErrorCode::pool_full, "handle pool is full");
    const std::uint32_t index = free_.back();
    free_.pop_back();
    Slot& slot = slots_[index];
    slot.value = std::move(value);
    return (static_cast<std::uint32_t>(slot.generation) << 16) | (index + 1);
  }

  T* get(std::uint32_t handle) {
    Slot* slot = find(handle);
    return slot ? &*slot->value : nullptr;
  }
  const T* get(std::uint32_t handle) const { return const_cast<HandlePool*>(this)->get(handle); }

  // Returns false for a handle that is not live (never issued, or released already).
  bool erase(std::uint32_t handle) {
    Slot* slot = find(handle);
    if (!slot) return false;
    slot->value.reset();
    ++slot->generation;
    free_.push_back((handle & 0xFFFF) - 1);
    return true;
  }

  template <class F>
  void for_each(F&& f) {
    for (Slot& slot : slots_)
      if (slot.value) f(*slot.value);
  }

 private:
  struct Slot {
    std::optional<T> value;
    std::uint16_t generation = 0;
  };

  Slot* find(std::uint32_t handle) {
    const std::uint32_t index = (handle & 0xFFFF);
    if (index == 0 || index > slots_.size()) return nullptr;
    Slot& slot = slots_[index - 1];
    if (!slot.value || slot.generation != (handle >> 16)) return nullptr;
    return &slot;
  }

  std::vector<Slot> slots_;
  std::vector<std::uint32_t> free_;
};

}  // namespace facet

// Sizes, offsets and counts a file decides, added and multiplied without
// wrapping. A loader that checks `offset + count * stride <= length` in plain
// 64-bit arithmetic lets an offset near 2^64 wrap the sum below the length and
// then reads far outside the buffer; every such check goes through these
// instead, which say "does not fit" rather than wrap.
#pragma once

#include <concepts>
#include <cstdint>
#include <optional>

namespace facet {

// a + b, or nullopt when it does not fit in T.
template <std::unsigned_integral T>
constexpr std::optional<T> checked_add(T a, T b) {
  T sum;
  if (__builtin_add_overflow(a, b, &sum)) return std::nullopt;
  return sum;
}

// a * b, or nullopt when it does not fit in T.
template <std::unsigned_integral T>
constexpr std::optional<T> checked_mul(T a, T b) {
  T product;
  if (__builtin_mul_overflow(a, b, &product)) return std::nullopt;
  return product;
}

// Whether `size` bytes from `offset` lie inside `length` bytes.
constexpr bool range_fits(std::uint64_t offset, std::uint64_t size, std::uint64_t length) {
  const std::optional<std::uint64_t> end = checked_add(offset, size);
  return end && *end <= length;
}

// Whether `count` elements `stride` bytes apart, the last one `last` bytes long,
// from `offset` lie inside `length` bytes (count 0: always).
constexpr bool elements_fit(std::uint64_t offset, std::uint64_t stride, std::uint64_t count, std::uint64_t last,
                            std::uint64_t length) {
  if (count == 0) return true;
  const std::optional<std::uint64_t> span = checked_mul(stride, count - 1);
  if (!span) return false;
  const std::optional<std::uint64_t> start_of_last = checked_add(offset, *span);
  return start_of_last && range_fits(*start_of_last, last, length);
}

// A byte count summed from file-given sizes that saturates at UINT64_MAX instead
// of wrapping, so that the total, charged against a budget, is refused.
class ByteTally {
 public:
  // Adds count * bytes_each.
  constexpr ByteTally& add(std::uint64_t count, std::uint64_t bytes_each) {
    const std::optional<std::uint64_t> product = checked_mul(count, bytes_each);
    const std::optional<std::uint64_t> sum = product ? checked_add(total_, *product) : std::nullopt;
    total_ = sum ? *sum : UINT64_MAX;
    return *this;
  }
  constexpr std::uint64_t total() const { return total_; }

 private:
  std::uint64_t total_ = 0;
};

}  // namespace facet

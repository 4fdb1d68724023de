#include "runtime/input/gesture_math.h"

#include <array>

#include "runtime/input/gesture.h"
#include "runtime/math/fixed.h"

namespace facet::input {
namespace {

// atan(2^-i) in microdegrees, i = 0..23 (CORDIC's elementary turns).
constexpr std::array<std::int64_t, 24> atan_table = {
    45000000, 26565051, 14036243, 7125016, 3576334, 1789911, 895174, 447614, 223811, 111906, 55953, 27976,
    13988,    6994,     3497,     1749,    874,     437,     219,    109,    55,     27,     14,    7};

// Q24.8 differences are below 2^32; 16 more bits keep the small turns exact
// and stay far below 2^63 with CORDIC's gain of 1.65.
constexpr int cordic_shift = 16;

}  // namespace

std::uint64_t distance_squared(Point a, Point b) {
  const std::int64_t dx = std::int64_t(b.x) - a.x, dy = std::int64_t(b.y) - a.y;
  return std::uint64_t(dx * dx) + std::uint64_t(dy * dy);
}

std::int64_t distance(Point a, Point b) { return std::int64_t(math::detail::rounded_sqrt(distance_squared(a, b))); }

// CORDIC in vectoring mode: turn the vector onto +x by the elementary turns,
// summing them (Volder 1959). A vector in the left half is first turned by 180.
std::int32_t direction_millidegrees(Point a, Point b) {
  std::int64_t x = (std::int64_t(b.x) - a.x) * (std::int64_t{1} << cordic_shift);
  std::int64_t y = (std::int64_t(b.y) - a.y) * (std::int64_t{1} << cordic_shift);
  if (x == 0 && y == 0) return 0;
  std::int64_t angle = 0;  // microdegrees
  if (x < 0) {
    x = -x;
    y = -y;
    angle = 180'000'000;
  }
  for (std::size_t i = 0; i < atan_table.size(); ++i) {
    const std::int64_t xs = x >> i, ys = y >> i;
    if (y > 0) {
      x += ys;
      y -= xs;
      angle += atan_table[i];
    } else {
      x -= ys;
      y += xs;
      angle -= atan_table[i];
    }
  }
  const std::int64_t rounded = angle >= 0 ? (angle + 500) / 1000 : -((-angle + 500) / 1000);
  return turn_millidegrees(0, std::int32_t(rounded));
}

std::int32_t turn_millidegrees(std::int32_t from, std::int32_t to) {
  std::int64_t turn = (std::int64_t(to) - from) % millidegrees_per_turn;
  if (turn > millidegrees_per_turn / 2) turn -= millidegrees_per_turn;
  if (turn <= -millidegrees_per_turn / 2) turn += millidegrees_per_turn;
  return std::int32_t(turn);
}

}  // namespace facet::input

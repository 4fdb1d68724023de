// The integer geometry the gesture recognisers share: distances between two
// Q24.8 points (an integer square root), the direction of the line between
// them (atan2 by CORDIC, in millidegrees) and the difference of two
// directions. No floating point: a recording gives the same gestures on
// every CPU.
#pragma once

#include <cstdint>

namespace facet::input {

struct Point {
  std::int32_t x = 0, y = 0;  // Q24.8 logical pixels
};

// (b - a) squared, in Q16.16 square pixels x 65536 (exact: 64 bits hold it for
// any two int32 points).
std::uint64_t distance_squared(Point a, Point b);
// round(|b - a|) in Q24.8.
std::int64_t distance(Point a, Point b);
// The direction from a to b, millidegrees in (-180000, 180000], 0 along +x and
// 90000 along +y (down on the screen: clockwise is positive); 0 for a == b.
// Within 1 millidegree of the exact angle.
std::int32_t direction_millidegrees(Point a, Point b);
// to - from, wrapped into (-180000, 180000].
std::int32_t turn_millidegrees(std::int32_t from, std::int32_t to);

}  // namespace facet::input

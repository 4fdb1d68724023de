// runtime/math/saturate.h: the float-to-integer conversions are total. Each edge
// value a hostile file can carry (NaN, infinities, 1e38, the int64 limits and
// the doubles either side of them) gives the stated integer, and in range they
// give std::floor(v + 0.5) / std::llround's integer exactly.
#include "runtime/math/saturate.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace facet {
namespace {

constexpr double nan_d = std::numeric_limits<double>::quiet_NaN();
constexpr double inf_d = std::numeric_limits<double>::infinity();
constexpr std::int64_t max64 = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t min64 = std::numeric_limits<std::int64_t>::min();
constexpr double two_63 = 9223372036854775808.0;

TEST(Saturate, RoundSaturatedAtTheEdges) {
  EXPECT_EQ(round_saturated(nan_d), 0);
  EXPECT_EQ(round_saturated(-nan_d), 0);
  EXPECT_EQ(round_saturated(inf_d), max64);
  EXPECT_EQ(round_saturated(-inf_d), min64);
  EXPECT_EQ(round_saturated(1e38), max64);
  EXPECT_EQ(round_saturated(-1e38), min64);
  EXPECT_EQ(round_saturated(two_63), max64);
  EXPECT_EQ(round_saturated(-two_63), min64);  // exactly INT64_MIN: fits
  EXPECT_EQ(round_saturated(std::nextafter(two_63, 0.0)), std::int64_t(std::nextafter(two_63, 0.0)));
  EXPECT_EQ(round_saturated(std::nextafter(-two_63, 0.0)), std::int64_t(std::nextafter(-two_63, 0.0)));
  EXPECT_EQ(round_saturated(std::nextafter(-two_63, -inf_d)), min64);
}

TEST(Saturate, RoundSaturatedRoundsHalvesUpAsFloorDoes) {
  for (double v : {0.0, -0.0, 0.5, -0.5, 1.5, -1.5, 2.5, -2.5, 0.49999999999999994, -0.49999999999999994, 1e15 + 0.5,
                   -1e15 - 0.5, 4503599627370497.0, -4503599627370497.0, 123456.789, -123456.789})
    EXPECT_EQ(round_saturated(v), std::int64_t(std::floor(v + 0.5))) << v;
  static_assert(round_saturated(-0.5) == 0 && round_saturated(0.5) == 1 && round_saturated(-1.5) == -1);
}

TEST(Saturate, RoundClampedHoldsTheRange) {
  EXPECT_EQ(round_clamped(nan_d, 1, 10), 1);  // 0, clamped
  EXPECT_EQ(round_clamped(nan_d, -10, 10), 0);
  EXPECT_EQ(round_clamped(inf_d, -10, 10), 10);
  EXPECT_EQ(round_clamped(-1e38, -10, 10), -10);
  EXPECT_EQ(round_clamped(7.5, -10, 10), 8);
}

TEST(Saturate, LlroundClampedAtTheEdges) {
  constexpr std::int64_t limit = std::int64_t(1) << 31;
  EXPECT_EQ(llround_clamped(nan_d, limit), 0);
  EXPECT_EQ(llround_clamped(inf_d, limit), limit);
  EXPECT_EQ(llround_clamped(-inf_d, limit), -limit);
  EXPECT_EQ(llround_clamped(3e38 * 1000.0, limit), limit);  // a flipbook's fps of 3e38, in thousandths
  EXPECT_EQ(llround_clamped(-1e38, limit), -limit);
  EXPECT_EQ(llround_clamped(1e38, max64), max64);
  EXPECT_EQ(llround_clamped(-1e38, max64), -max64);
  EXPECT_EQ(llround_clamped(double(limit) - 0.5, limit), limit);
  for (double v : {0.0, 0.5, -0.5, 2.5, -2.5, 0.49999999999999994, 1e9 + 0.5, -1e9 - 0.5})
    EXPECT_EQ(llround_clamped(v, limit), std::llround(v)) << v;
}

}  // namespace
}  // namespace facet

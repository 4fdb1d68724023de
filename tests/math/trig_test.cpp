// facet's float sin, cos and tan against double-precision libm, with the bounds
// stated in runtime/math/trig.h.
#include <gtest/gtest.h>

#include <cmath>
#include <initializer_list>
#include <limits>

#include "runtime/core/random.h"
#include "runtime/math/trig.h"

namespace facet::math {
namespace {

constexpr double sin_cos_bound = 1.2e-7;
constexpr double tan_bound = 1.5e-7;  // times 1 + tan^2, tan's derivative

void expect_within_bounds(float x) {
  const double xd = x;
  ASSERT_LE(std::fabs(math::sin(x) - std::sin(xd)), sin_cos_bound) << x;
  ASSERT_LE(std::fabs(math::cos(x) - std::cos(xd)), sin_cos_bound) << x;
  const double t = std::tan(xd);
  ASSERT_LE(std::fabs(math::tan(x) - t), tan_bound * (1.0 + t * t)) << x;
}

TEST(Trig, DenseSweepOverAFewTurns) {
  // +-25 radians in steps of 1e-4: 40,000 samples a turn (no closer: 2 million
  // double references cost 14 s on armel's soft float under qemu).
  for (int i = -250000; i <= 250000; ++i) expect_within_bounds(static_cast<float>(i) * 1e-4f);
}

TEST(Trig, RandomArgumentsUpTo2Pow24) {
  Random rng(21);
  for (int i = 0; i < 300000; ++i) {
    const float magnitude = std::ldexp(rng.next_float01(), static_cast<int>(rng.next_below(25)));  // < 2^24
    expect_within_bounds(rng.next_below(2) != 0 ? -magnitude : magnitude);
  }
}

// Floats closest to multiples of pi/2, where the reduced argument is tiny and
// cancellation would show.
TEST(Trig, NearMultiplesOfHalfPi) {
  const double half_pi = 1.57079632679489661923;
  for (int k = -2000; k <= 2000; ++k) {
    const auto x = static_cast<float>(k * half_pi);
    for (float y : {std::nextafter(x, -1e9f), x, std::nextafter(x, 1e9f)}) expect_within_bounds(y);
  }
}

TEST(Trig, ExactValuesAndSymmetry) {
  EXPECT_EQ(math::sin(0.0f), 0.0f);
  EXPECT_EQ(math::cos(0.0f), 1.0f);
  EXPECT_EQ(math::tan(0.0f), 0.0f);
  EXPECT_EQ(math::sin(1e-30f), 1e-30f);  // sin x = x below float's resolution of x^3/6
  Random rng(22);
  for (int i = 0; i < 100000; ++i) {
    const float x = (rng.next_float01() - 0.5f) * 2000.0f;
    ASSERT_EQ(math::sin(-x), -math::sin(x)) << x;
    ASSERT_EQ(math::cos(-x), math::cos(x)) << x;
    ASSERT_EQ(math::tan(-x), -math::tan(x)) << x;
  }
}

TEST(Trig, OutsideTheDomainIsNaN) {
  for (float x : {std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                  std::numeric_limits<float>::quiet_NaN(), 3e7f, -1e20f}) {
    EXPECT_TRUE(std::isnan(math::sin(x))) << x;
    EXPECT_TRUE(std::isnan(math::cos(x))) << x;
    EXPECT_TRUE(std::isnan(math::tan(x))) << x;
  }
  EXPECT_FALSE(std::isnan(math::sin(16777216.0f)));
}

}  // namespace
}  // namespace facet::math

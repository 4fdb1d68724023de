// Fixed<F> scalar arithmetic: conversions, the rounding rule at halfway values,
// saturation, division by zero, and reciprocal / sqrt / sin / cos accuracy
// against double references. "Step" below is one raw unit, 2^-F.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "runtime/core/random.h"
#include "runtime/math/fixed.h"
#include "tests/math/test_support.h"

namespace facet::math {
namespace {

using test::clamp_to_int32;
using test::divide_nearest;

constexpr double step16 = 1.0 / 65536.0;
constexpr std::int32_t raw_max = std::numeric_limits<std::int32_t>::max();
constexpr std::int32_t raw_min = std::numeric_limits<std::int32_t>::min();

Fixed16 raw16(std::int32_t r) { return Fixed16::from_raw(r); }

// Values at and around every boundary, for the exhaustive pair tests.
std::vector<std::int32_t> edge_raws() {
  return {raw_min, raw_min + 1, -(1 << 24), -65537, -65536, -65535, -32768,  -2,          -1,     0,
          1,       2,           32768,      65535,  65536,  65537,  1 << 24, raw_max - 1, raw_max};
}

// Random raws spread over all magnitudes (uniform in log scale), both signs.
std::int32_t random_raw(Random& rng) {
  const int bits = static_cast<int>(rng.next_below(32));  // 0..31
  const std::int64_t magnitude = bits == 0 ? 0 : (std::int64_t{1} << (bits - 1)) + rng.next_below(1u << (bits - 1));
  return static_cast<std::int32_t>(clamp_to_int32(rng.next_below(2) != 0 ? -magnitude : magnitude));
}

// Built at compile time: the type works in constant expressions.
static_assert(Fixed16(1).raw() == 65536);
static_assert((Fixed16(3) * Fixed16(0.5f)).raw() == 98304);
static_assert(Fixed30(1.0f).raw() == (1 << 30));
static_assert(sqrt(Fixed16(4)) == Fixed16(2));

TEST(FixedConversion, IntegersAreExactInsideTheRange) {
  EXPECT_EQ(Fixed16(0).raw(), 0);
  EXPECT_EQ(Fixed16(5).raw(), 5 * 65536);
  EXPECT_EQ(Fixed16(-7).raw(), -7 * 65536);
  EXPECT_EQ(Fixed16(32767).raw(), 32767 * 65536);
  EXPECT_EQ(Fixed16(-32768), Fixed16::min_value());
  EXPECT_EQ(Fixed30(1).raw(), 1 << 30);
  EXPECT_EQ(Fixed30(-2), Fixed30::min_value());
}

TEST(FixedConversion, IntegersOutsideTheRangeSaturate) {
  EXPECT_EQ(Fixed16(32768), Fixed16::max_value());
  EXPECT_EQ(Fixed16(-32769), Fixed16::min_value());
  EXPECT_EQ(Fixed16(std::numeric_limits<int>::max()), Fixed16::max_value());
  EXPECT_EQ(Fixed16(std::numeric_limits<int>::min()), Fixed16::min_value());
  EXPECT_EQ(Fixed30(2), Fixed30::max_value());
}

TEST(FixedConversion, FloatRoundsToNearest) {
  Random rng(1);
  for (int i = 0; i < 200000; ++i) {
    const float f = (rng.next_float01() - 0.5f) * 65000.0f * rng.next_float01();
    const auto expected = static_cast<std::int32_t>(std::llround(static_cast<double>(f) * 65536.0));
    ASSERT_EQ(Fixed16(f).raw(), expected) << f;
  }
}

TEST(FixedConversion, FloatTiesRoundAwayFromZero) {
  const float half_step = 0x1p-17f;
  EXPECT_EQ(Fixed16(half_step).raw(), 1);
  EXPECT_EQ(Fixed16(-half_step).raw(), -1);
  EXPECT_EQ(Fixed16(3.0f * half_step).raw(), 2);
  EXPECT_EQ(Fixed16(-3.0f * half_step).raw(), -2);
  EXPECT_EQ(Fixed16(5.0f * half_step).raw(), 3);
  EXPECT_EQ(Fixed16(1.0f + half_step).raw(), 65537);
  // Just below a half rounds down.
  EXPECT_EQ(Fixed16(std::nextafter(half_step, 0.0f)).raw(), 0);
  EXPECT_EQ(Fixed16(std::nextafter(-half_step, 0.0f)).raw(), 0);
}

TEST(FixedConversion, FloatOutsideTheRangeSaturates) {
  EXPECT_EQ(Fixed16(32768.0f), Fixed16::max_value());
  EXPECT_EQ(Fixed16(1e30f), Fixed16::max_value());
  EXPECT_EQ(Fixed16(-1e30f), Fixed16::min_value());
  EXPECT_EQ(Fixed16(std::numeric_limits<float>::max()), Fixed16::max_value());
  EXPECT_EQ(Fixed16(std::numeric_limits<float>::infinity()), Fixed16::max_value());
  EXPECT_EQ(Fixed16(-std::numeric_limits<float>::infinity()), Fixed16::min_value());
  EXPECT_EQ(Fixed16(-32768.0f).raw(), raw_min);            // exactly representable
  EXPECT_EQ(Fixed16(32767.998046875f).raw(), 2147483520);  // the largest float below 32768
  EXPECT_EQ(Fixed30(1.9999999f).raw(), 2147483520);        // 2 - 2^-23 in Q2.30
  EXPECT_EQ(Fixed30(2.0f), Fixed30::max_value());
}

TEST(FixedConversion, NaNIsZeroAndTinyValuesVanish) {
  EXPECT_EQ(Fixed16(std::numeric_limits<float>::quiet_NaN()).raw(), 0);
  EXPECT_EQ(Fixed16(std::numeric_limits<float>::denorm_min()).raw(), 0);
  EXPECT_EQ(Fixed16(-1e-30f).raw(), 0);
  EXPECT_EQ(Fixed16(-0.0f).raw(), 0);
}

TEST(FixedConversion, RawToFloatRoundTrips) {
  Random rng(2);
  for (int i = 0; i < 200000; ++i) {
    const std::int32_t raw = random_raw(rng);
    const Fixed16 x = raw16(raw);
    EXPECT_EQ(to_double(x), static_cast<double>(raw) / 65536.0);
    const float f = to_float(x);
    const std::int64_t back = Fixed16(f).raw();
    if (raw >= -(1 << 24) && raw <= (1 << 24)) {
      ASSERT_EQ(back, raw);  // every raw of 24 bits or fewer is an exact float
    } else {
      // A float keeps 24 significant bits, so larger raws come back within half its spacing.
      const double spacing = std::ldexp(1.0, std::ilogb(static_cast<double>(raw)) - 23);
      ASSERT_LE(std::fabs(static_cast<double>(back - raw)), spacing / 2) << raw;
    }
  }
}

TEST(FixedConversion, BetweenFormatsRoundsAndSaturates) {
  EXPECT_EQ(Fixed16(Fixed30(0.5f)), Fixed16(0.5f));
  EXPECT_EQ(Fixed30(Fixed16(-1)), Fixed30(-1));
  EXPECT_EQ(Fixed30(Fixed16(3)), Fixed30::max_value());
  EXPECT_EQ(Fixed30(Fixed16(-3)), Fixed30::min_value());
  // 2^13 raw Q30 units are half a Q16 step: a tie, away from zero.
  EXPECT_EQ(Fixed16(Fixed30::from_raw(1 << 13)).raw(), 1);
  EXPECT_EQ(Fixed16(Fixed30::from_raw(-(1 << 13))).raw(), -1);
  EXPECT_EQ(Fixed16(Fixed30::from_raw((1 << 13) - 1)).raw(), 0);
}

TEST(FixedArithmetic, AddAndSubtractAreExactOrSaturate) {
  const std::vector<std::int32_t> raws = edge_raws();
  for (std::int32_t a : raws) {
    for (std::int32_t b : raws) {
      EXPECT_EQ((raw16(a) + raw16(b)).raw(), clamp_to_int32(std::int64_t{a} + b)) << a << " + " << b;
      EXPECT_EQ((raw16(a) - raw16(b)).raw(), clamp_to_int32(std::int64_t{a} - b)) << a << " - " << b;
    }
  }
  EXPECT_EQ(Fixed16::max_value() + Fixed16::epsilon(), Fixed16::max_value());
  EXPECT_EQ(Fixed16::min_value() - Fixed16::epsilon(), Fixed16::min_value());
}

TEST(FixedArithmetic, NegationAndAbsSaturateAtTheMinimum) {
  EXPECT_EQ(-Fixed16::min_value(), Fixed16::max_value());
  EXPECT_EQ(abs(Fixed16::min_value()), Fixed16::max_value());
  EXPECT_EQ(-Fixed16::max_value(), raw16(raw_min + 1));
  EXPECT_EQ(abs(Fixed16(-3)), Fixed16(3));
  EXPECT_EQ(+Fixed16(-3), Fixed16(-3));
}

TEST(FixedArithmetic, MultiplyRoundsOnceToNearest) {
  Random rng(3);
  for (int i = 0; i < 300000; ++i) {
    const std::int32_t a = random_raw(rng);
    const std::int32_t b = random_raw(rng);
    const std::int64_t expected = clamp_to_int32(divide_nearest(std::int64_t{a} * b, 65536));
    ASSERT_EQ((raw16(a) * raw16(b)).raw(), expected) << a << " * " << b;
  }
  for (std::int32_t a : edge_raws()) {
    for (std::int32_t b : edge_raws()) {
      EXPECT_EQ((raw16(a) * raw16(b)).raw(), clamp_to_int32(divide_nearest(std::int64_t{a} * b, 65536)));
    }
  }
}

TEST(FixedArithmetic, MultiplyTiesRoundAwayFromZeroSymmetrically) {
  const Fixed16 half(0.5f);
  EXPECT_EQ((raw16(1) * half).raw(), 1);    // 0.5 step
  EXPECT_EQ((raw16(-1) * half).raw(), -1);  // -0.5 step
  EXPECT_EQ((raw16(3) * half).raw(), 2);    // 1.5 steps
  EXPECT_EQ((raw16(-3) * half).raw(), -2);
  EXPECT_EQ((raw16(5) * half).raw(), 3);
  EXPECT_EQ((raw16(1) * raw16(32767)).raw(), 0);  // just under half a step
  Random rng(4);
  for (int i = 0; i < 100000; ++i) {
    const Fixed16 a = raw16(random_raw(rng));
    const Fixed16 b = raw16(random_raw(rng));
    const Fixed16 product = a * b;
    // Saturation is not symmetric: min_value() has no positive twin.
    if (product == Fixed16::max_value() || product <= Fixed16::min_value() + Fixed16::epsilon()) continue;
    if (a == Fixed16::min_value()) continue;
    ASSERT_EQ((-a) * b, -product);
  }
}

TEST(FixedArithmetic, MultiplyOverflowSaturates) {
  EXPECT_EQ(Fixed16(200) * Fixed16(200), Fixed16::max_value());
  EXPECT_EQ(Fixed16(-200) * Fixed16(200), Fixed16::min_value());
  EXPECT_EQ(Fixed16::min_value() * Fixed16::min_value(), Fixed16::max_value());
  EXPECT_EQ(Fixed16::min_value() * Fixed16(-1), Fixed16::max_value());
  EXPECT_EQ(Fixed16(181) * Fixed16(181), Fixed16(32761));
}

TEST(FixedArithmetic, DivideRoundsOnceToNearest) {
  Random rng(5);
  for (int i = 0; i < 300000; ++i) {
    const std::int32_t a = random_raw(rng);
    const std::int32_t b = random_raw(rng);
    if (b == 0) continue;
    const std::int64_t expected = clamp_to_int32(divide_nearest(std::int64_t{a} * 65536, b));
    ASSERT_EQ((raw16(a) / raw16(b)).raw(), expected) << a << " / " << b;
  }
  EXPECT_EQ((raw16(1) / Fixed16(2)).raw(), 1);  // 0.5 step: a tie
  EXPECT_EQ((raw16(-1) / Fixed16(2)).raw(), -1);
  EXPECT_EQ((raw16(3) / Fixed16(2)).raw(), 2);
  EXPECT_EQ((raw16(1) / Fixed16(-2)).raw(), -1);
  EXPECT_EQ(Fixed16(1) / Fixed16(3), raw16(21845));
  EXPECT_EQ(Fixed16(2) / Fixed16(3), raw16(43691));
}

TEST(FixedArithmetic, DivideOverflowSaturates) {
  EXPECT_EQ(Fixed16(30000) / Fixed16(0.5f), Fixed16::max_value());
  EXPECT_EQ(Fixed16(-30000) / raw16(1), Fixed16::min_value());
  EXPECT_EQ(Fixed16::min_value() / Fixed16(-1), Fixed16::max_value());
  EXPECT_EQ(Fixed16::min_value() / Fixed16(1), Fixed16::min_value());
}

TEST(FixedArithmetic, DivideByZeroSaturatesToTheSignOfTheDividend) {
  EXPECT_EQ(Fixed16(1) / Fixed16(0), Fixed16::max_value());
  EXPECT_EQ(Fixed16(-1) / Fixed16(0), Fixed16::min_value());
  EXPECT_EQ(Fixed16(0) / Fixed16(0), Fixed16(0));
  EXPECT_EQ(Fixed16::min_value() / Fixed16(0), Fixed16::min_value());
  EXPECT_EQ(reciprocal(Fixed16(0)), Fixed16::max_value());
  EXPECT_EQ(Fixed30(1) / Fixed30(0), Fixed30::max_value());
  Fixed16 x(5);
  x /= Fixed16(0);
  EXPECT_EQ(x, Fixed16::max_value());
}

TEST(FixedArithmetic, CompoundAssignmentsMatchTheOperators) {
  Fixed16 x(10);
  x += Fixed16(2.5f);
  EXPECT_EQ(x, Fixed16(12.5f));
  x -= Fixed16(0.5f);
  EXPECT_EQ(x, Fixed16(12));
  x *= Fixed16(-0.25f);
  EXPECT_EQ(x, Fixed16(-3));
  x /= Fixed16(4);
  EXPECT_EQ(x, Fixed16(-0.75f));
}

TEST(FixedCompare, OrdersBySignedValue) {
  EXPECT_LT(Fixed16(-2), Fixed16(-1));
  EXPECT_LT(Fixed16(-1), Fixed16(0.5f));
  EXPECT_LE(Fixed16(1), Fixed16(1));
  EXPECT_GT(Fixed16::max_value(), Fixed16(32767));
  EXPECT_GE(Fixed16::min_value(), Fixed16::min_value());
  EXPECT_NE(Fixed16(1), Fixed16(1) + Fixed16::epsilon());
  EXPECT_EQ(Fixed16(0.25f), Fixed16(1) / Fixed16(4));
}

TEST(FixedFunctions, MinMaxClamp) {
  EXPECT_EQ(min(Fixed16(-1), Fixed16(2)), Fixed16(-1));
  EXPECT_EQ(max(Fixed16(-1), Fixed16(2)), Fixed16(2));
  EXPECT_EQ(clamp(Fixed16(3), Fixed16(0), Fixed16(1)), Fixed16(1));
  EXPECT_EQ(clamp(Fixed16(-3), Fixed16(0), Fixed16(1)), Fixed16(0));
  EXPECT_EQ(clamp(Fixed16(0.5f), Fixed16(0), Fixed16(1)), Fixed16(0.5f));
}

TEST(FixedFunctions, MixIsExactAtTheEndsAndDoesNotSaturateMidway) {
  const Fixed16 a(-30000), b(30000);
  EXPECT_EQ(mix(a, b, Fixed16(0)), a);
  EXPECT_EQ(mix(a, b, Fixed16(1)), b);
  EXPECT_EQ(mix(a, b, Fixed16(0.5f)), Fixed16(0));  // b - a = 60000 is out of range
  EXPECT_EQ(mix(a, b, Fixed16(0.25f)), Fixed16(-15000));
  EXPECT_EQ(mix(Fixed16(1), Fixed16(3), Fixed16(4)), Fixed16(9));  // extrapolation
  EXPECT_EQ(mix(a, b, Fixed16(-1000)), Fixed16::min_value());      // ... saturates
  EXPECT_EQ(mix(b, a, Fixed16(-1000)), Fixed16::max_value());
  // One rounding: 0 + 1 step * 0.5 is a tie, away from zero.
  EXPECT_EQ(mix(Fixed16(0), raw16(1), Fixed16(0.5f)).raw(), 1);
  EXPECT_EQ(mix(Fixed16(0), raw16(-1), Fixed16(0.5f)).raw(), -1);
}

TEST(FixedFunctions, FloorCeilRound) {
  EXPECT_EQ(floor_to_int(Fixed16(2.75f)), 2);
  EXPECT_EQ(floor_to_int(Fixed16(-0.5f)), -1);
  EXPECT_EQ(floor_to_int(Fixed16(-3)), -3);
  EXPECT_EQ(ceil_to_int(Fixed16(2) + Fixed16::epsilon()), 3);
  EXPECT_EQ(ceil_to_int(Fixed16(-0.5f)), 0);
  EXPECT_EQ(ceil_to_int(Fixed16(-3)), -3);
  EXPECT_EQ(round_to_int(Fixed16(2.5f)), 3);
  EXPECT_EQ(round_to_int(Fixed16(-2.5f)), -3);
  EXPECT_EQ(round_to_int(Fixed16(2.5f) - Fixed16::epsilon()), 2);
  EXPECT_EQ(round_to_int(Fixed16(-2.5f) + Fixed16::epsilon()), -2);
  EXPECT_EQ(round_to_int(Fixed16(0.5f)), 1);
  EXPECT_EQ(round_to_int(Fixed16(-0.5f)), -1);
  EXPECT_EQ(floor_to_int(Fixed16::min_value()), -32768);
  EXPECT_EQ(floor_to_int(Fixed16::max_value()), 32767);
  EXPECT_EQ(ceil_to_int(Fixed16::max_value()), 32768);
  EXPECT_EQ(round_to_int(Fixed16::max_value()), 32768);
  EXPECT_EQ(round_to_int(Fixed16::min_value()), -32768);
}

// Correctly rounded: within half a step of 1/x wherever 1/x is in range.
TEST(FixedFunctions, ReciprocalIsCorrectlyRounded) {
  Random rng(6);
  for (int i = 0; i < 300000; ++i) {
    const std::int32_t raw = random_raw(rng);
    if (raw == 0) continue;
    const double exact = 65536.0 / static_cast<double>(raw);
    const double got = to_double(reciprocal(raw16(raw)));
    if (std::fabs(exact) >= 32768.0) {
      ASSERT_EQ(got, exact > 0 ? to_double(Fixed16::max_value()) : to_double(Fixed16::min_value())) << raw;
    } else {
      ASSERT_LE(std::fabs(got - exact), 0.5 * step16 + 1e-12) << raw;
    }
  }
  EXPECT_EQ(reciprocal(Fixed16(4)), Fixed16(0.25f));
  EXPECT_EQ(reciprocal(Fixed16(-0.5f)), Fixed16(-2));
  EXPECT_EQ(reciprocal(Fixed30(1)), Fixed30(1));
}

// The integer root r of x satisfies (r - 1/2)^2 < x * 2^F < (r + 1/2)^2, checked
// exactly in integers: 4 x 2^F lies strictly between (2r - 1)^2 and (2r + 1)^2.
template <int F>
void expect_correctly_rounded_sqrt(std::int32_t raw) {
  const std::int64_t root = sqrt(Fixed<F>::from_raw(raw)).raw();
  const std::uint64_t scaled4 = static_cast<std::uint64_t>(raw) << (F + 2);
  const auto lower = static_cast<std::uint64_t>(2 * root - 1);
  const auto upper = static_cast<std::uint64_t>(2 * root + 1);
  ASSERT_TRUE(root == 0 || lower * lower < scaled4) << raw;
  ASSERT_LT(scaled4, upper * upper) << raw;
}

TEST(FixedFunctions, SqrtIsCorrectlyRounded) {
  for (std::int32_t raw = 0; raw < 200000; ++raw) expect_correctly_rounded_sqrt<16>(raw);
  Random rng(7);
  for (int i = 0; i < 300000; ++i) {
    const std::int32_t raw = random_raw(rng);
    if (raw < 0) continue;
    expect_correctly_rounded_sqrt<16>(raw);
    expect_correctly_rounded_sqrt<30>(raw);
    ASSERT_LE(std::fabs(to_double(sqrt(raw16(raw))) - std::sqrt(to_double(raw16(raw)))), 0.5 * step16 + 1e-12);
  }
  expect_correctly_rounded_sqrt<16>(raw_max);
  expect_correctly_rounded_sqrt<30>(raw_max);
  EXPECT_EQ(sqrt(Fixed16(9)), Fixed16(3));
  EXPECT_EQ(sqrt(Fixed16(0.25f)), Fixed16(0.5f));
  EXPECT_EQ(sqrt(Fixed30(1)), Fixed30(1));
  EXPECT_EQ(sqrt(Fixed16::max_value()), raw16(11863283));  // sqrt(32768) * 65536 = 11863283.2
}

TEST(FixedFunctions, SqrtOfANegativeIsZero) {
  EXPECT_EQ(sqrt(Fixed16(-4)), Fixed16(0));
  EXPECT_EQ(sqrt(Fixed16::min_value()), Fixed16(0));
}

// Every committed table entry is sin(i pi / 512) in Q2.30, rounded to nearest.
TEST(FixedTrig, TableMatchesDoubleSine) {
  const double pi = 3.14159265358979323846;
  for (int i = 0; i <= 256; ++i) {
    const double exact = std::sin(i * pi / 512.0) * 1073741824.0;
    EXPECT_LE(std::fabs(detail::sin_quarter_table[i] - exact), 0.5 + 1e-6) << i;
  }
}

// Over the whole Q16.16 range: within 0.81 step of double sin and cos (table
// error 0.31 step + rounding 0.5), odd and even exactly, never beyond [-1, 1].
TEST(FixedTrig, SinCos16WithinBoundOverTheWholeRange) {
  double worst = 0.0;
  // A prime stride: a million angles, at every phase of the turn.
  for (std::int64_t r = raw_min; r <= raw_max; r += 4093) {
    const Fixed16 a = raw16(static_cast<std::int32_t>(r));
    const Fixed16 s = sin(a);
    const Fixed16 c = cos(a);
    worst = std::fmax(worst, std::fabs(to_double(s) - std::sin(to_double(a))));
    worst = std::fmax(worst, std::fabs(to_double(c) - std::cos(to_double(a))));
    ASSERT_LE(abs(s), Fixed16(1));
    ASSERT_LE(abs(c), Fixed16(1));
    if (a != Fixed16::min_value()) {
      ASSERT_EQ(sin(-a), -s) << r;
      ASSERT_EQ(cos(-a), c) << r;
    }
  }
  EXPECT_LE(worst, 0.81 * step16);
}

TEST(FixedTrig, SinCos30WithinBound) {
  double worst = 0.0;
  for (std::int64_t r = raw_min; r <= raw_max; r += 4093) {
    const Fixed30 a = Fixed30::from_raw(static_cast<std::int32_t>(r));
    worst = std::fmax(worst, std::fabs(to_double(sin(a)) - std::sin(to_double(a))));
    worst = std::fmax(worst, std::fabs(to_double(cos(a)) - std::cos(to_double(a))));
  }
  EXPECT_LE(worst, 4.8e-6);
}

TEST(FixedTrig, ExactAtZeroAndAQuarterTurn) {
  EXPECT_EQ(sin(Fixed16(0)), Fixed16(0));
  EXPECT_EQ(cos(Fixed16(0)), Fixed16(1));
  EXPECT_EQ(cos(Fixed30(0)), Fixed30(1));
  EXPECT_EQ(sin(Fixed16(1.5707964f)), Fixed16(1));
  EXPECT_EQ(sin(-Fixed16(1.5707964f)), Fixed16(-1));
}

}  // namespace
}  // namespace facet::math

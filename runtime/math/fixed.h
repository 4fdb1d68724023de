// Fixed<FracBits>: a signed fixed-point number over int32 storage with FracBits
// fractional bits, the per-vertex number type of FACET_FIXED_POINT builds. Fixed16
// (Q16.16) holds positions, colours and clip coordinates; Fixed30 (Q2.30) holds
// unit-range values such as normals and sines at full precision.
//
// Every operation is exact integer arithmetic, the same on every CPU, and free of
// undefined behaviour for every input (docs/FIXED-POINT.md has the full contract):
// - results round to nearest, ties away from zero (so (-a)*b == -(a*b));
// - results outside the range saturate to max_value() / min_value();
// - x / 0 saturates to the sign of x, 0 / 0 is 0; sqrt of a negative is 0;
// - NaN converts to 0, infinities saturate.
// Multiply and divide use 64-bit intermediates. Functions are found by ADL:
// abs, min, max, clamp, mix, reciprocal, sqrt, floor_to_int, ceil_to_int,
// round_to_int, sin, cos, to_float, to_double.
#pragma once

#include <bit>
#include <compare>
#include <cstdint>
#include <limits>

#include "runtime/math/sin_table.h"

namespace facet::math {

namespace detail {

inline constexpr std::int32_t raw_max = std::numeric_limits<std::int32_t>::max();
inline constexpr std::int32_t raw_min = std::numeric_limits<std::int32_t>::min();

constexpr std::int32_t saturate_to_raw(std::int64_t value) {
  if (value > raw_max) return raw_max;
  if (value < raw_min) return raw_min;
  return static_cast<std::int32_t>(value);
}

constexpr std::uint64_t magnitude(std::int64_t value) {
  // 0 - unsigned wraps, so the most negative value has a magnitude too.
  return value < 0 ? 0u - static_cast<std::uint64_t>(value) : static_cast<std::uint64_t>(value);
}

// Gives a magnitude its sign and saturates it to int32.
constexpr std::int32_t signed_saturated(std::uint64_t magnitude, bool negative) {
  if (negative) return magnitude >= std::uint64_t{1} << 31 ? raw_min : -static_cast<std::int32_t>(magnitude);
  return magnitude > static_cast<std::uint64_t>(raw_max) ? raw_max : static_cast<std::int32_t>(magnitude);
}

// magnitude / 2^shift rounded to nearest, ties up (shift >= 1).
constexpr std::uint64_t round_shift_magnitude(std::uint64_t magnitude, int shift) {
  return (magnitude >> shift) + ((magnitude >> (shift - 1)) & 1u);
}

// value / 2^shift rounded to nearest, ties away from zero (shift >= 1).
constexpr std::int64_t round_shift_wide(std::int64_t value, int shift) {
  const auto rounded = static_cast<std::int64_t>(round_shift_magnitude(magnitude(value), shift));
  return value < 0 ? -rounded : rounded;
}

// The same, saturated to int32.
constexpr std::int32_t round_shift(std::int64_t value, int shift) {
  return saturate_to_raw(round_shift_wide(value, shift));
}

// numerator / denominator rounded to nearest, ties away from zero, saturated.
// Dividing by zero saturates to the numerator's sign; 0 / 0 is 0.
constexpr std::int32_t round_divide(std::int64_t numerator, std::int64_t denominator) {
  if (denominator == 0) return numerator > 0 ? raw_max : (numerator < 0 ? raw_min : 0);
  const std::uint64_t n = magnitude(numerator);
  const std::uint64_t d = magnitude(denominator);
  // For an odd d no quotient is a tie, so d / 2 rounding down is exact enough.
  return signed_saturated((n + d / 2) / d, (numerator < 0) != (denominator < 0));
}

// round(sqrt(n)): the bit-by-bit integer square root, then one rounding step.
// No tie exists, since (r + 1/2)^2 is never an integer.
constexpr std::uint64_t rounded_sqrt(std::uint64_t n) {
  std::uint64_t remainder = n;
  std::uint64_t root = 0;
  std::uint64_t bit = std::uint64_t{1} << 62;
  while (bit > n) bit >>= 2;
  while (bit != 0) {
    if (remainder >= root + bit) {
      remainder -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return remainder > root ? root + 1 : root;
}

// Float to raw with frac_bits fractional bits, from the float's bits so that it
// needs no FPU and rounds exactly: ties away from zero, saturating, NaN -> 0.
constexpr std::int32_t float_to_raw(float value, int frac_bits) {
  const auto bits = std::bit_cast<std::uint32_t>(value);
  const bool negative = (bits >> 31) != 0;
  int exponent = static_cast<int>((bits >> 23) & 0xFFu);
  std::uint64_t mantissa = bits & 0x7FFFFFu;
  if (exponent == 0xFF) return mantissa != 0 ? 0 : signed_saturated(~std::uint64_t{0}, negative);
  if (exponent == 0) {
    exponent = 1;  // subnormal: no implicit bit
  } else {
    mantissa |= 0x800000u;
  }
  // |value| = mantissa * 2^(exponent - 150); raw = |value| * 2^frac_bits.
  const int shift = exponent - 150 + frac_bits;
  if (shift >= 0) {
    if (shift > 8) return signed_saturated(~std::uint64_t{0}, negative);  // >= 2^31 already
    return signed_saturated(mantissa << shift, negative);
  }
  if (shift < -25) return 0;  // below a quarter of one raw step
  return signed_saturated(round_shift_magnitude(mantissa, -shift), negative);
}

}  // namespace detail

template <int FracBits>
class Fixed {
  static_assert(FracBits >= 1 && FracBits <= 30, "Fixed needs 1..30 fractional bits");

 public:
  static constexpr int frac_bits = FracBits;
  static constexpr std::int32_t one_raw = std::int32_t{1} << FracBits;

  constexpr Fixed() = default;
  explicit constexpr Fixed(int value) : raw_(detail::saturate_to_raw(std::int64_t{value} * one_raw)) {}
  explicit constexpr Fixed(float value) : raw_(detail::float_to_raw(value, FracBits)) {}
  // Not provided: write float literals (0.5f), as facet's setup math is float.
  explicit Fixed(double) = delete;
  // Converts between formats, rounding and saturating like every other operation.
  template <int OtherBits>
  explicit constexpr Fixed(Fixed<OtherBits> other) : raw_(convert_raw(other.raw(), OtherBits)) {}

  static constexpr Fixed from_raw(std::int32_t raw) {
    Fixed result;
    result.raw_ = raw;
    return result;
  }
  static constexpr Fixed max_value() { return from_raw(detail::raw_max); }
  static constexpr Fixed min_value() { return from_raw(detail::raw_min); }
  static constexpr Fixed epsilon() { return from_raw(1); }  // one step, 2^-FracBits

  constexpr std::int32_t raw() const { return raw_; }

  constexpr Fixed operator+() const { return *this; }
  // Saturating: -min_value() is max_value().
  constexpr Fixed operator-() const { return from_raw(detail::saturate_to_raw(-std::int64_t{raw_})); }

  friend constexpr Fixed operator+(Fixed a, Fixed b) {
    return from_raw(detail::saturate_to_raw(std::int64_t{a.raw_} + b.raw_));
  }
  friend constexpr Fixed operator-(Fixed a, Fixed b) {
    return from_raw(detail::saturate_to_raw(std::int64_t{a.raw_} - b.raw_));
  }
  friend constexpr Fixed operator*(Fixed a, Fixed b) {
    const std::int64_t product = std::int64_t{a.raw_} * b.raw_;  // |product| <= 2^62
    // Adding half, less one for negatives, then flooring rounds ties away from zero.
    const std::int64_t rounded = (product + (std::int64_t{1} << (FracBits - 1)) + (product >> 63)) >> FracBits;
    return from_raw(detail::saturate_to_raw(rounded));
  }
  friend constexpr Fixed operator/(Fixed a, Fixed b) {
    return from_raw(detail::round_divide(std::int64_t{a.raw_} * one_raw, b.raw_));
  }

  constexpr Fixed& operator+=(Fixed other) { return *this = *this + other; }
  constexpr Fixed& operator-=(Fixed other) { return *this = *this - other; }
  constexpr Fixed& operator*=(Fixed other) { return *this = *this * other; }
  constexpr Fixed& operator/=(Fixed other) { return *this = *this / other; }

  friend constexpr bool operator==(Fixed, Fixed) = default;
  friend constexpr auto operator<=>(Fixed, Fixed) = default;

 private:
  static constexpr std::int32_t convert_raw(std::int32_t raw, int from_bits) {
    if (from_bits > FracBits) return detail::round_shift(raw, from_bits - FracBits);
    return detail::saturate_to_raw(std::int64_t{raw} * (std::int64_t{1} << (FracBits - from_bits)));
  }

  std::int32_t raw_ = 0;
};

using Fixed16 = Fixed<16>;  // Q16.16: range [-32768, 32768), step 1/65536
using Fixed30 = Fixed<30>;  // Q2.30: range [-2, 2), step 2^-30

template <int F>
constexpr Fixed<F> abs(Fixed<F> x) {
  return x.raw() < 0 ? -x : x;
}
template <int F>
constexpr Fixed<F> min(Fixed<F> a, Fixed<F> b) {
  return b < a ? b : a;
}
template <int F>
constexpr Fixed<F> max(Fixed<F> a, Fixed<F> b) {
  return a < b ? b : a;
}
// lo <= hi is the caller's contract, as for std::clamp.
template <int F>
constexpr Fixed<F> clamp(Fixed<F> x, Fixed<F> lo, Fixed<F> hi) {
  return x < lo ? lo : (hi < x ? hi : x);
}

// a + (b - a) * t with a single rounding: the difference is exact in 64 bits,
// so far-apart a and b (clip-space vertices) do not saturate midway.
template <int F>
constexpr Fixed<F> mix(Fixed<F> a, Fixed<F> b, Fixed<F> t) {
  const std::int64_t difference = std::int64_t{b.raw()} - a.raw();  // |difference| < 2^32
  const std::int64_t step = difference * t.raw();                   // |step| < 2^63
  return Fixed<F>::from_raw(detail::saturate_to_raw(std::int64_t{a.raw()} + detail::round_shift_wide(step, F)));
}

template <int F>
constexpr Fixed<F> reciprocal(Fixed<F> x) {
  return Fixed<F>::from_raw(detail::round_divide(std::int64_t{1} << (2 * F), x.raw()));
}

// Correctly rounded square root by integer arithmetic; negative input gives 0.
template <int F>
constexpr Fixed<F> sqrt(Fixed<F> x) {
  if (x.raw() <= 0) return Fixed<F>{};
  const std::uint64_t scaled = static_cast<std::uint64_t>(x.raw()) << F;  // < 2^61
  return Fixed<F>::from_raw(static_cast<std::int32_t>(detail::rounded_sqrt(scaled)));
}

template <int F>
constexpr int floor_to_int(Fixed<F> x) {
  return x.raw() >> F;
}
template <int F>
constexpr int ceil_to_int(Fixed<F> x) {
  return static_cast<int>((std::int64_t{x.raw()} + Fixed<F>::one_raw - 1) >> F);
}
// Ties away from zero: 2.5 -> 3, -2.5 -> -3.
template <int F>
constexpr int round_to_int(Fixed<F> x) {
  const std::int64_t half = std::int64_t{1} << (F - 1);
  return static_cast<int>((std::int64_t{x.raw()} + half + (x.raw() < 0 ? -1 : 0)) >> F);
}

template <int F>
constexpr float to_float(Fixed<F> x) {
  return static_cast<float>(x.raw()) * (1.0f / static_cast<float>(Fixed<F>::one_raw));
}
template <int F>
constexpr double to_double(Fixed<F> x) {
  return static_cast<double>(x.raw()) / static_cast<double>(Fixed<F>::one_raw);
}

namespace detail {

// An angle in radians as a phase: one turn is 2^32, so wrapping is free. The
// scale 2^66 / (2 pi) keeps the phase exact to one unit even at +-32768 rad.
template <int F>
constexpr std::uint32_t angle_to_phase(std::int32_t raw) {
  constexpr std::uint64_t scale_high = 0xA2F9836Eu;  // round(2^66 / (2 pi)) = 0xA2F9836E'4E44152A
  constexpr std::uint64_t scale_low = 0x4E44152Au;
  const std::uint64_t m = magnitude(raw);                                 // <= 2^31
  const std::uint64_t scaled = m * scale_high + ((m * scale_low) >> 32);  // m * 2^34 / (2 pi)
  const auto phase = static_cast<std::uint32_t>((scaled + (std::uint64_t{1} << (F + 1))) >> (F + 2));
  return raw < 0 ? 0u - phase : phase;  // symmetric, so sin(-x) == -sin(x) exactly
}

// sin over the first quadrant, u in [0, 2^30] (a quarter turn), as Q2.30:
// a 256-segment table with linear interpolation, error below 4.8e-6.
constexpr std::int64_t quarter_sine_q30(std::uint32_t u) {
  const std::uint32_t index = u >> 22;
  if (index >= 256) return sin_quarter_table[256];
  const std::int64_t low = sin_quarter_table[index];
  const std::int64_t rise = sin_quarter_table[index + 1] - low;  // >= 0: sin rises here
  return low + ((rise * (u & 0x3FFFFFu) + (std::int64_t{1} << 21)) >> 22);
}

template <int F>
constexpr Fixed<F> sine_of_phase(std::uint32_t phase) {
  const std::uint32_t quadrant = phase >> 30;
  const std::uint32_t within = phase & 0x3FFFFFFFu;
  const std::uint32_t u = (quadrant & 1u) != 0 ? (std::uint32_t{1} << 30) - within : within;
  const std::int64_t q30 = quarter_sine_q30(u);
  std::int32_t magnitude_raw = static_cast<std::int32_t>(q30);
  if constexpr (F < 30) magnitude_raw = round_shift(q30, 30 - F);
  return Fixed<F>::from_raw(quadrant >= 2 ? -magnitude_raw : magnitude_raw);
}

}  // namespace detail

// sin and cos of an angle in radians, from a committed table (sin_table.h), with
// no floating point. Absolute error <= 4.8e-6 plus the result's rounding: 0.81
// step in Fixed16; sin(-x) == -sin(x) exactly and both stay within [-1, 1].
template <int F>
constexpr Fixed<F> sin(Fixed<F> angle) {
  return detail::sine_of_phase<F>(detail::angle_to_phase<F>(angle.raw()));
}
template <int F>
constexpr Fixed<F> cos(Fixed<F> angle) {
  return detail::sine_of_phase<F>(detail::angle_to_phase<F>(angle.raw()) + (std::uint32_t{1} << 30));
}

}  // namespace facet::math

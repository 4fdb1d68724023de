// Float-to-integer conversions that are total. C++ leaves the conversion of a
// floating-point value whose truncation does not fit the integer type undefined
// ([conv.fpint]/1), and NaN never fits; std::llround's result is unspecified out
// of range (C17 7.12.9.7). Every conversion on a path a file can steer (vertex to
// pixel, particle times) goes through these, so that NaN, infinities and values
// like 1e38 give a stated integer instead. GCC's UBSan does not check this
// conversion; clang's -fsanitize=float-cast-overflow does (scripts/fuzz-gltf.sh).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

namespace facet {

// floor(v + 0.5), saturated to int64: +inf and anything at or above 2^63 give
// INT64_MAX, -inf and anything below -2^63 give INT64_MIN, NaN gives 0. For every
// v whose result fits it is the same integer as std::floor(v + 0.5) (truncation
// corrected by one below zero, without a call into libm).
constexpr std::int64_t round_saturated(double v) {
  constexpr double two_63 = 9223372036854775808.0;
  const double x = v + 0.5;
  if (x >= two_63) return std::numeric_limits<std::int64_t>::max();
  if (x < -two_63) return std::numeric_limits<std::int64_t>::min();
  if (!(x == x)) return 0;
  const auto t = std::int64_t(x);
  return double(t) > x ? t - 1 : t;
}

// round_saturated, then clamped to [lo, hi] (lo <= hi): NaN gives 0 clamped.
constexpr std::int64_t round_clamped(double v, std::int64_t lo, std::int64_t hi) {
  const std::int64_t r = round_saturated(v);
  return r < lo ? lo : (r > hi ? hi : r);
}

// v rounded to nearest, halves away from zero (as std::llround), clamped to
// [-limit, limit] (limit >= 0); NaN gives 0.
inline std::int64_t llround_clamped(double v, std::int64_t limit) {
  if (!(v == v)) return 0;
  const double l = double(limit);
  if (v >= l) return limit;
  if (v <= -l) return -limit;
  const auto r = std::int64_t(std::llround(v));  // |v| < 2^63: fits; the same integer as std::llround
  return r > limit ? limit : (r < -limit ? -limit : r);
}

}  // namespace facet

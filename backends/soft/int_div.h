// Floor and ceiling division of signed integers by a positive divisor: the
// rounding every decision about which pixel a sub-pixel position falls in needs
// (C++'s / truncates towards zero, which is wrong for negative coordinates).
#pragma once

#include <cstdint>

namespace facet::soft {

// floor(n / d) and ceil(n / d) for d > 0.
inline std::int64_t floor_div(std::int64_t n, std::int64_t d) { return n >= 0 ? n / d : -((-n + d - 1) / d); }
inline std::int64_t ceil_div(std::int64_t n, std::int64_t d) { return n >= 0 ? (n + d - 1) / d : -((-n) / d); }

// n = q d + r with 0 <= r < d (d > 0): floor_div's quotient and its remainder,
// from the one truncating division (which gives both), corrected below zero.
inline void floor_div_mod(std::int64_t n, std::int64_t d, std::int64_t& q, std::int64_t& r) {
  q = n / d;
  r = n % d;
  if (r < 0) {
    q -= 1;
    r += d;
  }
}

}  // namespace facet::soft

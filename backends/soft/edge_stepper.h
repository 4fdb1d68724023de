// A triangle's span on each row without a division per row: the exact bound an
// edge function puts on the pixels of a row (span_rasterizer.cpp) is a floor
// quotient floor(k / d) whose numerator k grows by the same amount every row,
// so it is stepped as book 4.2.5's scanline fill steps its edges, made exact:
// quotient and remainder advance by fixed parts, with one carry (Bresenham's way).
// The result is bit for bit the quotient a division would give.
#pragma once

#include <cstdint>

#include "backends/soft/int_div.h"

namespace facet::soft {

// floor((k0 + n dk) / d) for rows n = 0, 1, 2, ..., d > 0. Ranges: |k| < 2^41
// (edge functions, triangle_setup.h) and d < 2^24, so nothing overflows.
class FloorStepper {
 public:
  FloorStepper() = default;
  FloorStepper(std::int64_t k0, std::int64_t dk, std::int64_t d) : d_(d) {
    floor_div_mod(k0, d, quotient_, remainder_);
    floor_div_mod(dk, d, dq_, dr_);
  }

  std::int64_t value() const { return quotient_; }

  void step() {
    quotient_ += dq_;
    remainder_ += dr_;
    if (remainder_ >= d_) {
      remainder_ -= d_;
      ++quotient_;
    }
  }

 private:
  std::int64_t quotient_ = 0, remainder_ = 0;  // k = quotient d + remainder, 0 <= remainder < d
  std::int64_t dq_ = 0, dr_ = 0, d_ = 1;       // dk = dq d + dr, 0 <= dr < d
};

}  // namespace facet::soft

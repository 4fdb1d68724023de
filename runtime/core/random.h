// facet's seeded random generator: PCG32 (O'Neill's permuted congruential
// generator, XSH-RR output). Each user owns one, seeded explicitly, so a scene
// rendered twice, or on another CPU, draws the same numbers. Distributions are
// facet's own integer arithmetic, never <random>'s, whose results differ between
// standard libraries.
#pragma once

#include <cstdint>

namespace facet {

class Random {
 public:
  explicit constexpr Random(std::uint64_t seed, std::uint64_t stream = 0x853c49e6748fea9bULL)
      : increment_((stream << 1) | 1u) {
    next_u32();
    state_ += seed;
    next_u32();
  }

  constexpr std::uint32_t next_u32() {
    const std::uint64_t old = state_;
    state_ = old * 6364136223846793005ULL + increment_;
    const auto xorshifted = static_cast<std::uint32_t>(((old >> 18u) ^ old) >> 27u);
    const auto rot = static_cast<std::uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32u - rot) & 31u));
  }

  // Uniform in [0, bound) without modulo bias (bound > 0).
  constexpr std::uint32_t next_below(std::uint32_t bound) {
    const std::uint32_t threshold = (0u - bound) % bound;
    for (;;) {
      const std::uint32_t r = next_u32();
      if (r >= threshold) return r % bound;
    }
  }

  // Uniform in [lo, hi] (inclusive), lo <= hi.
  constexpr std::int32_t next_in(std::int32_t lo, std::int32_t hi) {
    const auto span = static_cast<std::uint32_t>(static_cast<std::int64_t>(hi) - lo) + 1u;
    if (span == 0) return static_cast<std::int32_t>(next_u32());  // the full 32-bit range
    return static_cast<std::int32_t>(lo + static_cast<std::int64_t>(next_below(span)));
  }

  // Uniform float in [0, 1) with 24 random bits: exact in every float format.
  constexpr float next_float01() { return static_cast<float>(next_u32() >> 8) * (1.0f / 16777216.0f); }

 private:
  std::uint64_t state_ = 0;
  std::uint64_t increment_;
};

}  // namespace facet

#include "backends/soft/texture_lod.h"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <limits>

#include "backends/soft/texture_sampler.h"

namespace facet::soft {

std::int32_t log2_q16(std::uint64_t x) {
  const int msb = 63 - std::countl_zero(x);
  // The mantissa x / 2^msb in [1, 2) as 1.31; squaring it doubles its log2, so
  // each square that reaches 2 is one more fraction bit.
  std::uint64_t m = msb >= 31 ? x >> (msb - 31) : x << (31 - msb);
  std::int32_t fraction = 0;
  for (int bit = 15; bit >= 0; --bit) {
    m = (m * m) >> 31;  // m < 2^32, so m * m < 2^64
    if (m >= (std::uint64_t(1) << 32)) {
      fraction |= 1 << bit;
      m >>= 1;
    }
  }
  return std::int32_t(msb) * (1 << 16) + fraction;
}

std::int32_t triangle_lod(const SoftTexture& t, const TriangleSetup& tri) {
  const std::int32_t* p0 = tri.v[0].screen.varyings;
  const std::int32_t* p1 = tri.v[1].screen.varyings;
  const std::int32_t* p2 = tri.v[2].screen.varyings;
  std::int64_t du1 = std::int64_t(p1[varying_u]) - p0[varying_u], dv1 = std::int64_t(p1[varying_v]) - p0[varying_v];
  std::int64_t du2 = std::int64_t(p2[varying_u]) - p0[varying_u], dv2 = std::int64_t(p2[varying_v]) - p0[varying_v];
  // Differences of 16.16 texcoords reach 2^32: scale them below 2^30 so the
  // cross product (the doubled texcoord area, 32 fraction bits) fits 63 bits.
  const std::int64_t largest = std::max({std::abs(du1), std::abs(dv1), std::abs(du2), std::abs(dv2)});
  int shift = 0;
  while ((largest >> shift) >= (std::int64_t(1) << 30)) ++shift;
  du1 >>= shift, dv1 >>= shift, du2 >>= shift, dv2 >>= shift;
  const std::int64_t cross = du1 * dv2 - du2 * dv1;
  if (cross == 0) return std::numeric_limits<std::int32_t>::min() / 2;
  // log2(rho^2) = log2(texel area2) - log2(pixel area2), in 16.16:
  //   texel area2 = |cross| 2^(2 shift - 32) width height, pixel area2 = area2 / 2^8 (28.4 coordinates).
  const std::int64_t one = 1 << 16;
  const std::int64_t log_rho2 = std::int64_t(log2_q16(std::uint64_t(std::abs(cross)))) + (2 * shift - 32) * one +
                                log2_q16(t.width) + log2_q16(t.height) - log2_q16(std::uint64_t(tri.area2)) + 8 * one;
  // lambda = log2(rho^2) / 2, from 16 fraction bits to lod_frac_bits, floored.
  return std::int32_t(log_rho2 >> (1 + 16 - lod_frac_bits));
}

}  // namespace facet::soft

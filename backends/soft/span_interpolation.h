// What the span loop interpolates per pixel, set up once per triangle so that a
// pixel costs additions and one division (book 4.4.1's incremental Gouraud
// interpolation, made perspective-correct as 4.6's note 3 asks). Integer
// arithmetic only.
//
// Perspective: with edge functions E_i (zero on the edge opposite v_i, E_0 + E_1
// + E_2 = area2) and weights q_i (raster_types.h), M_i = E_i q_i is linear on the
// screen, so it steps exactly, by an integer per pixel. The corrected weights
// are t_i = M_i / S with S = M_0 + M_1 + M_2 (GL ES 2.0 3.5.1's formula, the
// b_i / w_i over their sum), taken per pixel with one division: the reciprocal
// of S. Nothing is subdivided, so t_i is exact up to rounding at every pixel.
// Ranges: E_i <= area2 < 2^40 at covered pixels, q_i <= 2^16, so M_i < 2^56;
// S is shifted right by `shift` (per triangle) to below 2^31 before dividing,
// which leaves it at least 2^30 q_min / q_max. t_i comes out as 0.28 with an
// error under 1 + (q_max / q_min) / 4 units (two truncations): under 2 units
// without perspective, which takes the same path, and under 2^-14 at the
// largest ratio the weights allow (65536).
//
// Depth is affine in screen space: it starts each span at the value the
// barycentrics give there and steps by a per-pixel slope with 16 extra fraction
// bits, so a span of n pixels drifts by under n 2^-16 of a depth unit (under a
// quarter unit across the largest span, 2^14 px); the slope is rounded towards
// zero. The start is a convex combination of the vertices' depths (its 0.28
// weights are never above the exact ones, whose sum is 1) within 8225 units of
// the exact depth there (each weight is off by under 257 units of 2^-28, times
// depth differences under 2^33), so a stepped depth strays outside the range
// of the vertices' depths by under 2^14 units.
//
// Varyings come in groups (colour, texcoords); a draw interpolates only the
// groups its fragments read (VaryingGroup), and of those only the ones whose
// varyings differ between the vertices (an unlit texture's white colour costs
// nothing per pixel), each varying as f_0 + t_1 (f_1 - f_0) + t_2 (f_2 - f_0).
// A group costs only the draws that ask for it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <iterator>

#include "backends/soft/raster_types.h"
#include "backends/soft/triangle_setup.h"

namespace facet::soft {

// Bits of the varying groups a draw interpolates.
enum VaryingGroup : std::uint32_t {
  varyings_color = 1,     // varying_r .. varying_b
  varyings_texcoord = 2,  // varying_u, varying_v
  varyings_lighting = 4,  // varying_nx .. varying_pz: per-pixel lighting's normal and position
  varyings_alpha = 8,     // varying_a, on its own: constant in most draws
};

// The first and one-past-last varying index of each group, in VaryingGroup's bit order.
struct VaryingRange {
  int first, last;
};
constexpr VaryingRange varying_group_ranges[] = {
    {varying_r, varying_b + 1}, {varying_u, varying_v + 1}, {varying_nx, varying_pz + 1}, {varying_a, varying_a + 1}};

// Perspective-correct weights of v1 and v2 at a pixel, unsigned 0.28.
struct PixelWeights {
  std::int64_t t1, t2;
};

// Per-triangle constants of the interpolation.
// All set by setup_interpolants (no default values: it is built per triangle).
struct TriangleInterpolants {
  std::int64_t q[3];             // the vertices' perspective weights, 0.16
  std::int64_t m_step[3];        // per pixel in x: M_1, M_2 and S
  int shift;                     // S >> shift < 2^31 over the whole triangle
  std::int64_t z0, dz1, dz2;     // depth at v0, v1 - v0, v2 - v0 (0.32)
  std::int64_t z_step;           // depth per pixel in x, 0.32 with 16 more fraction bits
  std::uint32_t groups;          // VaryingGroup bits: the varyings fragments read
  std::uint32_t varying_groups;  // those of them whose varyings differ between the vertices
  // f_0, f_1 - f_0, f_2 - f_0 of the draw's groups (those of the others unset).
  std::int64_t base[max_varyings], d1[max_varyings], d2[max_varyings];
};

TriangleInterpolants setup_interpolants(const TriangleSetup& t, std::uint32_t groups);

// The interpolated quantities at one pixel of a span, stepped pixel by pixel.
class SpanCursor {
 public:
  // At the covered pixel whose centre has sub-pixel coordinates (x, y).
  static SpanCursor at_centre(const TriangleSetup& t, const TriangleInterpolants& ip, std::int64_t x, std::int64_t y) {
    return SpanCursor(t, ip, t.edge[1].at(x, y), t.edge[2].at(x, y));
  }

  // At the covered pixel where the edge functions opposite v1 and v2 are e1 and e2.
  SpanCursor(const TriangleSetup& t, const TriangleInterpolants& ip, std::int64_t e1, std::int64_t e2)
      : SpanCursor(t, ip, e1, e2, start_depth(t, ip, e1, e2)) {}

  // The same with the stepped depth z (start_depth()'s format) given: a
  // span that found its first visible pixel by depth alone starts there.
  SpanCursor(const TriangleSetup& t, const TriangleInterpolants& ip, std::int64_t e1, std::int64_t e2, std::int64_t z) {
    m1_ = e1 * ip.q[1];
    m2_ = e2 * ip.q[2];
    s_ = (t.area2 - e1 - e2) * ip.q[0] + m1_ + m2_;
    z_ = z;
  }

  // Depth at a span's first pixel from its 0.28 barycentrics, as 0.32 with 16
  // more fraction bits; the span steps it by ip.z_step a pixel.
  static std::int64_t start_depth(const TriangleSetup& t, const TriangleInterpolants& ip, std::int64_t e1,
                                  std::int64_t e2) {
    const auto b1 = std::int64_t((std::uint64_t(e1) * t.inv_area) >> 32);
    const auto b2 = std::int64_t((std::uint64_t(e2) * t.inv_area) >> 32);
    return (ip.z0 << 16) + ((b1 * ip.dz1 + b2 * ip.dz2) >> (barycentric_bits - 16));
  }

  void step(const TriangleInterpolants& ip) {
    m1_ += ip.m_step[0];
    m2_ += ip.m_step[1];
    s_ += ip.m_step[2];
    z_ += ip.z_step;
  }

  // Depth, unsigned 0.32.
  // Clamped, since rounding can step it just past the range at a triangle on the
  // near or far plane; one test of the bits above the depth's passes every other
  // pixel (z_ >> 16 is in [0, 2^32) exactly when z_ is in [0, 2^48)).
  // A triangle whose stepped depth cannot leave the range (span_shaders.h's
  // in_range()) skips the test.
  template <bool Clamp = true>
  std::uint32_t depth() const {
    return depth_of<Clamp>(z_);
  }

  // The depth of a stepped depth z.
  template <bool Clamp = true>
  static std::uint32_t depth_of(std::int64_t z) {
    if constexpr (Clamp) {
      if (std::uint64_t(z) >> 48 != 0) [[unlikely]]
        return z < 0 ? 0u : 0xFFFFFFFFu;
    }
    return std::uint32_t(std::uint64_t(z) >> 16);
  }

  PixelWeights weights(const TriangleInterpolants& ip) const {
    // m_i <= s < 2^31, so r < 2^62 / s and m_i r <= 2^62.
    const auto s = std::uint64_t(s_) >> ip.shift;
    const std::uint64_t r = (std::uint64_t(1) << 62) / s;
    constexpr int down = 62 - barycentric_bits;
    return {std::int64_t(((std::uint64_t(m1_) >> ip.shift) * r) >> down),
            std::int64_t(((std::uint64_t(m2_) >> ip.shift) * r) >> down)};
  }

 private:
  std::int64_t m1_ = 0, m2_ = 0, s_ = 0;  // E_1 q_1, E_2 q_2, sum of E_i q_i
  std::int64_t z_ = 0;                    // depth << 16
};

// One varying: f_0 + t_1 (f_1 - f_0) + t_2 (f_2 - f_0). |f_i - f_0| < 2^33 and
// t_i <= 2^28, so each product stays below 2^61.
inline std::int64_t interpolate_varying(const TriangleInterpolants& ip, PixelWeights w, int i) {
  return ip.base[i] + ((w.t1 * ip.d1[i] + w.t2 * ip.d2[i]) >> barycentric_bits);
}

// A pixel's varyings before interpolation: the base values of the draw's groups
// (the constant groups' values for the whole triangle), zero elsewhere.
void start_varyings(const TriangleInterpolants& ip, std::int64_t out[max_varyings]);

template <int First, int Last>
void interpolate_group(const TriangleInterpolants& ip, PixelWeights w, std::int64_t out[max_varyings]) {
#pragma GCC unroll 8
  for (int i = First; i < Last; ++i) out[i] = interpolate_varying(ip, w, i);
}

// Sets the varying groups of a pixel's 16.16 varyings; the caller starts from
// TriangleInterpolants::base, which holds the constant ones.
inline void interpolate_varyings(const TriangleInterpolants& ip, PixelWeights w, std::int64_t out[max_varyings]) {
  // The two common sets (Gouraud colour, with or without a texture) with one
  // test each, ahead of the general chain's test per group.
  if (ip.varying_groups == varyings_color) return interpolate_group<varying_r, varying_b + 1>(ip, w, out);
  if (ip.varying_groups == (varyings_color | varyings_texcoord)) {
    interpolate_group<varying_r, varying_b + 1>(ip, w, out);
    return interpolate_group<varying_u, varying_v + 1>(ip, w, out);
  }
  if (ip.varying_groups & varyings_color) interpolate_group<varying_r, varying_b + 1>(ip, w, out);
  if (ip.varying_groups & varyings_alpha) out[varying_a] = interpolate_varying(ip, w, varying_a);
  if (ip.varying_groups & varyings_texcoord) interpolate_group<varying_u, varying_v + 1>(ip, w, out);
  if (ip.varying_groups & varyings_lighting) interpolate_group<varying_nx, varying_pz + 1>(ip, w, out);
}

}  // namespace facet::soft

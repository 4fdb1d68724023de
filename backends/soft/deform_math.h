// The arithmetic of vertex deformation (book 6.3; glTF 2.0 "Skins" and "Morph
// Targets"), once per build: the number formats of a mesh's skin weights and of
// a draw's joint matrices and morph weights, and the per-vertex operations
// deform.cpp builds every vertex from (inline: they run per vertex). deform.h
// says what is computed; this header says how exactly.
//
// Float build: plain float in a fixed order (-ffp-contract=off, so the same bits
// on every CPU): the blended matrix M = ((0 + w_0 J_0) + w_1 J_1) + ... over
// the non-zero weights in influence order, then M p row by row as
// ((m_0 x + m_1 y) + m_2 z) + t; morphing p + w_0 dp_0 + w_1 dp_1 + ... in
// target order. The per-vertex loops are unrolled (#pragma GCC unroll), as
// -O2 would not.
//
// Fixed build (Q16.16 positions and normals, runtime/math/fixed.h): each sum of
// products is exact in 64 bits and rounded once, to nearest with ties away from
// zero, then saturated, like the rest of facet's fixed point:
// - skin weights are Q2.30, and create_mesh refuses a vertex whose weights sum
//   to 2 or more, so that no blend below leaves int64;
// - a draw's joint matrices are converted once per draw: the upper 3x3 to Qf,
//   f in 16..30 the most fractional bits that hold the largest entry of the
//   draw's joints with a bit to spare (rotations keep 29 bits, a scale of 100
//   still 23; entries beyond +-16384 are clamped there), the translation to
//   Q16.16;
// - the blended 3x3 is rounded once to Qf, the blended translation kept exact,
//   and M p + t is one exact sum (its last two terms added with overflow
//   checks, so that it saturates rather than wraps) rounded once to Q16.16;
// - morph weights are Q8.24, clamped to +-16, and p + sum w_t dp_t is one
//   exact sum rounded once to Q16.16;
// - a skinned normal is scaled by a power of two so that its largest component
//   lies in [1, 2]: its direction keeps 17 bits however small the joints'
//   scale. The vertex stage normalizes every normal it lights with, so a
//   positive factor changes no colour. (Normal components beyond +-16384 give
//   a defined but meaningless direction.)
// A skinned position is so within half a step (7.6e-6) of the exact result for
// the converted matrices and weights; the conversions add at most 2^-(f+1) |p|
// per matrix entry, half a step of translation and 2^-31 |J p| per weight.
// A morphed position is rounded to Q16.16 before it is skinned, as the mesh's
// own are (deform.h gives the measured bounds).
#pragma once

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "runtime/math/real.h"

namespace facet::soft {

#if FACET_FIXED_POINT

using SkinWeight = std::int32_t;   // Q2.30: [0, 2), step 2^-30; a vertex's four sum below 2
using MorphWeight = std::int32_t;  // Q8.24 within [-16, 16], step 2^-24

// A joint matrix: the upper 3x3 column-major (linear[3c + r] is row r of
// column c) in its palette's Qf, the translation in Q16.16.
struct JointMatrix {
  std::int32_t linear[9];
  std::int32_t translation[3];
};

#else

using SkinWeight = float;
using MorphWeight = float;

// A joint matrix: the columns of the upper 3x3, and the translation.
struct JointMatrix {
  glm::vec3 column[3];
  glm::vec3 translation;
};

#endif

// A draw's joint matrices as deform.cpp reads them (matrices null: not skinned).
struct JointPalette {
  const JointMatrix* matrices = nullptr;
  int frac_bits = 16;  // fixed build: the upper 3x3's fractional bits (above)
};

// Whether create_mesh can keep a vertex's four weights (the fixed build's
// range: their sum below 2), and a weight as kept.
bool skin_weights_fit(const float* weights);
SkinWeight to_skin_weight(float weight);
MorphWeight to_morph_weight(float weight);

// Converts `count` joint matrices (affine: the bottom row is taken as 0 0 0 1)
// into out, once per draw.
JointPalette convert_joints(const glm::mat4* matrices, std::uint32_t count, JointMatrix* out);

#if FACET_FIXED_POINT

namespace deform_detail {

inline std::int32_t saturated(std::int64_t x) {
  return x < math::detail::raw_min   ? math::detail::raw_min
         : x > math::detail::raw_max ? math::detail::raw_max
                                     : std::int32_t(x);
}

// x / 2^shift (shift >= 1) rounded to nearest, ties away from zero, as fixed.h
// rounds (adding half, less one for negatives, then flooring), for |x| below
// 2^63 - 2^(shift - 1): fixed.h's general round_shift, which takes magnitude
// and sign apart, costs about twice the instructions.
inline std::int64_t rounded_shift(std::int64_t x, int shift) {
  return (x + (std::int64_t{1} << (shift - 1)) + (x >> 63)) >> shift;
}

// a + b + c + d where a + b cannot overflow: the last two added with overflow
// checks, then / 2^shift rounded and saturated to int32.
inline std::int32_t rounded_sum(std::int64_t a_plus_b, std::int64_t c, std::int64_t d, int shift) {
  std::int64_t sum = 0, biased = 0;
  if (__builtin_add_overflow(a_plus_b, c, &sum)) return c < 0 ? math::detail::raw_min : math::detail::raw_max;
  if (__builtin_add_overflow(sum, d, &sum)) return d < 0 ? math::detail::raw_min : math::detail::raw_max;
  if (__builtin_add_overflow(sum, (std::int64_t{1} << (shift - 1)) + (sum >> 63), &biased))
    return sum < 0 ? math::detail::raw_min : math::detail::raw_max;
  return saturated(biased >> shift);
}

}  // namespace deform_detail

struct BlendedJoint {
  std::int32_t linear[9];       // Qf, column-major
  std::int64_t translation[3];  // Q(f + 16), exact
  int frac_bits;
};

inline bool is_zero(SkinWeight w) { return w == 0; }

// The weights sum to less than 2^31 (create_mesh), the 3x3 entries are below
// 2^30 and the translations at most 2^31 (convert_joints), so the sums stay
// below 2^61 and 2^62, and the blended 3x3 within int32.
inline BlendedJoint blend_joints(const JointPalette& palette, const std::array<std::uint16_t, 4>& joints,
                                 const std::array<SkinWeight, 4>& weights) {
  std::int64_t linear[9] = {}, translation[3] = {};
#pragma GCC unroll 4
  for (int i = 0; i < 4; ++i) {
    if (is_zero(weights[i])) continue;
    const JointMatrix& j = palette.matrices[joints[i]];
    const std::int64_t w = weights[i];
#pragma GCC unroll 9
    for (int k = 0; k < 9; ++k) linear[k] += w * j.linear[k];
#pragma GCC unroll 3
    for (int k = 0; k < 3; ++k) translation[k] += w * j.translation[k];  // Q46
  }
  BlendedJoint m;
  const int f = palette.frac_bits;
  m.frac_bits = f;
#pragma GCC unroll 9
  for (int k = 0; k < 9; ++k) m.linear[k] = std::int32_t(deform_detail::rounded_shift(linear[k], 30));
#pragma GCC unroll 3
  for (int k = 0; k < 3; ++k)
    m.translation[k] = f == 30 ? translation[k] : deform_detail::rounded_shift(translation[k], 30 - f);
  return m;
}

// Each product of a 3x3 entry and a Q16.16 coordinate is below 2^62, so two
// of them sum within int64.
inline rvec3 apply_to_position(const BlendedJoint& m, const rvec3& p) {
  const std::int64_t x = p.x.raw(), y = p.y.raw(), z = p.z.raw();
  const auto row = [&](int r) {
    return real::from_raw(deform_detail::rounded_sum(m.linear[r] * x + m.linear[3 + r] * y, m.linear[6 + r] * z,
                                                     m.translation[r], m.frac_bits));
  };
  return {row(0), row(1), row(2)};
}

// The rows in modular arithmetic (defined for any input, exact while the
// normal's components are within +-16384), then scaled by a power of two so
// that the largest magnitude is in [2^16, 2^17].
inline rvec3 apply_to_normal(const BlendedJoint& m, const rvec3& n) {
  const std::uint64_t x = std::uint64_t(std::int64_t{n.x.raw()}), y = std::uint64_t(std::int64_t{n.y.raw()}),
                      z = std::uint64_t(std::int64_t{n.z.raw()});
  std::int64_t v[3];
  for (int r = 0; r < 3; ++r)
    v[r] =
        std::int64_t(std::uint64_t(std::int64_t{m.linear[r]}) * x + std::uint64_t(std::int64_t{m.linear[3 + r]}) * y +
                     std::uint64_t(std::int64_t{m.linear[6 + r]}) * z);
  const std::uint64_t largest =
      std::max({math::detail::magnitude(v[0]), math::detail::magnitude(v[1]), math::detail::magnitude(v[2])});
  if (largest == 0) return rvec3(real(0));
  const int shift = int(std::bit_width(largest)) - 17;
  rvec3 out;
  for (int i = 0; i < 3; ++i) {
    const std::uint64_t u = std::uint64_t(v[i]);
    const std::int64_t c =
        shift > 0 ? std::int64_t(u + (std::uint64_t{1} << (shift - 1)) + std::uint64_t(v[i] >> 63)) >> shift
                  : std::int64_t(u << -shift);
    out[i] = real::from_raw(std::int32_t(c));  // |c| <= 2^17
  }
  return out;
}

// Morph weights are at most 16 (2^28 raw) and displacements below 2^31, so
// each product is below 2^59 and eight of them and the base (below 2^55) sum
// to less than 2^63 - 2^23.
inline rvec3 morph(const rvec3& base, const MorphWeight* weights, const rvec3* const* displacements,
                   std::uint32_t count, std::uint32_t v) {
  std::int64_t x = std::int64_t{base.x.raw()} * (std::int64_t{1} << 24);
  std::int64_t y = std::int64_t{base.y.raw()} * (std::int64_t{1} << 24);
  std::int64_t z = std::int64_t{base.z.raw()} * (std::int64_t{1} << 24);
  for (std::uint32_t t = 0; t < count; ++t) {
    const rvec3& d = displacements[t][v];
    const std::int64_t w = weights[t];
    x += w * d.x.raw();
    y += w * d.y.raw();
    z += w * d.z.raw();
  }
  using deform_detail::rounded_shift, deform_detail::saturated;
  return {real::from_raw(saturated(rounded_shift(x, 24))), real::from_raw(saturated(rounded_shift(y, 24))),
          real::from_raw(saturated(rounded_shift(z, 24)))};
}

#else

struct BlendedJoint {
  JointMatrix m;
};

inline bool is_zero(SkinWeight w) { return w == 0.0f; }

inline BlendedJoint blend_joints(const JointPalette& palette, const std::array<std::uint16_t, 4>& joints,
                                 const std::array<SkinWeight, 4>& weights) {
  BlendedJoint b{};
#pragma GCC unroll 4
  for (int i = 0; i < 4; ++i) {
    if (is_zero(weights[i])) continue;
    const JointMatrix& j = palette.matrices[joints[i]];
    const float w = weights[i];
    b.m.column[0] = b.m.column[0] + w * j.column[0];
    b.m.column[1] = b.m.column[1] + w * j.column[1];
    b.m.column[2] = b.m.column[2] + w * j.column[2];
    b.m.translation = b.m.translation + w * j.translation;
  }
  return b;
}

// Per row ((m_0 x + m_1 y) + m_2 z) + t, as vectors of the columns.
inline rvec3 apply_to_position(const BlendedJoint& b, const rvec3& p) {
  return ((b.m.column[0] * p.x + b.m.column[1] * p.y) + b.m.column[2] * p.z) + b.m.translation;
}

inline rvec3 apply_to_normal(const BlendedJoint& b, const rvec3& n) {
  return (b.m.column[0] * n.x + b.m.column[1] * n.y) + b.m.column[2] * n.z;
}

inline rvec3 morph(const rvec3& base, const MorphWeight* weights, const rvec3* const* displacements,
                   std::uint32_t count, std::uint32_t v) {
  rvec3 p = base;
  for (std::uint32_t t = 0; t < count; ++t) p = p + weights[t] * displacements[t][v];
  return p;
}

#endif

}  // namespace facet::soft

#include "backends/soft/snap.h"

#include <algorithm>

#include "runtime/math/saturate.h"

namespace facet::soft {
namespace {

constexpr std::int64_t depth_one = std::int64_t(1) << 32;

std::uint32_t clamp_depth(std::int64_t z) { return std::uint32_t(std::clamp<std::int64_t>(z, 0, depth_one - 1)); }

std::uint32_t clamp_weight(std::int64_t q) {
  return std::uint32_t(std::clamp<std::int64_t>(q, 1, std::int64_t(1) << perspective_bits));
}

// A snapped x or y held to raster_types.h's +-2^18 sub-pixels. Clipping against
// the guard band already keeps every vertex there; the clamp is for the
// degenerate ones it cannot (a clipped vertex at w = 0), so that no edge
// function downstream leaves its range whatever the input.
std::int32_t clamp_screen(std::int64_t v) {
  constexpr std::int64_t limit = std::int64_t(max_screen_pixels) << subpixel_bits;
  return std::int32_t(std::clamp(v, -limit, limit));
}

std::int32_t clamp_int32(std::int64_t v) { return std::int32_t(std::clamp<std::int64_t>(v, INT32_MIN, INT32_MAX)); }

#if FACET_FIXED_POINT
// Division rounding to nearest, ties towards +infinity, for a positive divisor.
std::int64_t div_round(std::int64_t n, std::int64_t d) {
  const std::int64_t num = 2 * n + d;
  const std::int64_t den = 2 * d;
  const std::int64_t q = num / den;
  return (num % den != 0 && num < 0) ? q - 1 : q;  // floor division
}

// w_min x 2^16, the numerator of every weight of a polygon, formed once for it.
using Numerator = std::int64_t;
Numerator weight_numerator(real w_min) { return Numerator(w_min.raw()) << perspective_bits; }

std::uint32_t perspective_weight(Numerator numerator, real w) { return clamp_weight(numerator / w.raw()); }

std::uint8_t snap_channel(real v) {
  return std::uint8_t(std::clamp<std::int64_t>((std::int64_t(v.raw()) * 255 + (1 << 15)) >> 16, 0, 255));
}

std::int32_t snap_linear(real v) {
  return std::int32_t(std::clamp<std::int64_t>((std::int64_t(v.raw()) * linear_one + (1 << 15)) >> 16, 0, linear_one));
}

std::int32_t snap_color_varying(real v) { return clamp_int32(std::int64_t(v.raw()) * 255); }
std::int32_t snap_other_varying(real v) { return v.raw(); }
#else
// floor(v + 0.5) without a call into libm (GCC inlines std::floor only with
// SSE4.1), at several calls per vertex and per triangle; saturating, NaN -> 0
// (runtime/math/saturate.h), so a degenerate vertex (w = 0: 0 / 0) is defined.
constexpr std::int64_t round_to_int(double v) { return round_saturated(v); }

// A coordinate's offset from the viewport's corner, rounded and held within
// +-2^32 so that adding the corner cannot overflow; clamp_screen does the rest.
constexpr std::int64_t round_offset(double v) {
  return round_clamped(v, -(std::int64_t(1) << 32), std::int64_t(1) << 32);
}

// w_min x 2^16, the numerator of every weight of a polygon, formed once for it.
using Numerator = double;
Numerator weight_numerator(real w_min) { return double(w_min) * double(1 << perspective_bits); }

// round(w_min / w x 2^16), as (w_min x 2^16) / w: scaling by a power of two is
// exact, so the quotient is the same double.
std::uint32_t perspective_weight(Numerator numerator, real w) {
  return clamp_weight(round_to_int(numerator / double(w)));
}

std::uint8_t snap_channel(real v) {
  return std::uint8_t(std::clamp<std::int64_t>(round_to_int(double(v) * 255.0), 0, 255));
}

std::int32_t snap_linear(real v) {
  return std::int32_t(std::clamp<std::int64_t>(round_to_int(double(v) * linear_one), 0, linear_one));
}

// v x 255 x 2^16 in one multiply: a float times 255 x 2^16 needs at most 32
// significant bits, so the product is exact, the same double as in two steps.
std::int32_t snap_color_varying(real v) { return clamp_int32(round_to_int(double(v) * (255.0 * 65536.0))); }

std::int32_t snap_other_varying(real v) { return clamp_int32(round_to_int(double(v) * 65536.0)); }
#endif

// The nearest vertex's weight is exactly 1 (2^16) either way; no division for it.
std::uint32_t vertex_weight(real w, real w_min, Numerator numerator) {
  return w == w_min ? 1u << perspective_bits : perspective_weight(numerator, w);
}

// Colours first, then the rest: two loops, not a test per varying. The whole
// colour, which nearly every snap_vertex asks for, is written out.
void snap_varyings_unmarked(const ClipVertex& v, int first, int last, ScreenVertex& s) {
  if (first == varying_r && last >= varying_u) {
    s.varyings[varying_r] = snap_color_varying(v.varyings[varying_r]);
    s.varyings[varying_g] = snap_color_varying(v.varyings[varying_g]);
    s.varyings[varying_b] = snap_color_varying(v.varyings[varying_b]);
    s.varyings[varying_a] = snap_color_varying(v.varyings[varying_a]);
    first = varying_u;
  }
  const int colors_end = std::min(last, varying_u);
  for (int i = first; i < colors_end; ++i) s.varyings[i] = snap_color_varying(v.varyings[i]);
  for (int i = std::max(first, varying_u); i < last; ++i) s.varyings[i] = snap_other_varying(v.varyings[i]);
}

// Unsigned compares, one a value: z in [margin, 2^32 - margin), and a channel's
// (f + 2^11) >> 12 in [0, linear_one], that is f + 2^11 in [0, (linear_one + 1) 2^12).
[[gnu::always_inline]] inline void mark_unclamped_inline(ScreenVertex& s) {
  constexpr std::uint32_t margin = depth_stray;
  constexpr std::uint64_t channel_end = std::uint64_t(linear_one + 1) << 12;
  const auto outside = [&](int i) { return std::uint64_t(std::int64_t(s.varyings[i]) + (1 << 11)) >= channel_end; };
  const bool depth = s.z - margin < 0u - 2 * margin;
  const bool rgb = !(outside(varying_r) | outside(varying_g) | outside(varying_b));
  s.unclamped = (depth ? unclamped_depth : 0u) | (rgb ? unclamped_rgb : 0u);
}

}  // namespace

void mark_unclamped(ScreenVertex& s) { mark_unclamped_inline(s); }

void snap_varyings(const ClipVertex& v, int first, int last, ScreenVertex& s) {
  snap_varyings_unmarked(v, first, last, s);
  mark_unclamped_inline(s);
}

void snap_colors(const rvec4& c, ScreenVertex& s) {
  s.varyings[varying_r] = snap_color_varying(c.x);
  s.varyings[varying_g] = snap_color_varying(c.y);
  s.varyings[varying_b] = snap_color_varying(c.z);
  s.varyings[varying_a] = snap_color_varying(c.w);
  mark_unclamped_inline(s);
}

#if FACET_FIXED_POINT
// All raw Q16.16 integers: x/w is formed as one 64-bit division per coordinate.
// w is at least one raw unit: a clipped vertex can land on w = 0 (an edge
// through the clip-space origin), which would divide by zero.
std::int64_t divisor_w(const ClipVertex& v) { return std::max<std::int64_t>(v.position.w.raw(), 1); }

[[gnu::always_inline]] inline std::int32_t snapped_row(const ClipVertex& v, const SnapViewport& vp) {
  const std::int64_t half_h = std::int64_t(vp.height) * (subpixel_one / 2);
  return clamp_screen(vp.y * subpixel_one + half_h - div_round(v.position.y.raw() * half_h, divisor_w(v)));
}

ScreenVertex snap_vertex(const ClipVertex& v, const SnapViewport& vp, int varyings) {
  const std::int64_t w = divisor_w(v);
  ScreenVertex s;
  const std::int64_t half_w = std::int64_t(vp.width) * (subpixel_one / 2);
  s.x = clamp_screen(vp.x * subpixel_one + half_w + div_round(v.position.x.raw() * half_w, w));
  s.y = snapped_row(v, vp);
  s.z = clamp_depth((std::int64_t(1) << 31) + div_round(std::int64_t(v.position.z.raw()) * (std::int64_t(1) << 31), w));
  snap_varyings_unmarked(v, 0, varyings, s);
  mark_unclamped_inline(s);
  return s;
}
#else
// Double precision for the divide and the depth, so that a float build's depth
// keeps more than float's 24 bits; rounding is explicit and deterministic.
[[gnu::always_inline]] inline std::int32_t snapped_row(const ClipVertex& v, const SnapViewport& vp) {
  const double half_h = double(vp.height) * (subpixel_one / 2);
  return clamp_screen(vp.y * subpixel_one +
                      round_offset(half_h - double(v.position.y) / double(v.position.w) * half_h));
}

ScreenVertex snap_vertex(const ClipVertex& v, const SnapViewport& vp, int varyings) {
  const double w = v.position.w;
  const double half_w = double(vp.width) * (subpixel_one / 2);
  ScreenVertex s;
  s.x = clamp_screen(vp.x * subpixel_one + round_offset(half_w + double(v.position.x) / w * half_w));
  s.y = snapped_row(v, vp);
  s.z = clamp_depth(round_to_int((double(v.position.z) / w + 1.0) * 2147483648.0));
  snap_varyings_unmarked(v, 0, varyings, s);
  mark_unclamped_inline(s);
  return s;
}
#endif

std::int32_t snap_row(const ClipVertex& v, const SnapViewport& vp) { return snapped_row(v, vp); }

void perspective_weights(const real* w, int count, SnappedVertex* out) {
  if (count == 3) {  // a triangle, nearly every call: the same steps, without the loops
    const real w_min = std::min(std::min(w[0], w[1]), w[2]);
    const Numerator numerator = weight_numerator(w_min);
    out[0].q = vertex_weight(w[0], w_min, numerator);
    out[1].q = vertex_weight(w[1], w_min, numerator);
    out[2].q = vertex_weight(w[2], w_min, numerator);
    return;
  }
  real w_min = w[0];
  for (int i = 1; i < count; ++i) w_min = std::min(w_min, w[i]);
  const Numerator numerator = weight_numerator(w_min);
  for (int i = 0; i < count; ++i) out[i].q = vertex_weight(w[i], w_min, numerator);
}

void snap_polygon(const ClipVertex* in, int count, const SnapViewport& viewport, SnappedVertex* out) {
  real w[max_polygon_vertices] = {};
  for (int i = 0; i < count; ++i) {
    out[i].screen = snap_vertex(in[i], viewport);
    w[i] = in[i].position.w;
  }
  perspective_weights(w, count, out);
}

LinearColor snap_color(const rvec4& c) {
  return {snap_linear(c.x), snap_linear(c.y), snap_linear(c.z), snap_channel(c.w)};
}

}  // namespace facet::soft

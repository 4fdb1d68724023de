#include "backends/soft/span_rasterizer.h"

#include <algorithm>

#include "backends/soft/fragment.h"
#include "backends/soft/int_div.h"
#include "backends/soft/texture_lod.h"
#include "runtime/render/pixel_codec.h"

namespace facet::soft {
namespace {

// Narrows [x0, x1] to the pixels of row y inside one edge. With X = 16 px + 8,
// the pixel is inside when E(X, Y) > 0, or == 0 on a top-left edge.
void clip_span_to_edge(const EdgeFunction& e, std::int64_t row_y, std::int32_t& x0, std::int32_t& x1) {
  const std::int64_t bias = e.top_left ? 0 : 1;  // E - bias >= 0 is the test
  const std::int64_t k = e.a * (subpixel_one / 2) + e.b * row_y + e.c - bias;
  const std::int64_t step = e.a * subpixel_one;  // change of E per pixel in x
  if (step == 0) {
    if (k < 0) x1 = x0 - 1;
    return;
  }
  if (step > 0) {
    x0 = std::int32_t(std::max<std::int64_t>(x0, ceil_div(-k, step)));
  } else {
    x1 = std::int32_t(std::min<std::int64_t>(x1, floor_div(k, -step)));
  }
}

// Barycentric weights (0.28) of a covered pixel from its edge functions.
struct Weights {
  std::int64_t b1, b2;
};

Weights barycentrics(const TriangleSetup& t, std::int64_t e1, std::int64_t e2) {
  return {std::int64_t((std::uint64_t(e1) * t.inv_area) >> 32), std::int64_t((std::uint64_t(e2) * t.inv_area) >> 32)};
}

// Perspective correction: b'_i = b_i q_i / sum_j b_j q_j.
Weights perspective_correct(const TriangleSetup& t, Weights w) {
  const std::int64_t b0 = (std::int64_t(1) << barycentric_bits) - w.b1 - w.b2;
  const std::int64_t l0 = std::max<std::int64_t>(b0, 0) * t.v[0].q;
  const std::int64_t l1 = w.b1 * t.v[1].q;
  const std::int64_t l2 = w.b2 * t.v[2].q;
  const std::int64_t sum = (l0 + l1 + l2) >> 12;
  if (sum == 0) return w;
  return {(l1 << 16) / sum, (l2 << 16) / sum};
}

std::uint32_t interpolate_depth(const TriangleSetup& t, Weights w) {
  const std::int64_t z0 = t.v[0].screen.z;
  const std::int64_t dz = w.b1 * (std::int64_t(t.v[1].screen.z) - z0) + w.b2 * (std::int64_t(t.v[2].screen.z) - z0);
  return std::uint32_t(std::clamp<std::int64_t>(z0 + (dz >> barycentric_bits), 0, 0xFFFFFFFFll));
}

std::int64_t interpolate_varying(const TriangleSetup& t, Weights w, int i) {
  const std::int64_t v0 = t.v[0].screen.varyings[i];
  const std::int64_t dv = w.b1 * (t.v[1].screen.varyings[i] - v0) + w.b2 * (t.v[2].screen.varyings[i] - v0);
  return v0 + (dv >> barycentric_bits);
}

Rgba8 shade(const TriangleSetup& t, const RasterState& state, Weights w) {
  if (state.flat && !state.texture) return state.flat_color;
  const Weights pw = t.perspective ? perspective_correct(t, w) : w;
  const Rgba8 color = state.flat ? state.flat_color
                                 : Rgba8{to_channel(interpolate_varying(t, pw, varying_r)),
                                         to_channel(interpolate_varying(t, pw, varying_g)),
                                         to_channel(interpolate_varying(t, pw, varying_b)),
                                         to_channel(interpolate_varying(t, pw, varying_a))};
  if (!state.texture) return color;
  const Rgba8 texel =
      texel_at(state, interpolate_varying(t, pw, varying_u), interpolate_varying(t, pw, varying_v));
  return modulate(color, texel);
}

// One span, compiled per pixel format (Codec), depth format (Depth) and whether
// the draw blends or tests alpha (fragment.h's blends()): the innermost loop of
// the renderer, with no per-pixel switch on any of them, and the opaque loop as
// it was before blending existed.
template <class Codec, class Depth, bool Blended>
std::uint64_t rasterize_span(const TriangleSetup& t, const RasterState& state, const RasterTarget& target,
                             std::int32_t py, std::int32_t x0, std::int32_t x1) {
  const std::int64_t row_y = std::int64_t(py) * subpixel_one + subpixel_one / 2;
  const std::int64_t start_x = std::int64_t(x0) * subpixel_one + subpixel_one / 2;
  std::int64_t e1 = t.edge[1].at(start_x, row_y);
  std::int64_t e2 = t.edge[2].at(start_x, row_y);
  const std::int64_t step1 = t.edge[1].a * subpixel_one;
  const std::int64_t step2 = t.edge[2].a * subpixel_one;
  const std::int32_t sy = py - target.origin_y;
  std::uint8_t* color = target.color + std::int64_t(sy) * target.color_stride +
                        std::int64_t(x0 - target.origin_x) * Codec::bytes;
  Depth* depth = target.depth && state.depth_test
                     ? reinterpret_cast<Depth*>(target.depth + std::int64_t(sy) * target.depth_stride) +
                           (x0 - target.origin_x)
                     : nullptr;
  std::uint64_t written = 0;
  for (std::int32_t px = x0; px <= x1; ++px, e1 += step1, e2 += step2, color += Codec::bytes) {
    const Weights w = barycentrics(t, e1, e2);
    if constexpr (Blended) {
      const std::uint32_t z = depth ? interpolate_depth(t, w) : 0;
      written += write_blended_fragment<Codec>(state, target, px, py, color, depth, z, [&] { return shade(t, state, w); });
      if (depth) ++depth;
      continue;
    }
    if (depth) {
      const bool pass = depth_pass(state, depth, interpolate_depth(t, w));
      ++depth;
      if (!pass) continue;
    }
    Rgba8 c = shade(t, state, w);
    if (target.dither) c = pixel_codec::dither_565(c, px, py);
    Codec::encode(c, color);
    ++written;
  }
  return written;
}

template <class Codec, class Depth, bool Blended>
std::uint64_t rasterize_rows(const TriangleSetup& t, const RasterState& state, const RasterTarget& target) {
  const Rect& b = target.bounds;
  const std::int32_t y0 = std::max(t.min_y, b.y);
  const std::int32_t y1 = std::min(t.max_y, b.y + b.height - 1);
  std::uint64_t written = 0;
  for (std::int32_t py = y0; py <= y1; ++py) {
    const std::int64_t row_y = std::int64_t(py) * subpixel_one + subpixel_one / 2;
    std::int32_t x0 = std::max(t.min_x, b.x);
    std::int32_t x1 = std::min(t.max_x, b.x + b.width - 1);
    for (const EdgeFunction& e : t.edge) clip_span_to_edge(e, row_y, x0, x1);
    if (x0 <= x1) written += rasterize_span<Codec, Depth, Blended>(t, state, target, py, x0, x1);
  }
  return written;
}

template <bool Blended>
std::uint64_t rasterize_formats(const TriangleSetup& t, const RasterState& state, const RasterTarget& target) {
  return pixel_codec::with_pixel_codec(target.format, [&](auto codec) {
    using Codec = decltype(codec);
    return target.depth_format == DepthFormat::d16 ? rasterize_rows<Codec, std::uint16_t, Blended>(t, state, target)
                                                   : rasterize_rows<Codec, std::uint32_t, Blended>(t, state, target);
  });
}

}  // namespace

// A filtered or mipmapped texture is sampled at the triangle's level of detail
// (texture_lod.h: chosen per triangle, not per pixel).
std::uint64_t rasterize_triangle(const TriangleSetup& t, const RasterState& state, const RasterTarget& target) {
  RasterState s = state;
  if (s.texture && !s.texture->nearest_only) s.texture_lod = triangle_lod(*s.texture, t);
  return blends(s) ? rasterize_formats<true>(t, s, target) : rasterize_formats<false>(t, s, target);
}

}  // namespace facet::soft

#include "backends/soft/span_rasterizer.h"

#include <algorithm>

#include "backends/soft/depth_test.h"

namespace facet::soft {
namespace {

// floor(n / d) and ceil(n / d) for d > 0.
std::int64_t floor_div(std::int64_t n, std::int64_t d) { return n >= 0 ? n / d : -((-n + d - 1) / d); }
std::int64_t ceil_div(std::int64_t n, std::int64_t d) { return n >= 0 ? (n + d - 1) / d : -((-n) / d); }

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

std::uint8_t to_channel(std::int64_t v) {
  const std::int64_t c = (v + (1 << (varying_frac_bits - 1))) >> varying_frac_bits;
  return std::uint8_t(std::clamp<std::int64_t>(c, 0, 255));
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
  if (state.flat) return state.flat_color;
  const Weights pw = t.perspective ? perspective_correct(t, w) : w;
  return {to_channel(interpolate_varying(t, pw, varying_r)), to_channel(interpolate_varying(t, pw, varying_g)),
          to_channel(interpolate_varying(t, pw, varying_b)), to_channel(interpolate_varying(t, pw, varying_a))};
}

// Depth test and write for one pixel; true when the pixel is to be coloured.
bool depth_pass(const RasterState& state, const RasterTarget& target, std::uint8_t* depth_row, std::int32_t sx,
                std::uint32_t z) {
  if (!state.depth_test || !depth_row) return true;
  if (target.depth_format == DepthFormat::d16) {
    auto* d = reinterpret_cast<std::uint16_t*>(depth_row) + sx;
    const auto z16 = std::uint16_t(z >> 16);
    if (!depth_compare(state.depth_compare, z16, *d)) return false;
    if (state.depth_write) *d = z16;
  } else {
    auto* d = reinterpret_cast<std::uint32_t*>(depth_row) + sx;
    if (!depth_compare(state.depth_compare, z, *d)) return false;
    if (state.depth_write) *d = z;
  }
  return true;
}

std::uint64_t rasterize_span(const TriangleSetup& t, const RasterState& state, const RasterTarget& target,
                             std::int32_t py, std::int32_t x0, std::int32_t x1) {
  const std::int64_t row_y = std::int64_t(py) * subpixel_one + subpixel_one / 2;
  const std::int64_t start_x = std::int64_t(x0) * subpixel_one + subpixel_one / 2;
  std::int64_t e1 = t.edge[1].at(start_x, row_y);
  std::int64_t e2 = t.edge[2].at(start_x, row_y);
  const std::int64_t step1 = t.edge[1].a * subpixel_one;
  const std::int64_t step2 = t.edge[2].a * subpixel_one;
  const std::int32_t sy = py - target.origin_y;
  std::uint8_t* color_row = target.color + std::int64_t(sy) * target.color_stride;
  std::uint8_t* depth_row = target.depth ? target.depth + std::int64_t(sy) * target.depth_stride : nullptr;
  const int bpp = bytes_per_pixel(target.format);
  std::uint64_t written = 0;
  for (std::int32_t px = x0; px <= x1; ++px, e1 += step1, e2 += step2) {
    const Weights w = barycentrics(t, e1, e2);
    const std::int32_t sx = px - target.origin_x;
    if (!depth_pass(state, target, depth_row, sx, interpolate_depth(t, w))) continue;
    Rgba8 c = shade(t, state, w);
    if (target.dither) c = dither_565(c, px, py);
    encode_pixel(target.format, c, color_row + std::int64_t(sx) * bpp);
    ++written;
  }
  return written;
}

}  // namespace

std::uint64_t rasterize_triangle(const TriangleSetup& t, const RasterState& state, const RasterTarget& target) {
  const Rect& b = target.bounds;
  const std::int32_t y0 = std::max(t.min_y, b.y);
  const std::int32_t y1 = std::min(t.max_y, b.y + b.height - 1);
  std::uint64_t written = 0;
  for (std::int32_t py = y0; py <= y1; ++py) {
    const std::int64_t row_y = std::int64_t(py) * subpixel_one + subpixel_one / 2;
    std::int32_t x0 = std::max(t.min_x, b.x);
    std::int32_t x1 = std::min(t.max_x, b.x + b.width - 1);
    for (const EdgeFunction& e : t.edge) clip_span_to_edge(e, row_y, x0, x1);
    if (x0 <= x1) written += rasterize_span(t, state, target, py, x0, x1);
  }
  return written;
}

}  // namespace facet::soft

// The span shaders written out for the common draws (span_shaders.h) give the
// general shader's bytes. Seeded random triangles are drawn twice on cleared
// targets: once with the default material's depth test (`less` with writes,
// the loops that take the written-out shaders) and once with `lequal` (the
// general loop: the same pixels pass on a cleared buffer, and the same depths
// are written). Colour and depth must match byte for byte, for Gouraud colour
// inside and outside [0, 1], constant colours, varying alpha, flat colour, the
// textured fast path, depths at the near plane (the clamp the written-out
// loops skip), 16- and 32-bit depth, and a dithered RGB565 target.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "backends/soft/soft_texture.h"
#include "backends/soft/span_rasterizer.h"
#include "backends/soft/triangle_setup.h"

namespace facet::test {
namespace {

constexpr int size = 48;

struct Target {
  std::vector<std::uint8_t> color, depth;
  soft::RasterTarget raster;

  Target(PixelFormat format, DepthFormat depth_format, bool dither) {
    const int bytes = bytes_per_pixel(format), depth_bytes = depth_format == DepthFormat::d16 ? 2 : 4;
    color.assign(std::size_t(size) * size * std::size_t(bytes), 0x5A);
    depth.assign(std::size_t(size) * size * std::size_t(depth_bytes), 0xFF);
    raster.color = color.data();
    raster.color_stride = size * bytes;
    raster.format = format;
    raster.depth = depth.data();
    raster.depth_stride = size * depth_bytes;
    raster.depth_format = depth_format;
    raster.bounds = {0, 0, size, size};
    raster.dither = dither;
  }
};

struct Case {
  bool out_of_range = false;  // colours outside [0, 1]
  bool constant_color = false;
  bool varying_alpha = false;
  bool near_plane = false;  // depths down to 0
  bool flat = false;
  bool textured = false;
};

class Triangles {
 public:
  explicit Triangles(std::uint32_t seed) : random_(seed) {}

  soft::SnappedVertex vertex(const Case& c, const std::int32_t color[3]) {
    soft::SnappedVertex v;
    v.screen.x = coordinate(), v.screen.y = coordinate();
    v.screen.z = c.near_plane ? std::uint32_t(below(1u << 20)) : 0x1000'0000u + std::uint32_t(below(0xC000'0000u));
    const std::int32_t one = 255 << 16;
    for (int i = 0; i < 3; ++i) {
      v.screen.varyings[soft::varying_r + i] =
          c.constant_color ? color[i]
          : c.out_of_range ? std::int32_t(below(2 * std::uint32_t(one))) - one / 2
                           : std::int32_t(below(std::uint32_t(one) + 1));
    }
    v.screen.varyings[soft::varying_a] = c.varying_alpha ? std::int32_t(below(std::uint32_t(one) + 1)) : one;
    v.screen.varyings[soft::varying_u] = std::int32_t(below(4u << 16)) - (2 << 16);
    v.screen.varyings[soft::varying_v] = std::int32_t(below(4u << 16)) - (2 << 16);
    v.q = 1 + std::uint32_t(below(1u << soft::perspective_bits));
    return v;
  }

  bool triangle(const Case& c, soft::TriangleSetup& out) {
    const std::int32_t color[3] = {std::int32_t(below(255u << 16)), std::int32_t(below(255u << 16)),
                                   std::int32_t(below(255u << 16))};
    soft::SnappedVertex v[3] = {vertex(c, color), vertex(c, color), vertex(c, color)};
    v[below(3)].q = 1u << soft::perspective_bits;  // the nearest vertex's weight is exactly 1
    return soft::setup_triangle(v[0], v[1], v[2], CullMode::none, out);
  }

 private:
  // 28.4 sub-pixels, reaching a little past the target on every side.
  std::int32_t coordinate() { return std::int32_t(below(16 * (size + 8))) - 16 * 4; }
  std::uint64_t below(std::uint64_t n) { return std::uniform_int_distribution<std::uint64_t>(0, n - 1)(random_); }

  std::mt19937 random_;
};

soft::SoftTexture checker_texture() {
  static std::vector<Rgba8> texels = [] {
    std::vector<Rgba8> t(16 * 8);
    for (std::size_t i = 0; i < t.size(); ++i)
      t[i] = {std::uint8_t(i * 37), std::uint8_t(255 - i * 11), std::uint8_t(i * 5), std::uint8_t(128 + i)};
    return t;
  }();
  TextureDesc d;
  d.pixels = texels.data();
  d.width = 16, d.height = 8;  // powers of two, repeating, nearest: the fast path
  return soft::make_soft_texture(d);
}

void expect_shaders_agree(const Case& c, PixelFormat format, DepthFormat depth_format, bool dither,
                          std::uint32_t seed) {
  const soft::SoftTexture texture = checker_texture();
  soft::RasterState state;
  state.texture = c.textured ? &texture : nullptr;
  state.flat = c.flat;
  soft::set_flat_color(state, {1234, 567, 4000, 200});
  soft::RasterState general = state;
  general.depth_compare = CompareFunc::lequal;

  Triangles triangles(seed);
  int drawn = 0;
  for (int i = 0; i < 60; ++i) {
    soft::TriangleSetup t;
    if (!triangles.triangle(c, t)) continue;
    Target fast(format, depth_format, dither), reference(format, depth_format, dither);
    const std::uint64_t written = soft::rasterize_triangle(t, state, fast.raster);
    EXPECT_EQ(written, soft::rasterize_triangle(t, general, reference.raster)) << "triangle " << i;
    EXPECT_EQ(fast.color, reference.color) << "triangle " << i;
    EXPECT_EQ(fast.depth, reference.depth) << "triangle " << i;
    drawn += written > 0;
  }
  EXPECT_GT(drawn, 30);  // the cases cover pixels, not only empty triangles
}

TEST(SpanShaders, GouraudInRangeMatchesTheGeneralShader) {
  expect_shaders_agree({}, PixelFormat::xrgb8888, DepthFormat::d32, false, 1);
  expect_shaders_agree({}, PixelFormat::abgr8888, DepthFormat::d16, false, 2);
}

TEST(SpanShaders, GouraudOutOfRangeMatchesTheGeneralShader) {
  Case c;
  c.out_of_range = true;
  expect_shaders_agree(c, PixelFormat::xrgb8888, DepthFormat::d32, false, 3);
}

TEST(SpanShaders, ConstantColourMatchesTheGeneralShader) {
  Case c;
  c.constant_color = true;
  expect_shaders_agree(c, PixelFormat::argb8888, DepthFormat::d32, false, 4);
}

TEST(SpanShaders, VaryingAlphaMatchesTheGeneralShader) {
  Case c;
  c.varying_alpha = true;
  expect_shaders_agree(c, PixelFormat::abgr8888, DepthFormat::d32, false, 5);
}

TEST(SpanShaders, FlatMatchesTheGeneralShader) {
  Case c;
  c.flat = true;
  expect_shaders_agree(c, PixelFormat::xrgb8888, DepthFormat::d32, false, 6);
  c.near_plane = true;
  expect_shaders_agree(c, PixelFormat::xrgb8888, DepthFormat::d16, false, 7);
}

TEST(SpanShaders, NearPlaneDepthsMatchTheGeneralShader) {
  Case c;
  c.near_plane = true;
  expect_shaders_agree(c, PixelFormat::xrgb8888, DepthFormat::d32, false, 8);
  c.textured = true;
  expect_shaders_agree(c, PixelFormat::xrgb8888, DepthFormat::d32, false, 9);
}

TEST(SpanShaders, TexturedFastPathMatchesTheGeneralShader) {
  Case c;
  c.textured = true;
  expect_shaders_agree(c, PixelFormat::abgr8888, DepthFormat::d32, false, 10);
  c.varying_alpha = true;
  expect_shaders_agree(c, PixelFormat::argb8888, DepthFormat::d16, false, 11);
  c = {};
  c.textured = true;
  c.constant_color = true;
  expect_shaders_agree(c, PixelFormat::xrgb8888, DepthFormat::d32, false, 12);
}

TEST(SpanShaders, DitheredRgb565MatchesTheGeneralShader) {
  expect_shaders_agree({}, PixelFormat::rgb565, DepthFormat::d16, true, 13);
  Case c;
  c.textured = true;
  expect_shaders_agree(c, PixelFormat::bgr565, DepthFormat::d32, true, 14);
}

}  // namespace
}  // namespace facet::test

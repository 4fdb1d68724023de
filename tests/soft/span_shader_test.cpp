// The span shaders written out for the common draws (span_shaders.h) give the
// general shader's bytes. Seeded random triangles are drawn twice on cleared
// targets: once with the default material's depth test (`less` with writes,
// the loops that take the written-out shaders) and once with `lequal` (the
// general loop: the same pixels pass on a cleared buffer, and the same depths
// are written). Colour and depth must match byte for byte, for Gouraud colour
// inside and outside [0, 1], constant colours, varying alpha, flat colour, the
// textured fast path, depths at the near plane (the clamp the written-out
// loops skip), 16- and 32-bit depth, and a dithered RGB565 target. Over a depth
// buffer already holding depths, the `less` loops' skip of a span's hidden
// start gives exactly the pixels a reference draws.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "backends/soft/snap.h"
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
      v.screen.varyings[soft::varying_r + i] = c.constant_color ? color[i]
                                               : c.out_of_range ? std::int32_t(below(2 * std::uint32_t(one))) - one / 2
                                                                : std::int32_t(below(std::uint32_t(one) + 1));
    }
    v.screen.varyings[soft::varying_a] = c.varying_alpha ? std::int32_t(below(std::uint32_t(one) + 1)) : one;
    v.screen.varyings[soft::varying_u] = std::int32_t(below(4u << 16)) - (2 << 16);
    v.screen.varyings[soft::varying_v] = std::int32_t(below(4u << 16)) - (2 << 16);
    v.q = 1 + std::uint32_t(below(1u << soft::perspective_bits));
    soft::mark_unclamped(v.screen);  // as snapping does: what lets a triangle take a written-out shader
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

// A case's draw state with the default `less` (the loops with the written-out
// shaders) and with `lequal` (the general loop).
struct CaseStates {
  soft::SoftTexture texture = checker_texture();
  soft::RasterState less, lequal;

  explicit CaseStates(const Case& c) {
    less.texture = c.textured ? &texture : nullptr;
    less.flat = c.flat;
    soft::set_flat_color(less, {1234, 567, 4000, 200});
    lequal = less;
    lequal.depth_compare = CompareFunc::lequal;
  }
  CaseStates(const CaseStates&) = delete;
  CaseStates& operator=(const CaseStates&) = delete;
};

void expect_shaders_agree(const Case& c, PixelFormat format, DepthFormat depth_format, bool dither,
                          std::uint32_t seed) {
  const CaseStates states(c);
  const soft::RasterState& state = states.less;
  const soft::RasterState& general = states.lequal;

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

// A depth buffer already holding depths: the `less` loops skip the hidden
// pixels at a span's start by depth alone and start their cursor at the first
// visible one. Against the reference of the same triangle drawn on a cleared
// buffer: exactly its pixels nearer than what the buffer holds are written,
// with its colour and depth there, everything else is left as it was. Each
// covered pixel's held depth is the triangle's own moved a little nearer or
// farther at random, so that spans start, end and change within.
void expect_hidden_pixels_kept(const Case& c, PixelFormat format, DepthFormat depth_format, std::uint32_t seed) {
  const CaseStates states(c);
  const soft::RasterState& state = states.less;
  const soft::RasterState& general = states.lequal;

  Triangles triangles(seed);
  std::mt19937 random(seed + 1000);
  const auto below = [&](std::uint32_t n) { return std::uniform_int_distribution<std::uint32_t>(0, n - 1)(random); };
  const bool d16 = depth_format == DepthFormat::d16;
  const std::uint32_t far = d16 ? 0xFFFFu : 0xFFFFFFFFu;
  const int bytes = bytes_per_pixel(format);
  int hidden = 0, visible = 0;
  for (int i = 0; i < 60; ++i) {
    soft::TriangleSetup t;
    if (!triangles.triangle(c, t)) continue;
    Target open(format, depth_format, false), held(format, depth_format, false);
    soft::rasterize_triangle(t, general, open.raster);
    const auto depth_at = [&](const Target& target, int p) {
      return d16 ? std::uint32_t(reinterpret_cast<const std::uint16_t*>(target.depth.data())[p])
                 : reinterpret_cast<const std::uint32_t*>(target.depth.data())[p];
    };
    const auto set_depth = [&](Target& target, int p, std::uint32_t z) {
      if (d16) reinterpret_cast<std::uint16_t*>(target.depth.data())[p] = std::uint16_t(z);
      else reinterpret_cast<std::uint32_t*>(target.depth.data())[p] = z;
    };
    Target expected(format, depth_format, false);
    std::uint64_t drawn_here = 0;
    for (int p = 0; p < size * size; ++p) {
      const std::uint32_t z = depth_at(open, p);
      const bool covered = z != far;
      // Held farther than the triangle (it shows) or nearer (it is hidden); at
      // depth 0 nothing is nearer.
      const bool shows = covered && (z == 0 || below(2) == 0);
      const std::uint32_t step = 1 + below(64);
      const std::uint32_t d = !covered ? below(far) : shows ? (z + step < far ? z + step : far) : z - std::min(z, step);
      set_depth(held, p, d);
      const bool drawn = covered && z < d;
      set_depth(expected, p, drawn ? z : d);
      if (drawn) std::copy_n(open.color.begin() + p * bytes, bytes, expected.color.begin() + p * bytes);
      hidden += covered && !drawn;
      visible += drawn;
      drawn_here += drawn;
    }
    EXPECT_EQ(soft::rasterize_triangle(t, state, held.raster), drawn_here) << "triangle " << i;
    EXPECT_EQ(held.color, expected.color) << "triangle " << i;
    EXPECT_EQ(held.depth, expected.depth) << "triangle " << i;
  }
  EXPECT_GT(hidden, 500);
  EXPECT_GT(visible, 500);
}

TEST(SpanShaders, HiddenPixelsAreSkippedExactly) {
  expect_hidden_pixels_kept({}, PixelFormat::xrgb8888, DepthFormat::d32, 21);
  expect_hidden_pixels_kept({}, PixelFormat::rgb565, DepthFormat::d16, 22);
  Case c;
  c.flat = true;
  expect_hidden_pixels_kept(c, PixelFormat::xrgb8888, DepthFormat::d32, 23);
  c = {};
  c.textured = true;
  expect_hidden_pixels_kept(c, PixelFormat::abgr8888, DepthFormat::d32, 24);
  c = {};
  c.out_of_range = true;  // the general shader's clamping loop
  c.near_plane = true;
  expect_hidden_pixels_kept(c, PixelFormat::xrgb8888, DepthFormat::d16, 25);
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

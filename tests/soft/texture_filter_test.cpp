// Texture filtering of the software backend: bilinear sampling against a
// double-precision reference written here, every wrap mode under bilinear at the
// edges, L8/LA88, the mipmap chain of a non-power-of-two texture, the level of
// detail a triangle picks, trilinear blending, and the descriptor checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "backends/soft/soft_backend.h"
#include "backends/soft/soft_texture.h"
#include "backends/soft/span_rasterizer.h"
#include "backends/soft/texture_lod.h"
#include "backends/soft/texture_sampler.h"
#include "raster_test_util.h"
#include "runtime/backend/validate.h"

namespace facet::test {
namespace {

constexpr TextureWrapMode wrap_modes[] = {TextureWrapMode::repeat, TextureWrapMode::clamp_to_edge,
                                          TextureWrapMode::mirrored_repeat};

// A texcoord in 16.16 texture units, as the rasterizers hand it to the sampler.
constexpr std::int64_t fixed(double u) { return std::int64_t(std::floor(u * 65536.0)); }

soft::SoftTexture texture(const void* pixels, std::uint32_t w, std::uint32_t h, TextureFormat format,
                          TextureFilter filter = TextureFilter::linear, MipmapFilter mip = MipmapFilter::none,
                          TextureWrapMode ws = TextureWrapMode::repeat, TextureWrapMode wt = TextureWrapMode::repeat) {
  TextureDesc d;
  d.pixels = pixels;
  d.width = w;
  d.height = h;
  d.format = format;
  d.mag_filter = d.min_filter = filter;
  d.mipmap_filter = mip;
  d.wrap_s = ws;
  d.wrap_t = wt;
  EXPECT_TRUE(validate_texture_desc(d).ok());
  return soft::make_soft_texture(d);
}

// ---- the reference: GL's bilinear filter in doubles ----------------------

// GL 4.6 8.14.2's wrap functions, written from the spec's wording.
std::int64_t reference_wrap(TextureWrapMode mode, std::int64_t i, std::int64_t size) {
  if (mode == TextureWrapMode::clamp_to_edge) return i < 0 ? 0 : (i >= size ? size - 1 : i);
  const std::int64_t period = std::int64_t(std::floor(double(i) / double(size)));
  const std::int64_t within = i - period * size;
  if (mode == TextureWrapMode::repeat) return within;
  return period % 2 == 0 ? within : size - 1 - within;  // mirrored: odd periods run backwards
}

// Bilinear at (u, v) on texels (rgba, row-major). quantized: the fractions cut to
// 8 bits as the sampler documents, so the result must match exactly; otherwise
// the exact GL filter, which the 8-bit weights may miss by < 1 level an axis.
double reference_bilinear(const std::vector<Rgba8>& texels, std::int64_t w, std::int64_t h, TextureWrapMode ws,
                          TextureWrapMode wt, double u, double v, int channel, bool quantized) {
  const double su = u * double(w) - 0.5, sv = v * double(h) - 0.5;
  const double x0 = std::floor(su), y0 = std::floor(sv);
  double fx = su - x0, fy = sv - y0;
  if (quantized) fx = std::floor(fx * 256) / 256, fy = std::floor(fy * 256) / 256;
  auto at = [&](double x, double y) {
    const Rgba8 c =
        texels[std::size_t(reference_wrap(wt, std::int64_t(y), h) * w + reference_wrap(ws, std::int64_t(x), w))];
    const std::uint8_t ch[4] = {c.r, c.g, c.b, c.a};
    return double(ch[channel]);
  };
  return (1 - fx) * (1 - fy) * at(x0, y0) + fx * (1 - fy) * at(x0 + 1, y0) + (1 - fx) * fy * at(x0, y0 + 1) +
         fx * fy * at(x0 + 1, y0 + 1);
}

std::uint8_t channel(Rgba8 c, int i) { return i == 0 ? c.r : i == 1 ? c.g : i == 2 ? c.b : c.a; }

// A 5x3 texture (not a power of two) with every channel different.
std::vector<Rgba8> test_texels() {
  std::vector<Rgba8> t;
  for (int i = 0; i < 15; ++i)
    t.push_back(
        {std::uint8_t(17 * i), std::uint8_t(255 - 13 * i), std::uint8_t((i * 97) % 256), std::uint8_t(40 + 11 * i)});
  return t;
}

// Exact against the quantized reference (rounded to nearest, halves up: the
// reference's sum is a multiple of 2^-16, so its rounding is exact too), and
// within 2 levels of the exact filter (< 1 level each axis from the 8-bit
// weights, plus the rounding), at UVs inside, on texel centres and edges,
// outside [0, 1] on both sides, for every pair of wrap modes.
TEST(TextureFilter, BilinearMatchesTheReferenceForEveryWrapMode) {
  const std::vector<Rgba8> texels = test_texels();
  const double uvs[] = {-1.37, -0.5, -0.1, 0.0, 0.05, 0.1, 0.3, 0.333, 0.5, 0.61, 0.9, 0.99, 1.0, 1.2, 2.71};
  int worst = 0;
  for (TextureWrapMode ws : wrap_modes)
    for (TextureWrapMode wt : wrap_modes) {
      const soft::SoftTexture t =
          texture(texels.data(), 5, 3, TextureFormat::rgba8, TextureFilter::linear, MipmapFilter::none, ws, wt);
      for (double u : uvs)
        for (double v : uvs) {
          const std::int64_t fu = fixed(u), fv = fixed(v);
          const Rgba8 c = soft::sample_bilinear(t, t.levels[0], fu, fv);
          for (int ch = 0; ch < 4; ++ch) {
            const double uu = double(fu) / 65536.0, vv = double(fv) / 65536.0;
            const double q = reference_bilinear(texels, 5, 3, ws, wt, uu, vv, ch, true);
            const double exact = reference_bilinear(texels, 5, 3, ws, wt, uu, vv, ch, false);
            EXPECT_EQ(channel(c, ch), int(std::floor(q + 0.5))) << u << "," << v << " ch " << ch;
            worst = std::max(worst, int(std::ceil(std::abs(channel(c, ch) - exact))));
          }
        }
    }
  EXPECT_LE(worst, 2);
}

// A 4-texel row [10, 50, 90, 250] at its ends: u = 0 samples halfway between
// texel -1 and texel 0, u = 1 between texel 3 and texel 4, u = -1/8 exactly on
// the centre of texel -1.
TEST(TextureFilter, BilinearWrapsEachTapAtTheEdges) {
  const std::vector<Rgba8> row = {{10, 10, 10, 255}, {50, 50, 50, 255}, {90, 90, 90, 255}, {250, 250, 250, 255}};
  struct Case {
    TextureWrapMode mode;
    std::uint8_t at0, at1, at_minus_eighth, at_one_and_eighth;
  };
  const Case cases[] = {{TextureWrapMode::repeat, 130, 130, 250, 10},
                        {TextureWrapMode::clamp_to_edge, 10, 250, 10, 250},
                        {TextureWrapMode::mirrored_repeat, 10, 250, 10, 250}};
  for (const Case& c : cases) {
    // Along u (a row), and along v (the same texels as a column), the other axis clamped.
    const soft::SoftTexture s = texture(row.data(), 4, 1, TextureFormat::rgba8, TextureFilter::linear,
                                        MipmapFilter::none, c.mode, TextureWrapMode::clamp_to_edge);
    const soft::SoftTexture t = texture(row.data(), 1, 4, TextureFormat::rgba8, TextureFilter::linear,
                                        MipmapFilter::none, TextureWrapMode::clamp_to_edge, c.mode);
    const std::int64_t half = fixed(0.5);
    const std::int64_t at[4] = {0, fixed(1.0), fixed(-0.125), fixed(1.125)};
    const std::uint8_t want[4] = {c.at0, c.at1, c.at_minus_eighth, c.at_one_and_eighth};
    for (int i = 0; i < 4; ++i) {
      EXPECT_EQ(soft::sample_bilinear(s, s.levels[0], at[i], half).r, want[i]) << int(c.mode) << " u case " << i;
      EXPECT_EQ(soft::sample_bilinear(t, t.levels[0], half, at[i]).r, want[i]) << int(c.mode) << " v case " << i;
    }
  }
}

// Nearest through sample_texture is the nearest sampler: the default descriptor
// keeps today's lookups whatever lambda says.
TEST(TextureFilter, DefaultFiltersAreTheNearestSampler) {
  const std::vector<Rgba8> texels = test_texels();
  TextureDesc d;
  d.pixels = texels.data();
  d.width = 5;
  d.height = 3;
  const soft::SoftTexture t = soft::make_soft_texture(d);
  EXPECT_TRUE(t.nearest_only);
  EXPECT_EQ(t.level_count, 1u);
  for (double u : {-0.3, 0.0, 0.21, 0.5, 0.99, 1.7})
    for (std::int32_t lambda : {-512, 0, 300, 5000})
      EXPECT_EQ(soft::sample_texture(t, lambda, fixed(u), fixed(1 - u)),
                soft::sample_nearest(t, fixed(u), fixed(1 - u)));
}

TEST(TextureFilter, L8AndLa88AreStoredCompactlyAndWidened) {
  const std::uint8_t l8[4] = {0, 100, 200, 255};
  const soft::SoftTexture l = texture(l8, 4, 1, TextureFormat::l8);
  EXPECT_EQ(l.bytes(), 4u);
  EXPECT_EQ(soft::fetch_texel(l, 1, 0), (Rgba8{100, 100, 100, 255}));
  // Halfway between texels 1 and 2: 150.
  EXPECT_EQ(soft::sample_bilinear(l, l.levels[0], fixed(0.5), fixed(0.5)), (Rgba8{150, 150, 150, 255}));
  const std::uint8_t la88[8] = {10, 0, 30, 255, 50, 128, 70, 64};  // (l, a) pairs
  const soft::SoftTexture la = texture(la88, 2, 2, TextureFormat::la88);
  EXPECT_EQ(la.bytes(), 8u);
  EXPECT_EQ(soft::fetch_texel(la, 1, 1), (Rgba8{70, 70, 70, 64}));
  EXPECT_EQ(soft::fetch_texel(la, 0, 1), (Rgba8{50, 50, 50, 128}));
  // The centre of the 2x2: the mean of the four, luminance 40 and alpha (0 + 255 + 128 + 64) / 4 = 111.75.
  EXPECT_EQ(soft::sample_bilinear(la, la.levels[0], fixed(0.5), fixed(0.5)), (Rgba8{40, 40, 40, 112}));
}

// 5x3 -> 2x1 -> 1x1: each texel the rounded mean (halves up) of its 2x2 box on
// the stored values; column 4 takes no part; the 2x1 level's box clamps its row.
TEST(TextureFilter, MipChainOfANonPowerOfTwoTexture) {
  std::vector<Rgba8> texels(15);
  const std::uint8_t g[15] = {1, 2, 9, 9, 200, 2, 2, 9, 10, 200, 7, 7, 7, 7, 7};
  for (std::uint8_t i = 0; i < 15; ++i) texels[i] = {std::uint8_t(10 * (i % 5) + 60 * (i / 5)), g[i], 0, 255};
  const soft::SoftTexture t =
      texture(texels.data(), 5, 3, TextureFormat::rgba8, TextureFilter::nearest, MipmapFilter::nearest);
  ASSERT_EQ(t.level_count, 3u);
  EXPECT_EQ(t.levels[0].width, 5u);
  EXPECT_EQ(t.levels[0].height, 3u);
  EXPECT_EQ(t.levels[0].offset, 0u);
  EXPECT_EQ(t.levels[1].width, 2u);
  EXPECT_EQ(t.levels[1].height, 1u);
  EXPECT_EQ(t.levels[1].offset, 15u);
  EXPECT_EQ(t.levels[2].width, 1u);
  EXPECT_EQ(t.levels[2].height, 1u);
  EXPECT_EQ(t.levels[2].offset, 17u);
  EXPECT_EQ(t.bytes(), (15u + 2u + 1u) * 4u);
  // r: (0 + 10 + 60 + 70) / 4 = 35, (20 + 30 + 80 + 90) / 4 = 55, then (35 + 55 + 35 + 55) / 4 = 45.
  // g: (1 + 2 + 2 + 2) / 4 = 1.75 -> 2, (9 + 9 + 9 + 10) / 4 = 9.25 -> 9, then (2 + 9) / 2 = 5.5 -> 6.
  EXPECT_EQ(soft::fetch_texel(t, t.levels[1], 0, 0), (Rgba8{35, 2, 0, 255}));
  EXPECT_EQ(soft::fetch_texel(t, t.levels[1], 1, 0), (Rgba8{55, 9, 0, 255}));
  EXPECT_EQ(soft::fetch_texel(t, t.levels[2], 0, 0), (Rgba8{45, 6, 0, 255}));
  // The base level is the caller's texels unchanged.
  for (std::uint32_t i = 0; i < 15; ++i) EXPECT_EQ(t.rgba8[i], texels[i]);
}

// 565 averages its 5- and 6-bit fields as stored; LA88 both channels.
TEST(TextureFilter, MipChainOf565AndLa88AveragesStoredFields) {
  const std::uint16_t c565[4] = {std::uint16_t(31 << 11 | 63 << 5 | 1), std::uint16_t(30 << 11 | 0 << 5 | 2),
                                 std::uint16_t(0 << 11 | 1 << 5 | 2), std::uint16_t(1 << 11 | 2 << 5 | 2)};
  const soft::SoftTexture t = texture(c565, 2, 2, TextureFormat::rgb565, TextureFilter::nearest, MipmapFilter::linear);
  ASSERT_EQ(t.level_count, 2u);
  EXPECT_EQ(t.bytes(), 5u * 2u);
  // r5 (31 + 30 + 0 + 1) / 4 = 15.5 -> 16; g6 (63 + 0 + 1 + 2) / 4 = 16.5 -> 17; b5 7 / 4 -> 2.
  EXPECT_EQ(t.rgb565[4], std::uint16_t(16 << 11 | 17 << 5 | 2));
  const std::uint8_t la88[8] = {0, 255, 255, 255, 1, 0, 2, 1};
  const soft::SoftTexture la = texture(la88, 2, 2, TextureFormat::la88, TextureFilter::nearest, MipmapFilter::linear);
  EXPECT_EQ(la.bytes(), 5u * 2u);
  EXPECT_EQ(soft::fetch_texel(la, la.levels[1], 0, 0), (Rgba8{65, 65, 65, 128}));  // 258 / 4, 511 / 4
}

// An 8192 x 1 texture has 14 levels, the last 1 x 1.
TEST(TextureFilter, MipChainOfTheLargestTexture) {
  const std::vector<std::uint8_t> texels(8192, 77);
  const soft::SoftTexture t =
      texture(texels.data(), 8192, 1, TextureFormat::l8, TextureFilter::nearest, MipmapFilter::nearest);
  ASSERT_EQ(t.level_count, soft::max_mip_levels);
  EXPECT_EQ(t.levels[13].width, 1u);
  EXPECT_EQ(t.bytes(), 16383u);
  EXPECT_EQ(soft::fetch_texel(t, t.levels[13], 0, 0).r, 77);
}

TEST(TextureFilter, Log2IsExactOnPowersOfTwoAndTruncatedElsewhere) {
  for (int k = 0; k < 64; ++k) EXPECT_EQ(soft::log2_q16(std::uint64_t(1) << k), k << 16);
  for (std::uint64_t x : {3ull, 5ull, 7ull, 181ull, 1000ull, 65535ull, 123456789ull, 0xFFFFFFFFFFFFFFFFull}) {
    const double want = std::log2(double(x)) * 65536.0;
    EXPECT_NEAR(double(soft::log2_q16(x)), want, 2.0) << x;
    EXPECT_LE(double(soft::log2_q16(x)), want + 1e-6) << x;
  }
}

// ---- level selection ------------------------------------------------------

// A 16x16 texture whose four levels (16, 8, 4, 2, 1) are overwritten with one
// solid colour each, so the colour drawn names the level sampled.
const Rgba8 level_colors[5] = {
    {255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {200, 100, 0, 255}, {0, 100, 200, 255}};

soft::SoftTexture levels_texture(MipmapFilter mip, TextureFilter min) {
  const std::vector<Rgba8> base(16 * 16);
  soft::SoftTexture t = texture(base.data(), 16, 16, TextureFormat::rgba8, min, mip);
  EXPECT_EQ(t.level_count, 5u);
  for (std::uint32_t k = 0; k < t.level_count; ++k)
    for (std::size_t i = 0; i < std::size_t(t.levels[k].width) * t.levels[k].height; ++i)
      t.rgba8[t.levels[k].offset + i] = level_colors[k];
  return t;
}

soft::SnappedVertex vertex(std::int32_t x, std::int32_t y, double u, double v) {
  soft::SnappedVertex s;
  s.screen.x = x, s.screen.y = y;
  s.screen.varyings[soft::varying_u] = std::int32_t(fixed(u));
  s.screen.varyings[soft::varying_v] = std::int32_t(fixed(v));
  s.q = 1 << soft::perspective_bits;
  return s;
}

// Draws the texture on an axis-aligned square of side sub-pixels (28.4) at the
// origin, texcoords 0..1, white and unlit; returns every covered pixel's colour.
std::vector<Rgba8> draw_square(const soft::SoftTexture& t, std::int32_t side, std::int32_t* lod = nullptr) {
  const std::int32_t size = 40;
  std::vector<std::uint8_t> pixels(std::size_t(size) * size * 4, 0);
  soft::RasterTarget target;
  target.color = pixels.data();
  target.color_stride = size * 4;
  target.format = PixelFormat::abgr8888;
  target.bounds = {0, 0, size, size};
  soft::RasterState state;
  state.depth_test = false;
  state.flat = true;
  soft::set_flat_color(state, {soft::linear_one, soft::linear_one, soft::linear_one, 255});
  state.texture = &t;
  const soft::SnappedVertex a = vertex(0, 0, 0, 0), b = vertex(side, 0, 1, 0), c = vertex(side, side, 1, 1),
                            d = vertex(0, side, 0, 1);
  std::uint64_t written = 0;
  for (const auto& tri : {std::array{a, d, c}, std::array{a, c, b}}) {
    soft::TriangleSetup setup;
    EXPECT_TRUE(soft::setup_triangle(tri[0], tri[1], tri[2], CullMode::none, setup));
    if (lod) *lod = soft::triangle_lod(t, setup);
    written += soft::rasterize_triangle(setup, state, target);
  }
  std::vector<Rgba8> out;
  for (std::size_t i = 0; i < pixels.size(); i += 4)
    if (pixels[i + 3] != 0) out.push_back(decode_pixel(PixelFormat::abgr8888, &pixels[i]));
  EXPECT_EQ(out.size(), written);
  return out;
}

// 16 texels on 32, 16, 8 and 4 pixels: lambda -1, 0, 1, 2 exactly; the first two
// magnify (level 0), the others pick levels 1 and 2.
TEST(TextureFilter, SquareAtOneToOneHalfAndQuarterPicksLevelsZeroOneTwo) {
  const soft::SoftTexture t = levels_texture(MipmapFilter::nearest, TextureFilter::nearest);
  const struct { std::int32_t pixels, lambda, level; } cases[] = {{32, -256, 0}, {16, 0, 0}, {8, 256, 1}, {4, 512, 2}};
  for (const auto& c : cases) {
    std::int32_t lod = 0;
    const std::vector<Rgba8> drawn = draw_square(t, c.pixels * 16, &lod);
    EXPECT_EQ(lod, c.lambda) << c.pixels;
    ASSERT_EQ(drawn.size(), std::size_t(c.pixels * c.pixels));
    for (const Rgba8& p : drawn) EXPECT_EQ(p, level_colors[c.level]) << c.pixels << " pixels";
  }
}

// Nearest mipmap rounds lambda with halves down; linear blends by its fraction;
// both clamp to the last level.
TEST(TextureFilter, LevelChoiceFromLambda) {
  const soft::SoftTexture n = levels_texture(MipmapFilter::nearest, TextureFilter::nearest);
  const std::int64_t h = fixed(0.5);
  EXPECT_EQ(soft::sample_texture(n, 128, h, h), level_colors[0]);
  EXPECT_EQ(soft::sample_texture(n, 129, h, h), level_colors[1]);
  EXPECT_EQ(soft::sample_texture(n, 384, h, h), level_colors[1]);
  EXPECT_EQ(soft::sample_texture(n, 385, h, h), level_colors[2]);
  EXPECT_EQ(soft::sample_texture(n, 40 << 8, h, h), level_colors[4]);
  const soft::SoftTexture l = levels_texture(MipmapFilter::linear, TextureFilter::linear);
  // A quarter of the way from level 1 (0, 255, 0) to level 2 (0, 0, 255): 255 * 3 / 4 = 191.25, 63.75.
  EXPECT_EQ(soft::sample_texture(l, 256 + 64, h, h), (Rgba8{0, 191, 64, 255}));
  EXPECT_EQ(soft::sample_texture(l, (4 << 8) + 200, h, h), level_colors[4]);
}

// The magnification filter applies at lambda <= 0, the minification filter above.
TEST(TextureFilter, MagnificationAndMinificationFiltersApartByLambda) {
  const Rgba8 texels[2] = {{0, 0, 0, 255}, {200, 200, 200, 255}};
  TextureDesc d;
  d.pixels = texels;
  d.width = 2;
  d.height = 1;
  d.mag_filter = TextureFilter::linear;
  const soft::SoftTexture mag_linear = soft::make_soft_texture(d);
  const std::int64_t u = fixed(0.5), v = fixed(0.5);  // between the two texel centres
  EXPECT_EQ(soft::sample_texture(mag_linear, 0, u, v).r, 100);
  EXPECT_EQ(soft::sample_texture(mag_linear, 1, u, v).r, 200);  // nearest: floor(0.5 * 2) = texel 1
  d.mag_filter = TextureFilter::nearest;
  d.min_filter = TextureFilter::linear;
  const soft::SoftTexture min_linear = soft::make_soft_texture(d);
  EXPECT_EQ(soft::sample_texture(min_linear, 0, u, v).r, 200);
  EXPECT_EQ(soft::sample_texture(min_linear, 1, u, v).r, 100);
}

// 16 texels on 181/16 = 11.3125 pixels: rho = 1.41436, lambda = 0.50017, whose
// 8-bit fraction is exactly one half: the mean of levels 0 and 1 everywhere.
TEST(TextureFilter, TrilinearHalfwayBetweenTwoLevelsGivesTheMean) {
  const soft::SoftTexture t = levels_texture(MipmapFilter::linear, TextureFilter::linear);
  std::int32_t lod = 0;
  const std::vector<Rgba8> drawn = draw_square(t, 181, &lod);
  EXPECT_EQ(lod, 128);
  ASSERT_GT(drawn.size(), 100u);
  for (const Rgba8& p : drawn) EXPECT_EQ(p, (Rgba8{128, 128, 0, 255}));  // (255 + 0 + 1) / 2
}

// Lines and points sample level 0 with the magnification filter.
TEST(TextureFilter, PointsTakeTheMagnificationFilterThroughTheBackend) {
  soft::SoftBackend backend;
  const Rgba8 texels[2] = {{0, 0, 0, 255}, {200, 100, 50, 255}};
  TextureDesc td;
  td.pixels = texels;
  td.width = 2;
  td.height = 1;
  td.mag_filter = TextureFilter::linear;
  td.min_filter = TextureFilter::nearest;
  td.mipmap_filter = MipmapFilter::linear;
  const float positions[] = {ndc_x(8, 16), 0.5f, 0.0f};
  const float uv[] = {0.5f, 0.5f};
  MeshDesc md;
  md.positions = positions;
  md.texcoords = uv;
  md.vertex_count = 1;
  md.topology = PrimitiveTopology::points;
  MaterialDesc mat;
  mat.unlit = true;
  mat.base_color_texture = *backend.create_texture(td);
  std::vector<std::uint8_t> px(16 * 2 * 4, 0);
  RenderTarget target;
  target.color = {px.data(), 16 * 4, 16, 2, PixelFormat::abgr8888};
  ASSERT_TRUE(backend.begin_frame(target, {}).ok());
  backend.draw({*backend.create_mesh(md), 0, 0, *backend.create_material(mat)});
  ASSERT_TRUE(backend.end_frame().ok());
  EXPECT_EQ(decode_pixel(PixelFormat::abgr8888, px.data()), (Rgba8{100, 50, 25, 255}));
}

// ---- descriptors ----------------------------------------------------------

TEST(TextureFilter, UnknownFiltersAndFormatsAreRefusedByName) {
  const std::uint8_t texel[4] = {};
  TextureDesc d;
  d.pixels = texel;
  d.width = d.height = 1;
  d.label = "t";
  for (TextureFormat f : {TextureFormat::l8, TextureFormat::la88}) {
    d.format = f;
    EXPECT_TRUE(validate_texture_desc(d).ok());
  }
  d.format = TextureFormat(4);
  EXPECT_EQ(validate_texture_desc(d).error().message, "texture 't': unknown format 4");
  d.format = TextureFormat::l8;
  d.mag_filter = TextureFilter(2);
  EXPECT_EQ(validate_texture_desc(d).error().message, "texture 't': unknown mag_filter 2");
  d.mag_filter = TextureFilter::linear;
  d.min_filter = TextureFilter(9);
  EXPECT_EQ(validate_texture_desc(d).error().message, "texture 't': unknown min_filter 9");
  d.min_filter = TextureFilter::linear;
  d.mipmap_filter = MipmapFilter(3);
  const Status s = validate_texture_desc(d);
  EXPECT_EQ(s.error().code, ErrorCode::unsupported);
  EXPECT_EQ(s.error().message, "texture 't': unknown mipmap_filter 3");
  EXPECT_EQ(texel_bytes(TextureFormat::rgba8), 4u);
  EXPECT_EQ(texel_bytes(TextureFormat::rgb565), 2u);
  EXPECT_EQ(texel_bytes(TextureFormat::l8), 1u);
  EXPECT_EQ(texel_bytes(TextureFormat::la88), 2u);
  EXPECT_EQ(texel_bytes(TextureFormat(7)), 0u);
}

}  // namespace
}  // namespace facet::test

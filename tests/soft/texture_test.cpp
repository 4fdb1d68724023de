// Texture formats and wrap modes of the software backend: RGB565 kept at 16 bits
// a texel and widened by bit replication when sampled, and the nearest sampler's
// repeat, clamp_to_edge and mirrored_repeat at texcoords outside [0, 1], both on
// the sampler itself and through the backend (points carry their texcoords to
// the sampler exactly).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "backends/soft/soft_backend.h"
#include "backends/soft/soft_texture.h"
#include "backends/soft/texture_sampler.h"
#include "raster_test_util.h"

namespace facet::test {
namespace {

constexpr std::uint16_t rgb565(std::uint32_t r5, std::uint32_t g6, std::uint32_t b5) {
  return std::uint16_t(r5 << 11 | g6 << 5 | b5);
}

// 16.16 texture units, as the rasterizers hand them to the sampler.
constexpr std::int64_t fixed(double u) { return std::int64_t(u * 65536.0); }

// Draws one point per texcoord (unlit, white) into a 1-row canvas with the
// texture as base colour texture; returns the colour of each point's pixel.
std::vector<Rgba8> sample_through_points(const TextureDesc& texture, const std::vector<std::pair<float, float>>& uvs) {
  soft::SoftBackend backend;
  const std::int32_t width = 16;
  std::vector<float> positions, texcoords;
  for (std::size_t i = 0; i < uvs.size(); ++i) {
    positions.insert(positions.end(), {ndc_x(16 * std::int64_t(i) + 8, width), 0.5f, 0.0f});
    texcoords.insert(texcoords.end(), {uvs[i].first, uvs[i].second});
  }
  MeshDesc md;
  md.positions = positions.data();
  md.texcoords = texcoords.data();
  md.vertex_count = std::uint32_t(uvs.size());
  md.topology = PrimitiveTopology::points;
  MaterialDesc mat;
  mat.unlit = true;
  Result<TextureHandle> tex = backend.create_texture(texture);
  EXPECT_TRUE(tex.ok()) << (tex.ok() ? "" : tex.error().message);
  mat.base_color_texture = *tex;
  std::vector<std::uint8_t> px(std::size_t(width) * 2 * 4, 0);
  RenderTarget t;
  t.color = {px.data(), width * 4, width, 2, PixelFormat::abgr8888};
  EXPECT_TRUE(backend.begin_frame(t, {}).ok());
  backend.draw({*backend.create_mesh(md), 0, 0, *backend.create_material(mat)});
  EXPECT_TRUE(backend.end_frame().ok());
  std::vector<Rgba8> out;
  for (std::size_t i = 0; i < uvs.size(); ++i) out.push_back(decode_pixel(PixelFormat::abgr8888, &px[i * 4]));
  return out;
}

TEST(Texture, Rgb565IsStoredAtSixteenBitsATexel) {
  const std::vector<std::uint16_t> texels(8 * 4, 0x1234);
  TextureDesc d;
  d.pixels = texels.data();
  d.width = 8;
  d.height = 4;
  d.format = TextureFormat::rgb565;
  const soft::SoftTexture t = soft::make_soft_texture(d);
  EXPECT_EQ(t.rgb565, texels);
  EXPECT_TRUE(t.rgba8.empty());
  EXPECT_EQ(t.bytes(), 8u * 4u * 2u);
  const std::vector<Rgba8> rgba(8 * 4);
  d.pixels = rgba.data();
  d.format = TextureFormat::rgba8;
  EXPECT_EQ(soft::make_soft_texture(d).bytes(), 8u * 4u * 4u);
}

// Every 5- and 6-bit value widens as (v << 3) | (v >> 2) and (v << 2) | (v >> 4).
TEST(Texture, Rgb565ExpandsByBitReplication) {
  std::vector<std::uint16_t> texels;
  for (std::uint32_t v = 0; v < 64; ++v) texels.push_back(rgb565(v >> 1, v, 31 - (v >> 1)));
  TextureDesc d;
  d.pixels = texels.data();
  d.width = 64;
  d.height = 1;
  d.format = TextureFormat::rgb565;
  const soft::SoftTexture t = soft::make_soft_texture(d);
  for (std::uint32_t v = 0; v < 64; ++v) {
    const std::uint32_t r5 = v >> 1, b5 = 31 - (v >> 1);
    const Rgba8 c = soft::fetch_texel(t, v, 0);
    EXPECT_EQ(c.r, (r5 << 3) | (r5 >> 2)) << v;
    EXPECT_EQ(c.g, (v << 2) | (v >> 4)) << v;
    EXPECT_EQ(c.b, (b5 << 3) | (b5 >> 2)) << v;
    EXPECT_EQ(c.a, 255) << v;
  }
}

// Through the backend: r5 = 21, g6 = 51, b5 = 6 gives (173, 207, 49, 255).
TEST(Texture, Rgb565SampledGivesTheBitReplicatedColour) {
  const std::uint16_t texels[4] = {rgb565(21, 51, 6), rgb565(31, 0, 0), rgb565(0, 63, 0), rgb565(0, 0, 31)};
  TextureDesc d;
  d.pixels = texels;
  d.width = d.height = 2;
  d.format = TextureFormat::rgb565;
  const std::vector<Rgba8> c =
      sample_through_points(d, {{0.25f, 0.25f}, {0.75f, 0.25f}, {0.25f, 0.75f}, {0.75f, 0.75f}});
  EXPECT_EQ(c[0], (Rgba8{173, 207, 49, 255}));
  EXPECT_EQ(c[1], (Rgba8{255, 0, 0, 255}));
  EXPECT_EQ(c[2], (Rgba8{0, 255, 0, 255}));
  EXPECT_EQ(c[3], (Rgba8{0, 0, 255, 255}));
}

// A textured quad drawn with an RGB565 texture and with the RGBA8 texture of its
// widened texels gives the same bytes.
TEST(Texture, Rgb565AndItsWidenedRgba8DrawTheSameTriangles) {
  std::vector<std::uint16_t> small;
  std::vector<Rgba8> wide;
  for (std::uint32_t i = 0; i < 16; ++i) {
    small.push_back(std::uint16_t(i * 0x1357u + 0x0841u));
    const std::uint16_t v = small.back();
    wide.push_back({pixel_codec::high5(v), pixel_codec::green6(v), pixel_codec::low5(v), 255});
  }
  auto draw = [](const TextureDesc& td) {
    soft::SoftBackend backend;
    const float positions[] = {-1, 1, 0, -1, -1, 0, 1, -1, 0, -1, 1, 0, 1, -1, 0, 1, 1, 0};
    const float uv[] = {-0.3f, -0.2f, -0.3f, 1.7f, 1.6f, 1.7f, -0.3f, -0.2f, 1.6f, 1.7f, 1.6f, -0.2f};
    MeshDesc md;
    md.positions = positions;
    md.texcoords = uv;
    md.vertex_count = 6;
    MaterialDesc mat;
    mat.unlit = true;
    mat.base_color_texture = *backend.create_texture(td);
    std::vector<std::uint32_t> px(24 * 24);
    RenderTarget t;
    t.color = {px.data(), 24 * 4, 24, 24, PixelFormat::xrgb8888};
    EXPECT_TRUE(backend.begin_frame(t, {}).ok());
    backend.draw({*backend.create_mesh(md), 0, 0, *backend.create_material(mat)});
    EXPECT_TRUE(backend.end_frame().ok());
    return px;
  };
  for (TextureWrapMode wrap :
       {TextureWrapMode::repeat, TextureWrapMode::clamp_to_edge, TextureWrapMode::mirrored_repeat}) {
    TextureDesc d;
    d.width = d.height = 4;
    d.wrap_s = d.wrap_t = wrap;
    d.pixels = small.data();
    d.format = TextureFormat::rgb565;
    const std::vector<std::uint32_t> from_565 = draw(d);
    d.pixels = wide.data();
    d.format = TextureFormat::rgba8;
    EXPECT_EQ(from_565, draw(d)) << "wrap " << int(wrap);
  }
}

// Texel index for u on a 4-texel axis, per wrap mode: i = floor(4 u), then
// repeat i mod 4; clamp to [0, 3]; mirrored p = i mod 8, p < 4 ? p : 7 - p.
struct WrapCase {
  double u;
  std::int64_t repeat, clamp, mirrored;
};
constexpr WrapCase wrap_cases[] = {
    {-0.25, 3, 0, 0},    // i = -1
    {1.25, 1, 3, 2},     // i = 5
    {-0.125, 3, 0, 0},   // i = floor(-0.5) = -1
    {1.375, 1, 3, 2},    // i = 5
    {-0.8125, 0, 0, 3},  // i = -4: mirrored back to the last texel
    {-1.125, 3, 0, 3},   // i = -5
    {1.875, 3, 3, 0},    // i = 7
    {2.125, 0, 3, 0},    // i = 8: the period of mirrored_repeat is 2 sizes
    {0.5, 2, 2, 2},      // i = 2: inside, every mode agrees
    {0.0, 0, 0, 0},      // the first texel
    {0.999, 3, 3, 3},    // the last
};

// A 4 x 4 texture whose texel (x, y) is (x, y, 0, 255).
std::vector<Rgba8> coordinate_texels() {
  std::vector<Rgba8> t;
  for (std::uint8_t y = 0; y < 4; ++y)
    for (std::uint8_t x = 0; x < 4; ++x) t.push_back({x, y, 0, 255});
  return t;
}

std::int64_t expected_index(const WrapCase& c, TextureWrapMode mode) {
  return mode == TextureWrapMode::repeat ? c.repeat : mode == TextureWrapMode::clamp_to_edge ? c.clamp : c.mirrored;
}

TEST(Texture, WrapModesOfTheNearestSampler) {
  const std::vector<Rgba8> texels = coordinate_texels();
  const TextureWrapMode modes[] = {TextureWrapMode::repeat, TextureWrapMode::clamp_to_edge,
                                   TextureWrapMode::mirrored_repeat};
  for (TextureWrapMode s : modes)
    for (TextureWrapMode t : modes) {
      TextureDesc d;
      d.pixels = texels.data();
      d.width = d.height = 4;
      d.wrap_s = s;
      d.wrap_t = t;
      const soft::SoftTexture tex = soft::make_soft_texture(d);
      for (const WrapCase& cu : wrap_cases)
        for (const WrapCase& cv : wrap_cases) {
          const Rgba8 c = soft::sample_nearest(tex, fixed(cu.u), fixed(cv.u));
          ASSERT_EQ(c.r, expected_index(cu, s)) << "u " << cu.u << " wrap_s " << int(s);
          ASSERT_EQ(c.g, expected_index(cv, t)) << "v " << cv.u << " wrap_t " << int(t);
        }
    }
}

TEST(Texture, WrapModesReachTheSamplerThroughTheBackend) {
  const std::vector<Rgba8> texels = coordinate_texels();
  for (TextureWrapMode mode :
       {TextureWrapMode::repeat, TextureWrapMode::clamp_to_edge, TextureWrapMode::mirrored_repeat}) {
    TextureDesc d;
    d.pixels = texels.data();
    d.width = d.height = 4;
    d.wrap_s = mode;
    d.wrap_t = TextureWrapMode::clamp_to_edge;
    std::vector<std::pair<float, float>> uvs;
    for (const WrapCase& c : wrap_cases) uvs.push_back({float(c.u), float(-c.u)});
    const std::vector<Rgba8> got = sample_through_points(d, uvs);
    for (std::size_t i = 0; i < uvs.size(); ++i) {
      EXPECT_EQ(got[i].r, expected_index(wrap_cases[i], mode)) << "u " << wrap_cases[i].u << " mode " << int(mode);
      const std::int64_t row = std::clamp<std::int64_t>(std::int64_t(std::floor(-4.0 * wrap_cases[i].u)), 0, 3);
      EXPECT_EQ(got[i].g, row) << "v " << -wrap_cases[i].u;
    }
  }
}

}  // namespace
}  // namespace facet::test

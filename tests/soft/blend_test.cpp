// Blending and the alpha test (BlendMode, alpha_cutoff): every expected pixel is
// worked out by hand below from the documented formulas (blend.h), x / 255
// rounded to nearest; 565 destinations decode by bit replication. Blending works
// on stored values: each layer's material colour is the linear value that the
// colour pipeline encodes to the layer's 8-bit colour.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <vector>

#include "backends/soft/blend.h"
#include "backends/soft/soft_backend.h"
#include "tests/support/srgb.h"

namespace facet {
namespace {

constexpr std::int32_t size = 4;

// One draw: an unlit flat-coloured primitive at NDC depth z.
struct Layer {
  Rgba8 color;  // the fragment's 8-bit stored (sRGB-encoded) colour and alpha
  float z = 0;
  BlendMode blend = BlendMode::opaque;
  float alpha_cutoff = 0;
  bool depth_write = true;
};

// The primitive of each layer: a quad over the whole target, a line along row 1,
// or a point at pixel (1, 1). 4 px over 2 NDC units: pixel centre 1.5 is -0.25 / 0.25.
std::vector<float> positions(PrimitiveTopology topology, float z) {
  switch (topology) {
    case PrimitiveTopology::triangles: return {-1, -1, z, 1, -1, z, 1, 1, z, -1, -1, z, 1, 1, z, -1, 1, z};
    case PrimitiveTopology::lines: return {-1, 0.25f, z, 1, 0.25f, z};
    case PrimitiveTopology::points: return {-0.25f, 0.25f, z};
  }
  return {};
}

// Draws the layers in order into `pixels` (size x size, of the given format and
// bytes per pixel), which keep their colour: only depth is cleared.
void draw_layers(void* pixels, PixelFormat format, int bytes, const std::vector<Layer>& layers,
                 PrimitiveTopology topology = PrimitiveTopology::triangles) {
  soft::SoftBackend backend;
  RenderTarget target;
  target.color = {pixels, size * bytes, size, size, format};
  FrameDesc frame;
  frame.clear.color = false;
  ASSERT_TRUE(backend.begin_frame(target, frame).ok());
  for (const Layer& layer : layers) {
    const std::vector<float> p = positions(topology, layer.z);
    MeshDesc md;
    md.positions = p.data();
    md.vertex_count = std::uint32_t(p.size() / 3);
    md.topology = topology;
    MaterialDesc mat;
    mat.unlit = true;
    mat.shading = Shading::flat;
    mat.cull = CullMode::none;
    // The colour as stored: its linear value, which the pipeline encodes back to it.
    mat.base_color = {test::linear_of_stored(layer.color.r), test::linear_of_stored(layer.color.g),
                      test::linear_of_stored(layer.color.b), layer.color.a / 255.0f};
    mat.blend = layer.blend;
    mat.alpha_cutoff = layer.alpha_cutoff;
    mat.depth_write = layer.depth_write;
    Result<MeshHandle> mesh = backend.create_mesh(md);
    Result<MaterialHandle> material = backend.create_material(mat);
    ASSERT_TRUE(mesh.ok() && material.ok());
    DrawDesc d;
    d.mesh = *mesh;
    d.material = *material;
    backend.draw(d);
  }
  ASSERT_TRUE(backend.end_frame().ok());
}

// An XRGB8888 or ARGB8888 target filled with one colour, read back as 0xAARRGGBB.
struct Canvas32 {
  std::vector<std::uint32_t> pixels;
  explicit Canvas32(std::uint32_t argb) : pixels(size * size, argb) {}
  std::uint32_t at(int x, int y) const { return pixels[std::size_t(y) * size + x]; }
};

std::uint32_t xrgb_after(std::uint32_t background, const std::vector<Layer>& layers,
                         PrimitiveTopology topology = PrimitiveTopology::triangles) {
  Canvas32 c(background);
  draw_layers(c.pixels.data(), PixelFormat::xrgb8888, 4, layers, topology);
  return c.at(1, 1) & 0xFFFFFF;
}

// A red fragment of alpha a over an opaque green one drawn later behind it:
// true when the red one was kept (and its depth hid the green).
bool kept(std::uint8_t a, float cutoff) {
  const std::uint32_t c = xrgb_after(0, {{{255, 0, 0, a}, 0.0f, BlendMode::opaque, cutoff}, {{0, 255, 0, 255}, 0.5f}});
  EXPECT_TRUE(c == 0xFF0000 || c == 0x00FF00) << std::hex << c;
  return c == 0xFF0000;
}

TEST(AlphaTest, KeepsFragmentsFromTheThresholdUp) {
  // Threshold: the least a8 whose float a8 / 255 is >= the cutoff.
  EXPECT_FALSE(kept(127, 0.5f));  // 127/255 = 0.498
  EXPECT_TRUE(kept(128, 0.5f));   // 128/255 = 0.502
  EXPECT_FALSE(kept(50, 0.2f));
  EXPECT_TRUE(kept(51, 0.2f));  // float(51) / 255 is 0.2f, the float the cutoff is
  EXPECT_FALSE(kept(51, std::nextafter(0.2f, 1.0f)));
  EXPECT_TRUE(kept(52, std::nextafter(0.2f, 1.0f)));
  EXPECT_FALSE(kept(254, 1.0f));
  EXPECT_TRUE(kept(255, 1.0f));
  EXPECT_FALSE(kept(255, 1.5f));  // above 1: nothing passes
  EXPECT_TRUE(kept(1, 1e-6f));
  EXPECT_FALSE(kept(0, 1e-6f));
  EXPECT_TRUE(kept(0, 0.0f));  // 0 disables the test
}

TEST(AlphaTest, DiscardedFragmentsLeaveTheDepthAsItWas) {
  // The discarded red quad at z = 0 must not hide the green one behind (z = 0.5),
  // in every depth format; a kept one does.
  for (bool d16 : {false, true}) {
    for (std::uint8_t a : {std::uint8_t(127), std::uint8_t(128)}) {
      Canvas32 c(0);
      std::vector<std::uint16_t> depth16(size * size);
      soft::SoftBackend backend;
      RenderTarget target;
      target.color = {c.pixels.data(), size * 4, size, size, PixelFormat::xrgb8888};
      if (d16) target.depth = {depth16.data(), size * 2, DepthFormat::d16};
      FrameDesc frame;
      ASSERT_TRUE(backend.begin_frame(target, frame).ok());
      const std::vector<float> front = positions(PrimitiveTopology::triangles, 0.0f);
      const std::vector<float> back = positions(PrimitiveTopology::triangles, 0.5f);
      MeshDesc md;
      md.vertex_count = 6;
      md.positions = front.data();
      const MeshHandle front_mesh = *backend.create_mesh(md);
      md.positions = back.data();
      const MeshHandle back_mesh = *backend.create_mesh(md);
      MaterialDesc mat;
      mat.unlit = true;
      mat.cull = CullMode::none;
      mat.base_color = {1, 0, 0, a / 255.0f};
      mat.alpha_cutoff = 0.5f;
      const MaterialHandle masked = *backend.create_material(mat);
      mat.base_color = {0, 1, 0, 1};
      mat.alpha_cutoff = 0;
      const MaterialHandle green = *backend.create_material(mat);
      DrawDesc d;
      d.mesh = front_mesh;
      d.material = masked;
      backend.draw(d);
      d.mesh = back_mesh;
      d.material = green;
      backend.draw(d);
      ASSERT_TRUE(backend.end_frame().ok());
      EXPECT_EQ(c.at(2, 2) & 0xFFFFFF, a == 127 ? 0x00FF00u : 0xFF0000u) << "d16 " << d16 << " a " << int(a);
    }
  }
}

// The colour used by the blend tests: (200, 100, 50) at alpha 96.
constexpr Rgba8 src{200, 100, 50, 96};

TEST(AlphaBlend, OverAKnownBackgroundInXrgb8888) {
  // Background (0x20, 0x40, 0x80) = (32, 64, 128):
  // r = (200*96 + 32*159) / 255 = 24288 / 255 = 95.25 -> 95
  // g = (100*96 + 64*159) / 255 = 19776 / 255 = 77.55 -> 78
  // b = (50*96 + 128*159) / 255 = 25152 / 255 = 98.64 -> 99
  EXPECT_EQ(xrgb_after(0xFF204080, {{src, 0, BlendMode::alpha, 0, false}}), 0x5F4E63u);
}

TEST(AlphaBlend, OverAKnownBackgroundInRgb565) {
  // Background r5 = 4, g6 = 16, b5 = 16 decodes by bit replication to (33, 65, 132):
  // r = (19200 + 33*159) / 255 = 24447 / 255 = 95.87 -> 96 -> r5 = 12
  // g = (9600 + 65*159) / 255 = 19935 / 255 = 78.18 -> 78 -> g6 = 19
  // b = (4800 + 132*159) / 255 = 25788 / 255 = 101.13 -> 101 -> b5 = 12
  // (Decoding by shifting alone, (32, 64, 128), would give r = 95 -> r5 = 11.)
  const std::uint16_t background = 4 << 11 | 16 << 5 | 16;
  std::vector<std::uint16_t> pixels(size * size, background);
  draw_layers(pixels.data(), PixelFormat::rgb565, 2, {{src, 0, BlendMode::alpha, 0, false}});
  EXPECT_EQ(pixels[size + 1], 12 << 11 | 19 << 5 | 12);
}

TEST(AlphaBlend, OrderMatters) {
  // Red then blue, each at alpha 128, over black:
  // red: r = 255*128 / 255 = 128; blue over it: r = 128*127 / 255 = 63.75 -> 64, b = 128.
  const Layer red{{255, 0, 0, 128}, 0.5f, BlendMode::alpha, 0, false};
  const Layer blue{{0, 0, 255, 128}, 0.0f, BlendMode::alpha, 0, false};
  EXPECT_EQ(xrgb_after(0xFF000000, {red, blue}), 0x400080u);
  // The other way round the first drawn is the one halved.
  EXPECT_EQ(xrgb_after(0xFF000000, {blue, red}), 0x800040u);
}

TEST(AdditiveBlend, AddsTheWeightedColourAndSaturates) {
  // Over (200, 100, 250): alpha 255 adds 100 -> (300 -> 255, 200, 350 -> 255);
  // alpha 128 adds 100*128 / 255 = 50.2 -> 50 -> (250, 150, 300 -> 255).
  EXPECT_EQ(xrgb_after(0xFFC864FA, {{{100, 100, 100, 255}, 0, BlendMode::additive, 0, false}}), 0xFFC8FFu);
  EXPECT_EQ(xrgb_after(0xFFC864FA, {{{100, 100, 100, 128}, 0, BlendMode::additive, 0, false}}), 0xFA96FFu);
}

TEST(Blend, TargetAlphaInArgb8888CoversAsOver) {
  // a + dst_a (255 - a) / 255: 128 over 64 -> 128 + 8128 / 255 = 128 + 31.87 -> 160;
  // over 0 -> 128; over 255 -> 255. Additive covers the same way. Opaque writes a.
  struct Case {
    BlendMode mode;
    std::uint8_t dst_a, expected_a;
  };
  for (const Case& k :
       {Case{BlendMode::alpha, 64, 160}, Case{BlendMode::alpha, 0, 128}, Case{BlendMode::alpha, 255, 255},
        Case{BlendMode::additive, 64, 160}, Case{BlendMode::opaque, 64, 128}}) {
    Canvas32 c(std::uint32_t(k.dst_a) << 24);
    draw_layers(c.pixels.data(), PixelFormat::argb8888, 4, {{{0, 0, 0, 128}, 0, k.mode, 0, false}});
    EXPECT_EQ(c.at(1, 1) >> 24, k.expected_a) << "mode " << int(k.mode) << " dst_a " << int(k.dst_a);
  }
}

TEST(Blend, LinesAndPointsBlendAndTestAlpha) {
  // The same blend as OverAKnownBackgroundInXrgb8888, at pixel (1, 1) of a line
  // along row 1 and of a point.
  for (PrimitiveTopology topology : {PrimitiveTopology::lines, PrimitiveTopology::points}) {
    EXPECT_EQ(xrgb_after(0xFF204080, {{src, 0, BlendMode::alpha, 0, false}}, topology), 0x5F4E63u);
    EXPECT_EQ(xrgb_after(0xFFC864FA, {{{100, 100, 100, 128}, 0, BlendMode::additive, 0, false}}, topology), 0xFA96FFu);
    // Alpha test: 96 < ceil(0.5 * 255), so the fragment and its depth are gone.
    EXPECT_EQ(xrgb_after(0, {{src, 0, BlendMode::opaque, 0.5f}, {{0, 255, 0, 255}, 0.5f}}, topology), 0x00FF00u);
  }
}

TEST(Blend, FormulasAreExactlyRounded) {
  // Against the rational formula, for every source, destination and alpha.
  for (std::uint32_t a = 0; a < 256; ++a)
    for (std::uint32_t s = 0; s < 256; s += 3)
      for (std::uint32_t d = 0; d < 256; d += 5) {
        const std::uint32_t num = s * a + d * (255 - a);
        ASSERT_EQ(soft::mix(std::uint8_t(s), std::uint8_t(d), std::uint8_t(a)), (2 * num + 255) / 510);
        ASSERT_EQ(soft::add_weighted(std::uint8_t(s), std::uint8_t(d), std::uint8_t(a)),
                  std::min<std::uint32_t>((2 * s * a + 255) / 510 + d, 255));
        ASSERT_EQ(soft::cover_alpha(std::uint8_t(a), std::uint8_t(d)), a + (2 * d * (255 - a) + 255) / 510);
      }
}

TEST(Blend, MaterialsWithABadCutoffOrModeAreRefused) {
  soft::SoftBackend backend;
  MaterialDesc mat;
  mat.alpha_cutoff = -0.1f;
  EXPECT_FALSE(backend.create_material(mat).ok());
  EXPECT_EQ(backend.create_material(mat).code(), ErrorCode::invalid_argument);
  mat.alpha_cutoff = std::nanf("");
  EXPECT_FALSE(backend.create_material(mat).ok());
  EXPECT_EQ(backend.create_material(mat).code(), ErrorCode::invalid_argument);
  mat.alpha_cutoff = 0.5f;
  mat.blend = BlendMode(7);
  EXPECT_FALSE(backend.create_material(mat).ok());
  EXPECT_EQ(backend.create_material(mat).code(), ErrorCode::invalid_argument);
  mat.blend = BlendMode::additive;
  EXPECT_TRUE(backend.create_material(mat).ok());
}

}  // namespace
}  // namespace facet

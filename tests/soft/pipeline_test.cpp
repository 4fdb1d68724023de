// The software pipeline end to end, against analytic expectations: depth order
// of interpenetrating triangles, depth formats and compare functions, near/far
// clipping (geometry behind the eye), guard-band clipping of huge triangles,
// perspective-correct interpolation, Gouraud versus flat, targets (viewport,
// scissor, stride, origin), and the fixed-point build's coordinate range.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "backends/soft/soft_backend.h"
#include "runtime/math/real.h"
#include "tests/support/srgb.h"

namespace facet::test {
namespace {

// glFrustum, written out so the tests do not depend on facet's own helpers.
glm::mat4 frustum(float l, float r, float b, float t, float n, float f) {
  glm::mat4 m(0.0f);
  m[0][0] = 2 * n / (r - l);
  m[1][1] = 2 * n / (t - b);
  m[2][0] = (r + l) / (r - l);
  m[2][1] = (t + b) / (t - b);
  m[2][2] = -(f + n) / (f - n);
  m[2][3] = -1;
  m[3][2] = -2 * f * n / (f - n);
  return m;
}

struct Vertex {
  float x, y, z;
  float r = 1, g = 1, b = 1;
};

class Scene {
 public:
  Scene(std::int32_t w, std::int32_t h, PixelFormat format = PixelFormat::xrgb8888)
      : width(w), height(h), format(format), pixels(std::size_t(w) * h * bytes_per_pixel(format), 0) {}

  MeshHandle mesh(const std::vector<Vertex>& vs) {
    std::vector<float> p, c;
    for (const Vertex& v : vs) {
      p.insert(p.end(), {v.x, v.y, v.z});
      c.insert(c.end(), {v.r, v.g, v.b, 1.0f});
    }
    MeshDesc d;
    d.positions = p.data();
    d.colors = c.data();
    d.vertex_count = std::uint32_t(vs.size());
    Result<MeshHandle> m = backend.create_mesh(d);
    EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
    return m.ok() ? *m : MeshHandle{};
  }

  MaterialHandle material(MaterialDesc d) {
    d.unlit = true;
    Result<MaterialHandle> m = backend.create_material(d);
    EXPECT_TRUE(m.ok());
    return *m;
  }

  RenderTarget target() {
    RenderTarget t;
    t.color = {pixels.data(), width * bytes_per_pixel(format), width, height, format};
    return t;
  }

  void render(const std::vector<std::pair<MeshHandle, MaterialHandle>>& draws, RenderTarget t) {
    ASSERT_TRUE(backend.begin_frame(t, frame).ok());
    for (auto [mesh, material] : draws) {
      DrawDesc d;
      d.mesh = mesh;
      d.material = material;
      backend.draw(d);
    }
    ASSERT_TRUE(backend.end_frame().ok());
  }
  void render(const std::vector<std::pair<MeshHandle, MaterialHandle>>& draws) { render(draws, target()); }

  Rgba8 at(std::int32_t x, std::int32_t y) const {
    return decode_pixel(format, &pixels[(std::size_t(y) * width + x) * bytes_per_pixel(format)]);
  }

  std::int32_t width, height;
  PixelFormat format;
  std::vector<std::uint8_t> pixels;
  soft::SoftBackend backend;
  FrameDesc frame;
};

// Two triangles crossing each other along the line x = 0 (NDC): left of it the
// red one is nearer, right of it the blue one. Identity camera: depth grows with z.
TEST(Depth, InterpenetratingTrianglesResolvePerPixel) {
  for (DepthFormat format : {DepthFormat::d32, DepthFormat::d16}) {
    Scene s(33, 31);
    const MeshHandle red = s.mesh({{-1, -1, -0.5f, 1, 0, 0}, {1, -1, 0.5f, 1, 0, 0}, {0, 1, 0, 1, 0, 0}});
    const MeshHandle blue = s.mesh({{-1, -1, 0.5f, 0, 0, 1}, {1, -1, -0.5f, 0, 0, 1}, {0, 1, 0, 0, 0, 1}});
    const MaterialHandle m = s.material({});
    std::vector<std::uint32_t> depth(33 * 31);
    RenderTarget t = s.target();
    t.depth = {depth.data(), 33 * 4, format};
    s.render({{red, m}, {blue, m}}, t);
    int checked = 0;
    for (int y = 0; y < s.height; ++y)
      for (int x = 0; x < s.width; ++x) {
        const Rgba8 c = s.at(x, y);
        if (c.r == 0 && c.b == 0) continue;  // background
        const float ndc = (x + 0.5f) / s.width * 2 - 1;
        if (std::fabs(ndc) < 0.07f) continue;  // the crossing itself: either is right
        EXPECT_EQ(c.r, ndc < 0 ? 255 : 0) << "pixel " << x << "," << y;
        EXPECT_EQ(c.b, ndc < 0 ? 0 : 255) << "pixel " << x << "," << y;
        ++checked;
      }
    EXPECT_GT(checked, 300);
  }
}

TEST(Depth, CompareFunctionsAndWriteMask) {
  // A near quad drawn first, a far quad second, with the second's compare func.
  auto quad = [](float z, float r, float g, float b) {
    return std::vector<Vertex>{{-1, -1, z, r, g, b}, {1, -1, z, r, g, b}, {1, 1, z, r, g, b},
                               {-1, -1, z, r, g, b}, {1, 1, z, r, g, b},  {-1, 1, z, r, g, b}};
  };
  struct Case {
    CompareFunc func;
    bool second_visible;
  };
  const Case cases[] = {{CompareFunc::less, false},   {CompareFunc::lequal, false}, {CompareFunc::equal, false},
                        {CompareFunc::greater, true}, {CompareFunc::gequal, true},  {CompareFunc::notequal, true},
                        {CompareFunc::always, true},  {CompareFunc::never, false}};
  for (const Case& c : cases) {
    Scene s(8, 8);
    const MeshHandle near = s.mesh(quad(-0.5f, 1, 0, 0));  // identity camera: smaller z is nearer
    const MeshHandle far = s.mesh(quad(0.5f, 0, 1, 0));
    MaterialDesc second;
    second.depth_compare = c.func;
    s.render({{near, s.material({})}, {far, s.material(second)}});
    EXPECT_EQ(s.at(3, 3).g == 255, c.second_visible) << "compare func " << int(c.func);
  }
  // Equal depths resolve by draw order: less keeps the first, lequal takes the last.
  for (CompareFunc func : {CompareFunc::less, CompareFunc::lequal}) {
    Scene s(8, 8);
    const MeshHandle a = s.mesh(quad(0.25f, 1, 0, 0));
    const MeshHandle b = s.mesh(quad(0.25f, 0, 1, 0));
    MaterialDesc m;
    m.depth_compare = func;
    const MaterialHandle mat = s.material(m);
    s.render({{a, mat}, {b, mat}});
    EXPECT_EQ(s.at(4, 4).r, func == CompareFunc::less ? 255 : 0);
  }
  // Without depth writes, a later far quad still passes `less` against the clear value.
  Scene s(8, 8);
  MaterialDesc no_write;
  no_write.depth_write = false;
  s.render({{s.mesh(quad(-0.5f, 1, 0, 0)), s.material(no_write)}, {s.mesh(quad(0.5f, 0, 1, 0)), s.material({})}});
  EXPECT_EQ(s.at(2, 5).g, 255);
}

// A ground plane y = -1 reaching from behind the eye to beyond the far plane:
// pixels are covered exactly between the far-plane line and the bottom, nothing
// above, and the part behind the eye does not fold over the picture.
TEST(Clipping, GroundPlaneThroughNearAndFarPlanes) {
  const float n = 0.1f, f = 20.0f;
  Scene s(64, 48);
  s.frame.camera.projection = frustum(-0.1f, 0.1f, -0.075f, 0.075f, n, f);
  const float e = 100.0f;
  const MeshHandle ground = s.mesh({{-e, -1, e, 0, 1, 0},
                                    {e, -1, e, 0, 1, 0},
                                    {e, -1, -e, 0, 1, 0},
                                    {-e, -1, e, 0, 1, 0},
                                    {e, -1, -e, 0, 1, 0},
                                    {-e, -1, -e, 0, 1, 0}});
  MaterialDesc m;
  m.cull = CullMode::none;
  s.render({{ground, s.material(m)}});
  // The far-plane line: view z = -f, y = -1 projects to ndc_y = -(1/f) * (n / 0.075).
  const float ndc_far = -(1.0f / f) * (n / 0.075f);
  const float row_far = (1 - ndc_far) / 2 * s.height;  // image row of that line
  for (int y = 0; y < s.height; ++y) {
    const float centre = y + 0.5f;
    if (std::fabs(centre - row_far) < 1.0f) continue;
    for (int x = 0; x < s.width; ++x) EXPECT_EQ(s.at(x, y).g, centre > row_far ? 255 : 0) << "pixel " << x << "," << y;
  }
}

TEST(Clipping, TriangleEntirelyBehindTheEyeDrawsNothing) {
  Scene s(16, 16);
  s.frame.camera.projection = frustum(-0.1f, 0.1f, -0.1f, 0.1f, 0.1f, 10.0f);
  MaterialDesc m;
  m.cull = CullMode::none;
  s.render({{s.mesh({{-1, -1, 1}, {1, -1, 1}, {0, 1, 2}}), s.material(m)}});
  EXPECT_EQ(s.backend.stats().pixels_written, 0u);
}

// A triangle hundreds of screens wide covers every pixel exactly once.
TEST(Clipping, HugeTriangleIsClippedToTheGuardBand) {
  Scene s(37, 23);
  const float e = 5000.0f;
  s.render({{s.mesh({{-e, -e, 0}, {e, -e, 0}, {0, e, 0}}), s.material({})}});
  EXPECT_EQ(s.backend.stats().pixels_written, std::uint64_t(37 * 23));
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) ASSERT_EQ(s.at(x, y).r, 255);
}

// A plane seen at a grazing angle, its colour running from 0 at the near edge to
// 1 at the far edge: each pixel's value must be the perspective-correct one.
TEST(Interpolation, PerspectiveCorrectAlongAGrazingPlane) {
  const float n = 0.1f, f = 100.0f;
  Scene s(64, 64);
  s.frame.camera.projection = frustum(-0.1f, 0.1f, -0.1f, 0.1f, n, f);
  const float z0 = -1.0f, z1 = -40.0f;  // near and far edge of the plane y = -1
  const MeshHandle plane = s.mesh({{-50, -1, z0, 0, 0, 0},
                                   {50, -1, z0, 0, 0, 0},
                                   {50, -1, z1, 1, 0, 0},
                                   {-50, -1, z0, 0, 0, 0},
                                   {50, -1, z1, 1, 0, 0},
                                   {-50, -1, z1, 1, 0, 0}});
  s.render({{plane, s.material({})}});
  int checked = 0;
  for (int y = 0; y < s.height; ++y) {
    // Ray through the pixel centre hits y = -1 at view depth d = 1 / (-ndc_y * tan(half fov)).
    const double ndc_y = 1.0 - (y + 0.5) / s.height * 2.0;
    if (ndc_y >= 0) continue;
    const double depth = 1.0 / (-ndc_y * 1.0);  // tan(half fov) = 0.1 / 0.1
    if (depth < -z0 + 0.01 || depth > -z1 - 0.01) continue;
    const double expected = (depth - -z0) / (-z1 - -z0) * 255.0;
    const Rgba8 c = s.at(s.width / 2, y);
    EXPECT_TRUE(test::stored_matches_linear(c.r, expected, 1.5)) << "row " << y << " depth " << depth;
    ++checked;
  }
  EXPECT_GT(checked, 20);
}

TEST(Interpolation, GouraudBlendsAndFlatDoesNot) {
  const std::vector<Vertex> tri = {{-1, -1, 0, 1, 0, 0}, {1, -1, 0, 0, 1, 0}, {-1, 1, 0, 0, 0, 1}};
  Scene gouraud(64, 64);
  gouraud.render({{gouraud.mesh(tri), gouraud.material({})}});
  // Near each corner the corner's colour dominates; at the centroid all three mix.
  EXPECT_GT(gouraud.at(1, 62).r, 240);
  EXPECT_GT(gouraud.at(61, 62).g, 230);
  EXPECT_GT(gouraud.at(1, 4).b, 230);
  const Rgba8 mid = gouraud.at(21, 42);
  // Linear one third each, stored sRGB-encoded.
  EXPECT_TRUE(test::stored_matches_linear(mid.r, 85, 6));
  EXPECT_TRUE(test::stored_matches_linear(mid.g, 85, 6));
  EXPECT_TRUE(test::stored_matches_linear(mid.b, 85, 6));

  Scene flat(64, 64);
  MaterialDesc m;
  m.shading = Shading::flat;
  flat.render({{flat.mesh(tri), flat.material(m)}});
  for (auto [x, y] : {std::pair{1, 62}, {61, 62}, {1, 4}, {21, 42}}) {
    const Rgba8 c = flat.at(x, y);
    EXPECT_EQ(c.r, 255);  // the first vertex's colour
    EXPECT_EQ(c.g, 0);
    EXPECT_EQ(c.b, 0);
  }
}

TEST(Target, ViewportScissorStrideAndOrigin) {
  // A 20 x 10 surface with 8 bytes of padding per row; viewport = right half,
  // scissor cuts its bottom rows. Nothing outside is touched, padding included.
  const int w = 20, h = 10, stride = w * 4 + 8;
  std::vector<std::uint8_t> bytes(std::size_t(stride) * h, 0xAB);
  soft::SoftBackend backend;
  const float quad[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, -1, 0, 1, 1, 0, -1, 1, 0};
  MeshDesc md;
  md.positions = quad;
  md.vertex_count = 6;
  MaterialDesc mat;
  mat.unlit = true;
  RenderTarget t;
  t.color = {bytes.data(), stride, w, h, PixelFormat::xrgb8888};
  t.viewport = {10, 0, 10, 10};
  t.scissor = {0, 0, 20, 7};
  FrameDesc frame;
  frame.clear.color = false;
  ASSERT_TRUE(backend.begin_frame(t, frame).ok());
  backend.draw({*backend.create_mesh(md), 0, 0, *backend.create_material(mat)});
  ASSERT_TRUE(backend.end_frame().ok());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < stride; ++x) {
      const bool inside = x / 4 >= 10 && x / 4 < 20 && y < 7;
      const std::uint8_t b = bytes[std::size_t(y) * stride + x];
      EXPECT_EQ(b, inside ? 0xFF : 0xAB) << "byte " << x << " of row " << y;
    }
  EXPECT_EQ(backend.stats().pixels_written, 70u);
}

TEST(Target, BandWithOriginDrawsItsPartOfTheImage) {
  // The full 16 x 16 image, and the same image drawn as four bands of 4 rows.
  const float tri[] = {-1, -1, 0, 1, -0.5f, 0, -0.25f, 1, 0};
  auto draw = [&](std::vector<std::uint32_t>& px, int rows, int origin_y) {
    soft::SoftBackend backend;
    MeshDesc md;
    md.positions = tri;
    md.vertex_count = 3;
    MaterialDesc mat;
    mat.unlit = true;
    RenderTarget t;
    t.color = {px.data() + std::size_t(origin_y) * 16, 64, 16, rows, PixelFormat::xrgb8888};
    t.viewport = {0, 0, 16, 16};
    t.origin_y = origin_y;
    ASSERT_TRUE(backend.begin_frame(t, {}).ok());
    backend.draw({*backend.create_mesh(md), 0, 0, *backend.create_material(mat)});
    ASSERT_TRUE(backend.end_frame().ok());
  };
  std::vector<std::uint32_t> whole(256, 0), banded(256, 0);
  draw(whole, 16, 0);
  for (int band = 0; band < 4; ++band) draw(banded, 4, band * 4);
  EXPECT_EQ(whole, banded);
  EXPECT_GT(std::count(whole.begin(), whole.end(), 0xFFFFFFFFu), 40);
}

TEST(Target, EveryFormatStoresItsBytes) {
  struct Case {
    PixelFormat format;
    std::vector<std::uint8_t> bytes;  // of the colour (255, 0, 0) with alpha 255
  };
  const Case cases[] = {{PixelFormat::xrgb8888, {0, 0, 255, 255}}, {PixelFormat::argb8888, {0, 0, 255, 255}},
                        {PixelFormat::abgr8888, {255, 0, 0, 255}}, {PixelFormat::rgb565, {0x00, 0xF8}},
                        {PixelFormat::bgr565, {0x1F, 0x00}},       {PixelFormat::rgb565_be, {0xF8, 0x00}}};
  for (const Case& c : cases) {
    Scene s(4, 4, c.format);
    s.render({{s.mesh({{-1, -1, 0, 1, 0, 0}, {3, -1, 0, 1, 0, 0}, {-1, 3, 0, 1, 0, 0}}), s.material({})}});
    const std::vector<std::uint8_t> first(s.pixels.begin(), s.pixels.begin() + long(c.bytes.size()));
    EXPECT_EQ(first, c.bytes) << pixel_format_name(c.format);
  }
}

TEST(Target, ClearWritesAnyColourUnchangedTransparentIncluded) {
  Scene s(5, 3, PixelFormat::argb8888);
  s.frame.clear.color_value = {0x12, 0x34, 0x56, 0x00};
  s.render({});
  for (std::size_t i = 0; i < s.pixels.size(); i += 4) {
    ASSERT_EQ(s.pixels[i + 0], 0x56);  // B G R A in memory
    ASSERT_EQ(s.pixels[i + 1], 0x34);
    ASSERT_EQ(s.pixels[i + 2], 0x12);
    ASSERT_EQ(s.pixels[i + 3], 0x00);
  }
  Scene d(4, 4, PixelFormat::rgb565);  // dither never touches the clear colour
  d.frame.clear.color_value = {0x21, 0x43, 0x65, 0xFF};
  RenderTarget t = d.target();
  t.dither = true;
  d.render({}, t);
  for (std::size_t i = 0; i < d.pixels.size(); i += 2)
    ASSERT_EQ(d.pixels[i] | d.pixels[i + 1] << 8, (0x21 >> 3) << 11 | (0x43 >> 2) << 5 | (0x65 >> 3));
}

// texcoord (0, 0) is the first texel of the first row, with no flip: a 2 x 2
// texture on a quad whose top-left corner has uv (0, 0) shows texel row 0 at the
// top of the image; uv up to 2 repeats it twice across.
TEST(Texture, NearestRepeatWithoutFlip) {
  const Rgba8 texels[4] = {{255, 0, 0, 255}, {0, 255, 0, 255}, {0, 0, 255, 255}, {255, 255, 255, 255}};
  const float positions[] = {-1, 1, 0, -1, -1, 0, 1, -1, 0, -1, 1, 0, 1, -1, 0, 1, 1, 0};
  const float uv[] = {0, 0, 0, 2, 2, 2, 0, 0, 2, 2, 2, 0};
  soft::SoftBackend backend;
  TextureDesc td;
  td.pixels = texels;
  td.width = td.height = 2;
  const TextureHandle texture = *backend.create_texture(td);
  MeshDesc md;
  md.positions = positions;
  md.texcoords = uv;
  md.vertex_count = 6;
  MaterialDesc mat;
  mat.unlit = true;
  mat.base_color = {1, 1, 1, 1};
  mat.base_color_texture = texture;
  std::vector<std::uint32_t> px(8 * 8);
  RenderTarget t;
  t.color = {px.data(), 32, 8, 8, PixelFormat::xrgb8888};
  ASSERT_TRUE(backend.begin_frame(t, {}).ok());
  backend.draw({*backend.create_mesh(md), 0, 0, *backend.create_material(mat)});
  ASSERT_TRUE(backend.end_frame().ok());
  const std::uint32_t expected[2][2] = {{0xFFFF0000, 0xFF00FF00}, {0xFF0000FF, 0xFFFFFFFF}};
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) EXPECT_EQ(px[y * 8 + x], expected[(y / 2) % 2][(x / 2) % 2]) << x << "," << y;
}

TEST(Texture, MaterialWithADestroyedTextureIsRefused) {
  soft::SoftBackend backend;
  const Rgba8 texel{1, 2, 3, 4};
  TextureDesc td;
  td.pixels = &texel;
  td.width = td.height = 1;
  const TextureHandle texture = *backend.create_texture(td);
  backend.destroy_texture(texture);
  MaterialDesc mat;
  mat.base_color_texture = texture;
  EXPECT_EQ(backend.create_material(mat).code(), ErrorCode::invalid_handle);
}

TEST(Errors, TargetsAndMeshesAreValidated) {
  soft::SoftBackend backend;
  RenderTarget none;
  EXPECT_EQ(backend.begin_frame(none, {}).code(), ErrorCode::invalid_argument);
  std::uint32_t px[4];
  RenderTarget short_stride;
  short_stride.color = {px, 4, 2, 2, PixelFormat::xrgb8888};
  EXPECT_EQ(backend.begin_frame(short_stride, {}).code(), ErrorCode::invalid_argument);
  const float far_away[] = {0, 0, 0, 40000, 0, 0, 0, 1, 0};
  MeshDesc md;
  md.positions = far_away;
  md.vertex_count = 3;
  md.label = "tower";
  Result<MeshHandle> m = backend.create_mesh(md);
  if (real_is_fixed) {
    ASSERT_FALSE(m.ok());
    EXPECT_EQ(m.code(), ErrorCode::out_of_range);
    EXPECT_NE(m.error().message.find("tower"), std::string::npos);
  } else {
    EXPECT_TRUE(m.ok()) << "the float build has no such limit";
  }
}

}  // namespace
}  // namespace facet::test

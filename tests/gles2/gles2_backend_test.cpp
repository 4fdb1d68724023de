// Gles2Backend's behaviour (backends/gles2/gles2_backend.h), each test on a
// picture or a counter that a wrong backend gets wrong: coverage and culling,
// what a frame leaves alone (clear off, scissor, viewport, band origin, depth
// kept), the extension fallbacks (32-bit indices split into batches, NPOT
// textures resized) against the unmasked picture, strict mode's limits, context
// loss, redundant state, anti-aliasing, the six pixel formats and dither, bad
// input, and dynamic meshes (update_mesh: exact coverage and colours after an
// update, refused updates, lit faces, batches, context loss). Every test skips
// where there is no GL ES 2.0 (gles2_fixture.h); the second ctest pass runs
// them all again strict (FACET_GLES2_STRICT=1).
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <initializer_list>
#include <optional>
#include <ostream>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "backends/gles2/gles2_backend.h"
#include "bench/mesa_reference/image_diff.h"
#include "runtime/backend/image.h"
#include "runtime/backend/pixel_codec.h"
#include "runtime/backend/pixel_format.h"
#include "runtime/backend/validate.h"
#include "runtime/core/check.h"
#include "tests/gles2/gles2_fixture.h"
#include "tests/render/test_printers.h"
#include "tests/support/srgb.h"

namespace facet::gles2::test {
namespace {

using ::testing::AnyOf;
using ::testing::ContainsRegex;
using ::testing::HasSubstr;

// ---- helpers -------------------------------------------------------------

// A resource or frame the test needs and could not get ends the test: gtest
// reports the exception with the backend's message.
template <class T>
T must(Result<T> result) {
  if (!result) throw std::runtime_error(std::string(error_code_name(result.code())) + ": " + result.error().message);
  return std::move(*result);
}
void must(const Status& status) {
  if (!status) throw std::runtime_error(std::string(error_code_name(status.code())) + ": " + status.message());
}

constexpr Rgba8 clear_value = {0x20, 0x30, 0x40, 0xFF};
// Between 565 levels in every channel, so that a clear dithered would show.
constexpr Rgba8 odd_clear = {0x23, 0x35, 0x47, 0x40};
constexpr Rgba8 rose = {200, 60, 120, 0xFF};
constexpr Rgba8 leaf = {30, 210, 90, 0xFF};

// The linear colour the pipeline stores as c (docs/MATERIALS.md: light in
// linear, encode to sRGB; alpha is not encoded).
glm::vec4 linear_of(Rgba8 c) {
  using facet::test::linear_of_stored;
  return {linear_of_stored(c.r), linear_of_stored(c.g), linear_of_stored(c.b), float(c.a) / 255.0f};
}

// A point of the viewport in fractions of its size, v growing down as image rows do.
struct Uv {
  float u, v;
};
using Triangle = std::array<Uv, 3>;

// Twice the signed area in viewport fractions, v turned up as NDC's y: positive is
// counter-clockwise, GL's (and facet's) front face.
float ndc_area2(const Triangle& t) {
  const float ax = t[1].u - t[0].u, ay = t[0].v - t[1].v;
  const float bx = t[2].u - t[0].u, by = t[0].v - t[2].v;
  return ax * by - ay * bx;
}
Triangle front_facing(Triangle t) {
  if (ndc_area2(t) < 0) std::swap(t[1], t[2]);
  return t;
}
Triangle back_facing(Triangle t) {
  if (ndc_area2(t) > 0) std::swap(t[1], t[2]);
  return t;
}

// No side parallel to an axis and nothing symmetric, so a flipped or swapped
// axis moves pixels.
constexpr Triangle test_triangle = {{{0.14f, 0.10f}, {0.91f, 0.36f}, {0.33f, 0.89f}}};

// Two triangles, counter-clockwise in NDC.
std::vector<Uv> quad(Uv top_left, Uv bottom_right) {
  const Uv tl = top_left, br = bottom_right, bl = {tl.u, br.v}, tr = {br.u, tl.v};
  return {bl, br, tr, bl, tr, tl};
}
const std::vector<Uv> full_quad = quad({0, 0}, {1, 1});

struct Geometry {
  std::vector<float> positions, normals, colors, texcoords;
  std::vector<std::uint32_t> indices32;
  std::uint32_t vertex_count = 0;
};

Geometry geometry_of(std::span<const Uv> points, float z = 0.0f) {
  Geometry g;
  for (const Uv& p : points) g.positions.insert(g.positions.end(), {2 * p.u - 1, 1 - 2 * p.v, z});
  g.vertex_count = std::uint32_t(points.size());
  return g;
}

// Texcoords that follow the points (texcoord (0, 0) is the first texel, at the
// top left), `repeats` times across.
void add_texcoords(Geometry& g, std::span<const Uv> points, float repeats) {
  for (const Uv& p : points) g.texcoords.insert(g.texcoords.end(), {p.u * repeats, p.v * repeats});
}

MeshHandle create_mesh(Backend& backend, const Geometry& g, const char* label = "test mesh") {
  MeshDesc desc;
  desc.positions = g.positions.data();
  desc.normals = g.normals.empty() ? nullptr : g.normals.data();
  desc.colors = g.colors.empty() ? nullptr : g.colors.data();
  desc.texcoords = g.texcoords.empty() ? nullptr : g.texcoords.data();
  desc.vertex_count = g.vertex_count;
  desc.indices32 = g.indices32.empty() ? nullptr : g.indices32.data();
  desc.index_count = std::uint32_t(g.indices32.size());
  desc.label = label;
  return must(backend.create_mesh(desc));
}
MeshHandle create_mesh(Backend& backend, std::span<const Uv> points, const char* label = "test mesh") {
  return create_mesh(backend, geometry_of(points), label);
}

// Unlit, no depth test, no culling: every covered pixel is exactly the colour.
MaterialDesc flat_colour(Rgba8 stored) {
  MaterialDesc desc;
  desc.base_color = linear_of(stored);
  desc.unlit = true;
  desc.depth_test = false;
  desc.cull = CullMode::none;
  return desc;
}

DrawDesc draw_of(MeshHandle mesh, MaterialHandle material) {
  DrawDesc draw;
  draw.mesh = mesh;
  draw.material = material;
  return draw;
}

Image new_image(std::int32_t width, std::int32_t height, PixelFormat format) {
  return must(Image::create(width, height, format));
}
RenderTarget target_of(Image& image) {
  RenderTarget target;
  target.color = image.surface();
  return target;
}
FrameDesc cleared_to(Rgba8 color) {
  FrameDesc frame;
  frame.clear.color_value = color;
  return frame;
}

Status render(Backend& backend, const RenderTarget& target, const FrameDesc& frame,
              std::initializer_list<DrawDesc> draws) {
  if (Status begun = backend.begin_frame(target, frame); !begun) return begun;
  for (const DrawDesc& draw : draws) backend.draw(draw);
  return backend.end_frame();
}

enum class Side { inside, outside, edge };

// Where pixel (px, py)'s centre lies for triangle t drawn in a w x h viewport:
// `edge` within 1/16 pixel of a side, where GL's fill rule and vertex snapping decide.
Side side_of(const Triangle& t, int w, int h, int px, int py) {
  constexpr float margin = 1.0f / 16;
  const float sign = ndc_area2(t) > 0 ? -1.0f : 1.0f;  // pixel rows run down: the winding turns
  const float cx = float(px) + 0.5f, cy = float(py) + 0.5f;
  bool clear_of_edges = true;
  for (int i = 0; i < 3; ++i) {
    const float ax = t[i].u * w, ay = t[i].v * h;
    const float ex = t[(i + 1) % 3].u * w - ax, ey = t[(i + 1) % 3].v * h - ay;
    const float distance = sign * (ex * (cy - ay) - ey * (cx - ax)) / std::hypot(ex, ey);
    if (distance < -margin) return Side::outside;
    if (distance < margin) clear_of_edges = false;
  }
  return clear_of_edges ? Side::inside : Side::edge;
}

::testing::AssertionResult near(Rgba8 actual, Rgba8 expected, int tolerance) {
  const int d = std::max({std::abs(actual.r - expected.r), std::abs(actual.g - expected.g),
                          std::abs(actual.b - expected.b), std::abs(actual.a - expected.a)});
  if (d <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << ::testing::PrintToString(actual) << " is not "
                                       << ::testing::PrintToString(expected) << " +- " << tolerance;
}

::testing::AssertionResult identical(const Image& actual, const Image& expected) {
  if (actual.width != expected.width || actual.height != expected.height || actual.format != expected.format)
    return ::testing::AssertionFailure() << "the images differ in size or format";
  int differing = 0, first_x = -1, first_y = -1;
  const int bpp = bytes_per_pixel(actual.format);
  for (std::int32_t y = 0; y < actual.height; ++y)
    for (std::int32_t x = 0; x < actual.width; ++x)
      if (std::memcmp(actual.row(y) + x * bpp, expected.row(y) + x * bpp, std::size_t(bpp)) != 0 && differing++ == 0)
        first_x = x, first_y = y;
  if (differing == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << differing << " pixels differ; first (" << first_x << ", " << first_y
                                       << "): " << ::testing::PrintToString(actual.pixel(first_x, first_y))
                                       << " against " << ::testing::PrintToString(expected.pixel(first_x, first_y));
}

// What a pixel must hold: `colour`, each channel within `tolerance`; or
// anything, where the rules leave it open (an edge's fill rule).
struct Expected {
  Rgba8 colour;
  int tolerance = 0;
  bool any = false;
};
constexpr Expected anything = {{}, 0, true};

// Every pixel against expected(x, y), reported as a count and the first few.
template <class ExpectedAt>
::testing::AssertionResult pixels_match(const Image& image, ExpectedAt expected) {
  int wrong = 0;
  std::string first;
  for (std::int32_t y = 0; y < image.height; ++y)
    for (std::int32_t x = 0; x < image.width; ++x) {
      const Expected e = expected(x, y);
      const ::testing::AssertionResult ok =
          e.any ? ::testing::AssertionSuccess() : near(image.pixel(x, y), e.colour, e.tolerance);
      if (!ok && wrong++ < 3) first += " (" + std::to_string(x) + ", " + std::to_string(y) + "): " + ok.message() + ";";
    }
  if (wrong == 0) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << wrong << " of " << image.width * image.height << " pixels wrong, first"
                                       << first;
}

Image crop(const Image& image, std::int32_t x, std::int32_t y, std::int32_t width, std::int32_t height) {
  Image out = new_image(width, height, image.format);
  const int bpp = bytes_per_pixel(image.format);
  for (std::int32_t row = 0; row < height; ++row)
    std::memcpy(out.row(row), image.row(y + row) + x * bpp, std::size_t(width) * std::size_t(bpp));
  return out;
}

// A different colour in every pixel, alpha included: what must survive a frame untouched.
void fill_pattern(Image& image) {
  for (std::int32_t y = 0; y < image.height; ++y)
    for (std::int32_t x = 0; x < image.width; ++x)
      image.set_pixel(x, y,
                      {std::uint8_t(15 * x), std::uint8_t(20 * y), std::uint8_t(7 * (x + y)), std::uint8_t(0x80 + x)});
}

// ---- coverage and culling ------------------------------------------------

TEST(Gles2Coverage, ATriangleFillsThePixelsWhoseCentresItCovers) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  constexpr int w = 16, h = 12;  // not square: a swapped axis shows
  Image image = new_image(w, h, PixelFormat::xrgb8888);
  const Triangle triangle = front_facing(test_triangle);
  const MeshHandle mesh = create_mesh(*backend, triangle);
  const MaterialHandle material = must(backend->create_material(flat_colour(rose)));
  must(render(*backend, target_of(image), cleared_to(clear_value), {draw_of(mesh, material)}));
  int inside = 0;
  const auto expected_at = [&](int x, int y) {
    switch (side_of(triangle, w, h, x, y)) {
      case Side::inside: return ++inside, Expected{rose, 1};
      case Side::outside: return Expected{clear_value};
      case Side::edge: break;
    }
    return anything;
  };
  EXPECT_TRUE(pixels_match(image, expected_at));
  const double area = std::abs(ndc_area2(triangle)) / 2 * w * h;
  EXPECT_GT(inside, area / 2) << "the triangle covers about " << area << " pixels";
}

// The colour at the triangle's centroid after one frame of the draw.
Rgba8 centroid_colour(Gles2Backend& backend, const Triangle& triangle, CullMode cull, bool mirrored) {
  Image image = new_image(16, 12, PixelFormat::xrgb8888);
  MaterialDesc material_desc = flat_colour(rose);
  material_desc.cull = cull;
  DrawDesc draw = draw_of(create_mesh(backend, triangle), must(backend.create_material(material_desc)));
  draw.mirrored = mirrored;
  must(render(backend, target_of(image), cleared_to(clear_value), {draw}));
  const float u = (triangle[0].u + triangle[1].u + triangle[2].u) / 3;
  const float v = (triangle[0].v + triangle[1].v + triangle[2].v) / 3;
  return image.pixel(int(u * 16), int(v * 12));
}

TEST(Gles2Coverage, CullsByWindingInNdcAndMirroredSwapsTheFaces) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  const Triangle front = front_facing(test_triangle), back = back_facing(test_triangle);
  EXPECT_TRUE(near(centroid_colour(*backend, front, CullMode::back, false), rose, 1));
  EXPECT_EQ(centroid_colour(*backend, back, CullMode::back, false), clear_value);
  EXPECT_TRUE(near(centroid_colour(*backend, back, CullMode::front, false), rose, 1));
  EXPECT_EQ(centroid_colour(*backend, front, CullMode::front, false), clear_value);
  EXPECT_EQ(centroid_colour(*backend, front, CullMode::back, true), clear_value);
  EXPECT_TRUE(near(centroid_colour(*backend, back, CullMode::back, true), rose, 1));
}

// ---- what a frame leaves alone -------------------------------------------

// Pixels a frame neither clears nor draws keep their bytes, in 565 dithered
// targets too: re-encoding them (dither on a decoded 565 value) would move them.
struct KeepCase {
  const char* name;
  PixelFormat format;
  bool dither;
};

void PrintTo(const KeepCase& c, std::ostream* out) { *out << c.name; }

class Gles2Keep : public ::testing::TestWithParam<KeepCase> {
 protected:
  Image patterned(std::int32_t width, std::int32_t height) const {
    Image image = new_image(width, height, GetParam().format);
    fill_pattern(image);
    return image;
  }
  RenderTarget target(Image& image) const {
    RenderTarget t = target_of(image);
    t.dither = GetParam().dither;
    return t;
  }
  // A drawn pixel: rose, within one 5-bit step where the format keeps 5 bits.
  int drawn_tolerance() const { return bytes_per_pixel(GetParam().format) == 2 ? 8 : 1; }
};

TEST_P(Gles2Keep, WithoutAColourClearThePixelsNotDrawnKeepTheirBytes) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  constexpr int w = 16, h = 12;
  Image image = patterned(w, h);
  const Image before = image;
  const Triangle triangle = front_facing(test_triangle);
  const DrawDesc draw = draw_of(create_mesh(*backend, triangle), must(backend->create_material(flat_colour(rose))));
  FrameDesc frame = cleared_to(clear_value);
  frame.clear.color = false;
  must(render(*backend, target(image), frame, {draw}));
  const auto expected_at = [&](int x, int y) {
    switch (side_of(triangle, w, h, x, y)) {
      case Side::inside: return Expected{rose, drawn_tolerance()};
      case Side::outside: return Expected{before.pixel(x, y)};
      case Side::edge: break;
    }
    return anything;
  };
  EXPECT_TRUE(pixels_match(image, expected_at));
}

TEST_P(Gles2Keep, PixelsOutsideTheScissorAreNeitherClearedNorDrawn) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  constexpr int w = 16, h = 12;
  const Rect scissor = {3, 2, 7, 5};
  Image image = patterned(w, h);
  const Image before = image;
  const Image cleared = [&] {
    Image c = new_image(1, 1, GetParam().format);
    encode_pixel(c.format, odd_clear, c.row(0));  // a clear is written as given, undithered
    return c;
  }();
  // The left half: its edge at x = 8.0 lies between pixel centres.
  const DrawDesc draw =
      draw_of(create_mesh(*backend, quad({0, 0}, {0.5f, 1})), must(backend->create_material(flat_colour(rose))));
  RenderTarget t = target(image);
  t.scissor = scissor;
  must(render(*backend, t, cleared_to(odd_clear), {draw}));
  const auto expected_at = [&](int x, int y) {
    const bool in_scissor =
        x >= scissor.x && x < scissor.x + scissor.width && y >= scissor.y && y < scissor.y + scissor.height;
    if (!in_scissor) return Expected{before.pixel(x, y)};
    return x < w / 2 ? Expected{rose, drawn_tolerance()} : Expected{cleared.pixel(0, 0)};
  };
  EXPECT_TRUE(pixels_match(image, expected_at));
}

INSTANTIATE_TEST_SUITE_P(Gles2, Gles2Keep,
                         ::testing::Values(KeepCase{"argb8888", PixelFormat::argb8888, false},
                                           KeepCase{"rgb565_dither", PixelFormat::rgb565, true},
                                           KeepCase{"rgb565_be_dither", PixelFormat::rgb565_be, true}),
                         [](const ::testing::TestParamInfo<KeepCase>& info) { return std::string(info.param.name); });

TEST(Gles2Frame, TheViewportPlacesNdcInItsRectangleRowsDown) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  const Rect viewport = {4, 3, 8, 6};
  Image image = new_image(16, 16, PixelFormat::xrgb8888);
  // NDC's top-left quarter: the viewport's top-left quarter, in image rows.
  const DrawDesc draw =
      draw_of(create_mesh(*backend, quad({0, 0}, {0.5f, 0.5f})), must(backend->create_material(flat_colour(rose))));
  RenderTarget target = target_of(image);
  target.viewport = viewport;
  must(render(*backend, target, cleared_to(clear_value), {draw}));
  const auto expected_at = [&](int x, int y) {
    const bool drawn = x >= viewport.x && x < viewport.x + viewport.width / 2 && y >= viewport.y &&
                       y < viewport.y + viewport.height / 2;
    return drawn ? Expected{rose, 1} : Expected{clear_value};
  };
  EXPECT_TRUE(pixels_match(image, expected_at));
}

// A band of a logical image (origin_x/origin_y, the viewport in logical
// coordinates) holds exactly that part of the whole image's frame, dither included.
class Gles2BandOrigin : public ::testing::TestWithParam<bool> {};

TEST_P(Gles2BandOrigin, ABandIsThatPartOfTheWholeFrame) {
  const bool dither = GetParam();
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  const PixelFormat format = dither ? PixelFormat::rgb565 : PixelFormat::xrgb8888;
  Geometry gradient = geometry_of(full_quad);
  for (const Uv& p : full_quad) gradient.colors.insert(gradient.colors.end(), {p.u, 0.3f, p.v, 1});
  MaterialDesc unlit = flat_colour({255, 255, 255, 255});
  const MaterialHandle white = must(backend->create_material(unlit));
  const DrawDesc background = draw_of(create_mesh(*backend, gradient), white);
  const DrawDesc triangle =
      draw_of(create_mesh(*backend, front_facing(test_triangle)), must(backend->create_material(flat_colour(rose))));
  constexpr int w = 32, h = 24, band_x = 16, band_y = 8, band_w = 16, band_h = 12;
  Image whole = new_image(w, h, format);
  RenderTarget whole_target = target_of(whole);
  whole_target.dither = dither;
  must(render(*backend, whole_target, cleared_to(clear_value), {background, triangle}));
  Image band = new_image(band_w, band_h, format);
  RenderTarget band_target = target_of(band);
  band_target.dither = dither;
  band_target.origin_x = band_x;
  band_target.origin_y = band_y;
  band_target.viewport = {0, 0, w, h};
  must(render(*backend, band_target, cleared_to(clear_value), {background, triangle}));
  EXPECT_TRUE(identical(band, crop(whole, band_x, band_y, band_w, band_h)));
}

INSTANTIATE_TEST_SUITE_P(Gles2, Gles2BandOrigin, ::testing::Bool(), [](const ::testing::TestParamInfo<bool>& info) {
  return std::string(info.param ? "rgb565_dither" : "xrgb8888");
});

TEST(Gles2Frame, WithoutADepthClearTheLastFramesDepthStays) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  Image image = new_image(16, 12, PixelFormat::xrgb8888);
  MaterialDesc tested = flat_colour(rose);
  tested.depth_test = true;
  const MaterialHandle near_material = must(backend->create_material(tested));
  tested.base_color = linear_of(leaf);
  const MaterialHandle far_material = must(backend->create_material(tested));
  const DrawDesc near_quad = draw_of(create_mesh(*backend, geometry_of(full_quad, -0.5f)), near_material);
  const DrawDesc far_quad = draw_of(create_mesh(*backend, geometry_of(full_quad, 0.5f)), far_material);
  must(render(*backend, target_of(image), cleared_to(clear_value), {near_quad}));
  FrameDesc keep_depth = cleared_to(clear_value);
  keep_depth.clear.depth = false;
  must(render(*backend, target_of(image), keep_depth, {far_quad}));
  EXPECT_TRUE(pixels_match(image, [](int, int) { return Expected{clear_value}; })) << "behind the kept depth";
  must(render(*backend, target_of(image), cleared_to(clear_value), {far_quad}));
  EXPECT_TRUE(pixels_match(image, [](int, int) { return Expected{leaf, 1}; })) << "depth cleared";
}

// ---- extension fallbacks -------------------------------------------------

// A grid of n x n vertices over the whole viewport, each with its own colour,
// drawn through 32-bit indices: more vertices than 16-bit indices reach.
Geometry vertex_grid(std::uint32_t n) {
  Geometry g;
  for (std::uint32_t row = 0; row < n; ++row)
    for (std::uint32_t column = 0; column < n; ++column) {
      const float u = float(column) / float(n - 1), v = float(row) / float(n - 1);
      g.positions.insert(g.positions.end(), {2 * u - 1, 1 - 2 * v, 0});
      const std::uint32_t hash = (row * n + column) * 2654435761u;  // a vertex's colour is its own
      g.colors.insert(g.colors.end(),
                      {float(hash >> 24) / 255, float((hash >> 16) & 0xFF) / 255, float((hash >> 8) & 0xFF) / 255, 1});
    }
  for (std::uint32_t row = 0; row + 1 < n; ++row)
    for (std::uint32_t column = 0; column + 1 < n; ++column) {
      const std::uint32_t tl = row * n + column, tr = tl + 1, bl = tl + n, br = bl + 1;
      g.indices32.insert(g.indices32.end(), {bl, br, tr, bl, tr, tl});
    }
  g.vertex_count = n * n;
  return g;
}

struct Rendered {
  Image image;
  Gles2Info info;
};

// The grid in two draws, split at a triangle in the middle of the index list,
// on a backend made from desc. nullopt where the test is skipped or failed.
std::optional<Rendered> render_grid(const Gles2BackendDesc& desc) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip(desc);
  if (!backend) return std::nullopt;
  const Geometry grid = vertex_grid(260);
  EXPECT_GT(grid.vertex_count, 65536u);
  const MeshHandle mesh = create_mesh(*backend, grid, "grid");
  const MaterialHandle material = must(backend->create_material(flat_colour({255, 255, 255, 255})));
  DrawDesc first = draw_of(mesh, material), second = first;
  first.index_count = std::uint32_t(grid.indices32.size() / 6 * 3);
  second.first_index = first.index_count;
  Image image = new_image(61, 47, PixelFormat::xrgb8888);
  must(render(*backend, target_of(image), cleared_to(clear_value), {first, second}));
  return Rendered{std::move(image), backend->info()};
}

TEST(Gles2Fallbacks, ThirtyTwoBitIndicesSplitIntoBatchesDrawTheSamePicture) {
  const std::optional<Rendered> unmasked = render_grid({});
  if (!unmasked) return;
  Gles2BackendDesc masked_desc;
  masked_desc.disabled_extensions = extension_element_index_uint;
  const std::optional<Rendered> masked = render_grid(masked_desc);
  if (!masked) return;
  EXPECT_EQ(masked->info.extensions & extension_element_index_uint, 0u);
  EXPECT_GT(masked->info.index_batches_split, 0u);
  if (unmasked->info.extensions & extension_element_index_uint) {
    EXPECT_EQ(unmasked->info.index_batches_split, 0u);
  }
  EXPECT_TRUE(identical(masked->image, unmasked->image));
  // Every triangle was drawn, those past vertex 65535 too: the grid leaves no pixel clear.
  for (int y = 0; y < masked->image.height; ++y)
    for (int x = 0; x < masked->image.width; ++x) ASSERT_NE(masked->image.pixel(x, y), clear_value) << x << ", " << y;
}

// 3 x 5 texels, smooth in both directions, as stored sRGB values.
std::vector<std::uint8_t> npot_texels() {
  std::vector<std::uint8_t> texels;
  for (int t = 0; t < 5; ++t)
    for (int s = 0; s < 3; ++s)
      texels.insert(texels.end(),
                    {std::uint8_t(40 + 60 * s), std::uint8_t(50 + 35 * t), std::uint8_t(200 - 30 * s - 10 * t), 255});
  return texels;
}

// A quad across the viewport repeating the 3 x 5 texture twice each way,
// bilinear, on a backend made from desc.
std::optional<Rendered> render_npot(const Gles2BackendDesc& desc, TextureWrapMode wrap) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip(desc);
  if (!backend) return std::nullopt;
  const std::vector<std::uint8_t> texels = npot_texels();
  TextureDesc texture;
  texture.pixels = texels.data();
  texture.width = 3;
  texture.height = 5;
  texture.wrap_s = texture.wrap_t = wrap;
  texture.mag_filter = texture.min_filter = TextureFilter::linear;
  texture.label = "npot";
  MaterialDesc material = flat_colour({255, 255, 255, 255});
  material.base_color_texture = must(backend->create_texture(texture));
  Geometry g = geometry_of(full_quad);
  add_texcoords(g, full_quad, 2);
  Image image = new_image(48, 40, PixelFormat::xrgb8888);
  must(render(*backend, target_of(image), cleared_to(clear_value),
              {draw_of(create_mesh(*backend, g), must(backend->create_material(material)))}));
  return Rendered{std::move(image), backend->info()};
}

double psnr(const Image& a, const Image& b) { return must(mesa_reference::diff_images(a, b, 24)).psnr_db; }

TEST(Gles2Fallbacks, ARepeatingNpotTextureResizedLooksAsTheOriginal) {
  const std::optional<Rendered> unmasked = render_npot({}, TextureWrapMode::repeat);
  if (!unmasked) return;
  Gles2BackendDesc masked_desc;
  masked_desc.disabled_extensions = extension_texture_npot;
  const std::optional<Rendered> masked = render_npot(masked_desc, TextureWrapMode::repeat);
  const std::optional<Rendered> clamped = render_npot({}, TextureWrapMode::clamp_to_edge);
  if (!masked || !clamped) return;
  EXPECT_EQ(masked->info.textures_resized, 1u);
  if (unmasked->info.extensions & extension_texture_npot) {
    EXPECT_EQ(unmasked->info.textures_resized, 0u);
  }
  // Resizing moves the texel centres, so the pictures differ a little; one
  // that clamps instead of repeating is the mistake that differs a lot.
  const double resized = psnr(masked->image, unmasked->image), wrong = psnr(clamped->image, unmasked->image);
  std::printf("npot: resized %.2f dB, clamped instead %.2f dB from the unmasked picture\n", resized, wrong);
  EXPECT_GE(resized, 30.0);
  EXPECT_GT(resized, wrong + 10.0);
}

TEST(Gles2Fallbacks, OnlyRepeatingNpotTexturesAreResized) {
  Gles2BackendDesc desc;
  desc.disabled_extensions = extension_texture_npot;
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip(desc);
  if (!backend) return;
  const std::vector<std::uint8_t> texels(4 * 8 * 4, 0x80);
  TextureDesc pot;
  pot.pixels = texels.data();
  pot.width = 4;
  pot.height = 8;
  pot.mipmap_filter = MipmapFilter::linear;
  TextureDesc npot_clamped = pot;
  npot_clamped.width = 3;
  npot_clamped.height = 5;
  npot_clamped.wrap_s = npot_clamped.wrap_t = TextureWrapMode::clamp_to_edge;
  for (const TextureDesc& d : {pot, npot_clamped}) {
    MaterialDesc material = flat_colour({255, 255, 255, 255});
    material.base_color_texture = must(backend->create_texture(d));
    Geometry g = geometry_of(full_quad);
    add_texcoords(g, full_quad, 1);
    Image image = new_image(8, 8, PixelFormat::xrgb8888);
    must(render(*backend, target_of(image), cleared_to(clear_value),
                {draw_of(create_mesh(*backend, g), must(backend->create_material(material)))}));
  }
  EXPECT_EQ(backend->info().textures_resized, 0u);
}

// ---- strict mode ---------------------------------------------------------

TEST(Gles2Strict, MasksEveryExtensionAndHoldsToTheEs2Minimums) {
  Gles2BackendDesc strict_desc;
  strict_desc.strict = true;
  std::unique_ptr<Gles2Backend> strict = create_backend_or_skip(strict_desc);
  if (!strict) return;
  std::unique_ptr<Gles2Backend> normal = create_backend_or_skip();
  if (!normal) return;
  const Gles2Info& info = strict->info();
  EXPECT_TRUE(info.strict);
  EXPECT_EQ(info.extensions, 0u);
  // OpenGL ES 2.0.25, table 6.20.
  EXPECT_EQ(info.limits.vertex_attributes, 8u);
  EXPECT_EQ(info.limits.vertex_uniform_vectors, 128u);
  EXPECT_EQ(info.limits.fragment_uniform_vectors, 16u);
  EXPECT_EQ(info.limits.varying_vectors, 8u);
  // Sizes stay the driver's (gl_caps.h): the minimums would shrink every frame.
  EXPECT_EQ(info.limits.texture_size, normal->info().limits.texture_size);
  EXPECT_EQ(info.limits.renderbuffer_size, normal->info().limits.renderbuffer_size);
  EXPECT_GE(info.limits.texture_size, 64u);
  EXPECT_EQ(normal->info().strict, strict_run());
  // The driver's limits are at least the minimums.
  EXPECT_GE(normal->info().limits.vertex_attributes, 8u);
  EXPECT_GE(normal->info().limits.vertex_uniform_vectors, 128u);
  EXPECT_GE(normal->info().limits.fragment_uniform_vectors, 16u);
  EXPECT_GE(normal->info().limits.varying_vectors, 8u);
}

// 8 point lights per pixel need more than 16 fragment uniform vectors.
std::optional<Rendered> render_phong_lights(const Gles2BackendDesc& desc) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip(desc);
  if (!backend) return std::nullopt;
  Geometry g = geometry_of(full_quad, -0.5f);
  for (std::size_t i = 0; i < full_quad.size(); ++i) g.normals.insert(g.normals.end(), {0, 0, 1});
  MaterialDesc material;
  material.base_color = {0.8f, 0.7f, 0.6f, 1};
  material.shading = Shading::phong;
  material.cull = CullMode::none;
  FrameDesc frame = cleared_to(clear_value);
  for (std::uint32_t i = 0; i < max_lights; ++i) {
    LightDesc& light = frame.lights.lights[i];
    light.type = LightType::point;
    light.position = {float(i % 4) * 0.5f - 0.75f, float(i / 4) - 0.5f, 0.5f};
    light.color = {0.2f, 0.2f, 0.2f};
  }
  frame.lights.count = max_lights;
  Image image = new_image(24, 20, PixelFormat::xrgb8888);
  must(render(*backend, target_of(image), frame,
              {draw_of(create_mesh(*backend, g), must(backend->create_material(material)))}));
  return Rendered{std::move(image), backend->info()};
}

TEST(Gles2Strict, PerPixelLightingOverTheLimitsFallsBackToPerVertex) {
  Gles2BackendDesc strict_desc;
  strict_desc.strict = true;
  const std::optional<Rendered> strict = render_phong_lights(strict_desc);
  if (!strict) return;
  EXPECT_GT(strict->info.phong_fallbacks, 0u);
  for (int y = 0; y < strict->image.height; ++y)
    for (int x = 0; x < strict->image.width; ++x) ASSERT_NE(strict->image.pixel(x, y), clear_value) << "lit";
  if (strict_run()) return;
  const std::optional<Rendered> normal = render_phong_lights({});
  if (!normal) return;
  // 8 lights take a few dozen vectors, far below what llvmpipe and real GPUs give.
  if (normal->info.limits.fragment_uniform_vectors >= 128) {
    EXPECT_EQ(normal->info.phong_fallbacks, 0u);
  }
}

TEST(Gles2Strict, ExtensionNamesNameEachBitOnce) {
  EXPECT_EQ(extension_names(0), "");
  std::vector<std::string> names;
  for (std::uint32_t bit = 1; bit & extensions_all; bit <<= 1) {
    const std::string name = extension_names(bit);
    EXPECT_FALSE(name.empty()) << bit;
    EXPECT_EQ(name.find(' '), std::string::npos) << name;
    EXPECT_EQ(std::count(names.begin(), names.end(), name), 0) << name;
    names.push_back(name);
  }
  const std::string all = extension_names(extensions_all);
  EXPECT_EQ(std::count(all.begin(), all.end(), ' '), std::popcount(std::uint32_t(extensions_all)) - 1) << all;
}

// ---- context loss ----------------------------------------------------------

// A textured quad and a coloured triangle over it: meshes, a texture and
// materials, all to upload again after a loss.
struct LossScene {
  std::vector<std::uint8_t> texels = npot_texels();
  MeshHandle quad, triangle;
  TextureHandle texture;
  MaterialHandle textured, coloured;
};

void create_loss_scene(Backend& backend, LossScene& scene) {
  TextureDesc texture;
  texture.pixels = scene.texels.data();
  texture.width = 3;
  texture.height = 5;
  texture.label = "loss texture";
  scene.texture = must(backend.create_texture(texture));
  MaterialDesc textured = flat_colour({255, 255, 255, 255});
  textured.base_color_texture = scene.texture;
  scene.textured = must(backend.create_material(textured));
  scene.coloured = must(backend.create_material(flat_colour(rose)));
  Geometry g = geometry_of(full_quad);
  add_texcoords(g, full_quad, 1);
  scene.quad = create_mesh(backend, g, "loss quad");
  scene.triangle = create_mesh(backend, front_facing(test_triangle), "loss triangle");
}

Status render_loss_scene(Backend& backend, const LossScene& scene, Image& image) {
  return render(backend, target_of(image), cleared_to(clear_value),
                {draw_of(scene.quad, scene.textured), draw_of(scene.triangle, scene.coloured)});
}

TEST(Gles2ContextLoss, ResourcesAreUploadedAgainFromTheirCopies) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  LossScene scene;
  create_loss_scene(*backend, scene);
  Image before = new_image(24, 20, PixelFormat::xrgb8888), after = before;
  must(render_loss_scene(*backend, scene, before));
  EXPECT_GT(backend->info().resource_copy_bytes, 0u);
  const std::uint32_t generation = backend->context().generation();
  ASSERT_TRUE(backend->context().recreate().ok());
  EXPECT_EQ(backend->context().generation(), generation + 1);
  must(render_loss_scene(*backend, scene, after));
  EXPECT_TRUE(identical(after, before));
  EXPECT_EQ(backend->info().contexts_restored, 1u);
  must(render_loss_scene(*backend, scene, after));  // nothing lost this time
  EXPECT_EQ(backend->info().contexts_restored, 1u);
}

TEST(Gles2ContextLoss, WithoutCopiesTheFrameSaysWhatWasLost) {
  Gles2BackendDesc desc;
  desc.keep_copies = false;
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip(desc);
  if (!backend) return;
  LossScene scene;
  create_loss_scene(*backend, scene);
  Image before = new_image(24, 20, PixelFormat::xrgb8888), after = before;
  must(render_loss_scene(*backend, scene, before));
  EXPECT_EQ(backend->info().resource_copy_bytes, 0u);
  ASSERT_TRUE(backend->context().recreate().ok());
  const Status lost = render_loss_scene(*backend, scene, after);
  EXPECT_FALSE(lost.ok());
  EXPECT_EQ(lost.code(), ErrorCode::device_unavailable) << lost.message();
  EXPECT_THAT(lost.message(), AnyOf(HasSubstr("loss texture"), HasSubstr("loss quad"), HasSubstr("loss triangle")));
  // Created again, the same resources draw the same picture.
  backend->destroy_mesh(scene.quad);
  backend->destroy_mesh(scene.triangle);
  backend->destroy_material(scene.textured);
  backend->destroy_material(scene.coloured);
  backend->destroy_texture(scene.texture);
  create_loss_scene(*backend, scene);
  must(render_loss_scene(*backend, scene, after));
  EXPECT_TRUE(identical(after, before));
}

// ---- redundant state -------------------------------------------------------

struct StateCounts {
  std::uint64_t made, skipped;
};

StateCounts state_counts_of_frame(Gles2Backend& backend, Image& image, std::initializer_list<DrawDesc> draws) {
  const std::uint64_t made = backend.info().state_changes_made, skipped = backend.info().state_changes_skipped;
  must(render(backend, target_of(image), cleared_to(clear_value), draws));
  return {backend.info().state_changes_made - made, backend.info().state_changes_skipped - skipped};
}

TEST(Gles2State, ADrawRepeatedInAFrameSetsNoStateAgain) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  const DrawDesc draw =
      draw_of(create_mesh(*backend, front_facing(test_triangle)), must(backend->create_material(flat_colour(rose))));
  Image once = new_image(16, 12, PixelFormat::xrgb8888), twice = once;
  state_counts_of_frame(*backend, once, {draw});  // the first frame builds the program and sets everything
  const StateCounts one = state_counts_of_frame(*backend, once, {draw});
  const StateCounts two = state_counts_of_frame(*backend, twice, {draw, draw});
  EXPECT_GT(two.skipped, one.skipped);
  EXPECT_EQ(two.made, one.made) << "the second draw needs no state the first did not set";
  EXPECT_TRUE(identical(twice, once));
  EXPECT_EQ(backend->stats().draws, 2u);
  EXPECT_EQ(backend->stats().triangles_submitted, 2u);
}

// ---- anti-aliasing -----------------------------------------------------------

class Gles2AntiAliasing : public ::testing::TestWithParam<AntiAliasing> {};

// A rectangle with its corner at (8.5, 4.5) pixels: each edge pixel takes the
// rounded mean of its k x k samples (at x + (i + 0.5) / k), as the software
// backend resolves them.
TEST_P(Gles2AntiAliasing, EdgePixelsAreTheRoundedMeanOfTheirSamples) {
  const AntiAliasing aa = GetParam();
  const int k = aa == AntiAliasing::grid2x2 ? 2 : 4;
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  constexpr int w = 16, h = 12;
  constexpr float edge_x = 8.5f, edge_y = 4.5f;
  const DrawDesc draw = draw_of(create_mesh(*backend, quad({0, 0}, {edge_x / w, edge_y / h})),
                                must(backend->create_material(flat_colour(rose))));
  Image image = new_image(w, h, PixelFormat::xrgb8888);
  FrameDesc frame = cleared_to(clear_value);
  frame.anti_aliasing = aa;
  must(render(*backend, target_of(image), frame, {draw}));
  const int n = k * k;
  auto mean = [n](int inside, std::uint8_t a, std::uint8_t b) {
    return std::uint8_t((inside * a + (n - inside) * b + n / 2) / n);
  };
  int partial = 0;
  const auto expected_at = [&](int x, int y) {
    int inside = 0;
    for (int j = 0; j < k; ++j)
      for (int i = 0; i < k; ++i)
        if (float(x) + (float(i) + 0.5f) / float(k) < edge_x && float(y) + (float(j) + 0.5f) / float(k) < edge_y)
          ++inside;
    if (inside > 0 && inside < n) ++partial;
    const Rgba8 expected = {mean(inside, rose.r, clear_value.r), mean(inside, rose.g, clear_value.g),
                            mean(inside, rose.b, clear_value.b), 0xFF};
    return Expected{expected, 1};
  };
  EXPECT_TRUE(pixels_match(image, expected_at));
  EXPECT_EQ(partial, 8 + 4 + 1) << "the edge pixels: row 4, column 8 and their corner";
}

INSTANTIATE_TEST_SUITE_P(Gles2, Gles2AntiAliasing, ::testing::Values(AntiAliasing::grid2x2, AntiAliasing::grid4x4),
                         [](const ::testing::TestParamInfo<AntiAliasing>& info) {
                           return std::string(info.param == AntiAliasing::grid2x2 ? "grid2x2" : "grid4x4");
                         });

// ---- pixel formats -------------------------------------------------------

// A colour gradient under a triangle whose alpha (written as computed by an
// opaque draw) is half, over a clear colour with an alpha of its own.
Image render_formats_scene(Gles2Backend& backend, PixelFormat format, bool dither) {
  Geometry gradient = geometry_of(quad({0, 0}, {1, 0.8f}));
  for (const Uv& p : quad({0, 0}, {1, 0.8f})) gradient.colors.insert(gradient.colors.end(), {p.u, 0.5f, 1 - p.u, 1});
  const MaterialHandle white = must(backend.create_material(flat_colour({255, 255, 255, 255})));
  const MaterialHandle half = must(backend.create_material(flat_colour({rose.r, rose.g, rose.b, 0x80})));
  Image image = new_image(23, 17, format);
  RenderTarget target = target_of(image);
  target.dither = dither;
  must(render(backend, target, cleared_to(odd_clear),
              {draw_of(create_mesh(backend, gradient), white),
               draw_of(create_mesh(backend, front_facing(test_triangle)), half)}));
  return image;
}

constexpr PixelFormat all_formats[] = {PixelFormat::argb8888, PixelFormat::xrgb8888, PixelFormat::abgr8888,
                                       PixelFormat::rgb565,   PixelFormat::bgr565,   PixelFormat::rgb565_be};

TEST(Gles2Formats, EveryFormatHoldsTheSameColours) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  const Image reference = render_formats_scene(*backend, PixelFormat::abgr8888, false);
  EXPECT_EQ(reference.pixel(0, reference.height - 1), odd_clear) << "the clear colour, unchanged";
  for (const PixelFormat format : all_formats) {
    SCOPED_TRACE(pixel_format_name(format));
    Image copy = reference;
    // convert() truncates to 565 and writes X = 0xFF, as the backend must.
    EXPECT_TRUE(identical(render_formats_scene(*backend, format, false), convert(copy.surface(), format).value()));
  }
}

// What is drawn is dithered at its logical pixel; what is only cleared keeps
// the clear colour as given (ClearDesc: "written unchanged"), as in the
// software backend, whose clears fill rows undithered (pixel_format.h fill_row).
TEST(Gles2Formats, Rgb565IsDitheredAsTheSoftwareBackendDithers) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  const Image reference = render_formats_scene(*backend, PixelFormat::xrgb8888, false);
  int cleared = 0;
  for (const PixelFormat format : {PixelFormat::rgb565, PixelFormat::bgr565, PixelFormat::rgb565_be}) {
    SCOPED_TRACE(pixel_format_name(format));
    Image expected = new_image(reference.width, reference.height, format);
    for (std::int32_t y = 0; y < reference.height; ++y)
      for (std::int32_t x = 0; x < reference.width; ++x) {
        // The gradient and the triangle never meet the clear colour exactly.
        const bool only_cleared = reference.pixel(x, y) == Rgba8{odd_clear.r, odd_clear.g, odd_clear.b, 0xFF};
        cleared += only_cleared;
        const Rgba8 c = only_cleared ? odd_clear : pixel_codec::dither_565(reference.pixel(x, y), x, y);
        encode_pixel(format, c, expected.row(y) + x * bytes_per_pixel(format));
      }
    EXPECT_TRUE(identical(render_formats_scene(*backend, format, true), expected));
  }
  EXPECT_GT(cleared, 0) << "the scene leaves rows at the bottom cleared only";
}

// ---- bad input -----------------------------------------------------------

// Refused with validate_*'s error, as every backend refuses it (validate.h).
::testing::AssertionResult refused_as_validation_refuses(const Error& actual, const Status& expected) {
  if (expected.ok()) return ::testing::AssertionFailure() << "the test's descriptor is valid";
  if (actual.code == expected.code() && actual.message == expected.message()) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << error_code_name(actual.code) << " '" << actual.message << "', not "
                                       << error_code_name(expected.code()) << " '" << expected.message() << "'";
}

TEST(Gles2BadInput, MeshesAreRefusedAsValidationRefusesThem) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  const float positions[9] = {-1, -1, 0, 1, -1, 0, 0, 1, 0};
  const std::uint16_t past_the_end16[3] = {0, 1, 3};
  const std::uint32_t past_the_end32[3] = {0, 70000, 2};
  MeshDesc index16 = {.positions = positions, .vertex_count = 3, .indices16 = past_the_end16, .index_count = 3};
  MeshDesc index32 = {.positions = positions, .vertex_count = 3, .indices32 = past_the_end32, .index_count = 3};
  MeshDesc no_vertices = {.positions = positions, .vertex_count = 0};
  MeshDesc no_positions = {.vertex_count = 3};
  for (MeshDesc* desc : {&index16, &index32, &no_vertices, &no_positions}) {
    desc->label = "bad mesh";
    const Result<MeshHandle> mesh = backend->create_mesh(*desc);
    ASSERT_FALSE(mesh.ok());
    EXPECT_TRUE(refused_as_validation_refuses(mesh.error(), validate_mesh_desc(*desc)));
  }
}

TEST(Gles2BadInput, TexturesAndTargetsAreRefusedAsValidationRefusesThem) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  const std::uint8_t texel[4] = {};
  TextureDesc empty = {.pixels = texel, .width = 0, .height = 1, .label = "bad texture"};
  TextureDesc no_pixels = {.width = 1, .height = 1, .label = "bad texture"};
  TextureDesc unknown_format = {.pixels = texel, .width = 1, .height = 1, .format = TextureFormat(9)};
  for (const TextureDesc& desc : {empty, no_pixels, unknown_format}) {
    const Result<TextureHandle> texture = backend->create_texture(desc);
    ASSERT_FALSE(texture.ok());
    EXPECT_TRUE(refused_as_validation_refuses(texture.error(), validate_texture_desc(desc)));
  }
  RenderTarget no_surface;
  const Status refused = backend->begin_frame(no_surface, FrameDesc{});
  ASSERT_FALSE(refused.ok());
  EXPECT_TRUE(refused_as_validation_refuses(refused.error(), validate_render_target(no_surface)));
  Image image = new_image(4, 4, PixelFormat::xrgb8888);  // and the next frame is whole
  EXPECT_TRUE(render(*backend, target_of(image), cleared_to(clear_value), {}).ok());
  EXPECT_EQ(image.pixel(3, 3), clear_value);
}

struct CheckFailure : std::runtime_error {
  using std::runtime_error::runtime_error;
};
[[noreturn]] void throwing_check_handler(const char*, const char* message, const char*, int) {
  throw CheckFailure(message);
}

// backend.h: an index range outside its mesh is the caller's bug, FACET_CHECK's
// to catch, not GL's to read past a buffer.
TEST(Gles2BadInput, ADrawPastItsMeshIsACheckedCallersBug) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  DrawDesc draw =
      draw_of(create_mesh(*backend, front_facing(test_triangle)), must(backend->create_material(flat_colour(rose))));
  draw.first_index = 3;
  draw.index_count = 3;
  Image image = new_image(4, 4, PixelFormat::xrgb8888);
  must(backend->begin_frame(target_of(image), cleared_to(clear_value)));
  const CheckHandler previous = set_check_handler(throwing_check_handler);
  EXPECT_THROW(backend->draw(draw), CheckFailure);
  set_check_handler(previous);
}

// ---- dynamic meshes ----------------------------------------------------------

// Quads of 4 vertices each (bottom left, bottom right, top right, top left:
// counter-clockwise in NDC), indices 0 1 2 0 2 3 a quad, and the arrays an
// update reads. Corners at pixel edges of a w x h image cover exactly the
// pixels inside (the shader snaps to the software backend's grid).
struct DynamicQuads {
  std::uint32_t count;
  std::vector<float> positions, colors, texcoords;
  std::vector<std::uint32_t> indices;

  explicit DynamicQuads(std::uint32_t n)
      : count(n),
        positions(12 * std::size_t(n), 0.0f),
        colors(16 * std::size_t(n), 1.0f),
        texcoords(8 * std::size_t(n), 0.0f) {
    for (std::uint32_t q = 0; q < n; ++q)
      for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) indices.push_back(4 * q + i);
  }
  std::uint32_t vertices() const { return 4 * count; }
  // Quad q over pixels [x0, x1) x [y0, y1) of a w x h image, at depth z (NDC)
  // on the left and z_right on the right (a tilt: another face normal).
  void place(std::uint32_t q, int x0, int y0, int x1, int y1, int w, int h, float z = 0.0f, float z_right = 0.0f) {
    const float l = 2.0f * float(x0) / float(w) - 1, r = 2.0f * float(x1) / float(w) - 1;
    const float t = 1 - 2.0f * float(y0) / float(h), b = 1 - 2.0f * float(y1) / float(h);
    const float v[12] = {l, b, z, r, b, z_right, r, t, z_right, l, t, z};
    std::copy(v, v + 12, positions.begin() + 12 * std::ptrdiff_t(q));
  }
  void paint(std::uint32_t q, Rgba8 stored) {
    const glm::vec4 c = linear_of(stored);
    for (std::uint32_t v = 0; v < 4; ++v) std::copy(&c.x, &c.x + 4, colors.begin() + 16 * std::ptrdiff_t(q) + 4 * v);
  }
  MeshDesc desc(bool dynamic = true, const char* label = "sparks") const {
    MeshDesc d;
    d.positions = positions.data();
    d.colors = colors.data();
    d.texcoords = texcoords.data();
    d.vertex_count = vertices();
    d.indices32 = indices.data();
    d.index_count = std::uint32_t(indices.size());
    d.label = label;
    d.dynamic = dynamic;
    return d;
  }
  MeshUpdateDesc update(std::uint32_t vertices) const {
    MeshUpdateDesc u;
    u.positions = positions.data();
    u.colors = colors.data();
    u.texcoords = texcoords.data();
    u.vertex_count = vertices;
    return u;
  }
};

// A pixel rectangle [x0, x1) x [y0, y1) and its colour.
struct PaintedRect {
  int x0, y0, x1, y1;
  Rgba8 colour;
};

// The clear colour, and each rect's (later ones on top) within a level.
::testing::AssertionResult shows(const Image& image, std::initializer_list<PaintedRect> rects) {
  return pixels_match(image, [&](int x, int y) {
    Expected e{clear_value};
    for (const PaintedRect& r : rects)
      if (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1) e = Expected{r.colour, 1};
    return e;
  });
}

constexpr int dyn_w = 24, dyn_h = 20;
constexpr Rgba8 sky = {40, 90, 250, 0xFF};

DrawDesc live_quads(MeshHandle mesh, MaterialHandle material, std::uint32_t quads) {
  DrawDesc d = draw_of(mesh, material);
  d.index_count = 6 * quads;
  return d;
}

TEST(Gles2DynamicMesh, AnUpdateRewritesExactlyTheVerticesItGives) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  DynamicQuads quads(3);  // the third stays all zero: degenerate, no pixel
  quads.place(0, 2, 3, 9, 7, dyn_w, dyn_h);
  quads.paint(0, rose);
  quads.place(1, 14, 2, 22, 11, dyn_w, dyn_h);
  quads.paint(1, leaf);
  const MeshHandle mesh = must(backend->create_mesh(quads.desc()));
  const DrawDesc live = live_quads(mesh, must(backend->create_material(flat_colour({255, 255, 255, 255}))), 2);
  Image image = new_image(dyn_w, dyn_h, PixelFormat::xrgb8888);
  must(render(*backend, target_of(image), cleared_to(clear_value), {live}));
  EXPECT_TRUE(shows(image, {{2, 3, 9, 7, rose}, {14, 2, 22, 11, leaf}}));

  // The first quad moved and recoloured; the second keeps what it had.
  quads.place(0, 4, 12, 13, 19, dyn_w, dyn_h);
  quads.paint(0, sky);
  quads.place(1, 2, 3, 9, 7, dyn_w, dyn_h);  // not part of the update
  const std::uint64_t sent = backend->info().dynamic_bytes_uploaded;
  must(backend->update_mesh(mesh, quads.update(4)));
  // Its 4 vertices (position, colour, texcoord: 9 floats) and the 6 flat
  // vertices of its quad (15 floats), the variant lit faces without normals use.
  EXPECT_EQ(backend->info().dynamic_bytes_uploaded - sent, (4 * 9 + 6 * 15) * sizeof(float));
  must(render(*backend, target_of(image), cleared_to(clear_value), {live}));
  EXPECT_TRUE(shows(image, {{4, 12, 13, 19, sky}, {14, 2, 22, 11, leaf}}));

  // Colours alone: the positions stay where the last update put them.
  quads.paint(0, leaf);
  quads.paint(1, rose);
  MeshUpdateDesc colours = quads.update(8);
  colours.positions = colours.texcoords = nullptr;
  must(backend->update_mesh(mesh, colours));
  must(render(*backend, target_of(image), cleared_to(clear_value), {live}));
  EXPECT_TRUE(shows(image, {{4, 12, 13, 19, leaf}, {14, 2, 22, 11, rose}}));
}

TEST(Gles2DynamicMesh, RefusedUpdatesChangeNothing) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  DynamicQuads quads(2);
  quads.place(0, 2, 3, 9, 7, dyn_w, dyn_h);
  quads.paint(0, rose);
  quads.place(1, 14, 2, 22, 11, dyn_w, dyn_h);
  quads.paint(1, leaf);
  const MeshHandle mesh = must(backend->create_mesh(quads.desc()));
  const MeshHandle rock = must(backend->create_mesh(quads.desc(false, "rock")));
  const MaterialHandle material = must(backend->create_material(flat_colour({255, 255, 255, 255})));
  Image before = new_image(dyn_w, dyn_h, PixelFormat::xrgb8888), after = before;
  must(render(*backend, target_of(before), cleared_to(clear_value), {draw_of(mesh, material)}));
  ASSERT_TRUE(shows(before, {{2, 3, 9, 7, rose}, {14, 2, 22, 11, leaf}}));

  DynamicQuads more(3);  // one vertex more than the mesh holds, every array that long
  more.place(0, 4, 12, 13, 19, dyn_w, dyn_h);
  more.paint(0, sky);
  more.place(1, 4, 12, 13, 19, dyn_w, dyn_h);
  const std::uint64_t sent = backend->info().dynamic_bytes_uploaded;
  const Status over = backend->update_mesh(mesh, more.update(9));
  EXPECT_EQ(over.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(over.message(), "mesh 'sparks': update of 9 vertices, over its capacity of 8");
  must(render(*backend, target_of(after), cleared_to(clear_value), {draw_of(mesh, material)}));
  EXPECT_TRUE(identical(after, before));

  const Status fixed = backend->update_mesh(rock, more.update(4));
  EXPECT_EQ(fixed.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(fixed.message(), "mesh 'rock': update_mesh of a mesh that is not dynamic");
  must(render(*backend, target_of(after), cleared_to(clear_value), {draw_of(rock, material)}));
  EXPECT_TRUE(identical(after, before));
  EXPECT_EQ(backend->info().dynamic_bytes_uploaded, sent) << "nothing was sent";
}

// Lit without normals, a dynamic mesh's faces are drawn from its flat variant,
// which an update places again: the picture of a static mesh made from the
// updated contents.
TEST(Gles2DynamicMesh, LitFacesFollowAnUpdate) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  MaterialDesc lit;
  lit.cull = CullMode::none;
  const MaterialHandle material = must(backend->create_material(lit));
  FrameDesc frame = cleared_to(clear_value);
  frame.lights.count = 1;
  frame.lights.lights[0].direction = {0.5f, -0.3f, -1.0f};
  DynamicQuads quads(3);
  for (std::uint32_t q = 0; q < 3; ++q) {
    quads.place(q, 1 + 8 * int(q), 2, 7 + 8 * int(q), 9, dyn_w, dyn_h);
    quads.paint(q, {200, std::uint8_t(80 + 60 * q), 90, 0xFF});
  }
  const MeshHandle mesh = must(backend->create_mesh(quads.desc()));
  Image before = new_image(dyn_w, dyn_h, PixelFormat::xrgb8888), updated = before, reference = before;
  must(render(*backend, target_of(before), frame, {draw_of(mesh, material)}));
  for (std::uint32_t q = 0; q < 3; ++q) {  // down and tilted, each its own way
    quads.place(q, 1 + 8 * int(q), 9, 7 + 8 * int(q), 18, dyn_w, dyn_h, -0.3f * float(q + 1), 0.3f * float(q + 1));
    quads.paint(q, {90, 200, std::uint8_t(60 + 70 * q), 0xFF});
  }
  must(backend->update_mesh(mesh, quads.update(12)));
  must(render(*backend, target_of(updated), frame, {draw_of(mesh, material)}));
  must(render(*backend, target_of(reference), frame,
              {draw_of(must(backend->create_mesh(quads.desc(false))), material)}));
  EXPECT_TRUE(identical(updated, reference));
  EXPECT_FALSE(identical(updated, before));
  EXPECT_NE(updated.pixel(4, 14), updated.pixel(12, 14)) << "the tilts light the faces differently";
  EXPECT_EQ(updated.pixel(4, 4), clear_value) << "nothing left where the quads were";
}

// Without OES_element_index_uint a mesh of more than 65536 vertices is split
// into batches with vertices of their own, copied where a batch shares them
// with another: an update reaches every copy.
TEST(Gles2DynamicMesh, SplitIntoBatchesAnUpdateReachesEveryCopy) {
  Gles2BackendDesc desc;
  desc.disabled_extensions = extension_element_index_uint;
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip(desc);
  if (!backend) return;
  DynamicQuads quads(16385);                                      // 65540 vertices: the last quad is in a second batch,
  quads.indices.insert(quads.indices.end(), {0, 1, 2, 0, 2, 3});  // and the first again, copied into it
  const std::uint32_t last = quads.count - 1;
  quads.place(0, 2, 3, 9, 7, dyn_w, dyn_h);
  quads.paint(0, rose);
  quads.place(last, 14, 2, 22, 11, dyn_w, dyn_h);
  quads.paint(last, leaf);
  const MeshHandle mesh = must(backend->create_mesh(quads.desc()));
  EXPECT_GE(backend->info().index_batches_split, 2u);
  const DrawDesc all = draw_of(mesh, must(backend->create_material(flat_colour({255, 255, 255, 255}))));
  DrawDesc copy = all;  // the first quad drawn from the second batch's copies
  copy.first_index = 6 * quads.count;
  copy.index_count = 6;
  Image image = new_image(dyn_w, dyn_h, PixelFormat::xrgb8888), copied = image;
  must(render(*backend, target_of(image), cleared_to(clear_value), {all}));
  EXPECT_TRUE(shows(image, {{2, 3, 9, 7, rose}, {14, 2, 22, 11, leaf}}));

  quads.place(0, 14, 12, 22, 19, dyn_w, dyn_h);
  quads.paint(0, sky);
  quads.place(last, 1, 10, 8, 18, dyn_w, dyn_h);
  quads.paint(last, rose);
  must(backend->update_mesh(mesh, quads.update(quads.vertices())));
  must(render(*backend, target_of(image), cleared_to(clear_value), {all}));
  EXPECT_TRUE(shows(image, {{14, 12, 22, 19, sky}, {1, 10, 8, 18, rose}}));
  must(render(*backend, target_of(copied), cleared_to(clear_value), {copy}));
  EXPECT_TRUE(shows(copied, {{14, 12, 22, 19, sky}}));

  // The first quad alone: its 4 vertices and their 4 copies, and the flat
  // vertices from its quad to the copy's, the one range that holds both.
  quads.place(0, 10, 1, 13, 5, dyn_w, dyn_h);
  const std::uint64_t sent = backend->info().dynamic_bytes_uploaded;
  must(backend->update_mesh(mesh, quads.update(4)));
  EXPECT_EQ(backend->info().dynamic_bytes_uploaded - sent, (8 * 9 + 6 * (quads.count + 1) * 15) * sizeof(float));
  must(render(*backend, target_of(image), cleared_to(clear_value), {all}));
  EXPECT_TRUE(shows(image, {{10, 1, 13, 5, sky}, {1, 10, 8, 18, rose}}));
  must(render(*backend, target_of(copied), cleared_to(clear_value), {copy}));
  EXPECT_TRUE(shows(copied, {{10, 1, 13, 5, sky}}));
}

TEST(Gles2DynamicMesh, AnUpdateInsideAFrameIsACallersBug) {
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip();
  if (!backend) return;
  DynamicQuads quads(1);
  quads.place(0, 2, 3, 9, 7, dyn_w, dyn_h);
  quads.paint(0, rose);
  const DrawDesc d = draw_of(must(backend->create_mesh(quads.desc())),
                             must(backend->create_material(flat_colour({255, 255, 255, 255}))));
  Image image = new_image(dyn_w, dyn_h, PixelFormat::xrgb8888);
  must(backend->begin_frame(target_of(image), cleared_to(clear_value)));
  backend->draw(d);
  quads.place(0, 14, 2, 22, 11, dyn_w, dyn_h);
  const CheckHandler previous = set_check_handler(throwing_check_handler);
  EXPECT_THROW((void)backend->update_mesh(d.mesh, quads.update(4)), CheckFailure);
  set_check_handler(previous);
  must(backend->end_frame());
  EXPECT_TRUE(shows(image, {{2, 3, 9, 7, rose}}));
}

// A context lost after an update gets the updated contents uploaded again,
// with keep_copies or without (a dynamic mesh keeps its copy); and an update
// made while the context is lost reaches the frame after it.
TEST(Gles2ContextLoss, ADynamicMeshIsUploadedAgainWithItsUpdatedContents) {
  for (const bool keep_copies : {true, false}) {
    Gles2BackendDesc desc;
    desc.keep_copies = keep_copies;
    std::unique_ptr<Gles2Backend> backend = create_backend_or_skip(desc);
    if (!backend) return;
    MaterialDesc lit;  // lit too: the flat variant is made again from the copy
    lit.cull = CullMode::none;
    FrameDesc frame = cleared_to(clear_value);
    frame.lights.count = 1;
    DynamicQuads quads(2);
    quads.place(0, 2, 3, 9, 7, dyn_w, dyn_h);
    quads.paint(0, rose);
    quads.place(1, 14, 2, 22, 11, dyn_w, dyn_h, 0.2f, -0.2f);
    const MeshHandle mesh = must(backend->create_mesh(quads.desc()));
    const DrawDesc unlit = live_quads(mesh, must(backend->create_material(flat_colour({255, 255, 255, 255}))), 1);
    DrawDesc shaded = draw_of(mesh, must(backend->create_material(lit)));
    shaded.first_index = 6;
    Image before = new_image(dyn_w, dyn_h, PixelFormat::xrgb8888), updated = before, restored = before;
    must(render(*backend, target_of(before), frame, {unlit, shaded}));

    quads.place(0, 4, 12, 13, 19, dyn_w, dyn_h);
    quads.paint(0, sky);
    quads.place(1, 14, 4, 20, 9, dyn_w, dyn_h, -0.4f, 0.3f);
    must(backend->update_mesh(mesh, quads.update(8)));
    must(render(*backend, target_of(updated), frame, {unlit, shaded}));
    EXPECT_FALSE(identical(updated, before)) << "keep_copies " << keep_copies;

    ASSERT_TRUE(backend->context().recreate().ok());
    must(render(*backend, target_of(restored), frame, {unlit, shaded}));
    EXPECT_TRUE(identical(restored, updated)) << "keep_copies " << keep_copies;
    EXPECT_EQ(backend->info().contexts_restored, 1u);

    // Lost again, and updated before the next frame: that frame shows the update.
    ASSERT_TRUE(backend->context().recreate().ok());
    quads.paint(0, leaf);
    must(backend->update_mesh(mesh, quads.update(4)));
    must(render(*backend, target_of(restored), frame, {unlit}));
    EXPECT_TRUE(shows(restored, {{4, 12, 13, 19, leaf}})) << "keep_copies " << keep_copies;
    EXPECT_EQ(backend->info().contexts_restored, 2u);
  }
}

// ---- no driver -----------------------------------------------------------

// Its own ctest (tests/gles2/CMakeLists.txt) runs it with no EGL vendor for
// glvnd to load; elsewhere it skips.
TEST(Gles2Create, WithoutAnEglDriverCreateNamesTheEglCallThatFailed) {
  if (!env_is_one("FACET_EXPECT_NO_EGL")) GTEST_SKIP() << "run by gles2.no_egl (FACET_EXPECT_NO_EGL=1)";
  const Result<std::unique_ptr<Gles2Backend>> backend = Gles2Backend::create();
  ASSERT_FALSE(backend.ok());
  EXPECT_EQ(backend.code(), ErrorCode::device_unavailable);
  EXPECT_THAT(backend.error().message, ContainsRegex("egl[A-Z][A-Za-z]+"));
}

}  // namespace
}  // namespace facet::gles2::test

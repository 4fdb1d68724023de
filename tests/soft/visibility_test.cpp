// Band mode (soft_backend.h) against full mode: the bands it flushes make, byte
// for byte, the image full mode renders, for every band height, thread count,
// pixel format, dither, viewport, scissor and origin; each row is flushed once
// and no two flushes overlap; the memory it reports is its formula's; and its
// misuse is refused with a reason.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "backends/soft/raster_context.h"
#include "backends/soft/soft_backend.h"
#include "tests/soft/every_path_scene.h"

namespace facet {
namespace {

using soft::Band;
using soft::SoftBackend;
using soft::SoftBackendDesc;
using soft::Visibility;

// An image the bands are copied into, with the rows each flush covered.
struct BandSink {
  std::int32_t width = 0, height = 0, bpp = 0;
  std::int32_t origin_x = 0, origin_y = 0;  // the target's: band rows are logical
  std::vector<std::uint8_t> pixels;
  std::vector<std::int32_t> flushes_per_row;
  std::mutex inside;  // held during a flush: a second flush at once fails to take it
  bool overlapped = false;
  bool misplaced = false;

  BandSink(std::int32_t w, std::int32_t h, PixelFormat format)
      : width(w),
        height(h),
        bpp(bytes_per_pixel(format)),
        pixels(std::size_t(w) * h * bpp),
        flushes_per_row(std::size_t(h)) {}

  static void flush(const Band& band, void* user) {
    BandSink& s = *static_cast<BandSink*>(user);
    if (!s.inside.try_lock()) {
      s.overlapped = true;
      return;
    }
    const std::int32_t x0 = band.x - s.origin_x, y0 = band.y - s.origin_y;
    if (x0 < 0 || band.width < 1 || x0 + band.width > s.width || y0 < 0 || band.lines < 1 ||
        y0 + band.lines > s.height || band.stride_bytes < band.width * s.bpp) {
      s.misplaced = true;
    } else {
      for (std::int32_t y = 0; y < band.lines; ++y) {
        std::memcpy(&s.pixels[(std::size_t(y0 + y) * s.width + x0) * s.bpp],
                    band.pixels + std::int64_t(y) * band.stride_bytes, std::size_t(band.width * s.bpp));
        ++s.flushes_per_row[std::size_t(y0 + y)];
      }
    }
    s.inside.unlock();
  }
};

SoftBackendDesc band_desc(std::uint32_t lines, std::uint32_t threads, BandSink& sink,
                          Visibility mode = Visibility::band) {
  SoftBackendDesc desc;
  desc.visibility = mode;
  desc.band_lines = lines;
  desc.threads = threads;
  desc.flush = &BandSink::flush;
  desc.flush_user = &sink;
  return desc;
}

struct Case {
  Visibility mode;
  PixelFormat format;
  bool dither;
  std::uint32_t lines;
  std::uint32_t threads;
};

constexpr std::int32_t width = 83, height = 57;  // no row a multiple of 4 or 8 bytes; 57 = 3 x 19

class BandsMakeTheFullImage : public ::testing::TestWithParam<Case> {};

// Three frames of the scene that takes every path (clipping, lines, points,
// textures, blending, alpha test, the double-sided sphere's coarse depth),
// in submission order and with its opaque triangles first (which scanline
// mode resolves by polygon id, shading each visible pixel once).
TEST_P(BandsMakeTheFullImage, EveryPath) {
  const Case& c = GetParam();
  BandSink sink(width, height, c.format);
  SoftBackend banded(band_desc(c.lines, c.threads, sink, c.mode));
  SoftBackend full;
  test::EveryPathScene band_scene(banded), full_scene(full);
  std::vector<std::uint8_t> reference(sink.pixels.size());
  RenderTarget target;
  target.color = {nullptr, 0, width, height, c.format};
  target.dither = c.dither;
  for (int f = 0; f < 6; ++f) {
    const bool opaque_first = f >= 3;
    ASSERT_TRUE(banded.begin_frame(target, band_scene.frame()).ok());
    band_scene.draw(f, opaque_first);
    ASSERT_TRUE(banded.end_frame().ok());
    RenderTarget whole = target;
    whole.color.pixels = reference.data();
    ASSERT_TRUE(full.begin_frame(whole, full_scene.frame()).ok());
    full_scene.draw(f, opaque_first);
    ASSERT_TRUE(full.end_frame().ok());
    EXPECT_EQ(sink.pixels, reference) << "frame " << f;
    if (c.mode == Visibility::band) {
      EXPECT_EQ(banded.stats().pixels_written, full.stats().pixels_written);
    } else if (opaque_first) {  // each visible pixel of the opaque draws shaded once
      EXPECT_LT(banded.stats().pixels_written, full.stats().pixels_written);
    }
    EXPECT_EQ(banded.stats().draws, full.stats().draws);
    EXPECT_EQ(banded.stats().triangles_submitted, full.stats().triangles_submitted);
  }
  EXPECT_FALSE(sink.overlapped) << "two flushes at once";
  EXPECT_FALSE(sink.misplaced);
  for (std::int32_t y = 0; y < height; ++y) ASSERT_EQ(sink.flushes_per_row[std::size_t(y)], 6) << "row " << y;
  EXPECT_GT(full.stats().pixels_written, 2000u) << "the scene drew something";
}

constexpr Visibility band = Visibility::band, scanline = Visibility::scanline;
constexpr Case cases[] = {
    {band, PixelFormat::xrgb8888, false, 16, 1},     {band, PixelFormat::xrgb8888, false, 1, 1},
    {band, PixelFormat::xrgb8888, false, 7, 2},      {band, PixelFormat::xrgb8888, false, 19, 3},
    {band, PixelFormat::xrgb8888, false, 57, 2},     {band, PixelFormat::xrgb8888, false, 100, 1},
    {band, PixelFormat::rgb565, true, 5, 4},         {band, PixelFormat::rgb565_be, true, 3, 2},
    {band, PixelFormat::abgr8888, false, 8, 3},      {band, PixelFormat::bgr565, false, 2, 16},
    {scanline, PixelFormat::xrgb8888, false, 1, 1},  {scanline, PixelFormat::rgb565, true, 1, 3},
    {scanline, PixelFormat::xrgb8888, false, 6, 2},  {scanline, PixelFormat::abgr8888, false, 57, 1},
    {scanline, PixelFormat::rgb565_be, true, 16, 4},
};

std::string case_name(const ::testing::TestParamInfo<Case>& info) {
  const Case& c = info.param;
  return std::string(c.mode == band ? "band" : "scanline") + std::to_string(c.lines) + "_threads" +
         std::to_string(c.threads) + "_" + pixel_format_name(c.format) + (c.dither ? "_dither" : "");
}

INSTANTIATE_TEST_SUITE_P(Soft, BandsMakeTheFullImage, ::testing::ValuesIn(cases), case_name);

// A band of a larger image: viewport, scissor and origin stay logical, so the
// bands hold exactly the full-mode target's pixels, and only the scissor's
// pixels are flushed (and cleared).
TEST(BandMode, ViewportScissorAndOriginStayLogical) {
  BandSink sink(width, height, PixelFormat::rgb565);
  sink.origin_x = 40, sink.origin_y = 23;
  sink.pixels.assign(sink.pixels.size(), 0xAB);  // outside the scissor neither mode writes
  SoftBackend banded(band_desc(6, 2, sink));
  SoftBackend full;
  test::EveryPathScene band_scene(banded), full_scene(full);
  RenderTarget target;
  target.color = {nullptr, 0, width, height, PixelFormat::rgb565};
  target.origin_x = 40, target.origin_y = 23;
  target.viewport = {30, 20, 101, 71};
  target.scissor = {45, 31, 60, 37};
  target.dither = true;
  FrameDesc frame = band_scene.frame();
  frame.clear.color_value = {0x12, 0x34, 0x56, 0xFF};
  ASSERT_TRUE(banded.begin_frame(target, frame).ok());
  band_scene.draw(1);
  ASSERT_TRUE(banded.end_frame().ok());
  std::vector<std::uint8_t> reference(sink.pixels.size(), 0xAB);
  RenderTarget whole = target;
  whole.color.pixels = reference.data();
  ASSERT_TRUE(full.begin_frame(whole, frame).ok());
  full_scene.draw(1);
  ASSERT_TRUE(full.end_frame().ok());
  EXPECT_EQ(sink.pixels, reference);
  // Only the scissor's rows were flushed (the target's rows 8..44), each once.
  for (std::int32_t y = 0; y < height; ++y)
    EXPECT_EQ(sink.flushes_per_row[std::size_t(y)], y >= 31 - 23 && y < 31 - 23 + 37 ? 1 : 0) << "row " << y;
  EXPECT_EQ(banded.stats().pixels_written, full.stats().pixels_written);
  EXPECT_GT(full.stats().pixels_written, 500u);
  EXPECT_FALSE(sink.misplaced);
}

// Clip-space vertex, outcode, whether the band needs it, and snapped vertex;
// with a two-sided material, also the back colour and its snapped vertex.
std::size_t per_vertex_bytes(bool two_sided) {
  const std::size_t front = sizeof(soft::ClipVertex) + 1 + 1 + sizeof(soft::ScreenVertex);
  return two_sided ? front + sizeof(rvec4) + sizeof(soft::ScreenVertex) : front;
}

std::size_t tile_bytes(std::int32_t w, std::int32_t h) {
  auto tiles = [](std::int32_t n) { return std::size_t((n + 7) / 8 + 1); };
  return tiles(w) * tiles(h) * sizeof(std::uint32_t);
}

// The terms of the formula in docs/MEMORY.md, for a frame of
// one mesh of V vertices and T triangles at W x H, bands of N rows on P threads.
TEST(BandMode, MemoryIsItsFormula) {
  constexpr std::int32_t w = 320, h = 240;
  const std::vector<float> positions = {0, 0, -2, 1, 0, -2, 0, 1, -2, 1, 1, -2, -1, 0, -2};
  const std::uint16_t indices[] = {0, 1, 2, 2, 1, 3, 0, 2, 4};
  for (const auto& [lines, threads, depth, two_sided] :
       {std::tuple{8u, 1u, DepthFormat::d16, false}, std::tuple{13u, 3u, DepthFormat::d32, true},
        std::tuple{240u, 2u, DepthFormat::d16, false}}) {
    BandSink sink(w, h, PixelFormat::rgb565);
    SoftBackendDesc desc = band_desc(lines, threads, sink);
    desc.max_draws = 4;
    SoftBackend backend(desc);
    MeshDesc md;
    md.positions = positions.data();
    md.vertex_count = 5;
    md.indices16 = indices;
    md.index_count = 9;
    DrawDesc draw;
    draw.mesh = *backend.create_mesh(md);
    MaterialDesc material;
    material.two_sided_lighting = two_sided;  // after the mesh: its scratch grows then
    draw.material = *backend.create_material(material);
    RenderTarget target;
    target.color = {nullptr, 0, w, h, PixelFormat::rgb565};
    target.depth.format = depth;
    ASSERT_TRUE(backend.begin_frame(target, {}).ok());
    backend.draw(draw);
    ASSERT_TRUE(backend.end_frame().ok());
    const std::size_t n = std::size_t(lines), p = std::size_t(threads);
    const soft::SoftMemory m = backend.memory();
    EXPECT_EQ(m.color, p * w * n * 2);
    EXPECT_EQ(m.depth, p * w * n * (depth == DepthFormat::d16 ? 2 : 4));
    EXPECT_EQ(m.vertices, p * 5 * per_vertex_bytes(two_sided));
    EXPECT_EQ(m.triangles, p * 3 * sizeof(std::uint32_t));
    EXPECT_EQ(m.tiles, p * tile_bytes(w, std::int32_t(n)));
    EXPECT_EQ(m.draws, 4 * (sizeof(DrawDesc) + 12))
        << "a draw, the rows it may reach and its run of the deformed vertices";
    EXPECT_EQ(m.pipeline, sizeof(soft::FrameSettings) + p * sizeof(soft::RasterContext));
    EXPECT_EQ(m.deform, 0u) << "no mesh deforms";
    EXPECT_EQ(m.total(), m.color + m.depth + m.vertices + m.triangles + m.tiles + m.draws + m.pipeline);
  }
}

TEST(FullMode, MemoryIsItsFormula) {
  SoftBackend backend;
  std::vector<std::uint32_t> pixels(320 * 240);
  RenderTarget target;
  target.color = {pixels.data(), 0, 320, 240, PixelFormat::xrgb8888};
  ASSERT_TRUE(backend.begin_frame(target, {}).ok());
  ASSERT_TRUE(backend.end_frame().ok());
  const soft::SoftMemory m = backend.memory();
  EXPECT_EQ(m.color, 0u) << "the caller's target";
  EXPECT_EQ(m.depth, 320u * 240 * 4);
  EXPECT_EQ(m.tiles, tile_bytes(320, 240));
  EXPECT_EQ(m.draws, 0u);
  EXPECT_EQ(m.pipeline, sizeof(soft::FrameSettings) + sizeof(soft::RasterContext));
}

// A cube of 8 vertices with corners at +-1, for flat lighting (one normal a
// face, from its positions).
struct FlatCube {
  std::vector<float> positions;
  std::vector<std::uint16_t> indices = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                                        2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
  FlatCube() {
    for (int k = 0; k < 8; ++k)
      positions.insert(positions.end(), {(k & 1) ? 1.0f : -1.0f, (k & 2) ? 1.0f : -1.0f, (k & 4) ? 1.0f : -1.0f});
  }
  MeshDesc mesh() const {
    MeshDesc md;
    md.positions = positions.data();
    md.vertex_count = 8;
    md.indices16 = indices.data();
    md.index_count = std::uint32_t(indices.size());
    return md;
  }
};

// The goal of a handheld without a framebuffer: a 320x240 RGB565 scene of
// eight flat-lit cubes in bands of 8 rows with 16-bit depth, in 16 KB all told.
TEST(BandMode, HandheldSceneFitsSixteenKilobytes) {
  BandSink sink(320, 240, PixelFormat::rgb565);
  SoftBackendDesc desc = band_desc(8, 1, sink);
  desc.max_draws = 8;
  SoftBackend backend(desc);
  // A cube of 8 vertices, lit flat, drawn 8 times.
  const FlatCube cube;
  MaterialDesc material;
  material.cull = CullMode::none;  // either winding: the test is of memory, not of culling
  material.shading = Shading::flat;
  DrawDesc draw;
  draw.mesh = *backend.create_mesh(cube.mesh());
  draw.material = *backend.create_material(material);
  RenderTarget target;
  target.color = {nullptr, 0, 320, 240, PixelFormat::rgb565};
  target.depth.format = DepthFormat::d16;
  FrameDesc frame;
  frame.camera.projection = glm::mat4(1.0f);
  frame.camera.projection[2][3] = -1.0f, frame.camera.projection[3][3] = 0.0f;  // w = -z
  ASSERT_TRUE(backend.begin_frame(target, frame).ok());
  for (int i = 0; i < 8; ++i) {
    draw.model = glm::mat4(0.3f);
    draw.model[3] = {-1.2f + 0.35f * float(i), 0.1f * float(i % 3), -3.0f - 0.2f * float(i), 1.0f};
    backend.draw(draw);
  }
  ASSERT_TRUE(backend.end_frame().ok());
  EXPECT_GT(backend.stats().pixels_written, 3000u) << "the cubes were drawn";
  const soft::SoftMemory m = backend.memory();
  std::printf(
      "handheld scene, band:8: %zu bytes: colour %zu, depth %zu, vertices %zu, triangles %zu, tiles %zu, "
      "draws %zu, pipeline %zu\n",
      m.total(), m.color, m.depth, m.vertices, m.triangles, m.tiles, m.draws, m.pipeline);
  EXPECT_LE(m.total(), 16u * 1024) << "colour " << m.color << ", depth " << m.depth << ", vertices " << m.vertices
                                   << ", triangles " << m.triangles << ", tiles " << m.tiles << ", draws " << m.draws
                                   << ", pipeline " << m.pipeline;
}

// Fragments at exactly the same depth: with less the first drawn keeps the
// pixel, with lequal the last. The visibility pass sees them in the same order,
// so the polygon id it keeps is that triangle's, in one draw and across draws.
TEST(ScanlineMode, EqualDepthsResolveAsInFullMode) {
  const float quad[] = {-0.8f, -0.8f, 0, 0.8f, -0.8f, 0, 0.8f, 0.8f, 0, -0.8f, -0.8f, 0, 0.8f, 0.8f, 0, -0.8f, 0.8f, 0};
  const float red[] = {1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1};
  const float blue[] = {0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1, 1};
  for (const CompareFunc compare : {CompareFunc::less, CompareFunc::lequal}) {
    std::vector<std::uint8_t> images[2];
    for (const Visibility mode : {Visibility::full, Visibility::scanline}) {
      BandSink sink(20, 20, PixelFormat::xrgb8888);
      SoftBackend backend(band_desc(1, 2, sink, mode));
      // One mesh holding the quad twice, red then blue, and a third draw of it in green.
      std::vector<float> positions(quad, quad + 18), colors(red, red + 24);
      positions.insert(positions.end(), quad, quad + 18);
      colors.insert(colors.end(), blue, blue + 24);
      MeshDesc md;
      md.positions = positions.data();
      md.colors = colors.data();
      md.vertex_count = 12;
      MaterialDesc material;
      material.unlit = true;
      material.depth_compare = compare;
      DrawDesc both;
      both.mesh = *backend.create_mesh(md);
      both.material = *backend.create_material(material);
      MeshDesc white;  // the same quad, without colours: the material's green
      white.positions = quad;
      white.vertex_count = 6;
      DrawDesc green = both;
      green.mesh = *backend.create_mesh(white);
      material.base_color = {0, 1, 0, 1};
      green.material = *backend.create_material(material);
      std::vector<std::uint8_t> pixels(20 * 20 * 4);
      RenderTarget target;
      target.color = {mode == Visibility::full ? pixels.data() : nullptr, 0, 20, 20, PixelFormat::xrgb8888};
      ASSERT_TRUE(backend.begin_frame(target, {}).ok());
      backend.draw(both);
      backend.draw(green);
      ASSERT_TRUE(backend.end_frame().ok());
      images[mode == Visibility::full ? 0 : 1] = mode == Visibility::full ? pixels : sink.pixels;
    }
    EXPECT_EQ(images[0], images[1]) << (compare == CompareFunc::less ? "less" : "lequal");
    // The centre pixel: red (the first) with less, green (the last) with lequal.
    const std::uint8_t* centre = &images[1][(10 * 20 + 10) * 4];
    const std::uint32_t xrgb =
        std::uint32_t(centre[0]) | std::uint32_t(centre[1]) << 8 | std::uint32_t(centre[2]) << 16;
    EXPECT_EQ(xrgb, compare == CompareFunc::less ? 0xFF0000u : 0x00FF00u);
  }
}

// Many small objects at different heights, some crossing the near plane: a
// band skips the draws whose bounds miss its rows (and the picture shows it
// skipped none it needed).
TEST(BandMode, DrawsOutsideABandAreSkippedExactly) {
  const FlatCube cube;
  for (const Visibility mode : {Visibility::band, Visibility::scanline}) {
    std::vector<std::uint8_t> images[2];
    for (int banded = 0; banded < 2; ++banded) {
      BandSink sink(64, 96, PixelFormat::xrgb8888);
      SoftBackend backend = banded ? SoftBackend(band_desc(3, 2, sink, mode)) : SoftBackend();
      MaterialDesc material;
      material.shading = Shading::flat;
      material.cull = CullMode::none;
      DrawDesc draw;
      draw.mesh = *backend.create_mesh(cube.mesh());
      draw.material = *backend.create_material(material);
      std::vector<std::uint8_t> pixels(64 * 96 * 4);
      RenderTarget target;
      target.color = {banded ? nullptr : pixels.data(), 0, 64, 96, PixelFormat::xrgb8888};
      FrameDesc frame;
      frame.camera.projection = glm::mat4(1.0f);
      frame.camera.projection[2][3] = -1.0f, frame.camera.projection[3][3] = 0.0f;   // w = -z
      frame.camera.projection[2][2] = -1.0f, frame.camera.projection[3][2] = -0.2f;  // near plane at z = -0.1
      frame.lights.count = 1;
      frame.lights.lights[0] = {LightType::directional, {0.9f, 0.8f, 0.7f}, {0.3f, -0.5f, -1.0f}};
      ASSERT_TRUE(backend.begin_frame(target, frame).ok());
      for (int i = 0; i < 14; ++i) {
        draw.model = glm::mat4(0.12f);
        draw.model[3] = {0.15f * float(i % 3) - 0.15f, 1.3f - 0.2f * float(i), -1.5f + (i == 6 ? 1.45f : 0.0f), 1.0f};
        backend.draw(draw);  // the seventh crosses the near plane
      }
      ASSERT_TRUE(backend.end_frame().ok());
      images[banded] = banded ? sink.pixels : pixels;
      EXPECT_GT(backend.stats().pixels_written, 1500u);
    }
    EXPECT_EQ(images[0], images[1]) << (mode == Visibility::band ? "band" : "scanline");
  }
}

TEST(BandMode, RefusesWhatItCannotDraw) {
  BandSink sink(16, 16, PixelFormat::xrgb8888);
  RenderTarget target;
  target.color = {nullptr, 0, 16, 16, PixelFormat::xrgb8888};
  {
    SoftBackendDesc desc = band_desc(4, 1, sink);
    desc.flush = nullptr;
    SoftBackend backend(desc);
    const Status s = backend.begin_frame(target, {});
    EXPECT_EQ(s.code(), ErrorCode::invalid_argument);
    EXPECT_NE(s.message().find("flush"), std::string::npos) << s.message();
  }
  {
    SoftBackend backend(band_desc(4, 1, sink));
    std::vector<std::uint32_t> depth(16 * 16);
    RenderTarget with_depth = target;
    with_depth.depth.pixels = depth.data();
    const Status s = backend.begin_frame(with_depth, {});
    EXPECT_EQ(s.code(), ErrorCode::invalid_argument);
    EXPECT_NE(s.message().find("depth"), std::string::npos) << s.message();
    RenderTarget no_size = target;
    no_size.color.width = 0;
    const Status sizeless = backend.begin_frame(no_size, {});
    EXPECT_FALSE(sizeless.ok());
    EXPECT_EQ(sizeless.code(), ErrorCode::invalid_argument) << sizeless.message();
  }
  {
    // More draws than max_draws: end_frame says so and flushes nothing.
    SoftBackendDesc desc = band_desc(4, 2, sink);
    desc.max_draws = 2;
    SoftBackend backend(desc);
    const float tri[] = {-1, -1, 0, 1, -1, 0, 0, 1, 0};
    MeshDesc md;
    md.positions = tri;
    md.vertex_count = 3;
    DrawDesc draw;
    draw.mesh = *backend.create_mesh(md);
    draw.material = *backend.create_material({});
    ASSERT_TRUE(backend.begin_frame(target, {}).ok());
    for (int i = 0; i < 3; ++i) backend.draw(draw);
    const Status s = backend.end_frame();
    EXPECT_EQ(s.code(), ErrorCode::out_of_memory);
    EXPECT_NE(s.message().find("max_draws"), std::string::npos) << s.message();
    EXPECT_EQ(sink.flushes_per_row[0], 0);
    // The next frame, within the limit, is drawn.
    ASSERT_TRUE(backend.begin_frame(target, {}).ok());
    backend.draw(draw);
    ASSERT_TRUE(backend.end_frame().ok());
    EXPECT_EQ(sink.flushes_per_row[0], 1);
    EXPECT_GT(backend.stats().pixels_written, 50u);
  }
}

TEST(BandMode, ThreadsAreCappedAndDefaultsApply) {
  BandSink sink(8, 8, PixelFormat::xrgb8888);
  SoftBackend many(band_desc(0, 40, sink));
  EXPECT_EQ(many.threads(), 16u);
  SoftBackend none(band_desc(0, 0, sink));
  EXPECT_EQ(none.threads(), 1u);
  RenderTarget target;
  target.color = {nullptr, 0, 8, 40, PixelFormat::xrgb8888};
  BandSink tall(8, 40, PixelFormat::xrgb8888);
  SoftBackend defaults(band_desc(0, 1, tall));
  ASSERT_TRUE(defaults.begin_frame(target, {}).ok());
  ASSERT_TRUE(defaults.end_frame().ok());
  EXPECT_EQ(defaults.memory().color, 8u * 16 * 4) << "band_lines 0 is 16";
  for (std::int32_t y = 0; y < 40; ++y) EXPECT_EQ(tall.flushes_per_row[std::size_t(y)], 1);
  SoftBackend full;
  EXPECT_EQ(full.visibility(), Visibility::full);
  EXPECT_EQ(full.threads(), 1u);
}

}  // namespace
}  // namespace facet

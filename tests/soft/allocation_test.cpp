// After the first frame, rendering allocates nothing: a counting global operator
// new watches frames 2..N of the scene that takes every path of the backend
// (every_path_scene.h), in full mode and in band mode on several threads, and
// of skinned and morphed draws (deform_scene.h) in full, band and anti-aliased
// frames; a dynamic mesh's update_mesh between frames, in every mode; and a
// dynamic texture's update_texture, a camera frame's path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "backends/soft/soft_backend.h"
#include "tests/soft/deform_scene.h"
#include "tests/soft/every_path_scene.h"
#include "tests/support/counting_allocator.h"

namespace facet {
namespace {

using Part = test::EveryPathScene::Part;

constexpr std::int32_t width = 97, height = 61;

RenderTarget target_over(std::vector<std::uint16_t>& pixels) {
  RenderTarget target;
  target.color = {pixels.data(), width * 2, width, height, PixelFormat::rgb565};
  target.dither = true;
  return target;
}

TEST(Allocation, FramesAfterTheFirstAllocateNothing) {
  soft::SoftBackend backend;
  test::EveryPathScene scene(backend);
  std::vector<std::uint16_t> pixels(width * height);
  const RenderTarget target = target_over(pixels);

  std::uint64_t line_and_point_pixels = 0, quad_pixels = 0, blended_pixels = 0, hidden_triangles = 0;
  auto render = [&](int f) {
    ASSERT_TRUE(backend.begin_frame(target, scene.frame()).ok());
    std::uint64_t before = 0;
    scene.draw(f, [&](Part part) {
      const std::uint64_t now = backend.stats().pixels_written;
      if (part == Part::lines_and_points) line_and_point_pixels = now - before;
      if (part == Part::quad) quad_pixels = now - before;
      if (part == Part::blended) blended_pixels = now - before;
      before = now;
    });
    hidden_triangles = backend.stats().triangles_hidden;
    ASSERT_TRUE(backend.end_frame().ok());
  };
  render(0);
  ASSERT_TRUE(test::allocations_are_counted());
  const long before = test::allocation_count();
  for (int f = 1; f < 20; ++f) render(f);
  EXPECT_EQ(test::allocation_count() - before, 0) << "allocations in frames 2..20";
  EXPECT_GT(backend.stats().pixels_written, 1000u) << "the frames drew something";
  EXPECT_GT(line_and_point_pixels, 60u) << "lines and points drew something";
  EXPECT_GT(quad_pixels, 200u) << "the trilinear quad drew something";
  EXPECT_GT(blended_pixels, 2 * quad_pixels) << "the blended quads and masked lines drew something";
  EXPECT_GT(hidden_triangles, 30u) << "the sphere's back faces were tested against the coarse depth";
}

// Band mode on three threads: its workers are started with the backend, and a
// frame only wakes them. The bands it flushes make the full-mode image.
TEST(Allocation, BandFramesOnThreadsAfterTheFirstAllocateNothing) {
  struct Output {
    std::vector<std::uint16_t> pixels = std::vector<std::uint16_t>(width * height);
    int bands = 0;
  } out;
  soft::SoftBackendDesc desc;
  desc.visibility = soft::Visibility::band;
  desc.band_lines = 7;
  desc.threads = 3;
  desc.flush_user = &out;
  desc.flush = [](const soft::Band& band, void* user) {
    auto& o = *static_cast<Output*>(user);
    for (std::int32_t y = 0; y < band.lines; ++y)
      for (std::int32_t x = 0; x < band.width; ++x)
        o.pixels[std::size_t(band.y + y) * width + std::size_t(band.x + x)] =
            reinterpret_cast<const std::uint16_t*>(band.pixels + std::int64_t(y) * band.stride_bytes)[x];
    ++o.bands;
  };
  soft::SoftBackend banded(desc);
  soft::SoftBackend full;
  test::EveryPathScene band_scene(banded), full_scene(full);
  std::vector<std::uint16_t> reference(width * height);
  RenderTarget band_target = target_over(out.pixels);
  band_target.color.pixels = nullptr;  // band mode renders into its own band buffers

  auto render = [&](int f) {
    ASSERT_TRUE(banded.begin_frame(band_target, band_scene.frame()).ok());
    band_scene.draw(f);
    ASSERT_TRUE(banded.end_frame().ok());
  };
  render(0);
  ASSERT_TRUE(test::allocations_are_counted());
  const long before = test::allocation_count();
  for (int f = 1; f < 20; ++f) render(f);
  EXPECT_EQ(test::allocation_count() - before, 0) << "allocations in frames 2..20";
  EXPECT_EQ(banded.threads(), 3u);
  EXPECT_EQ(out.bands, 20 * 9) << "61 rows in bands of 7, every frame";
  EXPECT_GT(banded.stats().triangles_hidden, 30u);

  ASSERT_TRUE(full.begin_frame(target_over(reference), full_scene.frame()).ok());
  full_scene.draw(19);
  ASSERT_TRUE(full.end_frame().ok());
  EXPECT_EQ(out.pixels, reference) << "the bands of frame 20 make the full-mode image";
  EXPECT_EQ(banded.stats().pixels_written, full.stats().pixels_written);
}

// Anti-aliased frames are recorded and drawn as bands of samples: in full
// mode as one band, in scanline mode as bands of one row with polygon ids.
TEST(Allocation, AntiAliasedFramesAfterTheFirstAllocateNothing) {
  std::vector<std::uint16_t> pixels(width * height);
  soft::SoftBackend full;
  soft::SoftBackendDesc desc;
  desc.visibility = soft::Visibility::scanline;
  desc.band_lines = 1;
  desc.threads = 2;
  desc.flush = [](const soft::Band&, void*) {};
  soft::SoftBackend scanline(desc);
  test::EveryPathScene full_scene(full), scanline_scene(scanline);
  RenderTarget target = target_over(pixels);
  RenderTarget band_target = target;
  band_target.color.pixels = nullptr;
  FrameDesc frame = full_scene.frame();
  frame.anti_aliasing = AntiAliasing::grid2x2;
  auto render = [&](int f) {
    ASSERT_TRUE(full.begin_frame(target, frame).ok());
    full_scene.draw(f, f % 2 == 1);
    ASSERT_TRUE(full.end_frame().ok());
    ASSERT_TRUE(scanline.begin_frame(band_target, frame).ok());
    scanline_scene.draw(f, f % 2 == 1);
    ASSERT_TRUE(scanline.end_frame().ok());
  };
  render(0);
  ASSERT_TRUE(test::allocations_are_counted());
  const long before = test::allocation_count();
  for (int f = 1; f < 10; ++f) render(f);
  EXPECT_EQ(test::allocation_count() - before, 0) << "allocations in frames 2..10";
  EXPECT_GT(full.stats().pixels_written, 4000u) << "samples were drawn";
  EXPECT_GT(scanline.stats().pixels_written, 4000u);
}

// Skinned and morphed draws deform at draw(): full mode into one scratch
// sized at create_mesh, band modes and anti-aliased frames into the arena,
// grown by the first frame (max_deformed_vertices 0) or reserved at
// construction; both poses a frame from one joint array.
TEST(Allocation, DeformedFramesAfterTheFirstAllocateNothing) {
  std::vector<std::uint16_t> pixels(width * height);
  soft::SoftBackend full;
  soft::SoftBackendDesc desc;
  desc.visibility = soft::Visibility::band;
  desc.band_lines = 8;
  desc.threads = 2;
  desc.flush = [](const soft::Band&, void*) {};
  soft::SoftBackend grown(desc);
  desc.max_deformed_vertices = 1000;
  desc.max_draws = 8;
  desc.visibility = soft::Visibility::scanline;
  soft::SoftBackend reserved(desc);
  test::DeformScene full_scene(full), grown_scene(grown), reserved_scene(reserved);
  RenderTarget target = target_over(pixels);
  RenderTarget band_target = target;
  band_target.color.pixels = nullptr;
  std::uint64_t drawn = 0;
  auto render = [&](int f) {
    FrameDesc frame = full_scene.frame();
    frame.anti_aliasing = f % 3 == 2 ? AntiAliasing::grid2x2 : AntiAliasing::none;  // recorded in full mode too
    ASSERT_TRUE(full.begin_frame(target, frame).ok());
    full_scene.draw(f);
    drawn = full.stats().pixels_written;
    ASSERT_TRUE(full.end_frame().ok());
    for (auto [backend, scene] : {std::pair{&grown, &grown_scene}, std::pair{&reserved, &reserved_scene}}) {
      ASSERT_TRUE(backend->begin_frame(band_target, frame).ok());
      scene->draw(f);
      ASSERT_TRUE(backend->end_frame().ok());
    }
  };
  render(0);
  render(2);  // the first anti-aliased frame grows full mode's arena
  ASSERT_TRUE(test::allocations_are_counted());
  const long before = test::allocation_count();
  for (int f = 1; f < 15; ++f) render(f);
  EXPECT_EQ(test::allocation_count() - before, 0) << "allocations in frames 3..16";
  EXPECT_GT(full.stats().pixels_written + drawn, 500u) << "the arms were drawn";
  EXPECT_GT(reserved.stats().pixels_written, 500u);
}

// A particle system's frames: a dynamic mesh of quads rewritten by update_mesh
// (positions, colours, texcoords of a varying live part) before each frame,
// which draws the live part lit per face and additively; update_mesh and the
// frames allocate nothing in any mode.
TEST(Allocation, DynamicMeshUpdatesAllocateNothing) {
  constexpr std::uint32_t quads = 64;
  std::vector<float> positions(12 * quads), colors(16 * quads), texcoords(8 * quads);
  std::vector<std::uint16_t> indices;
  for (std::uint16_t q = 0; q < quads; ++q)
    for (std::uint16_t i : {0, 1, 2, 0, 2, 3}) indices.push_back(std::uint16_t(4 * q + i));
  // Frame f's quads, written into the arrays an update reads (no allocation).
  const auto place = [&](int f, std::uint32_t live) {
    for (std::uint32_t q = 0; q < live; ++q) {
      const float x = -0.9f + 0.027f * float(q) + 0.01f * float(f), y = -0.5f + 0.015f * float((q * 7 + f) % 64);
      const float v[12] = {x, y, -0.1f, x + 0.2f, y, 0.1f, x + 0.2f, y + 0.2f, 0.1f, x, y + 0.2f, -0.1f};
      std::copy(v, v + 12, positions.begin() + 12 * q);
      for (std::uint32_t k = 0; k < 4; ++k) {
        const float c[4] = {0.2f + 0.01f * float(q), 0.5f, 0.1f * float(f % 8), 1.0f};
        std::copy(c, c + 4, colors.begin() + 16 * q + 4 * k);
        texcoords[8 * q + 2 * k] = 0.1f * float(k), texcoords[8 * q + 2 * k + 1] = 0.05f * float(f);
      }
    }
  };
  MeshDesc desc;
  desc.vertex_count = 4 * quads;
  desc.indices16 = indices.data();
  desc.index_count = std::uint32_t(indices.size());
  desc.dynamic = true;
  desc.label = "sparks";
  for (soft::Visibility mode : {soft::Visibility::full, soft::Visibility::band, soft::Visibility::scanline}) {
    std::vector<std::uint16_t> pixels(width * height);
    soft::SoftBackendDesc backend_desc;
    backend_desc.visibility = mode;
    backend_desc.band_lines = 8;
    backend_desc.threads = 2;
    backend_desc.flush = [](const soft::Band&, void*) {};
    soft::SoftBackend backend(backend_desc);
    const MeshHandle mesh = *backend.create_mesh(desc);  // all zero until the first update
    MaterialDesc lit;
    lit.cull = CullMode::none;
    MaterialDesc glow;
    glow.unlit = true;
    glow.blend = BlendMode::additive;
    glow.depth_write = false;
    const MaterialHandle materials[2] = {*backend.create_material(lit), *backend.create_material(glow)};
    RenderTarget target = target_over(pixels);
    if (mode != soft::Visibility::full) target.color.pixels = nullptr;
    FrameDesc frame;
    frame.lights.count = 1;
    long in_updates = 0;
    std::uint64_t drawn = 0;
    const auto render = [&](int f) {
      const std::uint32_t live = 1 + std::uint32_t(f * 13) % quads;
      place(f, live);
      MeshUpdateDesc update;
      update.positions = positions.data();
      update.colors = colors.data();
      update.texcoords = texcoords.data();
      update.vertex_count = 4 * live;
      const long before_update = test::allocation_count();
      ASSERT_TRUE(backend.update_mesh(mesh, update).ok());
      in_updates += test::allocation_count() - before_update;
      ASSERT_TRUE(backend.begin_frame(target, frame).ok());
      for (const MaterialHandle material : materials) {
        DrawDesc d;
        d.mesh = mesh;
        d.material = material;
        d.index_count = 6 * live;
        backend.draw(d);
      }
      ASSERT_TRUE(backend.end_frame().ok());
      drawn += backend.stats().pixels_written;
    };
    render(0);
    ASSERT_TRUE(test::allocations_are_counted());
    const long before = test::allocation_count();
    for (int f = 1; f < 12; ++f) render(f);
    EXPECT_EQ(in_updates, 0) << "allocations in update_mesh, mode " << int(mode);
    EXPECT_EQ(test::allocation_count() - before, 0) << "allocations in frames 2..12, mode " << int(mode);
    EXPECT_GT(drawn, 2000u) << "the quads were drawn, mode " << int(mode);
  }
}

// A camera's frame each time: update_texture copies into the texels the texture
// has, and the storage stays where it was.
TEST(Allocation, TextureUpdatesAllocateNothing) {
  soft::SoftBackend backend;
  constexpr std::uint32_t side = 64;
  std::vector<std::uint16_t> texels(side * side, 0x1234);
  TextureDesc desc;
  desc.pixels = texels.data();
  desc.width = desc.height = side;
  desc.format = TextureFormat::rgb565;
  desc.dynamic = true;
  const TextureHandle texture = backend.create_texture(desc).value();
  ASSERT_TRUE(test::allocations_are_counted());
  const long before = test::allocation_count();
  for (std::uint16_t f = 0; f < 10; ++f) {
    std::fill(texels.begin(), texels.end(), f);
    ASSERT_TRUE(backend.update_texture(texture, {texels.data(), 0, 0, side, side}).ok());
  }
  EXPECT_EQ(test::allocation_count() - before, 0) << "allocations in 10 update_texture calls";
}

}  // namespace
}  // namespace facet

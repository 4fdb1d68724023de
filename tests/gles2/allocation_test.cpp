// Once its frames have been drawn once, the GLES2 backend allocates nothing on
// the heap to draw them again: a counting global operator new watches a second
// pass over frames 0..N of the scene that takes every path of the software backend
// (tests/soft/every_path_scene.h: lighting of every kind, flat and Phong faces,
// lines and points, mipmapped and blended textures, alpha tests, two-sided
// faces), into a dithered RGB565 target and with 2x2 anti-aliasing; with it,
// the tube of 200 joints and 4 morph targets (tube_model.h) in another pose
// and other weights each frame, Gouraud and flat: under strict mode split into
// palettes and morphed on the CPU, its flat faces deformed on the CPU. And a
// dynamic mesh rewritten by update_mesh before each frame: the update and the
// frames allocate nothing either.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "tests/gles2/gles2_fixture.h"
#include "tests/gles2/tube_model.h"
#include "tests/soft/every_path_scene.h"
#include "tests/support/counting_allocator.h"

namespace facet::gles2 {
namespace {

constexpr std::int32_t width = 97, height = 61;
constexpr int frames = 12;

// The tube's draws of every frame, made before the frames: a pose and weights each.
struct TubeDraws {
  test::TubeModel tube = test::make_tube();
  std::vector<glm::mat4> poses[frames];
  std::array<float, test::tube_targets> weights[frames];
  DrawDesc gouraud, flat;

  explicit TubeDraws(Backend& backend) {
    for (int f = 0; f < frames; ++f) {
      test::tube_pose(tube, 0.3f * float(f), poses[f]);
      for (std::uint32_t t = 0; t < test::tube_targets; ++t)
        weights[f][t] = test::tube_weights[t] * float(f % 4) / 3.0f;
    }
    gouraud.mesh = *backend.create_mesh(tube.desc());
    gouraud.material = *backend.create_material(MaterialDesc{});
    gouraud.model = glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, -3));
    flat = gouraud;
    MaterialDesc flat_material;
    flat_material.shading = Shading::flat;
    flat.material = *backend.create_material(flat_material);
    flat.model = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0.5f, -3));
  }
  void draw(Backend& backend, int f) {
    for (DrawDesc* d : {&gouraud, &flat}) {
      d->joint_matrices = poses[f].data();
      d->morph_weights = weights[f].data();
      d->morph_weight_count = test::tube_targets;
      backend.draw(*d);
    }
  }
};

void frames_allocate_nothing(AntiAliasing aa) {
#if defined(__SANITIZE_ADDRESS__)
  // Mesa dlopens LLVM after start-up; its operator new then binds to ASan's and
  // its delete to the counting one, which ASan reports as a mismatch. The
  // release, fixed and cross builds run this test.
  GTEST_SKIP() << "the counting operator new does not mix with ASan's in Mesa's LLVM";
#endif
  std::unique_ptr<Gles2Backend> backend = test::create_backend_or_skip();
  if (!backend) return;
  facet::test::EveryPathScene scene(*backend);
  TubeDraws tube(*backend);
  std::vector<std::uint16_t> pixels(width * height);
  RenderTarget target;
  target.color = {pixels.data(), width * 2, width, height, PixelFormat::rgb565};
  target.dither = true;
  FrameDesc frame = scene.frame();
  frame.anti_aliasing = aa;
  const auto render = [&](int f) {
    ASSERT_TRUE(backend->begin_frame(target, frame).ok());
    scene.draw(f, [](facet::test::EveryPathScene::Part) {});
    tube.draw(*backend, f);
    const Status ended = backend->end_frame();
    ASSERT_TRUE(ended.ok()) << ended.message();
  };
  // The counter also sees Mesa's own C++ (llvmpipe's LLVM JIT), which compiles a
  // variant of its pipeline for each new state it meets: the first pass warms
  // it, and the second repeats the same GL calls, so what is counted is ours.
  for (int f = 0; f < frames; ++f) render(f);
  ASSERT_TRUE(facet::test::allocations_are_counted());
  const long before = facet::test::allocation_count();
  for (int f = 0; f < frames; ++f) render(f);
  EXPECT_EQ(facet::test::allocation_count() - before, 0) << "allocations in the second pass of frames";
  EXPECT_GT(backend->stats().draws, 5u);
  EXPECT_GE(backend->info().programs_built, 5u) << "the scene took several feature sets";
  EXPECT_GE(backend->info().cpu_deformed_flat_draws, 2u * frames);
  if (test::strict_run()) {
    EXPECT_GT(backend->info().joint_batches_split, 1u);
    EXPECT_GE(backend->info().cpu_morphed_draws, 2u * frames);
  }
  const std::vector<std::uint16_t> blank(pixels.size(), pixels[0]);
  EXPECT_NE(pixels, blank) << "the frames drew something";
}

TEST(Gles2Allocation, FramesDrawnAgainAllocateNothing) { frames_allocate_nothing(AntiAliasing::none); }
TEST(Gles2Allocation, AntiAliasedFramesDrawnAgainAllocateNothing) { frames_allocate_nothing(AntiAliasing::grid2x2); }

// A particle system's frames: a dynamic mesh of quads, its live part's
// positions, colours and texcoords rewritten by update_mesh before each frame,
// which draws that part unlit and lit (lit faces without normals come from the
// flat variant, which the update places again).
TEST(Gles2Allocation, DynamicMeshUpdatesAllocateNothing) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "the counting operator new does not mix with ASan's in Mesa's LLVM";
#endif
  std::unique_ptr<Gles2Backend> backend = test::create_backend_or_skip();
  if (!backend) return;
  constexpr std::uint32_t quads = 64;
  std::vector<float> positions(12 * quads), colors(16 * quads), texcoords(8 * quads);
  std::vector<std::uint16_t> indices;
  for (std::uint16_t q = 0; q < quads; ++q)
    for (std::uint16_t i : {0, 1, 2, 0, 2, 3}) indices.push_back(std::uint16_t(4 * q + i));
  MeshDesc desc;
  desc.vertex_count = 4 * quads;
  desc.indices16 = indices.data();
  desc.index_count = std::uint32_t(indices.size());
  desc.dynamic = true;
  desc.label = "sparks";
  const MeshHandle mesh = *backend->create_mesh(desc);
  MaterialDesc lit, glow;
  lit.cull = CullMode::none;
  glow.unlit = true;
  glow.blend = BlendMode::additive;
  glow.depth_write = false;
  const MaterialHandle materials[2] = {*backend->create_material(lit), *backend->create_material(glow)};
  std::vector<std::uint16_t> pixels(width * height);
  RenderTarget target;
  target.color = {pixels.data(), width * 2, width, height, PixelFormat::rgb565};
  FrameDesc frame;
  frame.lights.count = 1;
  long in_updates = 0;
  const auto render = [&](int f) {
    const std::uint32_t live = 1 + std::uint32_t(f * 13) % quads;
    for (std::uint32_t q = 0; q < live; ++q) {  // written into the arrays an update reads
      const float x = -0.9f + 0.027f * float(q) + 0.01f * float(f), y = -0.5f + 0.015f * float((q * 7 + f) % 64);
      const float v[12] = {x, y, -0.1f, x + 0.2f, y, 0.1f, x + 0.2f, y + 0.2f, 0.1f, x, y + 0.2f, -0.1f};
      std::copy(v, v + 12, positions.begin() + 12 * q);
      for (std::uint32_t k = 0; k < 4; ++k) {
        const float c[4] = {0.2f + 0.01f * float(q), 0.5f, 0.1f * float(f % 8), 1.0f};
        std::copy(c, c + 4, colors.begin() + 16 * q + 4 * k);
        texcoords[8 * q + 2 * k] = 0.1f * float(k), texcoords[8 * q + 2 * k + 1] = 0.05f * float(f);
      }
    }
    MeshUpdateDesc update;
    update.positions = positions.data();
    update.colors = colors.data();
    update.texcoords = texcoords.data();
    update.vertex_count = 4 * live;
    const long before_update = facet::test::allocation_count();
    ASSERT_TRUE(backend->update_mesh(mesh, update).ok());
    in_updates += facet::test::allocation_count() - before_update;
    ASSERT_TRUE(backend->begin_frame(target, frame).ok());
    for (const MaterialHandle material : materials) {
      DrawDesc d;
      d.mesh = mesh;
      d.material = material;
      d.index_count = 6 * live;
      backend->draw(d);
    }
    const Status ended = backend->end_frame();
    ASSERT_TRUE(ended.ok()) << ended.message();
  };
  // As above: the first pass warms Mesa's own pipeline variants.
  for (int f = 0; f < frames; ++f) render(f);
  ASSERT_TRUE(facet::test::allocations_are_counted());
  const std::uint64_t sent = backend->info().dynamic_bytes_uploaded;
  in_updates = 0;
  const long before = facet::test::allocation_count();
  for (int f = 0; f < frames; ++f) render(f);
  EXPECT_EQ(in_updates, 0) << "allocations in update_mesh";
  EXPECT_EQ(facet::test::allocation_count() - before, 0) << "allocations in the second pass of updates and frames";
  EXPECT_GT(backend->info().dynamic_bytes_uploaded, sent) << "the updates were sent";
  const std::vector<std::uint16_t> blank(pixels.size(), pixels[0]);
  EXPECT_NE(pixels, blank) << "the frames drew something";
}

}  // namespace
}  // namespace facet::gles2

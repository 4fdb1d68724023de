// Once its frames have been drawn once, the GLES2 backend allocates nothing on
// the heap to draw them again: a counting global operator new watches a second
// pass over frames 0..N of the scene that takes every path of the software backend
// (tests/soft/every_path_scene.h: lighting of every kind, flat and Phong faces,
// lines and points, mipmapped and blended textures, alpha tests, two-sided
// faces), into a dithered RGB565 target and with 2x2 anti-aliasing; with it,
// the tube of 200 joints and 4 morph targets (tube_model.h) in another pose
// and other weights each frame, Gouraud and flat: under strict mode split into
// palettes and morphed on the CPU, its flat faces deformed on the CPU.
#include <gtest/gtest.h>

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
      for (std::uint32_t t = 0; t < test::tube_targets; ++t) weights[f][t] = test::tube_weights[t] * float(f % 4) / 3.0f;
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
TEST(Gles2Allocation, AntiAliasedFramesDrawnAgainAllocateNothing) {
  frames_allocate_nothing(AntiAliasing::grid2x2);
}

}  // namespace
}  // namespace facet::gles2

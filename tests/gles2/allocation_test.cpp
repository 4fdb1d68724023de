// Once its frames have been drawn once, the GLES2 backend allocates nothing on
// the heap to draw them again: a counting global operator new watches a second
// pass over frames 0..N of the scene that takes every path of the software backend
// (tests/soft/every_path_scene.h: lighting of every kind, flat and Phong faces,
// lines and points, mipmapped and blended textures, alpha tests, two-sided
// faces), into a dithered RGB565 target and with 2x2 anti-aliasing.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "tests/gles2/gles2_fixture.h"
#include "tests/soft/every_path_scene.h"
#include "tests/support/counting_allocator.h"

namespace facet::gles2 {
namespace {

constexpr std::int32_t width = 97, height = 61;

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
  std::vector<std::uint16_t> pixels(width * height);
  RenderTarget target;
  target.color = {pixels.data(), width * 2, width, height, PixelFormat::rgb565};
  target.dither = true;
  FrameDesc frame = scene.frame();
  frame.anti_aliasing = aa;
  const auto render = [&](int f) {
    ASSERT_TRUE(backend->begin_frame(target, frame).ok());
    scene.draw(f, [](facet::test::EveryPathScene::Part) {});
    const Status ended = backend->end_frame();
    ASSERT_TRUE(ended.ok()) << ended.message();
  };
  // The counter also sees Mesa's own C++ (llvmpipe's LLVM JIT), which compiles a
  // variant of its pipeline for each new state it meets: the first pass warms
  // it, and the second repeats the same GL calls, so what is counted is ours.
  constexpr int frames = 12;
  for (int f = 0; f < frames; ++f) render(f);
  ASSERT_TRUE(facet::test::allocations_are_counted());
  const long before = facet::test::allocation_count();
  for (int f = 0; f < frames; ++f) render(f);
  EXPECT_EQ(facet::test::allocation_count() - before, 0) << "allocations in the second pass of frames";
  EXPECT_GT(backend->stats().draws, 5u);
  EXPECT_GE(backend->info().programs_built, 5u) << "the scene took several feature sets";
  const std::vector<std::uint16_t> blank(pixels.size(), pixels[0]);
  EXPECT_NE(pixels, blank) << "the frames drew something";
}

TEST(Gles2Allocation, FramesDrawnAgainAllocateNothing) { frames_allocate_nothing(AntiAliasing::none); }
TEST(Gles2Allocation, AntiAliasedFramesDrawnAgainAllocateNothing) {
  frames_allocate_nothing(AntiAliasing::grid2x2);
}

}  // namespace
}  // namespace facet::gles2

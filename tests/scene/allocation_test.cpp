// After the first frame, the front end allocates nothing: a counting global
// operator new watches frames 2..N that move a node, update world transforms,
// cull, sort and draw.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include "backends/null/null_backend.h"
#include "runtime/math/transform.h"
#include "runtime/render/front_end.h"
#include "runtime/scene/hierarchy.h"
#include "tests/scene/scene_builders.h"

namespace {
std::atomic<long> g_allocations{0};
}

// GCC 12 flags free() on memory from a replaced operator new as a mismatch once
// it inlines both; here the pairing is exactly what is intended.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace facet {
namespace {

TEST(FrontEndAllocation, FramesAfterTheFirstAllocateNothing) {
  Scene scene;
  const std::uint32_t opaque = test::add_mesh(scene, {test::add_material(scene, AlphaMode::opaque)});
  const std::uint32_t blend = test::add_mesh(scene, {test::add_material(scene, AlphaMode::blend)});
  const std::uint32_t root = test::add_node(scene, {0, 0, -10});
  for (int i = 0; i < 12; ++i)
    scene.nodes[root].children.push_back(
        test::add_node(scene, {float(i % 5) * 3.0f - 6.0f, 0, float(i) - 6.0f}, i % 3 ? opaque : blend));
  scene.scenes.push_back({"", {root}});
  ASSERT_TRUE(link_node_hierarchy(scene).ok());

  NullBackend backend;
  RenderFrontEnd front(backend);
  ASSERT_TRUE(front.upload(scene, 0).ok());
  std::vector<std::uint32_t> pixels(16 * 16);
  RenderTarget target;
  target.color = {pixels.data(), 0, 16, 16, PixelFormat::argb8888};
  FrameDesc frame;
  frame.camera.projection = math::perspective(1.0f, 1.0f, 0.1f, 100.0f);

  std::uint32_t culled = 0, drawn = 0;
  auto render = [&](int f) {
    scene.nodes[root].translation.x = 0.5f * float(f);  // slides boxes out of view
    scene.world_transforms_dirty = true;
    update_world_transforms(scene);
    ASSERT_TRUE(front.render(target, frame).ok());
    culled += front.stats().culled;
    drawn += front.stats().drawn;
  };
  render(0);
  const long before = g_allocations.load();
  for (int f = 1; f < 20; ++f) render(f);
  EXPECT_EQ(g_allocations.load() - before, 0) << "allocations in frames 2..20";
  EXPECT_GT(culled, 0u) << "some boxes were culled";
  EXPECT_GT(drawn, 0u) << "some were drawn";
}

}  // namespace
}  // namespace facet

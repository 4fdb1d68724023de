// After the first frame, the front end allocates nothing: a counting global
// operator new watches frames 2..N that move a node, update world transforms,
// cull, sort and draw.
#include <gtest/gtest.h>

#include <vector>

#include "backends/null/null_backend.h"
#include "runtime/math/transform.h"
#include "runtime/render/front_end.h"
#include "runtime/scene/hierarchy.h"
#include "tests/scene/scene_builders.h"
#include "tests/support/counting_allocator.h"

namespace facet {
namespace {

TEST(FrontEndAllocation, FramesAfterTheFirstAllocateNothing) {
  Scene scene;
  const std::uint32_t opaque = test::add_mesh(scene, {test::add_material(scene, AlphaMode::opaque)});
  const std::uint32_t blend = test::add_mesh(scene, {test::add_material(scene, AlphaMode::blend)});
  const std::uint32_t root = test::add_node(scene, {0, 0, -10});
  for (int i = 0; i < 12; ++i) {
    // Added first: add_node grows scene.nodes, which would leave a reference to the root dangling.
    const std::uint32_t child =
        test::add_node(scene, {float(i % 5) * 3.0f - 6.0f, 0, float(i) - 6.0f}, i % 3 ? opaque : blend);
    scene.nodes[root].children.push_back(child);
  }
  scene.scenes.push_back({"", {root}});
  ASSERT_TRUE(link_node_hierarchy(scene).ok());

  null::NullBackend backend;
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
  ASSERT_TRUE(test::allocations_are_counted());
  const long before = test::allocation_count();
  for (int f = 1; f < 20; ++f) render(f);
  EXPECT_EQ(test::allocation_count() - before, 0) << "allocations in frames 2..20";
  EXPECT_GT(culled, 0u) << "some boxes were culled";
  EXPECT_GT(drawn, 0u) << "some were drawn";
}

}  // namespace
}  // namespace facet

// Node hierarchy: world matrices against hand-computed ones, recomputed once per
// change, and the links a loader can get wrong (cycles, two parents) refused.
#include "runtime/scene/hierarchy.h"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include "runtime/assets/validate_scene.h"
#include "tests/scene/scene_builders.h"

namespace facet {
namespace {

using test::add_node;

glm::mat4 columns(glm::vec4 x, glm::vec4 y, glm::vec4 z, glm::vec4 t) { return glm::mat4(x, y, z, t); }

// Parent: half a turn about Z (the quaternion (w, x, y, z) = (0, 0, 0, 1), exact),
// then moved to (10, 0, 0). Child: scaled by 2, moved to (1, 0, 0) in the parent.
// Grandchild: a matrix node moving (0, 0, 5).
Scene three_generations() {
  Scene scene;
  add_node(scene, {10, 0, 0});
  add_node(scene, {1, 0, 0});
  add_node(scene, {0, 0, 0});
  scene.nodes[0].rotation = glm::quat(0, 0, 0, 1);
  scene.nodes[0].children = {1};
  scene.nodes[1].scale = {2, 2, 2};
  scene.nodes[1].children = {2};
  scene.nodes[2].use_matrix = true;
  scene.nodes[2].matrix[3] = {0, 0, 5, 1};
  scene.scenes.push_back({"main", {0}});
  return scene;
}

TEST(Hierarchy, ParentRotationAndTranslationApplyToChildren) {
  Scene scene = three_generations();
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
  EXPECT_EQ(scene.nodes[0].world, columns({-1, 0, 0, 0}, {0, -1, 0, 0}, {0, 0, 1, 0}, {10, 0, 0, 1}));
  // R (1, 0, 0) + (10, 0, 0) = (9, 0, 0); the axes are R's, doubled.
  EXPECT_EQ(scene.nodes[1].world, columns({-2, 0, 0, 0}, {0, -2, 0, 0}, {0, 0, 2, 0}, {9, 0, 0, 1}));
  // (parent * child) (0, 0, 5) = (0, 0, 10) + (9, 0, 0).
  EXPECT_EQ(scene.nodes[2].world, columns({-2, 0, 0, 0}, {0, -2, 0, 0}, {0, 0, 2, 0}, {9, 0, 10, 1}));
  EXPECT_EQ(scene.nodes[2].parent, 1u);
  EXPECT_EQ(scene.nodes[0].parent, scene_no_index);
}

TEST(Hierarchy, QuarterTurnMatchesTheHandComputedMatrix) {
  Scene scene;
  add_node(scene, {0, 0, 0});
  const float s = 0.70710678f;                      // sin and cos of 45 degrees
  scene.nodes[0].rotation = glm::quat(s, 0, s, 0);  // a quarter turn about +Y
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
  // About +Y, x goes to -z and z to x.
  const glm::mat4 expected = columns({0, 0, -1, 0}, {0, 1, 0, 0}, {1, 0, 0, 0}, {0, 0, 0, 1});
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(scene.nodes[0].world[c][r], expected[c][r], 1e-6f) << c << "," << r;
}

TEST(Hierarchy, WorldTransformsAreRecomputedOnlyWhenMarkedDirty) {
  Scene scene = three_generations();
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
  EXPECT_FALSE(scene.world_transforms_dirty);
  scene.nodes[0].translation = {20, 0, 0};
  update_world_transforms(scene);  // not marked: the cached matrices stay
  EXPECT_EQ(scene.nodes[2].world[3], glm::vec4(9, 0, 10, 1));
  scene.world_transforms_dirty = true;
  update_world_transforms(scene);
  EXPECT_EQ(scene.nodes[2].world[3], glm::vec4(19, 0, 10, 1));
}

TEST(Hierarchy, UpdateOrderPutsParentsFirst) {
  Scene scene;
  for (int i = 0; i < 4; ++i) add_node(scene, {0, 0, 0});
  scene.nodes[3].children = {0};
  scene.nodes[0].children = {2, 1};
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  EXPECT_EQ(scene.update_order, (std::vector<std::uint32_t>{3, 0, 2, 1}));
}

TEST(Hierarchy, ACycleIsRefusedNamingItsLowestNode) {
  Scene scene;
  for (int i = 0; i < 4; ++i) add_node(scene, {0, 0, 0});
  scene.nodes[3].children = {1};
  scene.nodes[1].children = {2};
  scene.nodes[2].children = {3};
  const Status s = link_node_hierarchy(scene);
  EXPECT_EQ(s.code(), ErrorCode::bad_format);
  EXPECT_EQ(s.message(), "node 1 is its own ancestor (a cycle in the node hierarchy)");
  EXPECT_TRUE(scene.update_order.empty());
}

TEST(Hierarchy, ANodeThatIsItsOwnChildIsACycle) {
  Scene scene;
  for (int i = 0; i < 3; ++i) add_node(scene, {0, 0, 0});
  scene.nodes[2].children = {2};
  const Status s = link_node_hierarchy(scene);
  EXPECT_EQ(s.code(), ErrorCode::bad_format);
  EXPECT_EQ(s.message(), "node 2 is its own ancestor (a cycle in the node hierarchy)");
}

TEST(Hierarchy, ANodeWithTwoParentsIsRefused) {
  Scene scene;
  for (int i = 0; i < 3; ++i) add_node(scene, {0, 0, 0});
  scene.nodes[0].children = {2};
  scene.nodes[1].children = {2};
  const Status s = link_node_hierarchy(scene);
  EXPECT_EQ(s.code(), ErrorCode::bad_format);
  EXPECT_EQ(s.message(), "node 2 has two parents (nodes 0 and 1)");
}

TEST(Hierarchy, AChildThatIsNotANodeIsRefused) {
  Scene scene;
  add_node(scene, {0, 0, 0});
  scene.nodes[0].children = {7};
  const Status s = link_node_hierarchy(scene);
  EXPECT_EQ(s.code(), ErrorCode::bad_format);
  EXPECT_EQ(s.message(), "node 0: child 7 is not a node");
}

TEST(ValidateScene, AcceptsAConsistentScene) {
  Scene scene = three_generations();
  scene.nodes[1].mesh = test::add_mesh(scene, {test::add_material(scene, AlphaMode::blend)});
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  EXPECT_TRUE(validate_scene(scene).ok());
}

TEST(ValidateScene, RefusesARootNodeWithAParent) {
  Scene scene = three_generations();
  scene.scenes[0].nodes = {0, 2};
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  const Status s = validate_scene(scene);
  EXPECT_EQ(s.code(), ErrorCode::bad_format);
  EXPECT_EQ(s.message(), "scene 0: root node 2 has a parent");
}

TEST(ValidateScene, RefusesIndicesThatNameNothing) {
  Scene scene = three_generations();
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  scene.nodes[1].mesh = 3;
  EXPECT_EQ(validate_scene(scene).message(), "node 1: mesh 3 is not a mesh");
  scene.nodes[1].mesh = test::add_mesh(scene, {5});
  EXPECT_EQ(validate_scene(scene).message(), "mesh 0 primitive 0: material 5 is not a material");
  scene.meshes[0].primitives[0].material = scene_no_index;
  scene.meshes[0].primitives[0].data.indices16[4] = 99;
  const Status s = validate_scene(scene);
  EXPECT_EQ(s.code(), ErrorCode::bad_format);
  EXPECT_NE(s.message().find("mesh 0 primitive 0"), std::string::npos) << s.message();
}

TEST(ValidateScene, RefusesAnImageWhoseDataIsNotItsSize) {
  Scene scene;
  scene.images.push_back({"texels", 2, 2, TextureFormat::rgba8, std::vector<std::uint8_t>(15)});
  const Status s = validate_scene(scene);
  EXPECT_EQ(s.code(), ErrorCode::bad_format);
  EXPECT_EQ(s.message(), "image 0: pixel data is not width * height texels of its format");
}

TEST(ValidateScene, AnRgb565ImageHoldsTwoBytesATexel) {
  Scene scene;
  scene.images.push_back({"texels", 2, 2, TextureFormat::rgb565, std::vector<std::uint8_t>(8)});
  EXPECT_TRUE(validate_scene(scene).ok());
  scene.images[0].pixels.resize(16);
  EXPECT_EQ(validate_scene(scene).code(), ErrorCode::bad_format);
}

}  // namespace
}  // namespace facet

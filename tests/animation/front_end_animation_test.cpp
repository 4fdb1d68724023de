// Skinned and morphed primitives through the render front end (null backend):
// the draw carries the joint matrices and morph weights, culling uses bounds
// that hold the deformed mesh.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "backends/null/null_backend.h"
#include "runtime/animation/skinning.h"
#include "runtime/render/front_end.h"
#include "runtime/scene/hierarchy.h"

namespace facet {
namespace {

// Node 0: a triangle near the origin, skinned to joints node 1 and node 2 (the
// first vertex follows node 1, the others node 2), with one morph target that
// moves every vertex by (0, 0, -50). A camera at z = 5 looks down -z.
Scene skinned_scene() {
  Scene scene;
  ScenePrimitive p;
  p.data.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  p.data.joints = {0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  p.data.weights = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  p.data.joint_count = 2;
  p.data.morph_targets.push_back({{0, 0, -50, 0, 0, -50, 0, 0, -50}, {}});
  p.bounds = aabb_of_points(p.data.positions.data(), 3);
  scene.meshes.push_back({"skinned", {p}, {0.0f}});
  scene.nodes.resize(3);
  scene.nodes[0].mesh = 0;
  scene.nodes[0].skin = 0;
  scene.nodes[0].translation = {1000, 0, 0};  // ignored: skinned meshes follow their joints
  scene.nodes[0].children = {1, 2};
  scene.nodes[1].translation = {0.5f, 0, 0};
  scene.nodes[2].translation = {0, 0.5f, 0};
  SceneSkin skin;
  skin.joints = {1, 2};
  skin.inverse_bind_matrices = {glm::mat4(1.0f), glm::translate(glm::mat4(1.0f), glm::vec3(0, -0.5f, 0))};
  scene.skins.push_back(skin);
  scene.scenes.push_back({"main", {0}});
  EXPECT_TRUE(link_node_hierarchy(scene).ok());
  return scene;
}

struct FrontEndAnimation : ::testing::Test {
  Scene scene = skinned_scene();
  null::NullBackend backend;
  RenderFrontEnd front{backend};
  std::vector<std::uint8_t> pixels = std::vector<std::uint8_t>(64 * 64 * 4);
  RenderTarget target;
  FrameDesc frame;

  void SetUp() override {
    target.color = {pixels.data(), 64 * 4, 64, 64, PixelFormat::xrgb8888};
    target.viewport = {0, 0, 64, 64};
    frame.camera.view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
    frame.camera.projection = glm::perspective(0.8f, 1.0f, 0.1f, 20.0f);
    ASSERT_TRUE(front.upload(scene, 0).ok());
  }
  void render() {
    update_world_transforms(scene);
    ASSERT_TRUE(front.render(target, frame).ok());
  }
};

TEST_F(FrontEndAnimation, SkinnedDrawsCarryTheJointMatricesAndTheIdentity) {
  frame.camera.view = glm::lookAt(glm::vec3(1000, 0, 5), glm::vec3(1000, 0, 0), glm::vec3(0, 1, 0));
  render();
  ASSERT_EQ(backend.recorded_draws().size(), 1u);
  const DrawDesc& d = backend.recorded_draws()[0];
  EXPECT_EQ(d.model, glm::mat4(1.0f));
  ASSERT_NE(d.joint_matrices, nullptr);
  glm::mat4 expected[2];
  compute_joint_matrices(scene, scene.skins[0], expected);
  EXPECT_EQ(d.joint_matrices[0], expected[0]);
  EXPECT_EQ(d.joint_matrices[1], expected[1]);
  // world(joint 2) = T(1000, 0.5, 0), times its inverse bind T(0, -0.5, 0).
  EXPECT_EQ(glm::vec3(d.joint_matrices[1][3]), glm::vec3(1000, 0, 0));
  EXPECT_EQ(front.joint_matrix_capacity(), 2u);
  ASSERT_EQ(d.morph_weight_count, 1u);
  EXPECT_EQ(d.morph_weights[0], 0.0f);  // the mesh's default
}

TEST_F(FrontEndAnimation, CullingFollowsTheJointsNotTheNode) {
  // Joints at x = 1000: out of view although the primitive's own bounds are at the origin.
  render();
  EXPECT_EQ(front.stats().culled, 1u);  // the first render above put every joint far right
  scene.nodes[0].translation = {0, 0, 0};
  scene.world_transforms_dirty = true;
  render();
  EXPECT_EQ(front.stats().culled, 0u);
  EXPECT_EQ(front.stats().drawn, 1u);
}

TEST_F(FrontEndAnimation, MorphWeightsMoveTheBoundsAndGoWithTheDraw) {
  scene.nodes[0].translation = {0, 0, 0};
  scene.nodes[0].weights = {1.0f};  // the target moves it to z = -50, past the far plane
  scene.world_transforms_dirty = true;
  render();
  EXPECT_EQ(front.stats().culled, 1u);
  scene.nodes[0].weights = {0.1f};  // z = -5: in view
  render();
  ASSERT_EQ(backend.recorded_draws().size(), 1u);
  EXPECT_EQ(backend.recorded_draws()[0].morph_weights[0], 0.1f);
}

// Two nodes draw the one skinned mesh, each with its own skin over the same two
// joint nodes (joints shared by skins): two draws, each with its skin's matrices.
TEST(FrontEndSkins, AMeshSharedBySkinnedNodesDrawsEachWithItsOwnSkin) {
  Scene scene = skinned_scene();
  SceneSkin second = scene.skins[0];
  second.inverse_bind_matrices[0] = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -1));
  scene.skins.push_back(second);
  scene.nodes.push_back(scene.nodes[0]);
  scene.nodes[3].skin = 1;
  scene.nodes[3].children.clear();
  scene.scenes[0].nodes.push_back(3);
  scene.nodes[0].translation = {0, 0, 0};
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
  null::NullBackend backend;
  RenderFrontEnd front(backend);
  ASSERT_TRUE(front.upload(scene, 0).ok());
  EXPECT_EQ(front.joint_matrix_capacity(), 4u);
  std::vector<std::uint8_t> pixels(16 * 16 * 4);
  RenderTarget target;
  target.color = {pixels.data(), 16 * 4, 16, 16, PixelFormat::xrgb8888};
  FrameDesc frame;
  frame.camera.view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  frame.camera.projection = glm::perspective(0.8f, 1.0f, 0.1f, 20.0f);
  ASSERT_TRUE(front.render(target, frame).ok());
  ASSERT_EQ(backend.recorded_draws().size(), 2u);
  const glm::mat4 j0 = scene.nodes[1].world;  // skin 0's first inverse bind is the identity
  const glm::mat4 j0_second = j0 * glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -1));
  std::vector<glm::mat4> firsts;
  for (const DrawDesc& d : backend.recorded_draws()) firsts.push_back(d.joint_matrices[0]);
  EXPECT_TRUE((firsts[0] == j0 && firsts[1] == j0_second) || (firsts[0] == j0_second && firsts[1] == j0));
  EXPECT_EQ(backend.recorded_draws()[0].mesh, backend.recorded_draws()[1].mesh);
}

TEST(SkinnedBounds, HoldEveryBlendOfTheJoints) {
  const Aabb box{{-1, -1, -1}, {1, 1, 1}};
  const glm::mat4 joints[2] = {glm::translate(glm::mat4(1.0f), glm::vec3(10, 0, 0)),
                               glm::rotate(glm::mat4(1.0f), 0.7f, glm::vec3(0, 0, 1))};
  const Aabb out = skinned_bounds(box, joints, 2);
  for (float w = 0; w <= 1.0f; w += 0.125f)
    for (const glm::vec3& p : {glm::vec3(1, 1, 1), glm::vec3(-1, 1, -1), glm::vec3(1, -1, 1)}) {
      const glm::vec3 q = w * glm::vec3(joints[0] * glm::vec4(p, 1)) + (1 - w) * glm::vec3(joints[1] * glm::vec4(p, 1));
      EXPECT_TRUE(glm::all(glm::lessThanEqual(out.min, q + 1e-5f)) && glm::all(glm::lessThanEqual(q, out.max + 1e-5f)));
    }
  EXPECT_FLOAT_EQ(out.max.x, 11.0f);
}

}  // namespace
}  // namespace facet

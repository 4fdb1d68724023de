// Node transforms with known answers — TRS order, non-uniform and negative scale —
// and the glTF rule that a mirroring world matrix (negative determinant) reverses
// which winding faces front, checked by rendering through the front end on the
// software backend.
#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include "backends/soft/soft_backend.h"
#include "runtime/backend/image.h"
#include "runtime/render/front_end.h"
#include "runtime/scene/hierarchy.h"
#include "tests/scene/scene_builders.h"

namespace facet {
namespace {

TEST(Transform, ScaleThenRotateThenTranslate) {
  SceneNode node;
  node.translation = {10, 20, 30};
  node.rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
  node.scale = {2, 3, 4};
  // (1, 1, 1) scaled is (2, 3, 4); a quarter turn about Z takes (x, y) to (-y, x).
  const glm::vec4 p = local_matrix(node) * glm::vec4(1, 1, 1, 1);
  EXPECT_NEAR(p.x, 10 - 3, 1e-5f);
  EXPECT_NEAR(p.y, 20 + 2, 1e-5f);
  EXPECT_NEAR(p.z, 30 + 4, 1e-5f);
}

TEST(Transform, NonUniformScaleOfAParentStretchesItsChildsOffset) {
  Scene scene;
  test::add_node(scene, {0, 0, 0});
  test::add_node(scene, {1, 1, 0});
  scene.nodes[0].scale = {3, 1, 1};
  scene.nodes[0].children = {1};
  scene.scenes.push_back({"main", {0}});
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
  EXPECT_EQ(scene.nodes[1].world[3], glm::vec4(3, 1, 0, 1));
}

TEST(Transform, AMatrixNodeIsUsedAsGivenAndIgnoresTrs) {
  SceneNode node;
  node.translation = {5, 5, 5};  // ignored: glTF has either a matrix or TRS
  node.use_matrix = true;
  node.matrix = glm::mat4(glm::vec4(0, 1, 0, 0), glm::vec4(-1, 0, 0, 0), glm::vec4(0, 0, 1, 0), glm::vec4(7, 0, 0, 1));
  EXPECT_EQ(local_matrix(node) * glm::vec4(1, 0, 0, 1), glm::vec4(7, 1, 0, 1));
}

// One triangle in the z = 0 plane, counter-clockwise seen from +Z, where the
// camera looks from.
Scene one_triangle(glm::vec3 scale, bool clockwise) {
  Scene scene;
  ScenePrimitive primitive;
  primitive.data.positions = {-0.5f, -0.5f, 0, 0.5f, -0.5f, 0, 0, 0.5f, 0};
  if (clockwise) primitive.data.indices16 = {0, 2, 1};
  primitive.bounds = aabb_of_points(primitive.data.positions.data(), 3);
  SceneMaterial unlit;
  unlit.unlit = true;  // single-sided: back faces are culled
  scene.materials.push_back(unlit);
  primitive.material = 0;
  scene.meshes.push_back({"triangle", {primitive}, {}});
  test::add_node(scene, {0, 0, 0}, 0);
  scene.nodes[0].scale = scale;
  scene.scenes.push_back({"main", {0}});
  EXPECT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
  return scene;
}

std::uint64_t pixels_drawn(const Scene& scene) {
  soft::SoftBackend backend;
  RenderFrontEnd front(backend);
  EXPECT_TRUE(front.upload(scene, 0).ok());
  Result<Image> image = Image::create(32, 32, PixelFormat::xrgb8888);
  EXPECT_TRUE(image.ok());
  RenderTarget target;
  target.color = image->surface();
  FrameDesc frame;
  frame.camera.view = glm::mat4(1.0f);
  frame.camera.view[3] = {0, 0, -2, 1};  // the camera at z = 2 looking down -Z
  frame.camera.projection = glm::mat4(1.0f);
  frame.camera.projection[2][3] = -1.0f;  // w = -z: a plain perspective divide
  frame.camera.projection[3][3] = 0.0f;
  frame.camera.projection[2][2] = -1.0f;
  frame.camera.projection[3][2] = -0.2f;
  EXPECT_TRUE(front.render(target, frame).ok());
  return backend.stats().pixels_written;
}

TEST(Winding, AFrontFacingTriangleIsDrawnAndABackFacingOneCulled) {
  EXPECT_GT(pixels_drawn(one_triangle({1, 1, 1}, false)), 0u);
  EXPECT_EQ(pixels_drawn(one_triangle({1, 1, 1}, true)), 0u);
}

TEST(Winding, ANegativeScaleMirrorsSoClockwiseTrianglesFaceFront) {
  // Mirrored in x, the counter-clockwise triangle appears clockwise on screen; glTF
  // says its front is still the side it was modelled with, so it is drawn...
  EXPECT_GT(pixels_drawn(one_triangle({-1, 1, 1}, false)), 0u);
  // ...and the one modelled clockwise (a back face) is still culled.
  EXPECT_EQ(pixels_drawn(one_triangle({-1, 1, 1}, true)), 0u);
}

TEST(Winding, TwoNegativeScalesDoNotMirror) {
  EXPECT_GT(pixels_drawn(one_triangle({-1, -1, 1}, false)), 0u);
  EXPECT_EQ(pixels_drawn(one_triangle({-1, -1, 1}, true)), 0u);
}

TEST(Winding, ANonUniformScaleKeepsTheWinding) {
  EXPECT_GT(pixels_drawn(one_triangle({2, 0.5f, 1}, false)), 0u);
  EXPECT_EQ(pixels_drawn(one_triangle({2, 0.5f, 1}, true)), 0u);
}

}  // namespace
}  // namespace facet

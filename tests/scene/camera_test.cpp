// Camera nodes: view = inverse of the world matrix, looking down local -Z; glTF's
// projection matrices, checked entry by entry against the specification's.
#include "runtime/scene/camera.h"

#include <gtest/gtest.h>

#include <glm/gtc/quaternion.hpp>

#include "runtime/scene/hierarchy.h"
#include "tests/scene/scene_builders.h"

namespace facet {
namespace {

void expect_matrix_near(const glm::mat4& actual, const glm::mat4& expected, float tolerance) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(actual[c][r], expected[c][r], tolerance) << "column " << c << " row " << r;
}

TEST(Camera, ViewIsTheInverseOfTheCameraNodesWorldMatrix) {
  Scene scene;
  scene.cameras.push_back({});
  const std::uint32_t node = test::add_node(scene, {0, 0, -5});
  scene.nodes[node].rotation = glm::quat(0, 0, 1, 0);  // half a turn about +Y: looks down world +Z
  scene.nodes[node].camera = 0;
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
  const CameraDesc camera = scene_camera(scene, node, 1.0f);
  // The origin is 5 in front of the camera (view z = -5); (0, 0, -10) is behind it
  // and (1, 0, 0) is on its left, since it faces +Z.
  EXPECT_EQ(camera.view * glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, -5, 1));
  EXPECT_EQ(camera.view * glm::vec4(0, 0, -10, 1), glm::vec4(0, 0, 5, 1));
  EXPECT_EQ(camera.view * glm::vec4(1, 0, 0, 1), glm::vec4(-1, 0, -5, 1));
}

TEST(Camera, FinitePerspectiveUsesTheTargetAspectWhenTheCameraHasNone) {
  SceneCamera camera;
  camera.yfov = 1.5707963f;  // 90 degrees: 1 / tan(yfov / 2) = 1
  camera.znear = 1.0f;
  camera.zfar = 3.0f;
  glm::mat4 expected(0.0f);
  expected[0][0] = 0.5f;  // 1 / (aspect tan(yfov / 2)), aspect 2
  expected[1][1] = 1.0f;
  expected[2][2] = -2.0f;  // (f + n) / (n - f)
  expected[2][3] = -1.0f;
  expected[3][2] = -3.0f;  // 2 f n / (n - f)
  expect_matrix_near(camera_projection(camera, 2.0f), expected, 1e-6f);
  camera.aspect_ratio = 0.5f;  // the camera's own wins over the target's
  expected[0][0] = 2.0f;
  expect_matrix_near(camera_projection(camera, 2.0f), expected, 1e-6f);
}

TEST(Camera, NoZfarGivesTheInfinitePerspective) {
  SceneCamera camera;
  camera.yfov = 1.5707963f;
  camera.znear = 0.5f;
  glm::mat4 expected(0.0f);
  expected[0][0] = 0.25f;  // aspect 4
  expected[1][1] = 1.0f;
  expected[2][2] = -1.0f;
  expected[2][3] = -1.0f;
  expected[3][2] = -1.0f;  // -2 n
  expect_matrix_near(camera_projection(camera, 4.0f), expected, 1e-6f);
}

TEST(Camera, OrthographicMagnificationsAreHalfTheViewSize) {
  SceneCamera camera;
  camera.type = CameraType::orthographic;
  camera.xmag = 2.0f;
  camera.ymag = 0.5f;
  camera.znear = 1.0f;
  camera.zfar = 3.0f;
  glm::mat4 expected(1.0f);
  expected[0][0] = 0.5f;   // 1 / xmag
  expected[1][1] = 2.0f;   // 1 / ymag
  expected[2][2] = -1.0f;  // 2 / (n - f)
  expected[3][2] = -2.0f;  // (f + n) / (n - f)
  EXPECT_EQ(camera_projection(camera, 7.0f), expected);
}

}  // namespace
}  // namespace facet

// Camera nodes: view = inverse of the world matrix, looking down local -Z; glTF's
// projection matrices, checked entry by entry against the specification's.
#include "runtime/scene/camera.h"

#include <gtest/gtest.h>

#include <cmath>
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

// Cameras.gltf's perspective camera: yfov 0.7, where tan is no round number.
TEST(Camera, PerspectiveEntriesAreTheSpecificationsForAnyFieldOfView) {
  SceneCamera camera;
  camera.yfov = 0.7f;
  camera.znear = 0.01f;
  camera.zfar = 100.0f;
  const double focal = 1.0 / std::tan(0.5 * 0.7);
  const double n = 0.01, f = 100.0;
  for (const float aspect : {0.5f, 1.0f, 1.5f}) {
    camera.aspect_ratio = 0.0f;
    const glm::mat4 p = camera_projection(camera, aspect);  // the target's aspect
    EXPECT_NEAR(p[0][0], focal / aspect, 1e-6 * focal / aspect);
    EXPECT_NEAR(p[1][1], focal, 1e-6 * focal);
    EXPECT_NEAR(p[2][2], (f + n) / (n - f), 1e-6);
    EXPECT_EQ(p[2][3], -1.0f);
    EXPECT_NEAR(p[3][2], 2 * f * n / (n - f), 1e-6);
    EXPECT_EQ(p[3][3], 0.0f);
    camera.aspect_ratio = aspect;  // the camera's own, whatever the target's
    EXPECT_EQ(camera_projection(camera, 3.0f), p);
  }
  camera.zfar = 0.0f;
  camera.aspect_ratio = 1.5f;
  const glm::mat4 infinite = camera_projection(camera, 1.0f);
  EXPECT_NEAR(infinite[0][0], focal / 1.5, 1e-6 * focal);
  EXPECT_NEAR(infinite[1][1], focal, 1e-6 * focal);
  EXPECT_EQ(infinite[2][2], -1.0f);
  EXPECT_EQ(infinite[2][3], -1.0f);
  EXPECT_EQ(infinite[3][2], -0.02f);  // -2 n
  EXPECT_EQ(infinite[3][3], 0.0f);
}

TEST(Camera, OrthographicViewVolumeCornersMapToTheNdcCorners) {
  SceneCamera camera;
  camera.type = CameraType::orthographic;
  camera.xmag = 3.0f;
  camera.ymag = 1.5f;
  camera.znear = 0.5f;
  camera.zfar = 4.5f;
  const glm::mat4 p = camera_projection(camera, 1.0f);  // the target's aspect plays no part
  EXPECT_EQ(p * glm::vec4(3.0f, 1.5f, -0.5f, 1), glm::vec4(1, 1, -1, 1));
  EXPECT_EQ(p * glm::vec4(-3.0f, -1.5f, -4.5f, 1), glm::vec4(-1, -1, 1, 1));
  EXPECT_EQ(camera_projection(camera, 5.0f), p);
}

TEST(Camera, ViewFollowsTheNodesRotationAndTranslationThroughItsParent) {
  Scene scene;
  scene.cameras.push_back({});
  const std::uint32_t parent = test::add_node(scene, {0, 2, 0});
  const std::uint32_t node = test::add_node(scene, {3, 0, 0});
  scene.nodes[parent].children = {node};
  // A quarter turn about +Y: the camera's -Z (its view direction) becomes world -X.
  scene.nodes[node].rotation = glm::angleAxis(1.5707963f, glm::vec3(0, 1, 0));
  scene.nodes[node].camera = 0;
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
  const CameraDesc camera = scene_camera(scene, node, 1.0f);
  // The eye is at world (3, 2, 0): (1, 2, 0) is 2 in front of it, (3, 3, 0) 1 above,
  // and (3, 2, -1) 1 to its right.
  const glm::vec4 ahead = camera.view * glm::vec4(1, 2, 0, 1);
  const glm::vec4 above = camera.view * glm::vec4(3, 3, 0, 1);
  const glm::vec4 right = camera.view * glm::vec4(3, 2, -1, 1);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(ahead[i], glm::vec3(0, 0, -2)[i], 1e-6f) << i;
    EXPECT_NEAR(above[i], glm::vec3(0, 1, 0)[i], 1e-6f) << i;
    EXPECT_NEAR(right[i], glm::vec3(1, 0, 0)[i], 1e-6f) << i;
  }
}

// glTF 2.0, "View Matrix": the view matrix is derived from the camera node's global
// transform with the scaling ignored, so a scaled camera sees what an unscaled one
// at the same place sees.
TEST(Camera, ScaleOfTheCameraNodeAndItsParentsIsIgnored) {
  Scene scene;
  scene.cameras.push_back({});
  const std::uint32_t parent = test::add_node(scene, {0, 0, 0});
  scene.nodes[parent].scale = {2, 2, 2};
  const std::uint32_t node = test::add_node(scene, {0, 0, 5});  // world (0, 0, 10)
  scene.nodes[node].scale = {3, 0.5f, 4};
  scene.nodes[node].camera = 0;
  scene.nodes[parent].children = {node};
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
  const CameraDesc camera = scene_camera(scene, node, 1.0f);
  EXPECT_EQ(camera.view * glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, -10, 1));
  EXPECT_EQ(camera.view * glm::vec4(1, 1, 0, 1), glm::vec4(1, 1, -10, 1));
}

}  // namespace
}  // namespace facet

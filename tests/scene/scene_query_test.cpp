// Scene queries: depth-first node order and the camera nodes it finds, the world
// bounds of what a scene draws (known answers through a rotated, scaled child), and
// the framing camera, checked by projecting the box's corners and measuring the
// bounding sphere's distance to the frustum planes.
#include "runtime/scene/scene_query.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <limits>

#include "runtime/scene/hierarchy.h"
#include "tests/scene/scene_builders.h"

namespace facet {
namespace {

using test::add_mesh;
using test::add_node;

void link_and_update(Scene& scene) {
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
}

// Node indices deliberately out of walk order: node 0 is the second root, and the
// first root's deep child (node 3) is listed after its sibling's subtree starts.
//   scene 0 roots [1, 0]:  1 -> {2 -> {3 (camera 0)}, 4 (camera 1)},  0 (camera 0)
//   scene 1 roots [0]
//   scene 2 roots [2]:     2 -> {3 (camera 0)}, no other camera
struct CameraScene {
  Scene scene;
  CameraScene() {
    for (int i = 0; i < 5; ++i) add_node(scene, {0, 0, 0});
    scene.cameras.resize(3);
    scene.nodes[1].children = {2, 4};
    scene.nodes[2].children = {3};
    scene.nodes[0].camera = 0;
    scene.nodes[3].camera = 0;
    scene.nodes[4].camera = 1;
    scene.scenes = {{"", {1, 0}}, {"", {0}}, {"", {2}}};
  }
};

TEST(SceneQuery, NodeOrderIsDepthFirstFromTheRootsInOrder) {
  CameraScene s;
  link_and_update(s.scene);
  EXPECT_EQ(scene_node_order(s.scene, 0), (std::vector<std::uint32_t>{1, 2, 3, 4, 0}));
  EXPECT_EQ(scene_node_order(s.scene, 1), (std::vector<std::uint32_t>{0}));
  EXPECT_EQ(scene_node_order(s.scene, 2), (std::vector<std::uint32_t>{2, 3}));
}

TEST(SceneQuery, ADeepChildOfTheFirstRootComesBeforeALaterRoot) {
  CameraScene s;
  link_and_update(s.scene);
  // Node 0 has the lower index and is a root, but the first root's subtree is walked first.
  EXPECT_EQ(find_camera_node(s.scene, 0, 0), 3u);
  EXPECT_EQ(find_camera_node(s.scene, 0, 1), 4u);
  EXPECT_EQ(first_camera_node(s.scene, 0), 3u);
  EXPECT_EQ(find_camera_node(s.scene, 1, 0), 0u);
}

TEST(SceneQuery, ACameraOnNoNodeOfTheSceneIsNotFound) {
  CameraScene s;
  link_and_update(s.scene);
  EXPECT_EQ(find_camera_node(s.scene, 0, 2), scene_no_index);  // a camera no node carries
  EXPECT_EQ(find_camera_node(s.scene, 1, 1), scene_no_index);  // carried, but not in scene 1
  EXPECT_EQ(find_camera_node(s.scene, 2, 1), scene_no_index);
  EXPECT_EQ(first_camera_node(s.scene, 2), 3u);
  s.scene.nodes[3].camera = scene_no_index;
  EXPECT_EQ(first_camera_node(s.scene, 2), scene_no_index);
}

void expect_vec3_near(const glm::vec3& actual, const glm::vec3& expected, float tolerance) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

TEST(SceneQuery, BoundsAreTheUnionOfEveryDrawnPrimitiveInWorldSpace) {
  Scene scene;
  const std::uint32_t box = add_mesh(scene, {scene_no_index});  // [-0.5, 0.5]^3
  const std::uint32_t parent = add_node(scene, {10, 0, 0});
  // Scaled by 2 along its x, then a quarter turn about Z (x -> y): [-0.5, 0.5] x [-1, 1]
  // x [-0.5, 0.5] around the parent's origin.
  const std::uint32_t child = add_node(scene, {0, 0, 0}, box);
  scene.nodes[child].scale = {2, 1, 1};
  scene.nodes[child].rotation = glm::angleAxis(1.5707963f, glm::vec3(0, 0, 1));
  scene.nodes[parent].children = {child};
  const std::uint32_t behind = add_node(scene, {0, 0, -3}, box);
  // Neither of these draws: an empty primitive far away, and a node in no scene.
  SceneMesh empty;
  empty.primitives.push_back({});
  scene.meshes.push_back(empty);
  const std::uint32_t nothing = add_node(scene, {100, 100, 100}, 1);
  add_node(scene, {-100, 0, 0}, box);
  scene.scenes = {{"", {parent, behind, nothing}}, {"", {}}};
  link_and_update(scene);

  const std::optional<Aabb> bounds = scene_world_bounds(scene, 0);
  ASSERT_TRUE(bounds.has_value());
  expect_vec3_near(bounds->min, {-0.5f, -1.0f, -3.5f}, 1e-5f);
  expect_vec3_near(bounds->max, {10.5f, 1.0f, 0.5f}, 1e-5f);
  EXPECT_FALSE(scene_world_bounds(scene, 1).has_value());
}

// Plane (a, b, c, d) scaled so that (a, b, c) has unit length: a x + b y + c z + d
// is then the signed distance of (x, y, z) from it.
glm::vec4 unit_plane(const glm::vec4& plane) { return plane / glm::length(glm::vec3(plane)); }

float distance_to(const glm::vec4& plane, const glm::vec3& point) {
  const glm::vec4 p = unit_plane(plane);
  return glm::dot(glm::vec3(p), point) + p.w;
}

class FramingCamera : public ::testing::TestWithParam<float> {};

TEST_P(FramingCamera, ShowsEveryCornerAndTheSphereTouchesTheTighterEdges) {
  const float aspect = GetParam();
  const Aabb box{{-1, -2, -3}, {3, 1, 2}};  // off-centre and of three different extents
  const Result<CameraDesc> camera = framing_camera(box, aspect);
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  const glm::mat4 view_projection = camera->projection * camera->view;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::vec3 p(corner & 1 ? box.max.x : box.min.x, corner & 2 ? box.max.y : box.min.y,
                      corner & 4 ? box.max.z : box.min.z);
    const glm::vec4 clip = view_projection * glm::vec4(p, 1.0f);
    ASSERT_GT(clip.w, 0.0f);
    const glm::vec3 ndc = glm::vec3(clip) / clip.w;
    for (int i = 0; i < 3; ++i) {
      EXPECT_GE(ndc[i], -1.0f) << "corner " << corner << " axis " << i;
      EXPECT_LE(ndc[i], 1.0f) << "corner " << corner << " axis " << i;
    }
  }

  // Looking at the centre, from the documented direction (30 degrees round from +Z
  // towards +X, 20 up) with +Y up: the view's -Z axis points from the eye to it.
  const glm::vec3 center = box.center();
  const glm::vec4 center_in_view = camera->view * glm::vec4(center, 1.0f);
  EXPECT_NEAR(center_in_view.x, 0.0f, 1e-5f);
  EXPECT_NEAR(center_in_view.y, 0.0f, 1e-5f);
  EXPECT_LT(center_in_view.z, 0.0f);
  const glm::mat4 camera_to_world = glm::inverse(camera->view);
  const glm::vec3 eye_direction = glm::normalize(glm::vec3(camera_to_world[3]) - center);
  expect_vec3_near(eye_direction, {0.5f * 0.93969262f, 0.34202014f, 0.86602540f * 0.93969262f}, 1e-5f);
  EXPECT_NEAR(camera_to_world[0].y, 0.0f, 1e-6f);  // no roll: the view's x axis is level

  // Planes: left, right, bottom, top, near, far. The sphere is tangent to the
  // tighter pair (top and bottom when the image is at least as wide as high) and
  // inside the other.
  const float radius = glm::length(box.half_extent());
  const Frustum frustum = frustum_from_matrix(view_projection);
  const float horizontal = std::min(distance_to(frustum.planes[0], center), distance_to(frustum.planes[1], center));
  const float vertical = std::min(distance_to(frustum.planes[2], center), distance_to(frustum.planes[3], center));
  const float tight = aspect >= 1.0f ? vertical : horizontal;
  const float loose = aspect >= 1.0f ? horizontal : vertical;
  EXPECT_NEAR(tight, radius, 1e-5f * radius);
  EXPECT_GE(loose, radius * (1.0f - 1e-5f));
  if (aspect != 1.0f) {
    EXPECT_GT(loose, radius * 1.1f);
  }
  EXPECT_GT(distance_to(frustum.planes[4], center), radius);
  EXPECT_GT(distance_to(frustum.planes[5], center), radius);
}

INSTANTIATE_TEST_SUITE_P(Aspects, FramingCamera, ::testing::Values(0.5f, 1.0f, 2.0f));

TEST(SceneQuery, ABoxOfNoSizeIsFramedAsASphereOfRadiusOne) {
  const Result<CameraDesc> camera = framing_camera({{4, 5, 6}, {4, 5, 6}}, 1.0f);
  ASSERT_TRUE(camera.ok());
  const Frustum frustum = frustum_from_matrix(camera->projection * camera->view);
  EXPECT_NEAR(distance_to(frustum.planes[3], {4, 5, 6}), 1.0f, 1e-5f);
}

TEST(SceneQuery, BoundsThatAreNotFiniteCannotBeFramed) {
  const float inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(framing_camera({{0, 0, 0}, {inf, 1, 1}}, 1.0f).code(), ErrorCode::out_of_range);
  EXPECT_EQ(framing_camera({{0, 0, 0}, {std::nanf(""), 1, 1}}, 1.0f).code(), ErrorCode::out_of_range);
  EXPECT_EQ(framing_camera({{-3e38f, 0, 0}, {3e38f, 0, 0}}, 1.0f).code(), ErrorCode::out_of_range);
}

// A file steers the bounds: a valid triangle translated by 1e8 once tripped
// look_at's check (eye and centre rounded to one point). Every size and
// distance gives a camera or out_of_range, never an abort.
TEST(SceneQuery, AModelTooSmallForItsDistanceFromTheOriginIsRefused) {
  const Result<CameraDesc> far = framing_camera({{1e8f, 0, 0}, {1e8f + 8, 8, 0}}, 1.0f);
  EXPECT_EQ(far.code(), ErrorCode::out_of_range);
  EXPECT_NE(far.error().message.find("too small for its distance from the origin"), std::string::npos);
  EXPECT_TRUE(framing_camera({{1e4f, 0, 0}, {1e4f + 1, 1, 1}}, 1.0f).ok());
  for (float c = 1.0f; c < 1e38f; c *= 10.0f)
    for (float size : {0.0f, 1e-3f, 1.0f, 1e3f})
      for (const glm::vec3 axis : {glm::vec3(1, 0, 0), glm::vec3(0, -1, 0), glm::vec3(0, 0, 1), glm::vec3(1, 1, 1)}) {
        const glm::vec3 lo = axis * c;
        const Result<CameraDesc> camera = framing_camera({lo, lo + glm::vec3(size)}, 1.5f);
        if (!camera.ok()) {
          EXPECT_EQ(camera.code(), ErrorCode::out_of_range) << c << " " << size;
        }
      }
}

}  // namespace
}  // namespace facet

// The tools' glTF view rules on hand-built scenes: which scene and camera are
// chosen and how a wrong one is refused, the lights taken from the scene (clamped,
// placed by their nodes) or the headlight, and the frame a GltfView prepares.
#include "apps/common/gltf_view.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <limits>

#include "backends/null/null_backend.h"
#include "runtime/math/trig.h"
#include "runtime/scene/hierarchy.h"
#include "runtime/scene/scene_query.h"
#include "tests/scene/scene_builders.h"

namespace facet::apps {
namespace {

using test::add_mesh;
using test::add_node;

void link_and_update(Scene& scene) {
  ASSERT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
}

void expect_vec3_near(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-6f) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

// A box at (0, 0, -5) and two scenes: 0 holds the box, 1 the box and a camera node.
Scene box_scene() {
  Scene scene;
  const std::uint32_t box = add_node(scene, {0, 0, -5}, add_mesh(scene, {scene_no_index}));
  const std::uint32_t eye = add_node(scene, {0, 0, 3});
  scene.cameras.push_back({});
  scene.nodes[eye].camera = 0;
  scene.scenes = {{"", {box}}, {"", {box, eye}}};
  return scene;
}

TEST(GltfView, TheDefaultSceneUnlessOneIsAskedFor) {
  Scene scene = box_scene();
  scene.default_scene = 1;
  EXPECT_EQ(*choose_scene(scene, std::nullopt), 1u);
  EXPECT_EQ(*choose_scene(scene, 0u), 0u);
  const Result<std::uint32_t> missing = choose_scene(scene, 2u);
  EXPECT_EQ(missing.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(missing.error().message, "scene 2 is not a scene: the file has 2 scenes (0..1)");
  scene.scenes.clear();
  EXPECT_EQ(choose_scene(scene, std::nullopt).error().message, "nothing to draw: the file has no scenes");
}

TEST(GltfView, TheFirstCameraNodeElseTheFramingCamera) {
  Scene scene = box_scene();
  link_and_update(scene);
  const Result<CameraDesc> from_node = choose_camera(scene, 1, std::nullopt, 2.0f);
  ASSERT_TRUE(from_node.ok());
  EXPECT_EQ(from_node->view * glm::vec4(0, 0, 0, 1), glm::vec4(0, 0, -3, 1));
  EXPECT_EQ(from_node->projection[0][0] * 2.0f, from_node->projection[1][1]);  // the target's aspect

  const Result<CameraDesc> framed = choose_camera(scene, 0, std::nullopt, 2.0f);  // scene 0 has no camera node
  ASSERT_TRUE(framed.ok());
  EXPECT_FLOAT_EQ(framed->projection[1][1], 1.0f / math::tan(0.5f * framing_yfov));
  const glm::vec4 box_center = framed->view * glm::vec4(0, 0, -5, 1);
  EXPECT_EQ(box_center.x, 0.0f);
  EXPECT_EQ(box_center.y, 0.0f);
}

TEST(GltfView, ACameraTheFileLacksOrNoNodeOfTheSceneCarriesIsRefused) {
  Scene scene = box_scene();
  scene.cameras.push_back({});  // camera 1: on no node
  link_and_update(scene);
  const Result<CameraDesc> not_a_camera = choose_camera(scene, 1, 5u, 1.0f);
  EXPECT_EQ(not_a_camera.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(not_a_camera.error().message, "camera 5 is not a camera: the file has 2 cameras (0..1)");
  EXPECT_EQ(choose_camera(scene, 1, 1u, 1.0f).error().message, "camera 1 is on no node of scene 1");
  EXPECT_EQ(choose_camera(scene, 0, 0u, 1.0f).error().message, "camera 0 is on no node of scene 0");
  EXPECT_TRUE(choose_camera(scene, 1, 0u, 1.0f).ok());
}

TEST(GltfView, ACameraNodeSquashedToNothingGivesNoView) {
  Scene scene = box_scene();
  scene.nodes[1].scale = {1, 0, 1};
  link_and_update(scene);
  EXPECT_EQ(choose_camera(scene, 1, 0u, 1.0f).code(), ErrorCode::out_of_range);
}

std::uint32_t add_light(Scene& scene, PunctualLightType type, glm::vec3 color, float intensity) {
  SceneLight light;
  light.type = type;
  light.color = color;
  light.intensity = intensity;
  scene.lights.push_back(light);
  return static_cast<std::uint32_t>(scene.lights.size() - 1);
}

TEST(GltfView, DirectionalLightsShineDownTheirNodesMinusZWithIntensityClamped) {
  Scene scene = box_scene();
  const std::uint32_t sun = add_node(scene, {7, 7, 7});
  // A quarter turn about -X takes the node's -Z to world -Y: straight down.
  scene.nodes[sun].rotation = glm::angleAxis(1.5707963f, glm::vec3(-1, 0, 0));
  scene.nodes[sun].light = add_light(scene, PunctualLightType::directional, {1, 0.5f, 0.25f}, 100000.0f);
  const std::uint32_t dim = add_node(scene, {0, 0, 0});
  scene.nodes[dim].light = add_light(scene, PunctualLightType::directional, {1, 1, 1}, 0.5f);
  const std::uint32_t bulb = add_node(scene, {0, 0, 0});
  scene.nodes[bulb].light = add_light(scene, PunctualLightType::point, {1, 1, 1}, 1.0f);
  const std::uint32_t elsewhere = add_node(scene, {0, 0, 0});  // in no scene
  scene.nodes[elsewhere].light = 1;
  scene.scenes[0].nodes.insert(scene.scenes[0].nodes.end(), {sun, dim, bulb});
  link_and_update(scene);

  const SceneLighting lighting = choose_lights(scene, 0, CameraDesc{});
  EXPECT_FALSE(lighting.headlight);
  EXPECT_EQ(lighting.ignored, 0u);
  ASSERT_EQ(lighting.lights.count, 3u);
  EXPECT_EQ(lighting.lights.lights[0].type, LightType::directional);
  expect_vec3_near(lighting.lights.lights[0].direction, {0, -1, 0});
  EXPECT_EQ(lighting.lights.lights[0].color, glm::vec3(1, 0.5f, 0.25f));  // 100000 lux: full strength
  expect_vec3_near(lighting.lights.lights[1].direction, {0, 0, -1});
  EXPECT_EQ(lighting.lights.lights[1].color, glm::vec3(0.5f));
  EXPECT_EQ(lighting.lights.lights[2].type, LightType::point);
}

TEST(GltfView, PointAndSpotLightsStandAtTheirNodes) {
  Scene scene = box_scene();
  const std::uint32_t parent = add_node(scene, {1, 2, 3});
  const std::uint32_t bulb = add_node(scene, {0, 0, 4});  // a child: world (1, 2, 7)
  scene.nodes[parent].children.push_back(bulb);
  scene.nodes[bulb].light = add_light(scene, PunctualLightType::point, {1, 0.5f, 0.25f}, 1000.0f);
  scene.lights.back().range = 12.5f;
  const std::uint32_t spot = add_node(scene, {-2, 5, 0});
  scene.nodes[spot].rotation = glm::angleAxis(1.5707963f, glm::vec3(-1, 0, 0));  // -Z to world -Y
  scene.nodes[spot].light = add_light(scene, PunctualLightType::spot, {1, 1, 1}, 0.25f);
  scene.lights.back().inner_cone_angle = 0.3f;
  scene.lights.back().outer_cone_angle = 0.6f;
  scene.scenes[0].nodes.insert(scene.scenes[0].nodes.end(), {parent, spot});
  link_and_update(scene);

  const SceneLighting lighting = choose_lights(scene, 0, CameraDesc{});
  EXPECT_FALSE(lighting.headlight);
  EXPECT_EQ(lighting.ignored, 0u);
  ASSERT_EQ(lighting.lights.count, 2u);
  const LightDesc& p = lighting.lights.lights[0];
  EXPECT_EQ(p.type, LightType::point);
  expect_vec3_near(p.position, {1, 2, 7});
  EXPECT_EQ(p.color, glm::vec3(1, 0.5f, 0.25f));  // 1000 candela: clamped to full strength
  EXPECT_EQ(p.range, 12.5f);
  const LightDesc& s = lighting.lights.lights[1];
  EXPECT_EQ(s.type, LightType::spot);
  expect_vec3_near(s.position, {-2, 5, 0});
  expect_vec3_near(s.direction, {0, -1, 0});
  EXPECT_EQ(s.color, glm::vec3(0.25f));
  EXPECT_EQ(s.range, 0.0f);  // infinite
  // facet's cos, bit for bit, and within its stated accuracy of the true value.
  EXPECT_EQ(s.inner_cone_cos, math::cos(0.3f));
  EXPECT_EQ(s.outer_cone_cos, math::cos(0.6f));
  EXPECT_NEAR(s.inner_cone_cos, 0.955336489, 2e-7);
  EXPECT_NEAR(s.outer_cone_cos, 0.825335615, 2e-7);
}

TEST(GltfView, LightsWithoutAPlaceOrDirectionAreIgnored) {
  Scene scene = box_scene();
  const std::uint32_t flat_spot = add_node(scene, {0, 0, 0});
  scene.nodes[flat_spot].scale = {1, 1, 0};  // squashes -Z: no direction
  scene.nodes[flat_spot].light = add_light(scene, PunctualLightType::spot, {1, 1, 1}, 1.0f);
  const std::uint32_t flat_bulb = add_node(scene, {0, 0, 0});
  scene.nodes[flat_bulb].scale = {1, 1, 0};  // a point light needs no direction: drawn
  scene.nodes[flat_bulb].light = add_light(scene, PunctualLightType::point, {1, 1, 1}, 1.0f);
  const std::uint32_t far_bulb = add_node(scene, {std::numeric_limits<float>::infinity(), 0, 0});
  scene.nodes[far_bulb].light = scene.nodes[flat_bulb].light;
  scene.scenes[0].nodes.insert(scene.scenes[0].nodes.end(), {flat_spot, flat_bulb, far_bulb});
  link_and_update(scene);
  const SceneLighting lighting = choose_lights(scene, 0, CameraDesc{});
  EXPECT_EQ(lighting.ignored, 2u);
  ASSERT_EQ(lighting.lights.count, 1u);
  EXPECT_EQ(lighting.lights.lights[0].type, LightType::point);
}

TEST(GltfView, LightsPastTheBackendsLimitAreIgnored) {
  Scene scene = box_scene();
  const std::uint32_t light = add_light(scene, PunctualLightType::directional, {1, 1, 1}, 1.0f);
  for (std::uint32_t i = 0; i < max_lights + 2; ++i) {
    const std::uint32_t n = add_node(scene, {0, 0, 0});
    scene.nodes[n].light = light;
    scene.scenes[0].nodes.push_back(n);
  }
  link_and_update(scene);
  const SceneLighting lighting = choose_lights(scene, 0, CameraDesc{});
  EXPECT_EQ(lighting.lights.count, max_lights);
  EXPECT_EQ(lighting.ignored, 2u);
}

TEST(GltfView, ASceneWithNoLightDrawnGetsTheHeadlight) {
  Scene scene = box_scene();
  const std::uint32_t bulb = add_node(scene, {0, 0, 0});
  scene.nodes[bulb].scale = {0, 0, 0};  // a spot with no direction: not drawn
  scene.nodes[bulb].light = add_light(scene, PunctualLightType::spot, {1, 1, 1}, 1.0f);
  scene.scenes[0].nodes.push_back(bulb);
  link_and_update(scene);
  // The camera turned a quarter about +Y looks down world -X with its right along
  // world -Z, so view-space (1, -1, -1), right + down + forward, is world (-1, -1, -1).
  CameraDesc camera;
  camera.view = glm::mat4_cast(glm::inverse(glm::angleAxis(1.5707963f, glm::vec3(0, 1, 0))));
  const SceneLighting lighting = choose_lights(scene, 0, camera);
  EXPECT_TRUE(lighting.headlight);
  EXPECT_EQ(lighting.ignored, 1u);
  ASSERT_EQ(lighting.lights.count, 2u);
  EXPECT_EQ(lighting.lights.lights[0].type, LightType::ambient);
  EXPECT_EQ(lighting.lights.lights[0].color, glm::vec3(headlight_ambient));
  EXPECT_EQ(lighting.lights.lights[1].type, LightType::directional);
  EXPECT_EQ(lighting.lights.lights[1].color, glm::vec3(headlight_directional));
  expect_vec3_near(lighting.lights.lights[1].direction, glm::vec3(-1, -1, -1) / std::sqrt(3.0f));
}

TEST(GltfView, PrepareUploadsAndFillsTheFrame) {
  Scene scene = box_scene();
  link_and_update(scene);
  null::NullBackend backend;
  GltfView view(backend);
  GltfViewOptions options;
  options.scene = 1u;
  options.background = {0x12, 0x34, 0x56, 0x78};
  ASSERT_TRUE(view.prepare(scene, options, 1.5f).ok());
  EXPECT_EQ(view.scene_index(), 1u);
  EXPECT_EQ(view.frame().clear.color_value, options.background);
  EXPECT_EQ(view.frame().camera.view, choose_camera(scene, 1, std::nullopt, 1.5f)->view);
  EXPECT_TRUE(view.lighting().headlight);
  EXPECT_EQ(view.frame().lights.count, 2u);
  EXPECT_EQ(backend.live_meshes(), 1u);
}

TEST(GltfView, AFailedPrepareLeavesNothingUploaded) {
  Scene scene = box_scene();
  link_and_update(scene);
  null::NullBackend backend;
  GltfView view(backend);
  GltfViewOptions options;
  options.camera = 3u;
  const Status status = view.prepare(scene, options, 1.0f);
  EXPECT_EQ(status.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(backend.live_meshes(), 0u);
}

}  // namespace
}  // namespace facet::apps

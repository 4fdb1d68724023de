// PickScene on hand-placed triangles with analytic answers: interiors, edges,
// vertices and the tie rule, back faces, grazing rays, hits behind the camera,
// orthographic cameras, moved and mirrored nodes, skinned and morphed meshes
// through their animation, and the hierarchy against every triangle.
#include "runtime/picking/pick_scene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

#include "runtime/animation/clip_builder.h"
#include "runtime/animation/pose.h"
#include "runtime/assets/primitives.h"
#include "tests/picking/pick_scenes.h"

namespace facet {
namespace {

constexpr float inf = std::numeric_limits<float>::infinity();

// The relative tolerance of a world point: 1e-4 of the distance in the float
// build, 1e-3 in the fixed one (the scene's own numbers pass through Q16.16 there).
#if FACET_FIXED_POINT
constexpr float relative_tolerance = 1e-3f;
#else
constexpr float relative_tolerance = 1e-4f;
#endif

Ray ray_towards(glm::vec3 origin, glm::vec3 target) { return {origin, glm::normalize(target - origin), 0.0f, inf}; }

void expect_point(const PickHit& hit, glm::vec3 expected, float distance) {
  ASSERT_TRUE(hit.hit);
  const float tolerance = relative_tolerance * std::max(distance, 1.0f);
  EXPECT_NEAR(hit.world_point.x, expected.x, tolerance);
  EXPECT_NEAR(hit.world_point.y, expected.y, tolerance);
  EXPECT_NEAR(hit.world_point.z, expected.z, tolerance);
  EXPECT_NEAR(hit.distance, distance, tolerance);
}

void expect_barycentrics(const PickHit& hit, glm::vec3 expected) {
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.barycentrics.x, expected.x, 1e-5f);
  EXPECT_NEAR(hit.barycentrics.y, expected.y, 1e-5f);
  EXPECT_NEAR(hit.barycentrics.z, expected.z, 1e-5f);
}

// Counter-clockwise seen from +Z: its front faces a camera at the origin when it stands at z = -5.
ScenePrimitive front_triangle(float z = 0.0f, std::uint32_t material = scene_no_index) {
  return test::triangles({{-1, -1, z}, {1, -1, z}, {0, 1, z}}, material);
}

PickScene make_picks(const Scene& scene) {
  Result<PickScene> picks = PickScene::create(scene, 0);
  FACET_CHECK(picks.ok(), "PickScene::create");
  return std::move(*picks);
}

TEST(PickScene, InteriorHitHasTheAnalyticPointBarycentricsAndNames) {
  Scene scene;
  test::add_mesh_node(scene, front_triangle(), {0, 0, -5});
  test::finish(scene);
  const PickScene picks = make_picks(scene);
  const PickHit hit = picks.pick(ray_towards({0, 0, 0}, {0, 0, -5}));
  expect_point(hit, {0, 0, -5}, 5.0f);
  expect_barycentrics(hit, {0.25f, 0.25f, 0.5f});
  EXPECT_EQ(hit.node, 0u);
  EXPECT_EQ(hit.name, "node0");
  EXPECT_EQ(hit.mesh, 0u);
  EXPECT_EQ(hit.primitive, 0u);
  EXPECT_EQ(hit.triangle, 0u);
}

TEST(PickScene, EdgesAndVerticesAreHit) {
  Scene scene;
  test::add_mesh_node(scene, front_triangle(), {0, 0, -5});
  test::finish(scene);
  const PickScene picks = make_picks(scene);
  expect_barycentrics(picks.pick(ray_towards({0, -1, 0}, {0, -1, -5})), {0.5f, 0.5f, 0.0f});
  expect_barycentrics(picks.pick(ray_towards({1, -1, 0}, {1, -1, -5})), {0.0f, 1.0f, 0.0f});
  expect_barycentrics(picks.pick(ray_towards({0, 1, 0}, {0, 1, -5})), {0.0f, 0.0f, 1.0f});
  EXPECT_FALSE(picks.pick(ray_towards({0, 1.01f, 0}, {0, 1.01f, -5})).hit);
}

TEST(PickScene, ASharedEdgeGoesToTheLowerTriangleIndexByEitherMethod) {
  Scene scene;
  // A square of two triangles sharing the diagonal (-1, -1) - (1, 1).
  test::add_mesh_node(scene, test::triangles({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, -1, 0}, {1, 1, 0}, {-1, 1, 0}}),
                      {0, 0, -5});
  test::finish(scene);
  const PickScene picks = make_picks(scene);
  for (float s : {-0.5f, 0.0f, 0.25f}) {
    const Ray ray = {{s, s, 0}, {0, 0, -1}, 0.0f, inf};
    EXPECT_EQ(picks.pick(ray).triangle, 0u) << s;
    EXPECT_EQ(picks.pick(ray, PickMethod::every_triangle).triangle, 0u) << s;
  }
  EXPECT_EQ(picks.pick({{-0.5f, 0.5f, 0}, {0, 0, -1}, 0.0f, inf}).triangle, 1u);
}

TEST(PickScene, BackFacesAreHitOnlyWhenTheMaterialIsDoubleSided) {
  Scene scene;
  const std::uint32_t single = test::add_material(scene, false), both = test::add_material(scene, true);
  test::add_mesh_node(scene, front_triangle(0.0f, single), {0, 0, -5});
  test::add_mesh_node(scene, front_triangle(0.0f, both), {0, 0, -8});
  test::add_mesh_node(scene, front_triangle(0.0f, scene_no_index), {0, 0, -11});  // glTF's default: single-sided
  test::finish(scene);
  const PickScene picks = make_picks(scene);
  // From behind (looking down +Z from z = -20): the default and single-sided ones show their backs.
  const PickHit hit = picks.pick(ray_towards({0, 0, -20}, {0, 0, 0}));
  ASSERT_TRUE(hit.hit);
  EXPECT_EQ(hit.node, 1u);
  expect_point(hit, {0, 0, -8}, 12.0f);
  // From the front the nearest, single-sided, is hit.
  EXPECT_EQ(picks.pick(ray_towards({0, 0, 0}, {0, 0, -5})).node, 0u);
}

TEST(PickScene, RaysInThePlaneMissAndNearlyGrazingOnesHitWhereTheyShould) {
  Scene scene;
  test::add_mesh_node(scene, test::triangles({{-2000, 0, 2000}, {2000, 0, 2000}, {0, 0, -2000}}));  // faces +Y
  test::finish(scene);
  const PickScene picks = make_picks(scene);
  EXPECT_FALSE(picks.pick({{-100, 0, 0}, {1, 0, 0}, 0.0f, inf}).hit);
  const glm::vec3 from = {0, 1, 0}, to = {500, 0, 0};
  expect_point(picks.pick(ray_towards(from, to)), to, glm::length(to - from));
}

TEST(PickScene, NothingBehindTheRayOrBeforeItsNearDistanceIsHit) {
  Scene scene;
  test::add_mesh_node(scene, front_triangle(), {0, 0, 5});       // behind a camera looking down -Z
  test::add_mesh_node(scene, front_triangle(), {0, 0, -0.05f});  // before its near plane
  test::finish(scene);
  const PickScene picks = make_picks(scene);
  const CameraDesc camera = test::perspective_camera({0, 0, 0}, {0, 0, -1});
  const Result<PickHit> hit = pick_pixel(picks, camera, 3, 3, 1, 1);
  ASSERT_TRUE(hit.ok());
  EXPECT_FALSE(hit->hit);
}

TEST(PickScene, OrthographicPixelsHitStraightBelowThem) {
  Scene scene;
  test::add_mesh_node(scene, test::triangles({{-10, -10, 0}, {10, -10, 0}, {0, 10, 0}}));
  test::finish(scene);
  const PickScene picks = make_picks(scene);
  const CameraDesc camera = test::orthographic_camera({0, 0, 10}, {0, 0, 0}, 2.0f, 2.0f, 0.5f, 20.0f);
  const Result<PickHit> hit = pick_pixel(picks, camera, 4, 4, 3, 0);
  ASSERT_TRUE(hit.ok());
  expect_point(*hit, {1.5f, 1.5f, 0.0f}, 10.0f);
  // Past the far plane: nothing.
  const CameraDesc short_camera = test::orthographic_camera({0, 0, 10}, {0, 0, 0}, 2.0f, 2.0f, 0.5f, 9.0f);
  EXPECT_FALSE(pick_pixel(picks, short_camera, 4, 4, 3, 0)->hit);
}

TEST(PickScene, MovedScaledAndMirroredNodesAreHitInTheWorld) {
  Scene scene;
  const std::uint32_t n = test::add_mesh_node(scene, front_triangle(), {3, 0, -5});
  scene.nodes[n].scale = {2, 2, 2};
  const std::uint32_t m = test::add_mesh_node(scene, front_triangle(), {-3, 0, -5});
  scene.nodes[m].scale = {-1, 1, 1};  // mirrored: glTF turns its winding, so its front still faces +Z
  test::finish(scene);
  const PickScene picks = make_picks(scene);
  // (1, -1) of the scaled triangle's object space is world (5, -2, -5).
  const PickHit scaled = picks.pick(ray_towards({5, -2, 0}, {5, -2, -5}));
  expect_point(scaled, {5, -2, -5}, 5.0f);
  expect_barycentrics(scaled, {0, 1, 0});
  const PickHit mirrored = picks.pick(ray_towards({-3, 0, 0}, {-3, 0, -5}));
  ASSERT_TRUE(mirrored.hit);
  EXPECT_EQ(mirrored.node, m);
  EXPECT_FALSE(picks.pick(ray_towards({-3, 0, -10}, {-3, 0, -5})).hit);  // its back
}

// A skinned triangle: vertex 2 follows joint 1, the others joint 0; the clip moves joint 1.
Scene skinned_scene() {
  Scene scene;
  ScenePrimitive p = front_triangle();
  p.data.joints = {0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0};
  p.data.weights = {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0};
  p.data.joint_count = 2;
  const std::uint32_t mesh_node = test::add_mesh_node(scene, p, {100, 0, 0});  // ignored: skinned
  SceneNode j0, j1;
  j0.translation = {0, 0, -5};
  j1.translation = {0, 0, -5};
  scene.nodes.push_back(j0);
  scene.nodes.push_back(j1);
  scene.scenes[0].nodes.insert(scene.scenes[0].nodes.end(), {1, 2});
  scene.skins.push_back({"skin", {1, 2}, {glm::mat4(1.0f), glm::mat4(1.0f)}, scene_no_index});
  scene.nodes[mesh_node].skin = 0;
  const Vec3Key keys[] = {{0.0, {0, 0, -5}}, {1.0, {0, 0, -3}}};
  scene.animations.push_back(*ClipBuilder("lift").translation(2, keys).build());
  test::finish(scene);
  return scene;
}

TEST(PickScene, SkinnedMeshesAreHitWhereTheirJointsPutThemAtEachTime) {
  Scene scene = skinned_scene();
  PickScene picks = make_picks(scene);
  for (double seconds : {0.0, 0.25, 0.5, 1.0}) {
    apply_all_clips(scene, ticks_from_seconds(seconds));
    update_world_transforms(scene);
    picks.update();
    // Vertex 2 at (0, 1, -5 + 2 s); the ray down the triangle's median x = 0 meets
    // the line from (0, -1, -5) to it halfway, at y = 0.
    const float z2 = -5.0f + 2.0f * float(seconds);
    const glm::vec3 expected = {0, 0, (-5.0f + z2) / 2};
    const PickHit hit = picks.pick(ray_towards({0, 0, 5}, {0, 0, -10}) /* down -Z */);
    expect_point(hit, expected, 5.0f - expected.z);
    EXPECT_EQ(hit.node, 0u);
    expect_barycentrics(hit, {0.25f, 0.25f, 0.5f});
    // The same through every triangle.
    EXPECT_EQ(picks.pick(ray_towards({0, 0, 5}, {0, 0, -10}), PickMethod::every_triangle).distance, hit.distance);
  }
}

TEST(PickScene, MorphedMeshesAreHitAtTheirWeightedTargets) {
  Scene scene;
  ScenePrimitive p = front_triangle();
  MorphTargetData back;
  back.positions = {0, 0, -1, 0, 0, -1, 0, 0, -1};
  p.data.morph_targets.push_back(back);
  const std::uint32_t n = test::add_mesh_node(scene, p, {0, 0, -5});
  scene.meshes[0].weights = {0.0f};
  const WeightsKey keys[] = {{0.0, {0.0f}}, {2.0, {2.0f}}};
  scene.animations.push_back(*ClipBuilder("push").weights(n, keys).build());
  test::finish(scene);
  PickScene picks = make_picks(scene);
  for (double seconds : {0.0, 0.5, 1.5}) {
    apply_all_clips(scene, ticks_from_seconds(seconds));
    update_world_transforms(scene);
    picks.update();
    const float z = -5.0f - float(seconds);  // weight = seconds
    expect_point(picks.pick(ray_towards({0, 0, 0}, {0, 0, -1})), {0, 0, z}, -z);
  }
}

TEST(PickScene, TheHierarchyAgreesWithEveryTriangleOnARandomSoup) {
  Scene scene;
  ScenePrimitive p;
  p.data = random_triangles(3000, 7);
  p.bounds = aabb_of_points(p.data.positions.data(), p.data.vertex_count());
  const std::uint32_t n = test::add_mesh_node(scene, std::move(p), {0.2f, -0.1f, -4});
  scene.nodes[n].rotation = glm::angleAxis(0.3f, glm::normalize(glm::vec3(1, 2, 3)));
  test::finish(scene);
  const PickScene picks = make_picks(scene);
  const CameraDesc camera = test::perspective_camera({0, 0, 0}, {0, 0, -1});
  int hits = 0;
  for (std::uint32_t y = 0; y < 48; ++y)
    for (std::uint32_t x = 0; x < 48; ++x) {
      const Ray ray = *pixel_ray(camera, 48, 48, x, y);
      const PickHit a = picks.pick(ray), b = picks.pick(ray, PickMethod::every_triangle);
      ASSERT_EQ(a.hit, b.hit) << x << "," << y;
      if (!a.hit) continue;
      ++hits;
      EXPECT_EQ(a.triangle, b.triangle) << x << "," << y;
      EXPECT_EQ(a.distance, b.distance) << x << "," << y;
    }
  EXPECT_GT(hits, 48 * 48 / 4);  // the soup covers much of the view: the comparison means something
}

TEST(PickScene, NodesSharingAMeshAreToldApartWhereverTheyStand) {
  Scene scene;
  test::add_mesh_node(scene, front_triangle(), {-3, 0, -5});
  SceneNode twin;
  twin.name = "twin";
  twin.mesh = 0;  // the same mesh: one hierarchy for both
  twin.translation = {3, 0, -6};
  scene.nodes.push_back(twin);
  scene.scenes[0].nodes.push_back(1);
  test::finish(scene);
  PickScene picks = make_picks(scene);
  const PickHit left = picks.pick(ray_towards({-3, 0, 0}, {-3, 0, -5}));
  const PickHit right = picks.pick(ray_towards({3, 0, 0}, {3, 0, -6}));
  EXPECT_EQ(left.node, 0u);
  EXPECT_EQ(right.node, 1u);
  EXPECT_EQ(right.name, "twin");
  expect_point(right, {3, 0, -6}, 6.0f);
  // Moved, the twin is found where it went, the first one where it stayed.
  scene.nodes[1].translation = {3, 2, -6};
  scene.world_transforms_dirty = true;
  update_world_transforms(scene);
  picks.update();
  expect_point(picks.pick(ray_towards({3, 2, 0}, {3, 2, -6})), {3, 2, -6}, 6.0f);
  EXPECT_FALSE(picks.pick(ray_towards({3, 0, 0}, {3, 0, -6})).hit);
  EXPECT_EQ(picks.pick(ray_towards({-3, 0, 0}, {-3, 0, -5})).node, 0u);
  EXPECT_EQ(picks.triangle_count(), 2u);
}

TEST(PickScene, RefusesASceneIndexThatIsNotAScene) {
  Scene scene;
  test::add_mesh_node(scene, front_triangle());
  test::finish(scene);
  EXPECT_EQ(PickScene::create(scene, 1).code(), ErrorCode::invalid_argument);
}

}  // namespace
}  // namespace facet

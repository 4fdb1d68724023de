// pixel_ray: rays through pixel centres, row 0 at the top, for glTF's projections.
#include "runtime/picking/pick_ray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>

#include "runtime/scene/camera.h"
#include "tests/picking/pick_scenes.h"

namespace facet {
namespace {

void expect_near(glm::vec3 a, glm::vec3 b, float tolerance = 1e-5f) {
  EXPECT_NEAR(a.x, b.x, tolerance);
  EXPECT_NEAR(a.y, b.y, tolerance);
  EXPECT_NEAR(a.z, b.z, tolerance);
}

TEST(PixelRay, CentrePixelOfAnOddTargetLooksStraightAhead) {
  const CameraDesc camera = test::perspective_camera({0, 0, 0}, {0, 0, -1});
  const Result<Ray> ray = pixel_ray(camera, 3, 3, 1, 1);
  ASSERT_TRUE(ray.ok());
  expect_near(ray->origin, {0, 0, 0});
  expect_near(ray->direction, {0, 0, -1});
  EXPECT_NEAR(ray->t_near, 0.1f, 1e-6f);
  EXPECT_TRUE(std::isinf(ray->t_far));
}

TEST(PixelRay, RowZeroIsTheTopAndPixelsAreSampledAtTheirCentres) {
  const float yfov = 0.8f, aspect = 2.0f;
  const CameraDesc camera = test::perspective_camera({0, 0, 0}, {0, 0, -1}, yfov, aspect);
  // Pixel (0, 0) of 4x2: centre (0.5, 0.5), NDC (-0.75, +0.5).
  const Result<Ray> ray = pixel_ray(camera, 4, 2, 0, 0);
  ASSERT_TRUE(ray.ok());
  const float tan_half = std::tan(yfov / 2);
  const glm::vec3 expected = glm::normalize(glm::vec3(-0.75f * tan_half * aspect, 0.5f * tan_half, -1.0f));
  expect_near(ray->direction, expected);
  EXPECT_GT(ray->direction.y, 0.0f);
}

TEST(PixelRay, FollowsTheCameraNodeAndAFiniteFarPlane) {
  Scene scene;
  SceneCamera cam;
  cam.zfar = 50.0f;
  cam.znear = 0.5f;
  scene.cameras.push_back(cam);
  SceneNode node;
  node.camera = 0;
  node.translation = {1, 2, 3};
  node.rotation = glm::angleAxis(1.5707963f, glm::vec3(0, 1, 0));  // looks down world -X
  scene.nodes.push_back(node);
  scene.scenes.push_back({"", {0}});
  test::finish(scene);
  const CameraDesc camera = scene_camera(scene, 0, 1.0f);
  const Result<Ray> ray = pixel_ray(camera, 5, 5, 2, 2);
  ASSERT_TRUE(ray.ok());
  expect_near(ray->origin, {1, 2, 3});
  expect_near(ray->direction, {-1, 0, 0});
  EXPECT_NEAR(ray->t_near, 0.5f, 1e-5f);
  EXPECT_NEAR(ray->t_far, 50.0f, 1e-3f);
}

TEST(PixelRay, OrthographicRaysAreParallelFromThePixelOnTheCameraPlane) {
  const CameraDesc camera = test::orthographic_camera({0, 0, 10}, {0, 0, 0}, 2.0f, 2.0f, 0.5f, 20.0f);
  // Pixel (3, 0) of 4x4: NDC (0.75, 0.75).
  const Result<Ray> ray = pixel_ray(camera, 4, 4, 3, 0);
  ASSERT_TRUE(ray.ok());
  expect_near(ray->origin, {1.5f, 1.5f, 10.0f});
  expect_near(ray->direction, {0, 0, -1});
  EXPECT_NEAR(ray->t_near, 0.5f, 1e-5f);
  EXPECT_NEAR(ray->t_far, 20.0f, 1e-4f);
}

TEST(PixelRay, RefusesPixelsOutsideEmptyTargetsAndOtherProjections) {
  const CameraDesc camera = test::perspective_camera({0, 0, 0}, {0, 0, -1});
  EXPECT_EQ(pixel_ray(camera, 4, 4, 4, 0).code(), ErrorCode::out_of_range);
  EXPECT_EQ(pixel_ray(camera, 4, 4, 0, 4).code(), ErrorCode::out_of_range);
  EXPECT_EQ(pixel_ray(camera, 0, 4, 0, 0).code(), ErrorCode::invalid_argument);
  CameraDesc odd = camera;
  odd.projection = glm::mat4(0.0f);
  EXPECT_EQ(pixel_ray(odd, 4, 4, 0, 0).code(), ErrorCode::invalid_argument);
}

}  // namespace
}  // namespace facet

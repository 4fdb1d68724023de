// The matrices use only + - * /, sqrt and facet::math::tan (through math::perspective),
// so they are the same bits on every CPU.
#include "runtime/scene/camera.h"

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

#include "runtime/core/check.h"
#include "runtime/math/transform.h"
#include "runtime/math/trig.h"

namespace facet {
namespace {

// glTF's infinite perspective projection: the finite one as zfar -> infinity.
glm::mat4 infinite_perspective(float yfov, float aspect, float znear) {
  FACET_CHECK(yfov > 0.0f && yfov < 3.14159265f, "camera: yfov must be in (0, pi)");
  FACET_CHECK(znear > 0.0f, "camera: znear must be positive");
  const float focal = 1.0f / math::tan(0.5f * yfov);
  glm::mat4 m(0.0f);
  m[0][0] = focal / aspect;
  m[1][1] = focal;
  m[2][2] = -1.0f;
  m[2][3] = -1.0f;
  m[3][2] = -2.0f * znear;
  return m;
}

}  // namespace

// glTF 2.0, "View Matrix": derived from the node's global transform with the
// scaling ignored. Each basis column is brought to unit length (scale is what
// lengthens them), so a camera under a scaled parent sees what an unscaled one at
// the same place and orientation sees.
glm::mat4 camera_view(const SceneNode& node) {
  glm::mat4 unscaled = node.world;
  for (int c = 0; c < 3; ++c) {
    const glm::vec3 axis(unscaled[c]);
    unscaled[c] = glm::vec4(axis / std::sqrt(glm::dot(axis, axis)), 0.0f);
  }
  return glm::inverse(unscaled);
}

glm::mat4 camera_projection(const SceneCamera& camera, float target_aspect) {
  FACET_CHECK(target_aspect > 0.0f, "camera_projection: target_aspect must be positive");
  if (camera.type == CameraType::orthographic)
    return math::orthographic(-camera.xmag, camera.xmag, -camera.ymag, camera.ymag, camera.znear, camera.zfar);
  const float aspect = camera.aspect_ratio > 0.0f ? camera.aspect_ratio : target_aspect;
  if (camera.zfar == 0.0f) return infinite_perspective(camera.yfov, aspect, camera.znear);
  return math::perspective(camera.yfov, aspect, camera.znear, camera.zfar);
}

CameraDesc scene_camera(const Scene& scene, std::uint32_t node, float target_aspect) {
  FACET_CHECK(node < scene.nodes.size() && scene.nodes[node].camera < scene.cameras.size(),
              "scene_camera: the node has no camera");
  FACET_CHECK(!scene.world_transforms_dirty, "scene_camera: world transforms are stale (update_world_transforms)");
  const SceneNode& n = scene.nodes[node];
  return {camera_view(n), camera_projection(scene.cameras[n.camera], target_aspect)};
}

}  // namespace facet

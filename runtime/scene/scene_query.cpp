// The framing camera uses only + - * /, sqrt and facet::math::tan, so it is the
// same bits on every CPU, like every other camera (camera.cpp).
#include "runtime/scene/scene_query.h"

#include <algorithm>
#include <cmath>
#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "runtime/core/check.h"
#include "runtime/math/transform.h"
#include "runtime/math/trig.h"

namespace facet {
namespace {

// What the near and far planes leave around the bounding sphere, as a fraction of
// its radius: the box's extreme points then never sit exactly on a clip plane.
constexpr float depth_margin = 1.01f;

// Where the framing camera sits, seen from the centre: 30 degrees round from +Z
// towards +X and 20 degrees up, (sin 30 cos 20, sin 20, cos 30 cos 20), so a box
// shows three faces and a model lying in a plane through its centre (TwoSidedPlane
// in y = 0) is not seen edge-on. A unit vector, written out so that it is the same
// bits on every CPU.
const glm::vec3 framing_direction = {0.46984631f, 0.34202014f, 0.81379768f};

// Whether an eye `distance` from `center` is still that far in float: the
// coordinates of a point near |c| are 2^-23 |c| apart, so a model small for its
// distance from the origin (a unit triangle at 1e8) puts the eye on its own
// centre, or leaves its direction mostly rounding. At least 2^-20 |c| keeps each
// coordinate of the eye's offset within 2^-4 of the distance (its rounding is at
// most 2^-24 |c|).
bool far_enough_for_float(const glm::vec3& center, float distance) {
  const float coordinate = std::max({std::fabs(center.x), std::fabs(center.y), std::fabs(center.z)});
  return distance >= coordinate * 0x1p-20f;
}

std::uint32_t first_node_with_camera(const Scene& scene, std::uint32_t scene_index, std::uint32_t camera) {
  for (const std::uint32_t n : scene_node_order(scene, scene_index)) {
    const std::uint32_t c = scene.nodes[n].camera;
    if (c != scene_no_index && (camera == scene_no_index || c == camera)) return n;
  }
  return scene_no_index;
}

Aabb union_of(const Aabb& a, const Aabb& b) { return {glm::min(a.min, b.min), glm::max(a.max, b.max)}; }

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

}  // namespace

std::vector<std::uint32_t> scene_node_order(const Scene& scene, std::uint32_t scene_index) {
  FACET_CHECK(scene_index < scene.scenes.size(), "scene_node_order: not a scene");
  FACET_CHECK(scene.update_order.size() == scene.nodes.size(),
              "scene_node_order: the hierarchy is not linked (link_node_hierarchy)");
  const std::vector<std::uint32_t>& roots = scene.scenes[scene_index].nodes;
  std::vector<std::uint32_t> order;
  order.reserve(scene.nodes.size());
  std::vector<std::uint32_t> pending(roots.rbegin(), roots.rend());
  while (!pending.empty()) {
    const std::uint32_t n = pending.back();
    pending.pop_back();
    FACET_CHECK(n < scene.nodes.size(), "scene_node_order: a root is not a node (validate_scene)");
    order.push_back(n);
    const std::vector<std::uint32_t>& children = scene.nodes[n].children;
    pending.insert(pending.end(), children.rbegin(), children.rend());
  }
  return order;
}

std::uint32_t find_camera_node(const Scene& scene, std::uint32_t scene_index, std::uint32_t camera) {
  FACET_CHECK(camera != scene_no_index, "find_camera_node: no camera given (first_camera_node finds any)");
  return first_node_with_camera(scene, scene_index, camera);
}

std::uint32_t first_camera_node(const Scene& scene, std::uint32_t scene_index) {
  return first_node_with_camera(scene, scene_index, scene_no_index);
}

std::optional<Aabb> scene_world_bounds(const Scene& scene, std::uint32_t scene_index) {
  FACET_CHECK(!scene.world_transforms_dirty,
              "scene_world_bounds: world transforms are stale (update_world_transforms)");
  std::optional<Aabb> bounds;
  for (const std::uint32_t n : scene_node_order(scene, scene_index)) {
    const SceneNode& node = scene.nodes[n];
    if (node.mesh == scene_no_index) continue;
    for (const ScenePrimitive& primitive : scene.meshes[node.mesh].primitives) {
      if (primitive.data.vertex_count() == 0) continue;  // draws nothing; its bounds are a point at the origin
      if (node.skin != scene_no_index && primitive.data.joint_count > 0) {
        // Skinned: the mesh follows its joints, not its node (as the front end draws it).
        const SceneSkin& skin = scene.skins[node.skin];
        for (std::size_t j = 0; j < skin.joints.size(); ++j) {
          const Aabb box =
              transform_aabb(primitive.bounds, scene.nodes[skin.joints[j]].world * skin.inverse_bind_matrices[j]);
          bounds = bounds ? union_of(*bounds, box) : box;
        }
        continue;
      }
      const Aabb box = transform_aabb(primitive.bounds, node.world);
      bounds = bounds ? union_of(*bounds, box) : box;
    }
  }
  return bounds;
}

// The sphere fits a field of view of half angle a when the eye is r / sin(a) from
// its centre (the view's edge is then tangent to it). With t = tan(a),
// 1 / sin(a) = sqrt(1 + t^2) / t, so no arcsine or sine is needed. The tighter half
// angle is the vertical one, or the horizontal one (tan = aspect tan(yfov / 2))
// when the image is taller than wide: book 2.12.8's field of view and aspect ratio.
Result<CameraDesc> framing_camera(const Aabb& bounds, float aspect) {
  FACET_CHECK(aspect > 0.0f, "framing_camera: aspect must be positive");
  const glm::vec3 center = bounds.center();
  const glm::vec3 e = bounds.half_extent();
  float radius = std::sqrt(glm::dot(e, e));
  if (!finite(center) || !std::isfinite(radius))
    return make_error(ErrorCode::out_of_range, "framing camera: the scene's bounds are not finite or too large");
  if (radius == 0.0f) radius = 1.0f;

  const float tan_half_y = math::tan(0.5f * framing_yfov);
  const float t = std::min(tan_half_y, aspect * tan_half_y);
  const float distance = radius * std::sqrt(1.0f + t * t) / t;
  const float znear = distance - depth_margin * radius;
  const float zfar = distance + depth_margin * radius;
  if (!std::isfinite(zfar) || !(znear > 0.0f && znear < zfar))
    return make_error(ErrorCode::out_of_range, "framing camera: the scene is too large to frame in float");

  const glm::vec3 eye = center + distance * framing_direction;
  const glm::vec3 up(0.0f, 1.0f, 0.0f);
  if (!far_enough_for_float(center, distance) || !math::look_at_defined(eye, center, up))
    return make_error(ErrorCode::out_of_range,
                      "framing camera: the scene is too small for its distance from the origin to frame in float");
  CameraDesc camera;
  camera.view = math::look_at(eye, center, up);
  camera.projection = math::perspective(framing_yfov, aspect, znear, zfar);
  return camera;
}

}  // namespace facet

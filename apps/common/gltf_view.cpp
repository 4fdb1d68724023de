#include "apps/common/gltf_view.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>
#include <string>

#include "apps/common/scene_resources.h"
#include "runtime/math/trig.h"
#include "runtime/scene/camera.h"
#include "runtime/scene/scene_query.h"

namespace facet::apps {
namespace {

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// NaN-safe: a NaN intensity or channel lights nothing.
float unit_clamp(float value) { return value > 0.0f ? std::min(value, 1.0f) : 0.0f; }

// "the file has no cameras", "... 1 camera (0)", "... 3 cameras (0..2)".
std::string what_the_file_has(std::size_t count, const std::string& noun) {
  if (count == 0) return "the file has no " + noun + "s";
  if (count == 1) return "the file has 1 " + noun + " (0)";
  return "the file has " + std::to_string(count) + " " + noun + "s (0.." + std::to_string(count - 1) + ")";
}

Result<CameraDesc> camera_at_node(const Scene& scene, std::uint32_t node, float aspect) {
  const CameraDesc camera = scene_camera(scene, node, aspect);
  if (!finite(camera.view) || !finite(camera.projection))
    return make_error(ErrorCode::out_of_range, "camera " + std::to_string(scene.nodes[node].camera) + " on node " +
                                                   std::to_string(node) +
                                                   ": the node's transform gives no view (a zero scale?)");
  return camera;
}

Result<CameraDesc> framing(const Scene& scene, std::uint32_t scene_index, float aspect,
                           const std::optional<Aabb>& framed_bounds) {
  const std::optional<Aabb> bounds = framed_bounds ? framed_bounds : scene_world_bounds(scene, scene_index);
  return framing_camera(bounds ? *bounds : Aabb{{-1, -1, -1}, {1, 1, 1}}, aspect);
}

// The direction a directional or spot light travels in world space: its node's -Z. nullopt
// when the node's transform squashes that axis to nothing.
std::optional<glm::vec3> light_direction(const SceneNode& node) {
  const glm::vec3 d(node.world * glm::vec4(0, 0, -1, 0));
  const float length = std::sqrt(glm::dot(d, d));
  if (!(length > 0.0f) || !std::isfinite(length)) return std::nullopt;
  return d / length;
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

// A scene light as the backend takes it, or nullopt when its node gives it no
// usable place or (directional, spot) direction. Colour x intensity is clamped to
// [0, 1] for every type (see gltf_view.h); point and spot lights then fall off
// with distance in the backend.
std::optional<LightDesc> light_desc(const SceneLight& light, const SceneNode& node) {
  LightDesc out;
  const float strength = unit_clamp(light.intensity);
  out.color = glm::vec3(unit_clamp(light.color.r), unit_clamp(light.color.g), unit_clamp(light.color.b)) * strength;
  const std::optional<glm::vec3> direction = light_direction(node);
  if (direction) out.direction = *direction;
  switch (light.type) {
    case PunctualLightType::directional: out.type = LightType::directional; break;
    case PunctualLightType::point: out.type = LightType::point; break;
    case PunctualLightType::spot: out.type = LightType::spot; break;
  }
  if (out.type != LightType::point && !direction) return std::nullopt;
  if (out.type == LightType::directional) return out;
  out.position = glm::vec3(node.world[3]);
  if (!finite(out.position)) return std::nullopt;
  out.range = light.range;
  // facet's own cos, not libm's: the cone feeds pixels and must be the same bits everywhere.
  out.inner_cone_cos = math::cos(light.inner_cone_angle);
  out.outer_cone_cos = math::cos(light.outer_cone_angle);
  return out;
}

void add_headlight(LightSet& lights, const CameraDesc& camera) {
  // From the camera's upper left, behind it: travelling right, down and forward.
  const glm::vec3 travel_in_view(1.0f, -1.0f, -1.0f);
  const glm::vec3 world = glm::mat3(glm::inverse(camera.view)) * travel_in_view;
  add_light(lights, LightType::ambient, glm::vec3(headlight_ambient));
  const glm::vec3 direction = world / std::sqrt(glm::dot(world, world));
  add_light(lights, LightType::directional, glm::vec3(headlight_directional), direction);
}

}  // namespace

Result<std::uint32_t> choose_scene(const Scene& scene, std::optional<std::uint32_t> requested) {
  const std::uint32_t index = requested ? *requested : scene.default_scene;
  if (index < scene.scenes.size()) return index;
  if (scene.scenes.empty()) return make_error(ErrorCode::invalid_argument, "nothing to draw: the file has no scenes");
  const std::string what = requested ? "scene " : "the default scene ";
  return make_error(ErrorCode::invalid_argument, what + std::to_string(index) + " is not a scene: " +
                                                     what_the_file_has(scene.scenes.size(), "scene"));
}

Result<CameraDesc> choose_camera(const Scene& scene, std::uint32_t scene_index, std::optional<std::uint32_t> camera,
                                 float aspect, const std::optional<Aabb>& framed_bounds) {
  if (!camera) {
    const std::uint32_t node = first_camera_node(scene, scene_index);
    return node == scene_no_index ? framing(scene, scene_index, aspect, framed_bounds)
                                  : camera_at_node(scene, node, aspect);
  }
  if (*camera >= scene.cameras.size())
    return make_error(ErrorCode::invalid_argument, "camera " + std::to_string(*camera) + " is not a camera: " +
                                                       what_the_file_has(scene.cameras.size(), "camera"));
  const std::uint32_t node = find_camera_node(scene, scene_index, *camera);
  if (node == scene_no_index)
    return make_error(ErrorCode::invalid_argument,
                      "camera " + std::to_string(*camera) + " is on no node of scene " + std::to_string(scene_index));
  return camera_at_node(scene, node, aspect);
}

SceneLighting choose_lights(const Scene& scene, std::uint32_t scene_index, const CameraDesc& camera) {
  SceneLighting lighting;
  for (const std::uint32_t n : scene_node_order(scene, scene_index)) {
    const SceneNode& node = scene.nodes[n];
    if (node.light == scene_no_index) continue;
    const std::optional<LightDesc> light = light_desc(scene.lights[node.light], node);
    if (!light || lighting.lights.count == max_lights) {
      ++lighting.ignored;
      continue;
    }
    lighting.lights.lights[lighting.lights.count++] = *light;
  }
  if (lighting.lights.count == 0) {
    lighting.headlight = true;
    add_headlight(lighting.lights, camera);
  }
  return lighting;
}

Status GltfView::prepare(const Scene& scene, const GltfViewOptions& options, float aspect) {
  const Result<std::uint32_t> index = choose_scene(scene, options.scene);
  if (!index) return index.status();
  if (Status s = front_end_.upload(scene, *index); !s) return s;
  Result<SceneParticles> particles = SceneParticles::create(scene, *index);
  if (!particles) {
    front_end_.release();
    return particles.status();
  }
  particles_ = std::move(*particles);
  if (Status s = front_end_.upload_particles(particles_); !s) {
    front_end_.release();
    particles_ = SceneParticles{};
    return s;
  }
  const Result<CameraDesc> camera = choose_camera(scene, *index, options.camera, aspect, options.framed_bounds);
  if (!camera) {
    front_end_.release();
    return camera.status();
  }
  scene_index_ = *index;
  frame_ = FrameDesc{};
  frame_.clear.color_value = options.background;
  frame_.shading_override = options.shading;
  frame_.anti_aliasing = options.anti_aliasing;
  frame_.camera = *camera;
  lighting_ = choose_lights(scene, *index, *camera);
  frame_.lights = lighting_.lights;
  return {};
}

}  // namespace facet::apps

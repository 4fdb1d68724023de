// "tentacle": a skinned tube swaying on a chain of 12 joints, breathing through
// a morph target: skinning, morphing and keyframes built from code (book 6.1,
// 6.3) and drawn through the render front end, on any backend. The joints' sway
// is a ClipBuilder clip of cubic keys, the breath a weights track; frame f is
// the clip at f / 30 s, looped, so frame f looks the same everywhere.
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "apps/common/scene_resources.h"
#include "apps/common/scenes.h"
#include "runtime/animation/clip_builder.h"
#include "runtime/animation/pose.h"
#include "runtime/math/transform.h"
#include "runtime/math/trig.h"
#include "runtime/render/front_end.h"
#include "runtime/scene/hierarchy.h"

namespace facet::apps {
namespace {

constexpr std::uint32_t joints = 12;
constexpr std::uint32_t rings = 49, sides = 16;  // rings along the tube, vertices around
constexpr float segment = 0.25f;                 // between joints
constexpr float radius = 0.22f;
constexpr double period_seconds = 4.0;
constexpr std::uint32_t tentacle_frames_per_second = 30;

// The tube along +y from 0 to joints * segment, narrowing to the tip; each
// vertex follows the two joints around its height, blended linearly between
// them. The morph target swells the middle (a breath).
MeshData tube() {
  MeshData m;
  MorphTargetData swell;
  const float length = joints * segment;
  for (std::uint32_t r = 0; r < rings; ++r) {
    const float y = length * float(r) / float(rings - 1);
    const float taper = 1.0f - 0.7f * y / length;
    const float along = y / segment;
    const auto k = std::min(std::uint32_t(along), joints - 1);
    const float w = std::min(along - float(k), 1.0f);
    const float bulge = 0.35f * math::sin(pi * y / length);
    for (std::uint32_t s = 0; s <= sides; ++s) {
      const float a = 2 * pi * float(s % sides) / float(sides);
      const float c = math::cos(a), sn = math::sin(a);
      m.positions.insert(m.positions.end(), {radius * taper * c, y, radius * taper * sn});
      m.normals.insert(m.normals.end(), {c, 0.0f, sn});
      m.texcoords.insert(m.texcoords.end(), {float(s) / float(sides), float(r) / float(rings - 1)});
      const std::uint16_t next = std::uint16_t(std::min(k + 1, joints - 1));
      m.joints.insert(m.joints.end(), {std::uint16_t(k), next, 0, 0});
      m.weights.insert(m.weights.end(), {1.0f - w, w, 0.0f, 0.0f});
      swell.positions.insert(swell.positions.end(), {bulge * radius * c, 0.0f, bulge * radius * sn});
    }
  }
  for (std::uint32_t r = 0; r + 1 < rings; ++r)
    for (std::uint32_t s = 0; s < sides; ++s) {
      const auto a = std::uint16_t(r * (sides + 1) + s), b = std::uint16_t(a + sides + 1);
      m.indices16.insert(m.indices16.end(),
                         {a, b, std::uint16_t(a + 1), std::uint16_t(a + 1), b, std::uint16_t(b + 1)});
    }
  m.joint_count = joints;
  m.morph_targets.push_back(std::move(swell));
  return m;
}

// Node 0 carries the mesh and the skin; nodes 1..12 are the joint chain, each
// a segment above its parent.
Scene tentacle_scene() {
  Scene scene;
  ScenePrimitive primitive;
  primitive.data = tube();
  primitive.bounds = aabb_of_points(primitive.data.positions.data(), primitive.data.vertex_count());
  primitive.material = 0;
  scene.meshes.push_back({"tube", {primitive}, {0.0f}});
  SceneMaterial material;
  material.base_color = {0.85f, 0.35f, 0.12f, 1.0f};
  material.roughness = 0.45f;
  material.metallic = 0.0f;
  scene.materials.push_back(material);
  scene.nodes.resize(joints + 1);
  scene.nodes[0].mesh = 0;
  scene.nodes[0].skin = 0;
  scene.nodes[0].children = {1};
  SceneSkin skin;
  for (std::uint32_t j = 0; j < joints; ++j) {
    SceneNode& node = scene.nodes[j + 1];
    node.translation = {0, j == 0 ? 0.0f : segment, 0};
    if (j + 1 < joints) node.children = {j + 2};
    skin.joints.push_back(j + 1);
    skin.inverse_bind_matrices.push_back(glm::translate(glm::mat4(1.0f), glm::vec3(0, -segment * float(j), 0)));
  }
  scene.skins.push_back(skin);
  scene.scenes.push_back({"main", {0}});
  return scene;
}

// Each joint bends about z, a wave travelling up the chain; the swell rises and
// falls twice a period.
AnimationClip sway_clip() {
  ClipBuilder clip("sway");
  constexpr int keys = 9;
  for (std::uint32_t j = 0; j < joints; ++j) {
    std::vector<RotationKey> bend;
    for (int k = 0; k < keys; ++k) {
      const double t = period_seconds * k / (keys - 1);
      const float angle = 0.22f * math::sin(2 * pi * float(k) / float(keys - 1) - 0.55f * float(j));
      bend.push_back({t, glm::angleAxis(angle, glm::vec3(0, 0, 1))});
    }
    clip.rotation(j + 1, bend, Interpolation::cubic_spline);
  }
  const WeightsKey swell[] = {{0.0, {0.0f}}, {1.0, {1.0f}}, {2.0, {0.0f}}, {3.0, {1.0f}}, {4.0, {0.0f}}};
  clip.weights(0, swell, Interpolation::linear);
  return *clip.build();
}

class TentacleScene final : public DemoInstance {
 public:
  explicit TentacleScene(Backend& backend) : front_(backend) {}

  Status create() {
    scene_ = tentacle_scene();
    scene_.animations.push_back(sway_clip());
    if (Status s = link_node_hierarchy(scene_); !s) return s;
    update_world_transforms(scene_);
    return front_.upload(scene_, 0);
  }

  Status render(const RenderTarget& target, std::uint32_t frame) override {
    const Ticks period = ticks_from_seconds(period_seconds);
    const Ticks t = (Ticks(frame) * ticks_per_second / tentacle_frames_per_second) % period;
    apply_clip(scene_.animations[0], t, scene_);
    update_world_transforms(scene_);
    FrameDesc desc;
    desc.anti_aliasing = anti_aliasing;
    desc.clear.color_value = {20, 28, 40, 0xFF};
    desc.camera.view = math::look_at({0.5f, 1.6f, 4.7f}, {0, 1.45f, 0}, {0, 1, 0});
    desc.camera.projection = math::perspective(pi / 4, target_aspect(target), 0.1f, 20.0f);
    add_light(desc.lights, LightType::directional, {0.85f, 0.85f, 0.8f}, glm::normalize(glm::vec3(-0.6f, -0.5f, -1)));
    add_light(desc.lights, LightType::ambient, {0.18f, 0.2f, 0.25f});
    return front_.render(target, desc);
  }

 private:
  Scene scene_;
  RenderFrontEnd front_;
};

}  // namespace

Result<std::unique_ptr<DemoInstance>> load_tentacle_scene(Backend& backend) {
  return load_scene<TentacleScene>(backend);
}

}  // namespace facet::apps

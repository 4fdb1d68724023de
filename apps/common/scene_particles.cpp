// "particles" and "particles_<preset>": the particle presets (runtime/particles/
// presets.h) over a ground plane, drawn through the render front end with the
// scene's SceneParticles (book 7.5), on any backend. "particles" puts four of
// them side by side, fireworks behind and snow falling over them all;
// "particles_<preset>" is one preset alone, framed for it. The sparks come
// from a small box that a keyframed clip carries round a circle, the scene
// posed before every particle step as facet-render poses a glTF file's. Frame
// f is `start` + f / 30 s (start: the scene's, so that frame 0 shows the
// preset well); the particles step on from the last frame drawn, or replay
// from 0 for an earlier one, so frame f is the same picture whatever frames
// came before it.
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "apps/common/frame_sequence.h"
#include "apps/common/scene_resources.h"
#include "apps/common/scenes.h"
#include "runtime/animation/clip_builder.h"
#include "runtime/math/transform.h"
#include "runtime/math/trig.h"
#include "runtime/particles/presets.h"
#include "runtime/particles/scene_particles.h"
#include "runtime/render/front_end.h"
#include "runtime/scene/hierarchy.h"

namespace facet::apps {
namespace {

constexpr std::uint32_t particles_frames_per_second = 30;

struct Emitter {
  const char* preset;
  glm::vec3 position;
  float pedestal = 0.0f;  // half extent of a dark box under the emitter (its top at the emitter); 0: none
  // Carried round a circle of carry_radius about `position` by the clip, the
  // emitter's node drawing a small bright box of this half extent; 0: still.
  float carried = 0.0f;
  float delay = 0.0f;  // seconds added to the preset's burst times
};

constexpr float carry_radius = 0.55f;
constexpr double carry_period = 3.0;  // seconds a turn

struct ParticleDemo {
  double start_seconds;  // frame 0's time
  std::vector<Emitter> emitters;
  glm::vec3 eye, target;
  float fov;
};

constexpr float ground_half = 25.0f;

ParticleDemo demo_for(const std::string& preset) {
  if (preset == "fireworks") return {0.8, {{"fireworks", {0, 5.5f, 0}}}, {0, 2.0f, 9.0f}, {0, 3.5f, 0}, 0.9f};
  if (preset == "flame") return {2.0, {{"flame", {0, 0.5f, 0}, 0.25f}}, {0.4f, 1.2f, 3.0f}, {0, 0.95f, 0}, 0.7f};
  if (preset == "fountain") return {2.0, {{"fountain", {0, 0.2f, 0}, 0.1f}}, {0, 1.6f, 5.5f}, {0, 1.0f, 0}, 0.8f};
  if (preset == "smoke") return {4.0, {{"smoke", {0, 0.3f, 0}, 0.15f}}, {0.5f, 1.4f, 5.0f}, {0.8f, 1.5f, 0}, 0.8f};
  if (preset == "snow") return {5.0, {{"snow", {0, 3.5f, 0}}}, {0, 1.2f, 5.0f}, {0, 1.2f, 0}, 0.9f};
  if (preset == "sparks") return {2.0, {{"sparks", {0, 0.5f, 0}, 0, 0.05f}}, {0.5f, 1.5f, 6.0f}, {0, 1.1f, 0}, 0.8f};
  // "particles": four side by side, the fireworks behind them, snow over all.
  return {4.6,
          {{"fireworks", {0.5f, 5.2f, -5.0f}, 0, 0, 0.6f},
           {"flame", {-3.0f, 0.5f, 0}, 0.25f},
           {"fountain", {-1.2f, 0.2f, 0.3f}, 0.1f},
           {"smoke", {0.6f, 0.3f, -0.5f}, 0.15f},
           {"sparks", {2.6f, 0.5f, 0.4f}, 0, 0.05f},
           {"snow", {0, 4.0f, -1.0f}}},
          {0, 2.4f, 8.5f},
          {0, 1.6f, 0},
          0.85f};
}

MeshData ground(float half) {
  MeshData m;
  m.positions = {-half, 0, -half, -half, 0, half, half, 0, half, half, 0, -half};
  m.normals = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0};
  m.indices16 = {0, 1, 2, 0, 2, 3};
  return m;
}

SceneMaterial material(glm::vec4 color) { return plain_material(color, 0.9f); }

// The carried emitter's node goes round a circle in the XZ plane: cubic keys
// every 1/8 turn for a minute, then it holds.
AnimationClip carry_clip(std::uint32_t node, glm::vec3 centre) {
  std::vector<Vec3Key> keys;
  constexpr int per_turn = 8;
  const int turns = int(60.0 / carry_period);
  for (int k = 0; k <= per_turn * turns; ++k) {
    const float a = 2 * pi * float(k % per_turn) / float(per_turn);
    keys.push_back({carry_period * k / per_turn,
                    centre + glm::vec3(carry_radius * math::cos(a), 0.0f, carry_radius * math::sin(a))});
  }
  ClipBuilder clip("carry");
  clip.translation(node, keys, Interpolation::cubic_spline);
  return *clip.build();
}

Scene particle_scene(const ParticleDemo& demo) {
  Scene scene;
  scene.materials = {material({0.30f, 0.32f, 0.36f, 1.0f}), material({0.12f, 0.11f, 0.10f, 1.0f}),
                     material({0.9f, 0.75f, 0.3f, 1.0f})};
  const std::uint32_t ground_mesh = add_scene_mesh(scene, ground(ground_half), "ground", 0);
  scene.nodes.push_back({});
  scene.nodes[0].name = "ground";
  scene.nodes[0].mesh = ground_mesh;
  std::vector<std::uint32_t> roots = {0};
  for (const Emitter& e : demo.emitters) {
    if (e.pedestal > 0.0f) {
      // A box standing on the ground, its top at the emitter (a pedestal the
      // particles are born on): particles that fall behind it are hidden.
      const float half_height = e.position.y * 0.5f;
      MeshData box = cube(1.0f);
      for (std::size_t i = 0; i < box.positions.size(); i += 3) {
        box.positions[i] *= e.pedestal;
        box.positions[i + 1] *= half_height;
        box.positions[i + 2] *= e.pedestal;
      }
      SceneNode node;
      node.name = std::string(e.preset) + " pedestal";
      node.mesh = add_scene_mesh(scene, std::move(box), "pedestal", 1);
      node.translation = {e.position.x, half_height, e.position.z};
      roots.push_back(static_cast<std::uint32_t>(scene.nodes.size()));
      scene.nodes.push_back(node);
    }
    SceneNode node;
    node.name = e.preset;
    node.particle_emitter = static_cast<std::uint32_t>(scene.particle_emitters.size());
    node.translation = e.position;
    ParticleSystemDesc desc = *particle_preset(e.preset);
    for (Burst& burst : desc.emitter.bursts) burst.time += e.delay;
    scene.particle_emitters.push_back(desc);
    const auto index = static_cast<std::uint32_t>(scene.nodes.size());
    if (e.carried > 0.0f) {
      node.mesh = add_scene_mesh(scene, cube(e.carried), "carrier", 2);
      node.translation = e.position + glm::vec3(carry_radius, 0, 0);
      scene.animations.push_back(carry_clip(index, e.position));
    }
    roots.push_back(index);
    scene.nodes.push_back(node);
  }
  scene.scenes.push_back({"main", roots});
  return scene;
}

class ParticleScene final : public DemoInstance {
 public:
  ParticleScene(Backend& backend, std::string preset) : demo_(demo_for(preset)), front_(backend) {}

  Status create() {
    scene_ = particle_scene(demo_);
    if (Status s = link_node_hierarchy(scene_); !s) return s;
    update_world_transforms(scene_);
    if (Status s = front_.upload(scene_, 0); !s) return s;
    Result<SceneParticles> particles = SceneParticles::create(scene_, 0);
    if (!particles) return particles.status();
    particles_ = std::move(*particles);
    return front_.upload_particles(particles_);
  }

  Status render(const RenderTarget& target, std::uint32_t frame) override {
    const Ticks t =
        ticks_from_seconds(demo_.start_seconds) + Ticks(frame) * ticks_per_second / particles_frames_per_second;
    advance_particles(scene_, particles_, t, !scene_.animations.empty());
    FrameDesc desc;
    desc.anti_aliasing = anti_aliasing;
    desc.clear.color_value = {14, 18, 30, 0xFF};
    desc.camera.view = math::look_at(demo_.eye, demo_.target, {0, 1, 0});
    desc.camera.projection = math::perspective(demo_.fov, target_aspect(target), 0.1f, 60.0f);
    add_light(desc.lights, LightType::directional, {0.75f, 0.72f, 0.66f}, glm::normalize(glm::vec3(-0.5f, -1, -0.6f)));
    add_light(desc.lights, LightType::ambient, {0.22f, 0.24f, 0.3f});
    return front_.render(target, desc);
  }

  std::size_t particle_bytes() const override { return particles_.bytes() + front_.particle_bytes(); }

 private:
  ParticleDemo demo_;
  Scene scene_;
  SceneParticles particles_;
  RenderFrontEnd front_;  // last: it draws the scene and the particles until it goes
};

template <const char* preset>
Result<std::unique_ptr<DemoInstance>> load(Backend& backend) {
  auto scene = std::make_unique<ParticleScene>(backend, preset);
  if (Status status = scene->create(); !status) return status.error();
  return std::unique_ptr<DemoInstance>(std::move(scene));
}

constexpr char all[] = "particles", fireworks[] = "fireworks", flame[] = "flame", fountain[] = "fountain",
               smoke[] = "smoke", snow[] = "snow", sparks[] = "sparks";

}  // namespace

Result<std::unique_ptr<DemoInstance>> load_particles_scene(Backend& backend) { return load<all>(backend); }
Result<std::unique_ptr<DemoInstance>> load_fireworks_scene(Backend& backend) { return load<fireworks>(backend); }
Result<std::unique_ptr<DemoInstance>> load_flame_scene(Backend& backend) { return load<flame>(backend); }
Result<std::unique_ptr<DemoInstance>> load_fountain_scene(Backend& backend) { return load<fountain>(backend); }
Result<std::unique_ptr<DemoInstance>> load_smoke_scene(Backend& backend) { return load<smoke>(backend); }
Result<std::unique_ptr<DemoInstance>> load_snow_scene(Backend& backend) { return load<snow>(backend); }
Result<std::unique_ptr<DemoInstance>> load_sparks_scene(Backend& backend) { return load<sparks>(backend); }

}  // namespace facet::apps

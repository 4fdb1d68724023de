#include "apps/common/touch_scene.h"

#include <algorithm>

#include "apps/common/scene_resources.h"
#include "runtime/math/transform.h"
#include "runtime/math/trig.h"
#include "runtime/particles/presets.h"
#include "runtime/particles/scene_particles.h"
#include "runtime/render/front_end.h"
#include "runtime/scene/hierarchy.h"

namespace facet::apps {
namespace {

constexpr std::uint32_t cube_node = 1, sparks_node = 2;
constexpr float plane_half_width = 4.0f;  // the tap plane's half width at the origin, in the camera's view
constexpr float radians_per_pixel = 0.01f;
constexpr float spin_decay = 0.96f;  // a swipe's spin kept each 1/30 s

SceneMaterial touch_material(glm::vec4 color) { return plain_material(color, 0.8f); }

Scene make_touch_scene() {
  Scene scene;
  scene.materials = {touch_material({0.30f, 0.32f, 0.36f, 1.0f}), touch_material({0.85f, 0.35f, 0.25f, 1.0f})};
  MeshData ground = cube(1.0f);
  for (std::size_t i = 0; i < ground.positions.size(); i += 3) {
    ground.positions[i] *= 8.0f;
    ground.positions[i + 1] = ground.positions[i + 1] * 0.05f - 1.6f;
    ground.positions[i + 2] *= 8.0f;
  }
  scene.nodes.resize(3);
  scene.nodes[0].name = "ground";
  scene.nodes[0].mesh = add_scene_mesh(scene, std::move(ground), "ground", 0);
  scene.nodes[cube_node].name = "cube";
  scene.nodes[cube_node].mesh = add_scene_mesh(scene, cube(1.0f), "cube", 1);
  scene.nodes[sparks_node].name = "sparks";
  scene.nodes[sparks_node].particle_emitter = 0;
  scene.particle_emitters.push_back(*particle_preset("fireworks"));
  scene.scenes.push_back({"main", {0, cube_node, sparks_node}});
  return scene;
}

// A turn about a unit axis, with facet's own sin and cos (the same bits on every CPU).
glm::quat axis_turn(float angle, glm::vec3 axis) {
  const float s = math::sin(angle * 0.5f);
  return glm::quat(math::cos(angle * 0.5f), axis.x * s, axis.y * s, axis.z * s);
}

class Touch final : public TouchScene {
 public:
  explicit Touch(Backend& backend) : front_(backend) {}

  Status create() {
    scene_ = make_touch_scene();
    if (Status s = link_node_hierarchy(scene_); !s) return s;
    pose();
    if (Status s = front_.upload(scene_, 0); !s) return s;
    Result<SceneParticles> particles = SceneParticles::create(scene_, 0);
    if (!particles) return particles.status();
    particles_ = std::move(*particles);
    return front_.upload_particles(particles_);
  }

  void input(const loop::FrameInput& in, std::int32_t width, std::int32_t height) override {
    for (const input::Gesture& g : in.gestures) gesture(g, width, height);
  }

  void update(Ticks step) override {
    ticks_ += step;
    // The spin decays per 1/30 s step of the loop's time, whatever the frame rate.
    for (spin_ticks_ += step; spin_ticks_ >= ticks_per_second / 30; spin_ticks_ -= ticks_per_second / 30) {
      yaw_ += spin_;
      spin_ *= spin_decay;
    }
    pose();
    if (burst_start_) particles_.advance_to(scene_, ticks_ - *burst_start_);
  }

  Status render(const RenderTarget& target) override {
    FrameDesc desc;
    desc.clear.color_value = {14, 18, 30, 0xFF};
    desc.camera.view = math::look_at({0, 1.0f, 8.0f}, {0, 0, 0}, {0, 1, 0});
    desc.camera.projection = math::perspective(0.9f, target_aspect(target), 0.1f, 40.0f);
    add_light(desc.lights, LightType::directional, {0.75f, 0.72f, 0.66f}, glm::normalize(glm::vec3(-0.5f, -1, -0.6f)));
    add_light(desc.lights, LightType::ambient, {0.22f, 0.24f, 0.3f});
    return front_.render(target, desc);
  }

 private:
  void gesture(const input::Gesture& g, std::int32_t width, std::int32_t height) {
    const float px = 1.0f / float(input::touch_subpixels);
    switch (g.kind) {
      case input::GestureKind::drag:
        drag_yaw_ = float(g.dx) * px * radians_per_pixel;
        drag_pitch_ = float(g.dy) * px * radians_per_pixel;
        if (g.phase == input::GesturePhase::ended || g.phase == input::GesturePhase::cancelled) {
          yaw_ += drag_yaw_;
          pitch_ += drag_pitch_;
          drag_yaw_ = drag_pitch_ = 0.0f;
        }
        break;
      case input::GestureKind::swipe: {
        const float sign = g.direction == input::SwipeDirection::left ? -1.0f : 1.0f;
        if (g.direction == input::SwipeDirection::left || g.direction == input::SwipeDirection::right)
          spin_ = sign * std::min(float(g.speed), 3000.0f) * 0.00005f;
        break;
      }
      case input::GestureKind::pinch:
        pinch_ = float(g.scale) / float(input::scale_one);
        if (g.phase != input::GesturePhase::began && g.phase != input::GesturePhase::changed) {
          scale_ = std::clamp(scale_ * pinch_, 0.25f, 3.0f);
          pinch_ = 1.0f;
        }
        break;
      case input::GestureKind::tap: burst(g, width, height); break;
      case input::GestureKind::double_tap: yaw_ = pitch_ = spin_ = 0.0f, scale_ = 1.0f; break;
      default: break;
    }
  }

  // The sparks' node moves to the point tapped, and their system starts again.
  void burst(const input::Gesture& g, std::int32_t width, std::int32_t height) {
    const float u = float(g.x) / float(width * input::touch_subpixels) - 0.5f;
    const float v = 0.5f - float(g.y) / float(height * input::touch_subpixels);
    const float half_height = plane_half_width * float(height) / float(width);
    scene_.nodes[sparks_node].translation = {u * 2 * plane_half_width, v * 2 * half_height, 0.0f};
    scene_.world_transforms_dirty = true;
    particles_.reset();
    burst_start_ = ticks_;
  }

  void pose() {
    SceneNode& cube = scene_.nodes[cube_node];
    cube.rotation = axis_turn(yaw_ + drag_yaw_, {0, 1, 0}) * axis_turn(pitch_ + drag_pitch_, {1, 0, 0});
    const float s = std::clamp(scale_ * pinch_, 0.25f, 3.0f);
    cube.scale = {s, s, s};
    scene_.world_transforms_dirty = true;  // the nodes were moved by hand (hierarchy.h)
    update_world_transforms(scene_);
  }

  Scene scene_;
  SceneParticles particles_;
  Ticks ticks_ = 0, spin_ticks_ = 0;
  std::optional<Ticks> burst_start_;
  float yaw_ = 0.0f, pitch_ = 0.0f, drag_yaw_ = 0.0f, drag_pitch_ = 0.0f, spin_ = 0.0f;
  float scale_ = 1.0f, pinch_ = 1.0f;
  RenderFrontEnd front_;  // last: it draws the scene and the particles until it goes
};

}  // namespace

Result<std::unique_ptr<TouchScene>> load_touch_scene(Backend& backend) {
  auto scene = std::make_unique<Touch>(backend);
  if (Status s = scene->create(); !s) return s.error();
  return std::unique_ptr<TouchScene>(std::move(scene));
}

}  // namespace facet::apps

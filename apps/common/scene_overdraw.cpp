// "overdraw": eight large lit spheres in a row going away from the camera,
// drawn farthest first, so that each nearer one covers most of those behind:
// most pixels are drawn over several times, the depth test passing each time.
// A full or banded Z-buffer shades every layer; scanline mode (book 4.2.4)
// shades each visible pixel once. The row sways from side to side.
#include <cmath>

#include <glm/ext/matrix_transform.hpp>

#include "apps/common/scene_resources.h"
#include "apps/common/scenes.h"
#include "runtime/math/transform.h"

namespace facet::apps {
namespace {

constexpr std::uint32_t layers = 8;
constexpr std::uint32_t frames_per_sway = 120;

class OverdrawScene final : public DemoInstance {
 public:
  explicit OverdrawScene(Backend& backend) : resources_(backend) {}

  Status create() {
    Result<MeshHandle> m = resources_.add_mesh(icosphere(3), "overdraw sphere");
    if (!m) return m.status();
    mesh_ = *m;
    for (std::uint32_t i = 0; i < layers; ++i) {
      MaterialDesc material;
      const float t = float(i) / float(layers - 1);
      material.base_color = {0.25f + 0.7f * t, 0.45f, 0.95f - 0.7f * t, 1};
      material.label = "overdraw layer";
      Result<MaterialHandle> h = resources_.add_material(material);
      if (!h) return h.status();
      materials_[i] = *h;
    }
    return {};
  }

  Status render(const RenderTarget& target, std::uint32_t frame) override {
    FrameDesc desc;
    desc.anti_aliasing = anti_aliasing;
    desc.clear.color_value = {12, 14, 20, 0xFF};
    desc.camera.view = math::look_at({0, 0, 3}, {0, 0, 0}, {0, 1, 0});
    desc.camera.projection = math::perspective(pi / 3, target_aspect(target), 0.1f, 40.0f);
    add_light(desc.lights, LightType::directional, {0.8f, 0.8f, 0.8f}, glm::normalize(glm::vec3(-0.3f, -0.4f, -1)));
    add_light(desc.lights, LightType::ambient, {0.2f, 0.2f, 0.2f});
    if (Status s = resources_.backend().begin_frame(target, desc); !s) return s;
    const float sway = 0.35f * std::sin(turn_angle(frame, frames_per_sway));
    DrawDesc draw;
    draw.mesh = mesh_;
    for (std::uint32_t i = 0; i < layers; ++i) {  // farthest first
      const float back = float(layers - 1 - i);   // 0 for the nearest
      const glm::vec3 at = {-0.9f + 0.75f * back + sway * back, 0.35f - 0.3f * back, -1.6f * back};
      draw.material = materials_[i];
      draw.model = glm::scale(glm::translate(glm::mat4(1.0f), at), glm::vec3(1.0f + 0.42f * back));
      resources_.backend().draw(draw);
    }
    return resources_.backend().end_frame();
  }

 private:
  SceneResources resources_;
  MeshHandle mesh_;
  MaterialHandle materials_[layers];
};

}  // namespace

Result<std::unique_ptr<DemoInstance>> load_overdraw_scene(Backend& backend) {
  return load_scene<OverdrawScene>(backend);
}

}  // namespace facet::apps

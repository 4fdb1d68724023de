// "icosphere": the 320-triangle sphere of book fig. 4.15 (L2559) three times,
// turning about the vertical axis, under the same directional light: on the left
// lit with one colour per triangle (flat), in the middle per vertex (Gouraud)
// and on the right per pixel (Phong), the last two with the same Blinn-Phong
// highlight (book 4.4, 4.5), which the coarse mesh smears per vertex.
#include <glm/ext/matrix_transform.hpp>

#include "apps/common/scene_resources.h"
#include "apps/common/scenes.h"
#include "runtime/math/transform.h"

namespace facet::apps {
namespace {

constexpr std::uint32_t icosphere_frames_per_turn = 180;

class IcosphereScene final : public DemoInstance {
 public:
  explicit IcosphereScene(Backend& backend) : resources_(backend) {}

  Status create() {
    Result<MeshHandle> m = resources_.add_mesh(icosphere(2), "icosphere");
    if (!m) return m.status();
    mesh_ = *m;
    MaterialDesc material;
    material.base_color = {0.95f, 0.55f, 0.2f, 1};
    material.shading = Shading::flat;
    material.label = "icosphere flat";
    Result<MaterialHandle> flat = resources_.add_material(material);
    if (!flat) return flat.status();
    flat_ = *flat;
    material.base_color = {0.3f, 0.6f, 0.95f, 1};
    material.shading = Shading::gouraud;
    material.specular = {0.6f, 0.6f, 0.6f};
    material.shininess = 40.0f;
    material.label = "icosphere gouraud";
    Result<MaterialHandle> gouraud = resources_.add_material(material);
    if (!gouraud) return gouraud.status();
    gouraud_ = *gouraud;
    material.shading = Shading::phong;
    material.label = "icosphere phong";
    Result<MaterialHandle> phong = resources_.add_material(material);
    if (!phong) return phong.status();
    phong_ = *phong;
    return {};
  }

  Status render(const RenderTarget& target, std::uint32_t frame) override {
    FrameDesc desc;
    desc.anti_aliasing = anti_aliasing;
    desc.clear.color_value = {16, 20, 28, 0xFF};
    desc.camera.view = math::look_at({0, 0.8f, 4.8f}, {0, 0, 0}, {0, 1, 0});
    desc.camera.projection = math::perspective(pi / 3, target_aspect(target), 0.1f, 20.0f);
    add_light(desc.lights, LightType::directional, {0.85f, 0.85f, 0.85f}, glm::normalize(glm::vec3(-0.4f, -0.5f, -1)));
    add_light(desc.lights, LightType::ambient, {0.15f, 0.15f, 0.15f});
    if (Status s = resources_.backend().begin_frame(target, desc); !s) return s;

    const glm::mat4 spin = math::rotate(turn_angle(frame, icosphere_frames_per_turn), {0, 1, 0});
    DrawDesc draw;
    draw.mesh = mesh_;
    draw.material = flat_;
    draw.model = glm::translate(glm::mat4(1.0f), {-2.3f, 0, 0}) * spin;
    resources_.backend().draw(draw);
    draw.material = gouraud_;
    draw.model = spin;
    resources_.backend().draw(draw);
    draw.material = phong_;
    draw.model = glm::translate(glm::mat4(1.0f), {2.3f, 0, 0}) * spin;
    resources_.backend().draw(draw);
    return resources_.backend().end_frame();
  }

 private:
  SceneResources resources_;
  MeshHandle mesh_;
  MaterialHandle flat_, gouraud_, phong_;
};

}  // namespace

Result<std::unique_ptr<DemoInstance>> load_icosphere_scene(Backend& backend) {
  return load_scene<IcosphereScene>(backend);
}

}  // namespace facet::apps

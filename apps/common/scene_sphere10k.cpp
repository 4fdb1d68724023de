// "sphere10k": the SPHERE10K benchmark scene of the peer study (SOFT-PEERS.md §1),
// so facet's numbers compare with the other software rasterizers': the 51 x 100
// uv sphere, camera at the origin with glFrustum(-0.1, 0.1, -0.06, 0.06, 0.1, 10),
// model T(0, 0, -2.2) * RotY(2 pi f / 100), Gouraud lighting
// I = 0.15 + 0.85 max(0, N.L) with L = normalize(0.5, 0.7, 1.0) in view space,
// colour I * (1.0, 0.8, 0.6), no culling, cleared to RGB (32, 32, 48).
#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>

#include "apps/common/scene_resources.h"
#include "apps/common/scenes.h"
#include "runtime/math/transform.h"

namespace facet::apps {
namespace {

constexpr std::uint32_t sphere10k_frames_per_turn = 100;

class Sphere10kScene final : public SingleMeshScene {
 public:
  explicit Sphere10kScene(Backend& backend) : SingleMeshScene(backend) {}

  Status create() {
    MaterialDesc material;
    material.base_color = {1.0f, 0.8f, 0.6f, 1.0f};
    material.shading = Shading::gouraud;
    material.cull = CullMode::none;
    material.label = "sphere10k";
    return create_single(uv_sphere(51, 100), material, "sphere10k");
  }

  Status render(const RenderTarget& target, std::uint32_t frame) override {
    FrameDesc desc;
    desc.anti_aliasing = anti_aliasing;
    desc.clear.color_value = {32, 32, 48, 0xFF};
    // The benchmark's frustum at its 5:3 size; other aspects widen or narrow it
    // horizontally so the sphere stays round. widen is exactly 1 at 5:3.
    const Rect& v = target.viewport;
    const float width = static_cast<float>(v.empty() ? target.color.width : v.width);
    const float height = static_cast<float>(v.empty() ? target.color.height : v.height);
    const float widen = height > 0 ? (width * 3) / (height * 5) : 1.0f;
    desc.camera.projection = glm::frustum(-0.1f * widen, 0.1f * widen, -0.06f, 0.06f, 0.1f, 10.0f);
    // The camera's view is the identity, so view space is world space: the light
    // towards L travels along -L.
    add_light(desc.lights, LightType::directional, {0.85f, 0.85f, 0.85f}, -glm::normalize(glm::vec3(0.5f, 0.7f, 1.0f)));
    add_light(desc.lights, LightType::ambient, {0.15f, 0.15f, 0.15f});
    const glm::mat4 translate = glm::translate(glm::mat4(1.0f), {0, 0, -2.2f});
    return draw_single(target, desc, translate * math::rotate(turn_angle(frame, sphere10k_frames_per_turn), {0, 1, 0}));
  }
};

}  // namespace

Result<std::unique_ptr<DemoInstance>> load_sphere10k_scene(Backend& backend) {
  return load_scene<Sphere10kScene>(backend);
}

}  // namespace facet::apps

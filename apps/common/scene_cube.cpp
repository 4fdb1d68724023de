// "cube": a unit cube spinning about its vertical axis, tilted towards the camera
// so its top face shows; each face has its own colour, lit per vertex (Gouraud)
// by a directional light from the upper right and a little ambient light.
#include <array>

#include "apps/common/scene_resources.h"
#include "apps/common/scenes.h"
#include "runtime/math/transform.h"

namespace facet::apps {
namespace {

constexpr std::uint32_t cube_frames_per_turn = 120;

// Linear rgba per face, in the cube's face order +X, -X, +Y, -Y, +Z, -Z.
constexpr std::array<glm::vec4, 6> face_colors = {{
    {0.9f, 0.15f, 0.1f, 1},   // red
    {0.1f, 0.8f, 0.8f, 1},    // cyan
    {0.2f, 0.85f, 0.2f, 1},   // green
    {0.8f, 0.2f, 0.8f, 1},    // magenta
    {0.15f, 0.3f, 0.95f, 1},  // blue
    {0.95f, 0.85f, 0.1f, 1},  // yellow
}};

class CubeScene final : public SingleMeshScene {
 public:
  explicit CubeScene(Backend& backend) : SingleMeshScene(backend) {}

  Status create() {
    MeshData mesh = cube(0.5f);
    for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
      const glm::vec4& c = face_colors[v / 4];
      mesh.colors.insert(mesh.colors.end(), {c.r, c.g, c.b, c.a});
    }
    MaterialDesc material;
    material.shading = Shading::gouraud;
    material.label = "cube";
    return create_single(mesh, material, "cube");
  }

  Status render(const RenderTarget& target, std::uint32_t frame) override {
    FrameDesc desc;
    desc.anti_aliasing = anti_aliasing;
    desc.clear.color_value = {24, 24, 32, 0xFF};
    desc.camera.view = math::look_at({0, 0, 2.6f}, {0, 0, 0}, {0, 1, 0});
    desc.camera.projection = math::perspective(pi / 3, target_aspect(target), 0.1f, 10.0f);
    add_light(desc.lights, LightType::directional, {0.8f, 0.8f, 0.8f}, glm::normalize(glm::vec3(-0.5f, -0.6f, -1)));
    add_light(desc.lights, LightType::ambient, {0.2f, 0.2f, 0.2f});
    const float spin = turn_angle(frame, cube_frames_per_turn);
    return draw_single(target, desc, math::rotate(0.45f, {1, 0, 0}) * math::rotate(spin - 0.6f, {0, 1, 0}));
  }
};

}  // namespace

Result<std::unique_ptr<DemoInstance>> load_cube_scene(Backend& backend) { return load_scene<CubeScene>(backend); }

}  // namespace facet::apps

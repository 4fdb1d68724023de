// "fixture_f": a red capital F on a blue quad that fills the viewport, unlit and
// the same in every frame. The F is asymmetric left-right and top-bottom, so a
// mirrored or upside-down image is obvious, and red on blue shows a red/blue
// channel swap; black showing at the edges means the background quad did not
// cover the viewport. Drawn with identity camera matrices: positions are NDC.
#include <array>

#include "apps/common/scene_resources.h"
#include "apps/common/scenes.h"

namespace facet::apps {
namespace {

struct Quad {
  float x0, y0, x1, y1, z;
  glm::vec4 color;
};

constexpr glm::vec4 blue = {0, 0, 1, 1};
constexpr glm::vec4 red = {1, 0, 0, 1};
constexpr std::array<Quad, 4> quads = {{
    {-1.0f, -1.0f, 1.0f, 1.0f, 0.5f, blue},  // background, behind the F
    {-0.5f, -0.7f, -0.2f, 0.7f, 0.0f, red},  // stem
    {-0.2f, 0.4f, 0.5f, 0.7f, 0.0f, red},    // top arm, the longer
    {-0.2f, -0.1f, 0.25f, 0.2f, 0.0f, red},  // middle arm
}};

MeshData fixture_mesh() {
  MeshData mesh;
  for (const Quad& q : quads) {
    const auto base = static_cast<std::uint16_t>(mesh.vertex_count());
    const float corners[4][2] = {{q.x0, q.y0}, {q.x1, q.y0}, {q.x1, q.y1}, {q.x0, q.y1}};  // counter-clockwise
    for (const auto& c : corners) {
      mesh.positions.insert(mesh.positions.end(), {c[0], c[1], q.z});
      mesh.colors.insert(mesh.colors.end(), {q.color.r, q.color.g, q.color.b, q.color.a});
    }
    mesh.indices16.insert(mesh.indices16.end(), {base, std::uint16_t(base + 1), std::uint16_t(base + 2), base,
                                                 std::uint16_t(base + 2), std::uint16_t(base + 3)});
  }
  return mesh;
}

class FixtureFScene final : public SingleMeshScene {
 public:
  explicit FixtureFScene(Backend& backend) : SingleMeshScene(backend) {}

  Status create() {
    MaterialDesc material;
    material.unlit = true;
    material.label = "fixture_f";
    return create_single(fixture_mesh(), material, "fixture_f");
  }

  Status render(const RenderTarget& target, std::uint32_t /*frame*/) override {
    FrameDesc desc;
    desc.anti_aliasing = anti_aliasing;
    desc.clear.color_value = {0, 0, 0, 0xFF};
    return draw_single(target, desc);
  }
};

}  // namespace

Result<std::unique_ptr<DemoInstance>> load_fixture_f_scene(Backend& backend) {
  return load_scene<FixtureFScene>(backend);
}

}  // namespace facet::apps

// "triangles": 200 random triangles from a fixed seed, each vertex its own colour,
// unlit, interpenetrating in depth, so the depth test and colour interpolation
// decide every pixel; the whole set turns slowly about the view axis.
#include "apps/common/scene_resources.h"
#include "apps/common/scenes.h"
#include "runtime/math/transform.h"

namespace facet::apps {
namespace {

constexpr std::uint32_t triangle_count = 200;
constexpr std::uint64_t seed = 20240601;
constexpr std::uint32_t triangles_frames_per_turn = 360;

class TrianglesScene final : public SingleMeshScene {
 public:
  explicit TrianglesScene(Backend& backend) : SingleMeshScene(backend) {}

  Status create() {
    RandomTrianglesDesc shape;
    shape.center_min = {-1.1f, -0.8f, -0.8f};
    shape.center_max = {1.1f, 0.8f, 0.8f};
    shape.max_offset = 0.3f;
    MaterialDesc material;
    material.unlit = true;
    material.cull = CullMode::none;
    material.label = "triangles";
    return create_single(random_triangles(triangle_count, seed, shape), material, "triangles");
  }

  Status render(const RenderTarget& target, std::uint32_t frame) override {
    // Orthographic: one unit up from the centre is the top edge at every aspect.
    const float aspect = target_aspect(target);
    FrameDesc desc;
    desc.anti_aliasing = anti_aliasing;
    desc.clear.color_value = {0, 0, 0, 0xFF};
    desc.camera.projection = math::orthographic(-aspect, aspect, -1, 1, -2, 2);
    return draw_single(target, desc, math::rotate(turn_angle(frame, triangles_frames_per_turn), {0, 0, 1}));
  }
};

}  // namespace

Result<std::unique_ptr<DemoInstance>> load_triangles_scene(Backend& backend) {
  return load_scene<TrianglesScene>(backend);
}

}  // namespace facet::apps

// "procedural": a cube wearing a 128x128 marble texture generated at load time
// from Perlin noise (runtime/assets/procedural, book 4.7 and chapter 11), one
// whole texture per face, spinning like "cube" under a directional light from the
// upper right and a little ambient light, lit per vertex (Gouraud).
#include "apps/common/scene_resources.h"
#include "apps/common/scenes.h"
#include "runtime/assets/procedural/procedural_texture.h"
#include "runtime/math/transform.h"

namespace facet::apps {
namespace {

constexpr std::uint32_t procedural_frames_per_turn = 150;

ProceduralTextureDesc marble_desc() {
  ProceduralTextureDesc desc;
  desc.pattern = ProceduralPattern::marble;
  desc.width = 128;
  desc.height = 128;
  desc.seed = 2014;                    // the book's year: any seed gives a marble, this one the committed pictures
  desc.color0 = {38, 28, 46, 255};     // dark veins
  desc.color1 = {236, 228, 214, 255};  // cream stone
  desc.scale = 3;
  desc.distortion = 0.6f;
  desc.octaves = 5;
  desc.tileable = true;  // each face's edges meet their neighbours' without a cut line
  return desc;
}

// Owns the texture; declared before the scene's other resources so the material
// that samples it is destroyed first.
class OwnedTexture {
 public:
  explicit OwnedTexture(Backend& backend) : backend_(backend) {}
  ~OwnedTexture() {
    if (handle_) backend_.destroy_texture(handle_);
  }
  OwnedTexture(const OwnedTexture&) = delete;
  OwnedTexture& operator=(const OwnedTexture&) = delete;

  Status create(const TextureDesc& desc) {
    Result<TextureHandle> handle = backend_.create_texture(desc);
    if (!handle) return handle.status();
    handle_ = *handle;
    return {};
  }
  TextureHandle handle() const { return handle_; }

 private:
  Backend& backend_;
  TextureHandle handle_;
};

class ProceduralScene final : public DemoInstance {
 public:
  explicit ProceduralScene(Backend& backend) : texture_(backend), resources_(backend) {}

  Status create() {
    Result<ProceduralImage> marble = generate_procedural_texture(marble_desc());
    if (!marble) return marble.error();
    if (Status s = texture_.create(marble->desc("procedural marble")); !s) return s;  // the backend copies the texels
    Result<MeshHandle> mesh = resources_.add_mesh(cube(0.5f), "procedural cube");
    if (!mesh) return mesh.status();
    mesh_ = *mesh;
    MaterialDesc material;
    material.shading = Shading::gouraud;
    material.base_color_texture = texture_.handle();
    material.label = "procedural marble";
    Result<MaterialHandle> m = resources_.add_material(material);
    if (!m) return m.status();
    material_ = *m;
    return {};
  }

  Status render(const RenderTarget& target, std::uint32_t frame) override {
    FrameDesc desc;
    desc.anti_aliasing = anti_aliasing;
    desc.clear.color_value = {20, 22, 30, 0xFF};
    desc.camera.view = math::look_at({0, 0, 2.6f}, {0, 0, 0}, {0, 1, 0});
    desc.camera.projection = math::perspective(pi / 3, target_aspect(target), 0.1f, 10.0f);
    add_light(desc.lights, LightType::directional, {0.85f, 0.85f, 0.85f}, glm::normalize(glm::vec3(-0.5f, -0.6f, -1)));
    add_light(desc.lights, LightType::ambient, {0.25f, 0.25f, 0.25f});
    Backend& backend = resources_.backend();
    if (Status s = backend.begin_frame(target, desc); !s) return s;
    DrawDesc draw;
    draw.mesh = mesh_;
    draw.material = material_;
    draw.model =
        math::rotate(0.5f, {1, 0, 0}) * math::rotate(turn_angle(frame, procedural_frames_per_turn) - 0.7f, {0, 1, 0});
    backend.draw(draw);
    return backend.end_frame();
  }

 private:
  OwnedTexture texture_;
  SceneResources resources_;
  MeshHandle mesh_;
  MaterialHandle material_;
};

}  // namespace

Result<std::unique_ptr<DemoInstance>> load_procedural_scene(Backend& backend) {
  return load_scene<ProceduralScene>(backend);
}

}  // namespace facet::apps

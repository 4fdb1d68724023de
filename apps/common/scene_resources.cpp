#include "apps/common/scene_resources.h"

#include "runtime/core/check.h"
#include "runtime/scene/bounds.h"

namespace facet::apps {

// Materials first: they may sample the textures.
SceneResources::~SceneResources() {
  for (MaterialHandle material : materials_) backend_.destroy_material(material);
  for (TextureHandle texture : textures_) backend_.destroy_texture(texture);
  for (MeshHandle mesh : meshes_) backend_.destroy_mesh(mesh);
}

Result<MeshHandle> SceneResources::add_mesh(const MeshData& mesh, const char* label) {
  Result<MeshHandle> handle = backend_.create_mesh(mesh.desc(label));
  if (handle) meshes_.push_back(*handle);
  return handle;
}

Result<TextureHandle> SceneResources::add_texture(const TextureDesc& desc) {
  Result<TextureHandle> handle = backend_.create_texture(desc);
  if (handle) textures_.push_back(*handle);
  return handle;
}

Result<MaterialHandle> SceneResources::add_material(const MaterialDesc& desc) {
  Result<MaterialHandle> handle = backend_.create_material(desc);
  if (handle) materials_.push_back(*handle);
  return handle;
}

float target_aspect(const RenderTarget& target) {
  const Rect& v = target.viewport;
  const std::int32_t width = v.empty() ? target.color.width : v.width;
  const std::int32_t height = v.empty() ? target.color.height : v.height;
  // A target without a size is refused by begin_frame; any finite aspect will do here.
  return height > 0 ? static_cast<float>(width) / static_cast<float>(height) : 1.0f;
}

float turn_angle(std::uint32_t frame, std::uint32_t frames_per_turn) {
  return 2 * pi * static_cast<float>(frame % frames_per_turn) / static_cast<float>(frames_per_turn);
}

void add_light(LightSet& lights, LightType type, glm::vec3 color, glm::vec3 direction) {
  FACET_CHECK(lights.count < max_lights, "add_light: the light set is full");
  lights.lights[lights.count++] = LightDesc{type, color, direction};
}

Status SingleMeshScene::create_single(const MeshData& mesh, const MaterialDesc& material, const char* label) {
  Result<MeshHandle> m = resources_.add_mesh(mesh, label);
  if (!m) return m.status();
  mesh_ = *m;
  Result<MaterialHandle> mat = resources_.add_material(material);
  if (!mat) return mat.status();
  material_ = *mat;
  return {};
}

Status SingleMeshScene::draw_single(const RenderTarget& target, const FrameDesc& frame, const glm::mat4& model) {
  Backend& backend = resources_.backend();
  if (Status s = backend.begin_frame(target, frame); !s) return s;
  DrawDesc draw;
  draw.mesh = mesh_;
  draw.material = material_;
  draw.model = model;
  backend.draw(draw);
  return backend.end_frame();
}

SceneMaterial plain_material(glm::vec4 color, float roughness) {
  SceneMaterial m;
  m.base_color = color;
  m.metallic = 0.0f;
  m.roughness = roughness;
  return m;
}

std::uint32_t add_scene_mesh(Scene& scene, MeshData data, const char* name, std::uint32_t material) {
  ScenePrimitive primitive;
  primitive.data = std::move(data);
  primitive.bounds = aabb_of_points(primitive.data.positions.data(), primitive.data.vertex_count());
  primitive.material = material;
  scene.meshes.push_back({name, {std::move(primitive)}, {}});
  return static_cast<std::uint32_t>(scene.meshes.size() - 1);
}

}  // namespace facet::apps

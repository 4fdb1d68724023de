#include "runtime/render/front_end.h"

#include <algorithm>
#include <glm/common.hpp>
#include <glm/matrix.hpp>
#include <string>

#include "runtime/animation/skinning.h"
#include "runtime/assets/validate_scene.h"
#include "runtime/core/check.h"

namespace facet {
namespace {

const char* label_or_null(const std::string& name) { return name.empty() ? nullptr : name.c_str(); }

Error upload_error(const std::string& what, const Error& error) {
  return make_error(error.code, what + ": " + error.message);
}

// glTF metallic-roughness as the backends' Blinn-Phong model. facet has no
// environment light, so the PBR split (diffuse = base x (1 - metallic)) would
// paint every metal, glTF's default with metallicFactor 1, black but for a
// highlight; the diffuse colour stays the base colour instead. The highlight
// takes PBR's reflectance at normal incidence, F0 = mix(0.04, base, metallic),
// scaled by (1 - roughness)^2 so that rough surfaces (the default roughness 1
// included) get none and do not turn chalky; its sharpness follows the usual
// Blinn-Phong match of a microfacet lobe, shininess = 2 / alpha^2 - 2 with
// alpha = roughness^2, which the backend clamps to [1, 2048] (roughness below
// about 0.18 is as sharp as 2048).
void map_metallic_roughness(const SceneMaterial& material, MaterialDesc& desc) {
  const float metallic = std::clamp(material.metallic, 0.0f, 1.0f);
  const float roughness = std::clamp(material.roughness, 0.0f, 1.0f);
  const float smooth = (1.0f - roughness) * (1.0f - roughness);
  desc.specular = glm::mix(glm::vec3(0.04f), glm::vec3(material.base_color), metallic) * smooth;
  const float alpha = roughness * roughness;
  desc.shininess = alpha > 0.0f ? 2.0f / (alpha * alpha) - 2.0f : 2048.0f;
}

MaterialDesc material_desc(const SceneMaterial& material, TextureHandle base_color_texture) {
  MaterialDesc desc;
  desc.base_color = material.base_color;
  desc.unlit = material.unlit;
  desc.emissive = material.emissive;
  map_metallic_roughness(material, desc);
  desc.cull = material.double_sided ? CullMode::none : CullMode::back;
  desc.two_sided_lighting = material.double_sided;             // glTF: back faces lit with the normal reversed
  desc.depth_write = material.alpha_mode != AlphaMode::blend;  // blended surfaces do not hide what follows
  // glTF 3.9.4: MASK keeps a fragment when its alpha >= alphaCutoff, BLEND composes
  // it over what is behind ("over", straight alpha).
  if (material.alpha_mode == AlphaMode::mask) desc.alpha_cutoff = material.alpha_cutoff;
  if (material.alpha_mode == AlphaMode::blend) desc.blend = BlendMode::alpha;
  desc.base_color_texture = base_color_texture;
  desc.label = label_or_null(material.name);
  return desc;
}

bool draws_before(const auto& a, const auto& b) {
  if (a.blend != b.blend) return !a.blend;
  if (a.sort_key != b.sort_key) return a.sort_key < b.sort_key;
  return a.item < b.item;
}

}  // namespace

Status RenderFrontEnd::upload(const Scene& scene, std::uint32_t scene_index) {
  release();
  FACET_CHECK(scene.update_order.size() == scene.nodes.size(),
              "upload: the hierarchy is not linked (link_node_hierarchy)");
  if (scene_index >= scene.scenes.size())
    return make_error(ErrorCode::invalid_argument, "front end: scene " + std::to_string(scene_index) +
                                                       " is not one of the " + std::to_string(scene.scenes.size()) +
                                                       " scenes");
  if (Status s = validate_scene(scene); !s) return s;
  for (auto step :
       {&RenderFrontEnd::upload_textures, &RenderFrontEnd::upload_materials, &RenderFrontEnd::upload_meshes}) {
    if (Status s = (this->*step)(scene); !s) {
      release();
      return s;
    }
  }
  scene_ = &scene;
  collect_draw_items(scene, scene_index);
  queue_.reserve(items_.size());
  return {};
}

// One backend texture per scene texture, not per image: the wrap modes and
// filters belong to the texture's sampler, and two textures may share an image
// with different ones. Scene textures are base colour textures: sRGB.
Status RenderFrontEnd::upload_textures(const Scene& scene) {
  textures_.reserve(scene.textures.size());
  for (std::size_t i = 0; i < scene.textures.size(); ++i) {
    const SceneTexture& texture = scene.textures[i];
    const SceneImage& image = scene.images[texture.image];
    if (image.unsampled) {  // nothing samples it (validate_scene): no backend texture
      textures_.push_back(TextureHandle{});
      continue;
    }
    if (image.released)
      return make_error(ErrorCode::invalid_argument, "front end: texture " + std::to_string(i) + ": image " +
                                                         std::to_string(texture.image) +
                                                         "'s pixels were released after an earlier upload");
    TextureDesc desc;
    desc.pixels = image.pixels.data();
    desc.width = image.width;
    desc.height = image.height;
    desc.format = image.format;
    const SceneSampler sampler = texture.sampler != scene_no_index ? scene.samplers[texture.sampler] : SceneSampler{};
    desc.wrap_s = sampler.wrap_s;
    desc.wrap_t = sampler.wrap_t;
    desc.mag_filter = sampler.mag_filter;
    desc.min_filter = sampler.min_filter;
    desc.mipmap_filter = sampler.mipmap_filter;
    desc.label = label_or_null(image.name);
    Result<TextureHandle> handle = backend_.create_texture(desc);
    if (!handle) return upload_error("texture " + std::to_string(i), handle.error());
    textures_.push_back(*handle);
  }
  return {};
}

Status RenderFrontEnd::upload_materials(const Scene& scene) {
  Result<MaterialHandle> fallback = backend_.create_material(material_desc(SceneMaterial{}, {}));
  if (!fallback) return upload_error("default material", fallback.error());
  default_material_ = *fallback;
  materials_.reserve(scene.materials.size());
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const SceneMaterial& material = scene.materials[i];
    TextureHandle texture;
    if (material.base_color_texture != scene_no_index) texture = textures_[material.base_color_texture];
    Result<MaterialHandle> handle = backend_.create_material(material_desc(material, texture));
    if (!handle) return upload_error("material " + std::to_string(i), handle.error());
    materials_.push_back(*handle);
  }
  return {};
}

Status RenderFrontEnd::upload_meshes(const Scene& scene) {
  first_primitive_.reserve(scene.meshes.size());
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    first_primitive_.push_back(static_cast<std::uint32_t>(primitives_.size()));
    const SceneMesh& mesh = scene.meshes[m];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const std::string what = "mesh " + std::to_string(m) + " primitive " + std::to_string(p);
      std::vector<MorphTargetDesc> targets;
      Result<MeshHandle> handle = backend_.create_mesh(mesh.primitives[p].data.desc(what.c_str(), &targets));
      if (!handle) return upload_error(what, handle.error());
      primitives_.push_back(*handle);
    }
  }
  return {};
}

// Depth first from the roots, parents before children, children in their order.
void RenderFrontEnd::collect_draw_items(const Scene& scene, std::uint32_t scene_index) {
  const std::vector<std::uint32_t>& roots = scene.scenes[scene_index].nodes;
  std::vector<std::uint32_t> pending(roots.rbegin(), roots.rend());
  palettes_.clear();
  joint_matrices_.clear();
  while (!pending.empty()) {
    const std::uint32_t n = pending.back();
    pending.pop_back();
    const SceneNode& node = scene.nodes[n];
    if (node.mesh != scene_no_index) {
      const std::vector<ScenePrimitive>& primitives = scene.meshes[node.mesh].primitives;
      for (std::size_t p = 0; p < primitives.size(); ++p) {
        const ScenePrimitive& primitive = primitives[p];
        const bool has_material = primitive.material != scene_no_index;
        DrawItem item;
        item.node = n;
        item.scene_mesh = node.mesh;
        item.scene_primitive = static_cast<std::uint32_t>(p);
        item.mesh = primitives_[first_primitive_[node.mesh] + p];
        item.material = material(primitive.material);
        item.blend = has_material && scene.materials[primitive.material].alpha_mode == AlphaMode::blend;
        item.bounds = primitive.bounds;
        if (primitive.data.joint_count > 0) {
          item.palette = palette_for(scene, n, primitive.data.joint_count);
          item.joint_count = primitive.data.joint_count;
        }
        item.first_target = static_cast<std::uint32_t>(target_bounds_.size());
        item.targets = static_cast<std::uint32_t>(primitive.data.morph_targets.size());
        item.default_weights = &scene.meshes[node.mesh].weights;
        for (const MorphTargetData& target : primitive.data.morph_targets)
          target_bounds_.push_back(aabb_of_points(target.positions.data(), std::uint32_t(target.positions.size() / 3)));
        items_.push_back(item);
      }
    }
    pending.insert(pending.end(), node.children.rbegin(), node.children.rend());
  }
}

// The node's palette, shared by its primitives: its skin's joints, or (no skin)
// as many joints as the primitive indexes, all at the node.
std::uint32_t RenderFrontEnd::palette_for(const Scene& scene, std::uint32_t node, std::uint32_t joint_count) {
  for (std::uint32_t i = 0; i < palettes_.size(); ++i)
    if (palettes_[i].node == node && palettes_[i].count >= joint_count) return palettes_[i].first;
  Palette p;
  p.node = node;
  p.skin = scene.nodes[node].skin;
  p.count = p.skin != scene_no_index ? std::uint32_t(scene.skins[p.skin].joints.size()) : joint_count;
  p.first = static_cast<std::uint32_t>(joint_matrices_.size());
  joint_matrices_.resize(joint_matrices_.size() + p.count);
  palettes_.push_back(p);
  return p.first;
}

void RenderFrontEnd::update_palettes() {
  for (const Palette& p : palettes_) {
    glm::mat4* out = &joint_matrices_[p.first];
    if (p.skin != scene_no_index) compute_joint_matrices(*scene_, scene_->skins[p.skin], out);
    else std::fill(out, out + p.count, scene_->nodes[p.node].world);
  }
}

std::span<const float> RenderFrontEnd::morph_weights(const DrawItem& item) const {
  if (item.targets == 0) return {};
  const std::vector<float>& own = scene_->nodes[item.node].weights;
  const std::vector<float>& w = own.empty() ? *item.default_weights : own;
  return {w.data(), std::min<std::size_t>(w.size(), item.targets)};
}

// Bounds that hold the deformed primitive (see front_end.h), in world space.
Aabb RenderFrontEnd::world_bounds(const DrawItem& item) const {
  Aabb box = item.bounds;
  const std::span<const float> weights = morph_weights(item);
  for (std::size_t t = 0; t < weights.size(); ++t) {
    const Aabb& d = target_bounds_[item.first_target + t];
    const float w = weights[t];
    box.min += glm::min(w * d.min, w * d.max);
    box.max += glm::max(w * d.min, w * d.max);
  }
  if (item.palette != no_palette) return skinned_bounds(box, &joint_matrices_[item.palette], item.joint_count);
  return transform_aabb(box, scene_->nodes[item.node].world);
}

Status RenderFrontEnd::upload_particles(const SceneParticles& particles) {
  FACET_CHECK(scene_, "upload_particles: no scene uploaded");
  if (Status s = particles_.upload(backend_, particles, textures_); !s) return s;
  queue_.reserve(items_.size() + particles_.count());
  return {};
}

void RenderFrontEnd::release() {
  particles_.release(backend_);  // before the textures its materials may name
  for (const MeshHandle mesh : primitives_) backend_.destroy_mesh(mesh);
  for (const MaterialHandle m : materials_) backend_.destroy_material(m);  // before the textures they name
  if (default_material_) backend_.destroy_material(default_material_);
  for (const TextureHandle texture : textures_)
    if (texture) backend_.destroy_texture(texture);
  primitives_.clear();
  first_primitive_.clear();
  materials_.clear();
  default_material_ = {};
  textures_.clear();
  items_.clear();
  palettes_.clear();
  joint_matrices_.clear();
  target_bounds_.clear();
  queue_.clear();
  scene_ = nullptr;
  stats_ = {};
}

void RenderFrontEnd::queue_visible_draws(const CameraDesc& camera) {
  const Frustum frustum = frustum_from_matrix(camera.projection * camera.view);
  queue_.clear();
  for (std::uint32_t i = 0; i < items_.size(); ++i) {
    const DrawItem& item = items_[i];
    const Aabb bounds = world_bounds(item);
    if (outside_frustum(frustum, bounds)) {
      ++stats_.culled;
      continue;
    }
    float depth = -(camera.view * glm::vec4(bounds.center(), 1.0f)).z;
    if (depth != depth) depth = 0.0f;  // NaN bounds would break the ordering's strict weak order
    queue_.push_back({item.blend, item.blend ? -depth : depth, i});
  }
  const auto first_particle = static_cast<std::uint32_t>(items_.size());
  for (const ParticleDraws::Visible& v : particles_.visible())
    queue_.push_back({true, -v.depth, first_particle + v.system});
}

Status RenderFrontEnd::render(const RenderTarget& target, const FrameDesc& frame) {
  FACET_CHECK(scene_, "render: nothing uploaded");
  FACET_CHECK(!scene_->world_transforms_dirty, "render: world transforms are stale (update_world_transforms)");
  stats_ = {};
  stats_.candidates = static_cast<std::uint32_t>(items_.size());
  const Frustum frustum = frustum_from_matrix(frame.camera.projection * frame.camera.view);
  // Dynamic meshes are written outside the frame (backend.h, update_mesh).
  if (Status s = particles_.prepare(backend_, frame.camera.view, frustum); !s) return s;
  if (Status s = backend_.begin_frame(target, frame); !s) return s;
  update_palettes();
  queue_visible_draws(frame.camera);
  std::sort(queue_.begin(), queue_.end(), [](const QueuedDraw& a, const QueuedDraw& b) { return draws_before(a, b); });
  stats_.particle_systems_drawn = static_cast<std::uint32_t>(particles_.visible().size());
  stats_.particle_systems_culled = particles_.culled();
  for (const QueuedDraw& queued : queue_) {
    if (queued.item >= items_.size()) {
      backend_.draw(particles_.draw(queued.item - static_cast<std::uint32_t>(items_.size())));
      continue;
    }
    const DrawItem& item = items_[queued.item];
    DrawDesc draw;
    draw.mesh = item.mesh;
    draw.material = item.material;
    draw.model = scene_->nodes[item.node].world;
    if (item.palette != no_palette) {
      // Skinned: the joints place the vertices in the world (glTF ignores the
      // skinned node's transform); a mirroring first joint mirrors the mesh.
      draw.model = glm::mat4(1.0f);
      draw.joint_matrices = &joint_matrices_[item.palette];
      draw.mirrored = glm::determinant(glm::mat3(joint_matrices_[item.palette])) < 0.0f;
    } else {
      draw.mirrored = glm::determinant(glm::mat3(draw.model)) < 0.0f;
    }
    const std::span<const float> weights = morph_weights(item);
    draw.morph_weights = weights.empty() ? nullptr : weights.data();
    draw.morph_weight_count = static_cast<std::uint32_t>(weights.size());
    backend_.draw(draw);
  }
  stats_.drawn = static_cast<std::uint32_t>(queue_.size());
  return backend_.end_frame();
}

RenderFrontEnd::DrawSource RenderFrontEnd::draw_source(std::uint32_t k) const {
  if (k >= queue_.size() || queue_[k].item >= items_.size()) return {};
  const DrawItem& item = items_[queue_[k].item];
  return {item.node, item.scene_mesh, item.scene_primitive};
}

MeshHandle RenderFrontEnd::primitive_mesh(std::uint32_t mesh, std::uint32_t primitive) const {
  FACET_CHECK(mesh < first_primitive_.size(), "primitive_mesh: not an uploaded mesh");
  const std::uint32_t slot = first_primitive_[mesh] + primitive;
  const std::uint32_t end =
      mesh + 1 < first_primitive_.size() ? first_primitive_[mesh + 1] : static_cast<std::uint32_t>(primitives_.size());
  FACET_CHECK(slot < end, "primitive_mesh: not a primitive of the mesh");
  return primitives_[slot];
}

MaterialHandle RenderFrontEnd::material(std::uint32_t material) const {
  if (material == scene_no_index) return default_material_;
  FACET_CHECK(material < materials_.size(), "material: not an uploaded material");
  return materials_[material];
}

}  // namespace facet

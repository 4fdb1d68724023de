#include "runtime/render/particle_draws.h"

#include <string>

#include "runtime/particles/sprites.h"

namespace facet {
namespace {

MaterialDesc particle_material(const ParticleRenderDesc& render, TextureHandle texture, const char* label) {
  MaterialDesc m;
  m.unlit = true;
  m.blend = render.blend == ParticleBlend::additive ? BlendMode::additive : BlendMode::alpha;
  m.depth_test = true;
  m.depth_write = false;  // book 7.5: particles test depth, never hide each other
  m.cull = CullMode::none;
  m.base_color_texture = texture;
  m.label = label;
  return m;
}

PrimitiveTopology topology_of(ParticleRenderMode mode) {
  return mode == ParticleRenderMode::points ? PrimitiveTopology::points : PrimitiveTopology::triangles;
}

}  // namespace

Status ParticleDraws::upload(Backend& backend, const SceneParticles& particles,
                             std::span<const TextureHandle> textures) {
  release(backend);
  systems_.resize(particles.systems().size());
  for (std::size_t i = 0; i < systems_.size(); ++i) {
    systems_[i].system = &particles.systems()[i].system;
    if (Status s = upload_system(backend, systems_[i], textures); !s) {
      release(backend);
      return s;
    }
  }
  visible_.assign(systems_.size(), {});
  return {};
}

Status ParticleDraws::upload_system(Backend& backend, System& s, std::span<const TextureHandle> textures) {
  const ParticleSystemDesc& desc = s.system->desc();
  const char* label = desc.label ? desc.label : "particles";
  TextureHandle texture;
  if (desc.render.texture != 0xFFFFFFFFu) {
    if (desc.render.texture >= textures.size())
      return make_error(
          ErrorCode::invalid_argument,
          std::string(label) + ": render.texture " + std::to_string(desc.render.texture) + " is not a scene texture");
    texture = textures[desc.render.texture];
  } else if (desc.render.sprite == ParticleSprite::soft_dot) {
    if (!sprite_) {
      const std::vector<std::uint8_t> pixels = soft_dot_pixels();
      TextureDesc t;
      t.pixels = pixels.data();
      t.width = t.height = soft_dot_size;
      t.format = TextureFormat::la88;
      t.wrap_s = t.wrap_t = TextureWrapMode::clamp_to_edge;
      t.mag_filter = t.min_filter = TextureFilter::linear;
      t.color_space = TextureColorSpace::linear;
      t.label = "particle soft dot";
      Result<TextureHandle> made = backend.create_texture(t);
      if (!made) return made.error();
      sprite_ = *made;
    }
    texture = sprite_;
  }
  s.geometry.allocate(desc.capacity, desc.render.mode);
  MeshDesc mesh;
  mesh.vertex_count = s.geometry.vertex_capacity();
  mesh.colors = s.geometry.colors();
  mesh.texcoords = s.geometry.texcoords();
  mesh.positions = s.geometry.positions();
  mesh.indices16 = s.geometry.indices16().empty() ? nullptr : s.geometry.indices16().data();
  mesh.indices32 = s.geometry.indices32().empty() ? nullptr : s.geometry.indices32().data();
  mesh.index_count = static_cast<std::uint32_t>(s.geometry.indices16().size() + s.geometry.indices32().size());
  mesh.topology = topology_of(desc.render.mode);
  mesh.label = label;
  mesh.dynamic = true;
  Result<MeshHandle> made_mesh = backend.create_mesh(mesh);
  if (!made_mesh) return made_mesh.error();
  s.mesh = *made_mesh;
  Result<MaterialHandle> material = backend.create_material(particle_material(desc.render, texture, label));
  if (!material) return material.error();
  s.material = *material;
  return {};
}

void ParticleDraws::release(Backend& backend) {
  for (System& s : systems_) {
    if (s.mesh) backend.destroy_mesh(s.mesh);
    if (s.material) backend.destroy_material(s.material);
  }
  if (sprite_) backend.destroy_texture(sprite_);
  sprite_ = {};
  systems_.clear();
  visible_.clear();
  visible_count_ = 0;
  culled_ = 0;
}

Status ParticleDraws::prepare(Backend& backend, const glm::mat4& view, const Frustum& frustum) {
  visible_count_ = 0;
  culled_ = 0;
  for (std::uint32_t i = 0; i < systems_.size(); ++i) {
    System& s = systems_[i];
    s.index_count = 0;
    if (s.system->empty()) continue;
    const Aabb bounds = s.system->world_bounds();
    if (outside_frustum(frustum, bounds)) {
      ++culled_;
      continue;
    }
    const std::uint32_t vertices = s.geometry.build(*s.system, view);
    MeshUpdateDesc update;
    update.positions = s.geometry.positions();
    update.colors = s.geometry.colors();
    update.texcoords = s.geometry.texcoords();
    update.vertex_count = vertices;
    if (Status status = backend.update_mesh(s.mesh, update); !status) return status;
    s.index_count = s.geometry.index_count(vertices);
    float depth = -(view * glm::vec4(bounds.center(), 1.0f)).z;
    if (depth != depth) depth = 0.0f;
    visible_[visible_count_++] = {i, depth};
  }
  return {};
}

DrawDesc ParticleDraws::draw(std::uint32_t system) const {
  const System& s = systems_[system];
  DrawDesc d;
  d.mesh = s.mesh;
  d.material = s.material;
  d.index_count = s.index_count;  // quads are in world space: model stays the identity
  return d;
}

std::size_t ParticleDraws::bytes() const {
  std::size_t n = 0;
  for (const System& s : systems_) n += s.geometry.bytes();
  return n;
}

}  // namespace facet

#include "backends/null/null_backend.h"

namespace facet::null {

// Every check is the contract's (Backend, validate.cpp), so a front end tested
// here meets the refusals and FACET_CHECKs of the backends that draw.
NullBackend::NullBackend(const NullBackendDesc& desc)
    : meshes_(desc.max_meshes),
      textures_(desc.max_textures),
      materials_(desc.max_materials),
      max_recorded_draws_(desc.max_recorded_draws) {
  draws_.reserve(max_recorded_draws_);
}

Result<MeshHandle> NullBackend::do_create_mesh(const MeshDesc& desc) {
  MeshInfo info;
  static_cast<MeshFacts&>(info) = mesh_facts_of(desc);
  auto id = meshes_.insert(std::move(info));
  if (!id) return id.error();
  return MeshHandle{*id};
}

Status NullBackend::do_update_mesh(MeshHandle mesh, const MeshUpdateDesc& update) {
  MeshInfo* info = meshes_.get(mesh.id);
  ++info->updates;
  info->last_update_vertex_count = update.vertex_count;
  return {};
}

Result<TextureHandle> NullBackend::do_create_texture(const TextureDesc& desc) {
  TextureInfo info;
  static_cast<TextureFacts&>(info) = texture_facts_of(desc);
  auto id = textures_.insert(std::move(info));
  if (!id) return id.error();
  return TextureHandle{*id};
}

Status NullBackend::do_update_texture(TextureHandle texture, const TextureUpdateDesc&) {
  ++textures_.get(texture.id)->updates;
  return {};
}

Result<MaterialHandle> NullBackend::do_create_material(const MaterialDesc& desc) {
  auto id = materials_.insert(desc);
  if (!id) return id.error();
  return MaterialHandle{*id};
}

Status NullBackend::do_begin_frame(const RenderTarget& target, const FrameDesc& frame) {
  target_ = target;
  frame_ = frame;
  draws_.clear();
  stats_ = {};
  return {};
}

void NullBackend::do_draw(const DrawDesc& draw) {
  const MeshInfo& mesh = *meshes_.get(draw.mesh.id);
  ++stats_.draws;
  if (mesh.topology == PrimitiveTopology::triangles)
    stats_.triangles_submitted += resolved_index_count(draw, mesh.index_count) / 3;
  if (draws_.size() < max_recorded_draws_) draws_.push_back(draw);
}

Status NullBackend::do_end_frame() {
  ++frames_ended_;
  return {};
}

}  // namespace facet::null

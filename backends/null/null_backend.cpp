#include "backends/null/null_backend.h"

#include "runtime/backend/validate.h"
#include "runtime/core/check.h"

namespace facet {

NullBackend::NullBackend(const NullBackendDesc& desc)
    : meshes_(desc.max_meshes), textures_(desc.max_textures), materials_(desc.max_materials),
      max_recorded_draws_(desc.max_recorded_draws) {
  draws_.reserve(max_recorded_draws_);
}

Result<MeshHandle> NullBackend::create_mesh(const MeshDesc& desc) {
  if (Status s = validate_mesh_desc(desc); !s) return s.error();
  const bool indexed = desc.indices16 || desc.indices32;
  MeshInfo info;
  info.vertex_count = desc.vertex_count;
  info.index_count = indexed ? desc.index_count : desc.vertex_count;
  info.topology = desc.topology;
  info.joint_count = desc.joints ? desc.joint_count : 0;
  info.morph_targets = desc.morph_target_count;
  info.dynamic = desc.dynamic;
  if (desc.label) info.label = desc.label;
  auto id = meshes_.insert(std::move(info));
  if (!id) return id.error();
  return MeshHandle{*id};
}

void NullBackend::destroy_mesh(MeshHandle mesh) {
  FACET_CHECK(meshes_.erase(mesh.id), "destroy_mesh: not a live mesh handle");
}

// The same checks as the other backends, so that a front end tested here
// meets the same refusals and contract checks.
Status NullBackend::update_mesh(MeshHandle mesh, const MeshUpdateDesc& update) {
  FACET_CHECK(!in_frame_, "update_mesh: inside a frame (update between end_frame and begin_frame)");
  MeshInfo* info = meshes_.get(mesh.id);
  FACET_CHECK(info, "update_mesh: not a live mesh handle");
  const char* label = info->label.empty() ? nullptr : info->label.c_str();
  if (Status s = validate_mesh_update(update, label, info->dynamic, info->vertex_count); !s) return s;
  ++info->updates;
  info->last_update_vertex_count = update.vertex_count;
  return {};
}

Result<TextureHandle> NullBackend::create_texture(const TextureDesc& desc) {
  if (Status s = validate_texture_desc(desc); !s) return s.error();
  TextureDesc kept = desc;
  kept.pixels = nullptr;  // the caller's memory need not outlive the call
  auto id = textures_.insert(kept);
  if (!id) return id.error();
  return TextureHandle{*id};
}

void NullBackend::destroy_texture(TextureHandle texture) {
  FACET_CHECK(textures_.erase(texture.id), "destroy_texture: not a live texture handle");
}

Result<MaterialHandle> NullBackend::create_material(const MaterialDesc& desc) {
  if (desc.base_color_texture && !textures_.get(desc.base_color_texture.id))
    return make_error(ErrorCode::invalid_handle, "material: base_color_texture is not a live texture");
  auto id = materials_.insert(desc);
  if (!id) return id.error();
  return MaterialHandle{*id};
}

void NullBackend::destroy_material(MaterialHandle material) {
  FACET_CHECK(materials_.erase(material.id), "destroy_material: not a live material handle");
}

Status NullBackend::begin_frame(const RenderTarget& target, const FrameDesc& frame) {
  FACET_CHECK(!in_frame_, "begin_frame: the previous frame was not ended");
  if (Status s = validate_render_target(target); !s) return s;
  in_frame_ = true;
  target_ = target;
  frame_ = frame;
  draws_.clear();
  stats_ = {};
  return {};
}

void NullBackend::draw(const DrawDesc& draw) {
  FACET_CHECK(in_frame_, "draw: outside begin_frame/end_frame");
  const MeshInfo* mesh = meshes_.get(draw.mesh.id);
  FACET_CHECK(mesh, "draw: not a live mesh handle");
  FACET_CHECK(materials_.get(draw.material.id), "draw: not a live material handle");
  const std::uint32_t count = resolved_index_count(draw, mesh->index_count);
  FACET_CHECK(draw.first_index <= mesh->index_count && count <= mesh->index_count - draw.first_index,
              "draw: index range outside the mesh");
  FACET_CHECK(count % indices_per_primitive(mesh->topology) == 0, "draw: index count is not whole primitives");
  check_draw_deformation(draw, mesh->joint_count > 0, mesh->morph_targets);
  ++stats_.draws;
  if (mesh->topology == PrimitiveTopology::triangles) stats_.triangles_submitted += count / 3;
  if (draws_.size() < max_recorded_draws_) draws_.push_back(draw);
}

Status NullBackend::end_frame() {
  FACET_CHECK(in_frame_, "end_frame: no frame begun");
  in_frame_ = false;
  ++frames_ended_;
  return {};
}

}  // namespace facet

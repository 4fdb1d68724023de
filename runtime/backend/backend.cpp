// The Backend entry points: each runs the contract's checks (validate.h) once,
// then the backend's own do_* function.
#include "runtime/backend/backend.h"

#include "runtime/backend/validate.h"
#include "runtime/core/check.h"

namespace facet {

Result<MeshHandle> Backend::create_mesh(const MeshDesc& desc) {
  if (Status s = validate_mesh_desc(desc); !s) return s.error();
  return do_create_mesh(desc);
}

void Backend::destroy_mesh(MeshHandle mesh) {
  FACET_CHECK(find_mesh(mesh), "destroy_mesh: not a live mesh handle");
  do_destroy_mesh(mesh);
}

Status Backend::update_mesh(MeshHandle mesh, const MeshUpdateDesc& update) {
  FACET_CHECK(!in_frame_, "update_mesh: inside a frame (update between end_frame and begin_frame)");
  const MeshFacts* facts = find_mesh(mesh);
  FACET_CHECK(facts, "update_mesh: not a live mesh handle");
  if (Status s = validate_mesh_update(update, facts->label_or_null(), facts->dynamic, facts->vertex_count); !s)
    return s;
  return do_update_mesh(mesh, update);
}

Result<TextureHandle> Backend::create_texture(const TextureDesc& desc) {
  if (Status s = validate_texture_desc(desc); !s) return s.error();
  return do_create_texture(desc);
}

void Backend::destroy_texture(TextureHandle texture) {
  FACET_CHECK(has_texture(texture), "destroy_texture: not a live texture handle");
  do_destroy_texture(texture);
}

Status Backend::update_texture(TextureHandle texture, const TextureUpdateDesc& update) {
  FACET_CHECK(!in_frame_, "update_texture: inside a frame (update between end_frame and begin_frame)");
  const TextureFacts* facts = find_texture_facts(texture);
  FACET_CHECK(facts, "update_texture: not a live texture handle");
  if (Status s = validate_texture_update(update, *facts); !s) return s;
  return do_update_texture(texture, update);
}

Result<MaterialHandle> Backend::create_material(const MaterialDesc& desc) {
  if (Status s = validate_material_desc(desc); !s) return s.error();
  if (desc.base_color_texture && !has_texture(desc.base_color_texture))
    return make_error(ErrorCode::invalid_handle, "material: base_color_texture is not a live texture");
  return do_create_material(desc);
}

void Backend::destroy_material(MaterialHandle material) {
  FACET_CHECK(find_material(material), "destroy_material: not a live material handle");
  do_destroy_material(material);
}

Status Backend::check_target(const RenderTarget& target) const { return validate_render_target(target); }

Status Backend::begin_frame(const RenderTarget& target, const FrameDesc& frame) {
  FACET_CHECK(!in_frame_, "begin_frame: the previous frame was not ended");
  if (Status s = check_target(target); !s) return s;
  if (Status s = validate_frame_desc(frame); !s) return s;
  if (Status s = do_begin_frame(target, frame); !s) return s;
  in_frame_ = true;
  return {};
}

void Backend::draw(const DrawDesc& draw) {
  FACET_CHECK(in_frame_, "draw: outside begin_frame/end_frame");
  const MeshFacts* mesh = find_mesh(draw.mesh);
  FACET_CHECK(mesh, "draw: not a live mesh handle");
  const MaterialDesc* material = find_material(draw.material);
  FACET_CHECK(material, "draw: not a live material handle");
  check_draw(draw, *mesh, !material->base_color_texture || has_texture(material->base_color_texture));
  do_draw(draw);
}

Status Backend::end_frame() {
  FACET_CHECK(in_frame_, "end_frame: no frame begun");
  in_frame_ = false;
  return do_end_frame();
}

}  // namespace facet

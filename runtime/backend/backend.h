// The backend contract: the one interface between the render front end and every
// renderer (null, soft, gles2). Resources are described by plain structs whose
// zero value is valid (sokol style), uploaded once, and released explicitly. A frame
// is begin_frame(target, frame) ... draw(...) ... end_frame(). Backends see only
// these records, never the scene graph.
//
// Failures the caller cannot prevent (memory, a budget, an unusable target) come back
// as Status/Result. Using a destroyed handle or an index range outside its mesh is a
// caller's bug and goes to FACET_CHECK.
#pragma once

#include "runtime/backend/backend_types.h"
#include "runtime/core/error.h"

namespace facet {

struct MeshFacts;     // validate.h
struct TextureFacts;  // validate.h

// The entry points are not virtual: each runs the checks the contract makes of
// every call (validate.h), once and with one set of messages, then the
// backend's own do_* function. So every backend refuses a bad call with the
// same error code and message, or the same FACET_CHECK, and a backend cannot
// leave a check out. A backend implements the do_* functions and tells the
// checks what it holds (find_mesh, has_texture, find_texture_facts,
// find_material).
class Backend {
 public:
  virtual ~Backend() = default;
  virtual const char* name() const = 0;

  Result<MeshHandle> create_mesh(const MeshDesc& desc);
  void destroy_mesh(MeshHandle mesh);
  // Rewrites a dynamic mesh's vertices (MeshUpdateDesc), outside a frame only
  // (before begin_frame or after end_frame: a band-mode frame reads its meshes
  // at end_frame). invalid_argument, naming the mesh's label, for a mesh that is
  // not dynamic or a vertex_count over its capacity; nothing changes then.
  Status update_mesh(MeshHandle mesh, const MeshUpdateDesc& update);
  Result<TextureHandle> create_texture(const TextureDesc& desc);
  void destroy_texture(TextureHandle texture);
  // Rewrites a rectangle of a dynamic texture's texels in place (TextureUpdateDesc),
  // the handle and the texture's storage staying the same, outside a frame only
  // (as update_mesh). invalid_argument, naming the texture's label, for a texture
  // that is not dynamic or an update without pixels; out_of_range for a
  // rectangle outside the texture; nothing changes then.
  Status update_texture(TextureHandle texture, const TextureUpdateDesc& update);
  Result<MaterialHandle> create_material(const MaterialDesc& desc);
  void destroy_material(MaterialHandle material);

  Status begin_frame(const RenderTarget& target, const FrameDesc& frame);
  void draw(const DrawDesc& draw);
  Status end_frame();

  // Counters since the last begin_frame.
  virtual BackendStats stats() const = 0;

 protected:
  // Between a begin_frame that succeeded and its end_frame.
  bool in_frame() const { return in_frame_; }

 private:
  // What the checks read of the backend's live resources; null: not live.
  virtual const MeshFacts* find_mesh(MeshHandle mesh) const = 0;
  virtual bool has_texture(TextureHandle texture) const = 0;
  virtual const TextureFacts* find_texture_facts(TextureHandle texture) const = 0;
  virtual const MaterialDesc* find_material(MaterialHandle material) const = 0;
  // The target a frame may render to: validate_render_target's, unless the
  // backend renders elsewhere (the software backend's band modes).
  virtual Status check_target(const RenderTarget& target) const;

  // The backend's work on a call that passed the checks.
  virtual Result<MeshHandle> do_create_mesh(const MeshDesc& desc) = 0;
  virtual void do_destroy_mesh(MeshHandle mesh) = 0;
  virtual Status do_update_mesh(MeshHandle mesh, const MeshUpdateDesc& update) = 0;
  virtual Result<TextureHandle> do_create_texture(const TextureDesc& desc) = 0;
  virtual void do_destroy_texture(TextureHandle texture) = 0;
  virtual Status do_update_texture(TextureHandle texture, const TextureUpdateDesc& update) = 0;
  virtual Result<MaterialHandle> do_create_material(const MaterialDesc& desc) = 0;
  virtual void do_destroy_material(MaterialHandle material) = 0;
  virtual Status do_begin_frame(const RenderTarget& target, const FrameDesc& frame) = 0;
  virtual void do_draw(const DrawDesc& draw) = 0;
  virtual Status do_end_frame() = 0;

  bool in_frame_ = false;
};

}  // namespace facet

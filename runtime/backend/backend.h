// The backend contract: the one interface between the render front end and every
// renderer (null, soft, later gles2). Resources are described by plain structs whose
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

class Backend {
 public:
  virtual ~Backend() = default;
  virtual const char* name() const = 0;

  virtual Result<MeshHandle> create_mesh(const MeshDesc& desc) = 0;
  virtual void destroy_mesh(MeshHandle mesh) = 0;
  // Rewrites a dynamic mesh's vertices (MeshUpdateDesc), outside a frame only
  // (before begin_frame or after end_frame: a band-mode frame reads its meshes
  // at end_frame). invalid_argument, naming the mesh's label, for a mesh that is
  // not dynamic or a vertex_count over its capacity; nothing changes then.
  virtual Status update_mesh(MeshHandle mesh, const MeshUpdateDesc& update) = 0;
  virtual Result<TextureHandle> create_texture(const TextureDesc& desc) = 0;
  virtual void destroy_texture(TextureHandle texture) = 0;
  virtual Result<MaterialHandle> create_material(const MaterialDesc& desc) = 0;
  virtual void destroy_material(MaterialHandle material) = 0;

  virtual Status begin_frame(const RenderTarget& target, const FrameDesc& frame) = 0;
  virtual void draw(const DrawDesc& draw) = 0;
  virtual Status end_frame() = 0;

  // Counters since the last begin_frame.
  virtual BackendStats stats() const = 0;
};

}  // namespace facet

// Checks of what every backend is handed, which the Backend entry points
// (backend.cpp) run before a backend's own do_* function: all backends refuse
// the same call with the same error code and message, or the same FACET_CHECK.
#pragma once

#include <string>

#include "runtime/backend/backend_types.h"
#include "runtime/core/error.h"

namespace facet {

// What the checks of draw and update_mesh read of a live mesh: each backend
// keeps the one mesh_facts_of made at creation beside its own copy.
struct MeshFacts {
  std::uint32_t vertex_count = 0;  // a dynamic mesh's capacity
  std::uint32_t index_count = 0;   // its indices; a mesh without: its vertices
  PrimitiveTopology topology = PrimitiveTopology::triangles;
  std::uint32_t joint_count = 0;  // skinned: its joints; else 0
  std::uint32_t morph_target_count = 0;
  bool dynamic = false;
  bool labelled = false;  // MeshDesc::label was given (it may be "")
  std::string label;
  const char* label_or_null() const { return labelled ? label.c_str() : nullptr; }
};

// The facts of a mesh made from a descriptor validate_mesh_desc accepted.
MeshFacts mesh_facts_of(const MeshDesc& desc);

// What the checks of update_texture read of a live texture: each backend keeps
// the one texture_facts_of made at creation.
struct TextureFacts {
  std::uint32_t width = 0, height = 0;
  TextureFormat format = TextureFormat::rgba8;
  bool dynamic = false;
  bool labelled = false;  // TextureDesc::label was given (it may be "")
  std::string label;
  const char* label_or_null() const { return labelled ? label.c_str() : nullptr; }
};

// The facts of a texture made from a descriptor validate_texture_desc accepted.
TextureFacts texture_facts_of(const TextureDesc& desc);

// Positions present (a dynamic mesh may have none: all zero), a known
// topology, counts consistent (whole triangles or lines), every index below
// vertex_count; a dynamic mesh without normals, joints, weights or morph
// targets; then validate_mesh_deformation.
Status validate_mesh_desc(const MeshDesc& desc);
// An update_mesh of a mesh labelled `label` (null: none), `dynamic` or not, of
// `capacity` vertices: the mesh dynamic and update.vertex_count at most its
// capacity, else invalid_argument naming the mesh. Builds no string (allocates
// nothing) unless it refuses.
Status validate_mesh_update(const MeshUpdateDesc& update, const char* label, bool dynamic, std::uint32_t capacity);
// Joints and weights together, joint_count in 1..max_mesh_joints, every weight
// finite and >= 0 and not all 4 of a vertex 0, the joint of every non-zero
// weight below joint_count; at
// most max_morph_targets targets, every displacement finite.
Status validate_mesh_deformation(const MeshDesc& desc);
// FACET_CHECKs of a draw of a live mesh with a live material (texture_live:
// the material has no texture, or it is live): the index range inside the mesh,
// starting and ending on whole primitives; the texture live; joint matrices
// present when skinned, no more weights than targets.
void check_draw(const DrawDesc& draw, const MeshFacts& mesh, bool texture_live);
// A known anti-aliasing.
Status validate_frame_desc(const FrameDesc& frame);
// Pixels present, a size within the limits, a known format, wrap modes and
// filters; a dynamic texture without mipmaps.
Status validate_texture_desc(const TextureDesc& desc);
// An update_texture of a live texture: the texture dynamic, pixels present, a
// rectangle of positive size inside the texture, else invalid_argument (out_of_range
// for the rectangle) naming the texture. Builds no string (allocates nothing)
// unless it refuses.
Status validate_texture_update(const TextureUpdateDesc& update, const TextureFacts& texture);
// Known blend mode and shading; alpha cutoff, specular and shininess 0 or more
// (not NaN).
Status validate_material_desc(const MaterialDesc& desc);
// A surface with pixels, a known format, a stride that holds a row, a viewport
// of positive size within the limits of the rasterizer's coordinates.
Status validate_render_target(const RenderTarget& target);

// Indices per primitive: 3 for triangles, 2 for lines, 1 for points; 0 for a
// value that is no PrimitiveTopology.
std::uint32_t indices_per_primitive(PrimitiveTopology topology);

// The index count a draw covers once 0 ("to the end") is resolved.
std::uint32_t resolved_index_count(const DrawDesc& draw, std::uint32_t mesh_index_count);

// Largest viewport edge any backend accepts, in pixels: keeps snapped 28.4
// coordinates and edge functions inside their integer ranges (docs/RASTERIZER.md).
constexpr std::int32_t max_viewport_size = 8192;

}  // namespace facet

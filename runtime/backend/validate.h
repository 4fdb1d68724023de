// Checks every backend runs on what it is handed, so that all backends refuse the
// same descriptors with the same error ids and messages.
#pragma once

#include "runtime/backend/backend_types.h"
#include "runtime/core/error.h"

namespace facet {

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
// FACET_CHECKs of a draw of a mesh (skinned: it has joints; morph_targets: its
// count): joint matrices present when skinned, no more weights than targets.
void check_draw_deformation(const DrawDesc& draw, bool skinned, std::uint32_t morph_targets);
// Pixels present, a size within the limits, a known format, wrap modes and filters.
Status validate_texture_desc(const TextureDesc& desc);
// Known blend mode and shading; alpha cutoff, specular and shininess 0 or more
// (not NaN).
Status validate_material_desc(const MaterialDesc& desc);
// A surface with pixels, a known format, a stride that holds a row, a viewport
// of positive size within the limits of the rasterizer's coordinates.
Status validate_render_target(const RenderTarget& target);

// Indices per primitive: 3 for triangles, 2 for lines, 1 for points; 0 for a
// value that is no PrimitiveTopology.
std::uint32_t indices_per_primitive(PrimitiveTopology topology);

// Bytes a texel of the format takes in TextureDesc::pixels: 4 (rgba8), 2 (rgb565,
// la88), 1 (l8); 0 for a value that is no TextureFormat.
std::uint32_t texture_bytes_per_texel(TextureFormat format);

// The index count a draw covers once 0 ("to the end") is resolved.
std::uint32_t resolved_index_count(const DrawDesc& draw, std::uint32_t mesh_index_count);

// Largest viewport edge any backend accepts, in pixels: keeps snapped 28.4
// coordinates and edge functions inside their integer ranges (docs/RASTERIZER.md).
constexpr std::int32_t max_viewport_size = 8192;

}  // namespace facet

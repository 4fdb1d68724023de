// A mesh as GL ES 2.0 draws it: one interleaved vertex buffer and one index
// buffer, uploaded at creation. Without OES_element_index_uint, 32-bit indices
// are narrowed to 16 bits, or, where the mesh has more than 65536 vertices,
// split into batches of triangles (lines, points) whose vertices are copied
// into a range of at most 65536 of their own. Flat faces (and lit faces of
// meshes without normals) need each face's vertices to carry its face normal
// and first vertex: a de-indexed variant, made on first use (`flat`).
//
// Deformation (backend.h, MeshDesc). A skinned vertex carries its 4 joints and
// weights; a skinned mesh whose joints are more than a palette holds (the
// vertex uniforms left, palette_joints) is split the same way, into batches
// of whole primitives that each reference at most that many joints, their
// vertices copied with the joints renumbered into the batch's own palette
// (GpuMesh::palette). Morph targets' displacements are attributes of the
// vertex where the driver has attributes enough for them (MorphMode::gpu);
// otherwise they stay on the CPU, which morphs the positions and normals into
// a second vertex buffer made at creation (MorphMode::cpu) before the shader
// skins them.
//
// Dynamic meshes (MeshDesc::dynamic) always carry colours and texcoords, and
// their buffers are GL_DYNAMIC_DRAW: update_mesh rewrites the copy
// (write_update), sends the updated vertices (upload_vertices) and places the
// flat faces that use them again (refresh_flat).
#pragma once

#include <GLES2/gl2.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/backend/backend.h"
#include "runtime/backend/validate.h"
#include "runtime/core/error.h"

namespace facet::gles2 {

// Where each attribute is in an interleaved vertex, in floats; -1 where absent.
struct VertexLayout {
  std::int32_t position = 0, normal = -1, color = -1, texcoord = -1, light_position = -1;
  std::int32_t joints = -1, weights = -1;  // skinned: 4 joints (integers as floats), 4 weights
  std::int32_t morph = -1;                 // MorphMode::gpu: morph_slots displacements, 3 floats each
  std::int32_t morph_slots = 0;
  std::int32_t stride = 3;  // floats a vertex
};

// The flat variant's vertices: position, normal, colour, texcoord, light position.
constexpr VertexLayout flat_vertex_layout{
    .position = 0, .normal = 3, .color = 6, .texcoord = 10, .light_position = 12, .stride = 15};

enum class MorphMode : std::uint8_t {
  none = 0,  // no targets, or none displacing anything
  gpu,       // displacements are vertex attributes, weights uniforms
  cpu,       // morphed on the CPU into GpuMesh::morphed
};

// The morph targets as kept: which of positions and normals any target
// displaces (a target lacking one displaces it by 0), and where.
struct MorphData {
  std::uint32_t targets = 0;
  bool positions = false, normals = false;  // normals only where the mesh has normals
  MorphMode mode = MorphMode::none;
  std::uint32_t slots = 0;    // displacements a vertex: targets x (positions + normals)
  std::vector<float> deltas;  // cpu: per vertex, `slots` xyz displacements (morph_slot order)
};

// The CPU copy of a mesh, its vertices interleaved as `layout`: what is
// uploaded, kept to upload again after a context loss. (Not the asset side's
// MeshData, runtime/assets/primitives.h, which is a mesh built in code.)
struct InterleavedMesh {
  std::vector<float> vertices;  // interleaved, as `layout`
  VertexLayout layout;
  std::uint32_t vertex_count = 0;
  std::vector<std::uint32_t> indices;  // empty: vertices in order
  PrimitiveTopology topology = PrimitiveTopology::triangles;
  std::string label;
  std::uint32_t joint_count = 0;  // skinned: joints are the mesh's own indices, weight-0 ones 0
  MorphData morph;
  bool dynamic = false;  // MeshDesc::dynamic: colours and texcoords always in the layout
};

// A run of the mesh's index list drawn with one set of attribute pointers.
struct IndexBatch {
  std::uint32_t first = 0, count = 0;                  // in the mesh's index list
  std::uint32_t vertex_base = 0;                       // first vertex of the batch's range in the vertex buffer
  std::uint32_t index_offset_bytes = 0;                // where its indices start in the index buffer
  std::uint32_t palette_first = 0, palette_count = 0;  // skinned: its joints in GpuMesh::palette
};

struct GpuMesh {
  GLuint vertices = 0, indices = 0;
  GLuint morphed = 0;     // MorphMode::cpu: morphed positions (and normals), morphed_floats a vertex
  GLenum index_type = 0;  // GL_UNSIGNED_SHORT, GL_UNSIGNED_INT; 0: none (glDrawArrays)
  std::vector<IndexBatch> batches;
  // Skinned: the mesh joints of each batch's palette, batch after batch (all
  // the mesh's, in order, where it is not split for its joints).
  std::vector<std::uint16_t> palette;
  std::uint32_t palette_size = 0;  // the shader's palette: the largest batch's, rounded up
  bool joint_split = false;        // batches made for their joints
  // The mesh vertex each vertex of the buffer copies, where batches copied
  // them (kept for CPU morphing and dynamic meshes); empty: vertex i is mesh
  // vertex i.
  std::vector<std::uint32_t> source_vertices;
  std::uint32_t vertex_count = 0;  // in the buffer
  std::size_t bytes = 0;
};

struct UploadOptions {
  bool uint_indices = false;  // the driver takes 32-bit indices
  // Most joints a batch may reference (palette_joints); a skinned mesh with
  // more is split. A primitive references up to 12.
  std::uint32_t palette_joints = max_mesh_joints;
  bool dynamic = false;  // vertices rewritten by draws or updates (GL_DYNAMIC_DRAW)
};

struct Gles2Mesh {
  InterleavedMesh data;  // emptied after upload without keep_copies (kept where deformed)
  bool has_copy = true;
  MeshFacts facts;  // as described, what the contract's checks read (validate.h)
  bool has_normals = false;
  GpuMesh gpu;
  GpuMesh flat;  // de-indexed, made by upload_flat on first use
  bool flat_ready = false;
  // CPU work of deformed meshes, sized once (creation, first flat draw) so
  // that draws allocate nothing: morphed (MorphMode::cpu), the last weights
  // it holds; deformed (flat draws: every mesh vertex morphed and skinned,
  // position then normal) and the flat variant's vertices rewritten from it;
  // a dynamic mesh's flat variant's vertices, which its updates rewrite.
  std::vector<float> morphed;
  std::array<float, max_morph_targets> morphed_weights{};
  bool morphed_current = false;  // `morphed` holds morphed_weights' result, uploaded
  std::vector<float> deformed, flat_vertices;
  bool deformed_mesh() const { return data.joint_count > 0 || data.morph.mode != MorphMode::none; }
};

// A descriptor validate_mesh_desc accepted (Backend::create_mesh), interleaved;
// morph targets as attributes where they take at most `morph_attributes` (the
// driver's attributes from attribute_morph_first on), else kept for the CPU.
Result<InterleavedMesh> copy_mesh(const MeshDesc& desc, std::uint32_t morph_attributes);
// Uploads `data` in batches as needed (see above); with MorphMode::cpu also
// the buffer of morphed vertices.
Result<GpuMesh> upload_mesh(const InterleavedMesh& data, const UploadOptions& options);
// The flat variant: per index, its own vertex, with the primitive's first
// vertex's normal (triangles: the face normal), colour and position as the
// light position.
InterleavedMesh flat_variant(const InterleavedMesh& data);
// Rewrites the flat variant's positions, normals and light positions from
// xyz positions and normals (null: none) `stride` floats apart, indexed as
// the mesh's vertices: the flat faces of a deformed mesh.
void place_flat(const InterleavedMesh& data, const float* positions, const float* normals, std::size_t stride,
                float* flat_vertices);
// A dynamic mesh's update (validated) written into its copy: the first
// update.vertex_count vertices' given attributes.
void write_update(InterleavedMesh& data, const MeshUpdateDesc& update);
// The copy's first `vertices` vertices sent to the buffer bound as
// GL_ARRAY_BUFFER, gpu's vertex buffer: one glBufferSubData of the prefix, or
// where batches copied them (GpuMesh::source_vertices), one per run of
// consecutive mesh vertices. The bytes sent.
std::size_t upload_vertices(const InterleavedMesh& data, const GpuMesh& gpu, std::uint32_t vertices);
// Flat vertices [first, end) (of flat_vertex_layout); empty: first == end.
struct FlatRange {
  std::uint32_t first = 0, end = 0;
};
// Places again, from the copy, the flat variant's primitives that use any of
// the mesh's first `vertices` vertices (a dynamic mesh's update): the smallest
// range holding them.
FlatRange refresh_flat(const InterleavedMesh& data, std::uint32_t vertices, float* flat_vertices);
// Floats a vertex of GpuMesh::morphed: position, and normal where the mesh has normals.
std::uint32_t morphed_floats(const InterleavedMesh& data);
// Target t's displacement of mesh vertex v's position (normal), or null where
// no target displaces it.
const float* morph_delta(const InterleavedMesh& data, std::uint32_t v, std::uint32_t t, bool normal);
void release(GpuMesh& mesh);

}  // namespace facet::gles2

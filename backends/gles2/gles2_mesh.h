// A mesh as GL ES 2.0 draws it: one interleaved vertex buffer and one index
// buffer, uploaded at creation. Without OES_element_index_uint, 32-bit indices
// are narrowed to 16 bits, or, where the mesh has more than 65536 vertices,
// split into batches of triangles (lines, points) whose vertices are copied
// into a range of at most 65536 of their own. Flat faces (and lit faces of
// meshes without normals) need each face's vertices to carry its face normal
// and first vertex: a de-indexed variant, made on first use (`flat`).
#pragma once

#include <GLES2/gl2.h>

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/core/error.h"
#include "runtime/render/backend.h"

namespace facet::gles2 {

// Where each attribute is in an interleaved vertex, in floats; -1 where absent.
struct VertexLayout {
  std::int32_t position = 0, normal = -1, color = -1, texcoord = -1, light_position = -1;
  std::int32_t stride = 3;  // floats a vertex
};

// The flat variant's vertices: position, normal, colour, texcoord, light position.
constexpr VertexLayout flat_vertex_layout{0, 3, 6, 10, 12, 15};

// The CPU copy: what is uploaded, kept to upload again after a context loss.
struct MeshData {
  std::vector<float> vertices;  // interleaved, as `layout`
  VertexLayout layout;
  std::uint32_t vertex_count = 0;
  std::vector<std::uint32_t> indices;  // empty: vertices in order
  PrimitiveTopology topology = PrimitiveTopology::triangles;
  std::string label;
};

// A run of the mesh's index list drawn with one set of attribute pointers.
struct IndexBatch {
  std::uint32_t first = 0, count = 0;    // in the mesh's index list
  std::uint32_t vertex_base = 0;         // first vertex of the batch's range in the vertex buffer
  std::uint32_t index_offset_bytes = 0;  // where its indices start in the index buffer
};

struct GpuMesh {
  GLuint vertices = 0, indices = 0;
  GLenum index_type = 0;  // GL_UNSIGNED_SHORT, GL_UNSIGNED_INT; 0: none (glDrawArrays)
  std::vector<IndexBatch> batches;
  std::size_t bytes = 0;
};

struct Gles2Mesh {
  MeshData data;       // emptied after upload without keep_copies
  bool has_copy = true;
  std::uint32_t index_count = 0;  // of the mesh as described (vertex_count without indices)
  bool has_normals = false;
  GpuMesh gpu;
  GpuMesh flat;  // de-indexed, made by upload_flat on first use
  bool flat_ready = false;
};

// Validated (runtime/render/validate.h) and interleaved.
Result<MeshData> copy_mesh(const MeshDesc& desc);
// Uploads `data`; `uint_indices`: the driver takes 32-bit indices. Returns the
// batches split (1 where nothing was split).
Result<GpuMesh> upload_mesh(const MeshData& data, bool uint_indices);
// The flat variant: per index, its own vertex, with the primitive's first
// vertex's normal (triangles: the face normal), colour and position as the
// light position.
MeshData flat_variant(const MeshData& data);
void release(GpuMesh& mesh);

}  // namespace facet::gles2

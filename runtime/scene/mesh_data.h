// A mesh's vertex and index arrays as the scene owns them (ScenePrimitive),
// in the layout the backend contract's MeshDesc points into (desc()). The glTF
// loader and the procedural generators (runtime/assets/primitives.h) fill it;
// the render front end uploads it. Plain data: it lives in the scene layer so
// that the scene model holds meshes without depending on who makes them.
#pragma once

#include <cstdint>
#include <vector>

#include "runtime/backend/backend_types.h"

namespace facet {

// One morph target (glTF "Morph Targets"): displacements added to the base
// mesh, weighted by the draw's morph weights.
struct MorphTargetData {
  std::vector<float> positions;  // xyz per vertex, or empty (no displacement)
  std::vector<float> normals;    // xyz per vertex, or empty
};

struct MeshData {
  std::vector<float> positions;  // xyz per vertex
  std::vector<float> normals;    // xyz per vertex, or empty
  std::vector<float> colors;     // linear rgba per vertex, or empty
  std::vector<float> texcoords;  // uv per vertex, or empty
  // Skinning (MeshDesc::joints): 4 joint indices and 4 weights per vertex, or both empty.
  std::vector<std::uint16_t> joints;
  std::vector<float> weights;
  std::uint32_t joint_count = 0;  // joints index [0, joint_count): the skin's joints
  std::vector<MorphTargetData> morph_targets;
  // At most one of the two is filled; both empty: vertices 0, 1, 2, ... in order.
  std::vector<std::uint16_t> indices16;
  std::vector<std::uint32_t> indices32;
  PrimitiveTopology topology = PrimitiveTopology::triangles;

  std::uint32_t vertex_count() const { return static_cast<std::uint32_t>(positions.size() / 3); }
  // Indices a draw walks: the index count, or the vertex count when unindexed.
  std::uint32_t element_count() const;
  // Triangles of a triangle list; 0 for lines and points.
  std::uint32_t triangle_count() const { return topology == PrimitiveTopology::triangles ? element_count() / 3 : 0; }
  // Index k of the triangle list (k itself when unindexed).
  std::uint32_t index(std::uint32_t k) const;

  // A descriptor pointing into this data; valid while the MeshData lives unchanged.
  // `targets` receives one MorphTargetDesc per morph target (the descriptor points
  // into it); it may be null only when there are none.
  MeshDesc desc(const char* label = nullptr, std::vector<MorphTargetDesc>* targets = nullptr) const;
};

}  // namespace facet

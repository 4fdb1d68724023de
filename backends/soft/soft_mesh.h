// A mesh as the software backend keeps it: vertex attributes converted to
// facet::real once at upload, indices as given (16- or 32-bit), its topology, and
// for triangle lists one face normal per triangle for flat shading, computed in
// float at upload. A skinned or morphed mesh also keeps its joints and weights
// and its morph targets' displacements, which a draw deforms it by (deform.h).
// A dynamic mesh (MeshDesc::dynamic) always keeps colours and texcoords, so that
// update_soft_mesh rewrites them in place; its face normals and bounds come
// from its stored positions, at creation as after each update.
//
// The pipeline reads a mesh through a MeshView: the mesh's own arrays, or a
// deformed draw's positions and normals beside the mesh's other attributes
// and indices, which a deformed draw shares rather than copies.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "backends/soft/deform_math.h"
#include "runtime/backend/backend.h"
#include "runtime/backend/validate.h"
#include "runtime/core/error.h"
#include "runtime/math/real.h"

namespace facet::soft {

// A vertex's four skin influences (glTF JOINTS_0 / WEIGHTS_0). A weight of 0 is
// no influence, whatever its joint.
struct SkinVertex {
  std::array<std::uint16_t, 4> joints;
  std::array<SkinWeight, 4> weights;
};

// One morph target's displacements, each empty or one per vertex.
struct SoftMorphTarget {
  std::vector<rvec3> positions;
  std::vector<rvec3> normals;
};

// The arrays a draw reads. Null colours are white, null texcoords (0, 0), null
// normals none (lighting uses the face normal); null face normals (a deformed
// draw's) are computed per face from the positions (deform.h face_normal).
struct MeshView {
  const rvec3* positions = nullptr;
  const rvec3* normals = nullptr;
  const rvec4* colors = nullptr;
  const rvec2* texcoords = nullptr;
  const rvec3* face_normals = nullptr;
  const std::uint16_t* indices16 = nullptr;
  const std::uint32_t* indices32 = nullptr;  // used when the mesh came with 32-bit indices
  std::uint32_t vertices = 0;
  std::uint32_t index_count = 0;
  PrimitiveTopology topology = PrimitiveTopology::triangles;

  std::uint32_t vertex_count() const { return vertices; }
  std::uint32_t index(std::uint32_t i) const {
    if (indices32) return indices32[i];
    if (indices16) return indices16[i];
    return i;
  }
};

struct SoftMesh {
  std::vector<rvec3> positions;
  std::vector<rvec3> normals;    // empty: no normals, lighting uses the face normal
  std::vector<rvec4> colors;     // empty: white
  std::vector<rvec2> texcoords;  // empty: (0, 0)
  std::vector<std::uint16_t> indices16;
  std::vector<std::uint32_t> indices32;  // used when the mesh came with 32-bit indices
  std::vector<rvec3> face_normals;       // one per triangle, unit length; empty for lines and points
  std::uint32_t index_count = 0;
  PrimitiveTopology topology = PrimitiveTopology::triangles;
  glm::vec3 box_min{0.0f}, box_max{0.0f};  // object-space bounds of the positions, as given
  std::vector<SkinVertex> skin;            // one per vertex; empty: not skinned
  std::uint32_t joint_count = 0;           // the joint matrices a draw of a skinned mesh gives
  std::vector<SoftMorphTarget> morph_targets;
  bool dynamic = false;  // its vertices are rewritten by update_soft_mesh; vertex_count() is its capacity
  MeshFacts facts;       // what the contract's checks read (validate.h)

  std::uint32_t vertex_count() const { return std::uint32_t(positions.size()); }
  std::uint32_t index(std::uint32_t i) const {
    if (!indices32.empty()) return indices32[i];
    if (!indices16.empty()) return indices16[i];
    return i;
  }
  bool skinned() const { return !skin.empty(); }
  bool deformable() const { return skinned() || !morph_targets.empty(); }
  MeshView view() const;
  std::size_t bytes() const;
};

// Converts a validated descriptor. In the fixed-point build, a coordinate (or
// a morph target's position displacement) outside Q16.16's range, or a vertex
// whose skin weights sum to 2 or more, is refused (ErrorCode::out_of_range)
// rather than saturated.
Result<SoftMesh> make_soft_mesh(const MeshDesc& desc);

// A dynamic mesh's first update.vertex_count vertices rewritten in place, their
// face normals and the bounds made again; allocates nothing. The update was
// validated (validate_mesh_update). In the fixed-point build a coordinate
// outside Q16.16's range is refused (out_of_range) before anything changes.
Status update_soft_mesh(SoftMesh& mesh, const MeshUpdateDesc& update);

// A triangle's unit normal in float, zero when it is degenerate: the face
// normals of make_soft_mesh, and of a deformed draw in the float build.
glm::vec3 unit_face_normal(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2);

}  // namespace facet::soft

// A mesh as the software backend keeps it: vertex attributes converted to
// facet::real once at upload, indices as given (16- or 32-bit), its topology, and
// for triangle lists one face normal per triangle for flat shading, computed in
// float at upload.
#pragma once

#include <cstdint>
#include <vector>

#include "runtime/core/error.h"
#include "runtime/math/real.h"
#include "runtime/render/backend.h"

namespace facet::soft {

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

  std::uint32_t vertex_count() const { return std::uint32_t(positions.size()); }
  std::uint32_t index(std::uint32_t i) const {
    if (!indices32.empty()) return indices32[i];
    if (!indices16.empty()) return indices16[i];
    return i;
  }
  std::size_t bytes() const;
};

// Converts a validated descriptor. In the fixed-point build, a coordinate outside
// Q16.16's range is refused (ErrorCode::out_of_range) rather than saturated.
Result<SoftMesh> make_soft_mesh(const MeshDesc& desc);

}  // namespace facet::soft

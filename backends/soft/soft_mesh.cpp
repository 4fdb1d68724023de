#include "backends/soft/soft_mesh.h"

#include <cmath>
#include <string>

#include <glm/geometric.hpp>

namespace facet::soft {
namespace {

// Largest magnitude a Q16.16 coordinate can hold, with a margin for the w = 1
// added by the transform. Floats have no such limit.
constexpr float max_fixed_coordinate = 32767.0f;

Status check_range(const MeshDesc& desc) {
  if (!real_is_fixed) return {};
  for (std::uint32_t i = 0; i < desc.vertex_count * 3; ++i) {
    const float v = desc.positions[i];
    if (!(std::fabs(v) <= max_fixed_coordinate))
      return make_error(ErrorCode::out_of_range,
                        std::string("mesh") + (desc.label ? std::string(" '") + desc.label + "'" : std::string()) +
                            ": vertex " + std::to_string(i / 3) + " has coordinate " + std::to_string(v) +
                            ", outside the fixed-point build's range of +-32767 (scale the model down)");
  }
  return {};
}

glm::vec3 position_of(const MeshDesc& d, std::uint32_t v) {
  return {d.positions[3 * v], d.positions[3 * v + 1], d.positions[3 * v + 2]};
}

std::uint32_t index_of(const MeshDesc& d, std::uint32_t i) {
  if (d.indices32) return d.indices32[i];
  if (d.indices16) return d.indices16[i];
  return i;
}

// Float setup: the face normal of each triangle, unit length (zero for degenerate ones).
void compute_face_normals(const MeshDesc& d, std::uint32_t index_count, SoftMesh& m) {
  m.face_normals.reserve(index_count / 3);
  for (std::uint32_t t = 0; t + 2 < index_count; t += 3) {
    const glm::vec3 p0 = position_of(d, index_of(d, t));
    const glm::vec3 n = glm::cross(position_of(d, index_of(d, t + 1)) - p0, position_of(d, index_of(d, t + 2)) - p0);
    const float len = std::sqrt(glm::dot(n, n));
    m.face_normals.push_back(to_real(len > 0.0f ? n / len : glm::vec3(0.0f)));
  }
}

}  // namespace

std::size_t SoftMesh::bytes() const {
  return positions.size() * sizeof(rvec3) + normals.size() * sizeof(rvec3) + colors.size() * sizeof(rvec4) +
         texcoords.size() * sizeof(rvec2) + indices16.size() * 2 + indices32.size() * 4 +
         face_normals.size() * sizeof(rvec3);
}

Result<SoftMesh> make_soft_mesh(const MeshDesc& d) {
  if (Status s = check_range(d); !s) return s.error();
  SoftMesh m;
  const std::uint32_t n = d.vertex_count;
  m.positions.reserve(n);
  for (std::uint32_t v = 0; v < n; ++v) m.positions.push_back(to_real(position_of(d, v)));
  for (std::uint32_t v = 0; v < n; ++v) {
    m.box_min = v ? glm::min(m.box_min, position_of(d, v)) : position_of(d, v);
    m.box_max = v ? glm::max(m.box_max, position_of(d, v)) : position_of(d, v);
  }
  if (d.normals)
    for (std::uint32_t v = 0; v < n; ++v)
      m.normals.push_back(to_real(glm::vec3(d.normals[3 * v], d.normals[3 * v + 1], d.normals[3 * v + 2])));
  if (d.colors)
    for (std::uint32_t v = 0; v < n; ++v)
      m.colors.push_back(
          to_real(glm::vec4(d.colors[4 * v], d.colors[4 * v + 1], d.colors[4 * v + 2], d.colors[4 * v + 3])));
  if (d.texcoords)
    for (std::uint32_t v = 0; v < n; ++v) m.texcoords.push_back(to_real(glm::vec2(d.texcoords[2 * v], d.texcoords[2 * v + 1])));
  if (d.indices16) m.indices16.assign(d.indices16, d.indices16 + d.index_count);
  if (d.indices32) m.indices32.assign(d.indices32, d.indices32 + d.index_count);
  m.index_count = (d.indices16 || d.indices32) ? d.index_count : n;
  m.topology = d.topology;
  if (d.topology == PrimitiveTopology::triangles) compute_face_normals(d, m.index_count, m);
  return m;
}

}  // namespace facet::soft

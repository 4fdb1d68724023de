#include "backends/soft/soft_mesh.h"

#include <cmath>
#include <string>

#include <glm/geometric.hpp>

namespace facet::soft {
namespace {

// Largest magnitude a Q16.16 coordinate can hold, with a margin for the w = 1
// added by the transform. Floats have no such limit.
constexpr float max_fixed_coordinate = 32767.0f;

std::string mesh_name(const MeshDesc& desc) {
  return std::string("mesh") + (desc.label ? std::string(" '") + desc.label + "'" : std::string());
}

Status check_coordinates(const MeshDesc& desc, const float* values, const std::string& what) {
  for (std::uint32_t i = 0; i < desc.vertex_count * 3; ++i) {
    const float v = values[i];
    if (!(std::fabs(v) <= max_fixed_coordinate))
      return make_error(ErrorCode::out_of_range,
                        mesh_name(desc) + ": " + what + "vertex " + std::to_string(i / 3) + " has coordinate " +
                            std::to_string(v) +
                            ", outside the fixed-point build's range of +-32767 (scale the model down)");
  }
  return {};
}

// The fixed-point build's limits (deform_math.h): coordinates and morph
// displacements within Q16.16, a vertex's skin weights summing below 2.
Status check_range(const MeshDesc& desc) {
  if (!real_is_fixed) return {};
  if (Status s = check_coordinates(desc, desc.positions, ""); !s) return s;
  for (std::uint32_t t = 0; t < desc.morph_target_count; ++t) {
    const float* displaced = desc.morph_targets[t].positions;
    if (!displaced) continue;
    if (Status s = check_coordinates(desc, displaced, "morph target " + std::to_string(t) + ": "); !s) return s;
  }
  for (std::uint32_t v = 0; desc.weights && v < desc.vertex_count; ++v)
    if (!skin_weights_fit(desc.weights + 4 * v))
      return make_error(ErrorCode::out_of_range, mesh_name(desc) + ": the weights of vertex " + std::to_string(v) +
                                                     " sum to 2 or more, outside the fixed-point build's range [0, 2)");
  return {};
}

glm::vec3 vec3_at(const float* values, std::uint32_t v) {
  return {values[3 * v], values[3 * v + 1], values[3 * v + 2]};
}

glm::vec3 position_of(const MeshDesc& d, std::uint32_t v) { return vec3_at(d.positions, v); }

std::uint32_t index_of(const MeshDesc& d, std::uint32_t i) {
  if (d.indices32) return d.indices32[i];
  if (d.indices16) return d.indices16[i];
  return i;
}

// Float setup: the face normal of each triangle, unit length (zero for degenerate ones).
void compute_face_normals(const MeshDesc& d, std::uint32_t index_count, SoftMesh& m) {
  m.face_normals.reserve(index_count / 3);
  for (std::uint32_t t = 0; t + 2 < index_count; t += 3)
    m.face_normals.push_back(to_real(unit_face_normal(
        position_of(d, index_of(d, t)), position_of(d, index_of(d, t + 1)), position_of(d, index_of(d, t + 2)))));
}

std::vector<rvec3> converted(const float* values, std::uint32_t n) {
  std::vector<rvec3> out;
  if (!values) return out;
  out.reserve(n);
  for (std::uint32_t v = 0; v < n; ++v) out.push_back(to_real(vec3_at(values, v)));
  return out;
}

void convert_deformation(const MeshDesc& d, SoftMesh& m) {
  if (d.joints) {
    m.skin.resize(d.vertex_count);
    for (std::uint32_t v = 0; v < d.vertex_count; ++v)
      for (int i = 0; i < 4; ++i) {
        m.skin[v].joints[i] = d.joints[4 * v + i];
        m.skin[v].weights[i] = to_skin_weight(d.weights[4 * v + i]);
      }
    m.joint_count = d.joint_count;
  }
  m.morph_targets.resize(d.morph_target_count);
  for (std::uint32_t t = 0; t < d.morph_target_count; ++t) {
    m.morph_targets[t].positions = converted(d.morph_targets[t].positions, d.vertex_count);
    m.morph_targets[t].normals = converted(d.morph_targets[t].normals, d.vertex_count);
  }
}

}  // namespace

glm::vec3 unit_face_normal(const glm::vec3& p0, const glm::vec3& p1, const glm::vec3& p2) {
  const glm::vec3 n = glm::cross(p1 - p0, p2 - p0);
  const float len = std::sqrt(glm::dot(n, n));
  return len > 0.0f ? n / len : glm::vec3(0.0f);
}

MeshView SoftMesh::view() const {
  MeshView v;
  v.positions = positions.data();
  v.normals = normals.empty() ? nullptr : normals.data();
  v.colors = colors.empty() ? nullptr : colors.data();
  v.texcoords = texcoords.empty() ? nullptr : texcoords.data();
  v.face_normals = face_normals.empty() ? nullptr : face_normals.data();
  v.indices16 = indices16.empty() ? nullptr : indices16.data();
  v.indices32 = indices32.empty() ? nullptr : indices32.data();
  v.vertices = vertex_count();
  v.index_count = index_count;
  v.topology = topology;
  return v;
}

std::size_t SoftMesh::bytes() const {
  std::size_t morph = 0;
  for (const SoftMorphTarget& t : morph_targets) morph += (t.positions.size() + t.normals.size()) * sizeof(rvec3);
  return positions.size() * sizeof(rvec3) + normals.size() * sizeof(rvec3) + colors.size() * sizeof(rvec4) +
         texcoords.size() * sizeof(rvec2) + indices16.size() * 2 + indices32.size() * 4 +
         face_normals.size() * sizeof(rvec3) + skin.size() * sizeof(SkinVertex) + morph;
}

Result<SoftMesh> make_soft_mesh(const MeshDesc& d) {
  if (Status s = check_range(d); !s) return s.error();
  SoftMesh m;
  const std::uint32_t n = d.vertex_count;
  m.positions = converted(d.positions, n);
  for (std::uint32_t v = 0; v < n; ++v) {
    m.box_min = v ? glm::min(m.box_min, position_of(d, v)) : position_of(d, v);
    m.box_max = v ? glm::max(m.box_max, position_of(d, v)) : position_of(d, v);
  }
  m.normals = converted(d.normals, n);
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
  convert_deformation(d, m);
  return m;
}

}  // namespace facet::soft

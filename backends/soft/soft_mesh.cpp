#include "backends/soft/soft_mesh.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/geometric.hpp>

#include "backends/soft/deform.h"

namespace facet::soft {
namespace {

// Largest magnitude a Q16.16 coordinate can hold, with a margin for the w = 1
// added by the transform. Floats have no such limit.
constexpr float max_fixed_coordinate = 32767.0f;

std::string mesh_name(const char* label) {
  return std::string("mesh") + (label ? std::string(" '") + label + "'" : std::string());
}
std::string mesh_name(const MeshDesc& desc) { return mesh_name(desc.label); }

// `what` (a prefix naming a morph target, or "") is a pointer, so that an
// update's check builds no string unless it refuses.
Status check_coordinates(const char* label, std::uint32_t vertices, const float* values, const char* what) {
  for (std::uint32_t i = 0; values && i < vertices * 3; ++i) {
    const float v = values[i];
    if (!(std::fabs(v) <= max_fixed_coordinate))
      return make_error(ErrorCode::out_of_range,
                        mesh_name(label) + ": " + what + "vertex " + std::to_string(i / 3) + " has coordinate " +
                            std::to_string(v) +
                            ", outside the fixed-point build's range of +-32767 (scale the model down)");
  }
  return {};
}

// The fixed-point build's limits (deform_math.h): coordinates and morph
// displacements within Q16.16, a vertex's skin weights summing below 2.
Status check_range(const MeshDesc& desc) {
  if (!real_is_fixed) return {};
  if (Status s = check_coordinates(desc.label, desc.vertex_count, desc.positions, ""); !s) return s;
  for (std::uint32_t t = 0; t < desc.morph_target_count; ++t) {
    const float* displaced = desc.morph_targets[t].positions;
    if (!displaced) continue;
    const std::string target = "morph target " + std::to_string(t) + ": ";
    if (Status s = check_coordinates(desc.label, desc.vertex_count, displaced, target.c_str()); !s) return s;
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

// What follows from a dynamic mesh's positions, from the stored ones (so that
// creation and every update agree, in either build): the face normals of the
// triangles using any of its first `changed` vertices, and the bounds of all
// of them, which a recorded frame skips bands by. In the float build the
// normals are exactly those of compute_face_normals (deform.h face_normal).
void place_dynamic(SoftMesh& m, std::uint32_t changed) {
  for (std::uint32_t t = 0; t < m.face_normals.size(); ++t) {
    const std::uint32_t a = m.index(3 * t), b = m.index(3 * t + 1), c = m.index(3 * t + 2);
    if (std::min({a, b, c}) < changed) m.face_normals[t] = face_normal(m.positions[a], m.positions[b], m.positions[c]);
  }
  bounds_of(m.positions.data(), m.vertex_count(), m.box_min, m.box_max);
}

// A dynamic mesh keeps every attribute update_mesh may write, whether or not
// its desc gave them (positions zero, colours white, texcoords zero), sized
// now so that updates allocate nothing.
void make_dynamic(SoftMesh& m, std::uint32_t n) {
  m.dynamic = true;
  m.positions.resize(n, rvec3(real(0), real(0), real(0)));
  m.colors.resize(n, rvec4(real(1), real(1), real(1), real(1)));
  m.texcoords.resize(n, rvec2(real(0), real(0)));
  if (m.topology == PrimitiveTopology::triangles) m.face_normals.resize(m.index_count / 3);
  place_dynamic(m, n);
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
  if (d.positions)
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
    for (std::uint32_t v = 0; v < n; ++v)
      m.texcoords.push_back(to_real(glm::vec2(d.texcoords[2 * v], d.texcoords[2 * v + 1])));
  if (d.indices16) m.indices16.assign(d.indices16, d.indices16 + d.index_count);
  if (d.indices32) m.indices32.assign(d.indices32, d.indices32 + d.index_count);
  m.index_count = (d.indices16 || d.indices32) ? d.index_count : n;
  m.topology = d.topology;
  m.facts = mesh_facts_of(d);
  if (d.dynamic) {
    make_dynamic(m, n);
  } else if (d.topology == PrimitiveTopology::triangles) {
    compute_face_normals(d, m.index_count, m);
  }
  convert_deformation(d, m);
  return m;
}

Status update_soft_mesh(SoftMesh& m, const MeshUpdateDesc& u) {
  if (real_is_fixed) {
    if (Status s = check_coordinates(m.facts.label_or_null(), u.vertex_count, u.positions, ""); !s) return s;
  }
  for (std::uint32_t v = 0; u.positions && v < u.vertex_count; ++v) m.positions[v] = to_real(vec3_at(u.positions, v));
  for (std::uint32_t v = 0; u.colors && v < u.vertex_count; ++v)
    m.colors[v] = to_real(glm::vec4(u.colors[4 * v], u.colors[4 * v + 1], u.colors[4 * v + 2], u.colors[4 * v + 3]));
  for (std::uint32_t v = 0; u.texcoords && v < u.vertex_count; ++v)
    m.texcoords[v] = to_real(glm::vec2(u.texcoords[2 * v], u.texcoords[2 * v + 1]));
  if (u.positions && u.vertex_count > 0) place_dynamic(m, u.vertex_count);
  return {};
}

}  // namespace facet::soft

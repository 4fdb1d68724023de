#include "backends/soft/deform.h"

#include <algorithm>
#include <bit>

namespace facet::soft {
namespace {

// Adds target t's displacements of weight w to the deformation's lists.
void add_target(const SoftMorphTarget& target, MorphWeight w, bool normals, DrawDeformation& d) {
  if (!target.positions.empty()) {
    d.position_weights[d.position_targets] = w;
    d.position_displacements[d.position_targets++] = target.positions.data();
  }
  if (normals && !target.normals.empty()) {
    d.normal_weights[d.normal_targets] = w;
    d.normal_displacements[d.normal_targets++] = target.normals.data();
  }
}

// Vertex v's morphed position and (has_normal) normal.
struct Morphed {
  rvec3 position;
  rvec3 normal;
};

[[gnu::always_inline]] inline Morphed morphed(const SoftMesh& mesh, const DrawDeformation& d, std::uint32_t v,
                                              bool has_normal) {
  Morphed m;
  m.position = d.position_targets
                   ? morph(mesh.positions[v], d.position_weights, d.position_displacements, d.position_targets, v)
                   : mesh.positions[v];
  if (has_normal)
    m.normal = d.normal_targets ? morph(mesh.normals[v], d.normal_weights, d.normal_displacements, d.normal_targets, v)
                                : mesh.normals[v];
  return m;
}

}  // namespace

DrawDeformation prepare_deformation(const SoftMesh& mesh, const DrawDesc& draw, JointMatrix* joint_scratch) {
  DrawDeformation d;
  if (mesh.skinned()) d.joints = convert_joints(draw.joint_matrices, mesh.joint_count, joint_scratch);
  if (!draw.morph_weights) return d;
  const std::uint32_t weights = std::min(draw.morph_weight_count, std::uint32_t(mesh.morph_targets.size()));
  for (std::uint32_t t = 0; t < weights; ++t) {
    const MorphWeight w = to_morph_weight(draw.morph_weights[t]);
    if (w == MorphWeight(0)) continue;  // a target of weight 0 moves nothing
    add_target(mesh.morph_targets[t], w, !mesh.normals.empty(), d);
  }
  return d;
}

void deform_vertices(const SoftMesh& mesh, const DrawDeformation& d, rvec3* positions, rvec3* normals) {
  const bool has_normals = normals && !mesh.normals.empty();
  const std::uint32_t n = mesh.vertex_count();
  if (!d.joints.matrices) {
    for (std::uint32_t v = 0; v < n; ++v) {
      const Morphed m = morphed(mesh, d, v, has_normals);
      positions[v] = m.position;
      if (has_normals) normals[v] = m.normal;
    }
    return;
  }
  for (std::uint32_t v = 0; v < n; ++v) {
    const Morphed m = morphed(mesh, d, v, has_normals);
    const BlendedJoint joint = blend_joints(d.joints, mesh.skin[v].joints, mesh.skin[v].weights);
    positions[v] = apply_to_position(joint, m.position);
    if (has_normals) normals[v] = apply_to_normal(joint, m.normal);
  }
}

#if FACET_FIXED_POINT

namespace {

// v scaled down by a power of two until every component is below 2^30 in
// magnitude: its direction, with room for products.
void fit_30_bits(std::int64_t (&v)[3]) {
  const std::uint64_t largest =
      std::max({math::detail::magnitude(v[0]), math::detail::magnitude(v[1]), math::detail::magnitude(v[2])});
  const int shift = int(std::bit_width(largest)) - 30;
  if (shift <= 0) return;
  for (std::int64_t& c : v) c = math::detail::round_shift_wide(c, shift);
}

}  // namespace

// The edges' raw differences (below 2^32) cut to 30 bits, so that each product
// of the cross product is below 2^60; the result cut to 30 bits again, then
// normalized (fixed_vec.h: within 0.51 step).
rvec3 face_normal(const rvec3& p0, const rvec3& p1, const rvec3& p2) {
  std::int64_t a[3], b[3];
  for (int k = 0; k < 3; ++k) {
    a[k] = std::int64_t{p1[k].raw()} - p0[k].raw();
    b[k] = std::int64_t{p2[k].raw()} - p0[k].raw();
  }
  fit_30_bits(a);
  fit_30_bits(b);
  std::int64_t n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  fit_30_bits(n);
  return normalize(rvec3(real::from_raw(std::int32_t(n[0])), real::from_raw(std::int32_t(n[1])),
                         real::from_raw(std::int32_t(n[2]))));
}

#else

rvec3 face_normal(const rvec3& p0, const rvec3& p1, const rvec3& p2) { return unit_face_normal(p0, p1, p2); }

#endif

void bounds_of(const rvec3* positions, std::uint32_t count, glm::vec3& box_min, glm::vec3& box_max) {
  if (count == 0) return;
  rvec3 lo = positions[0], hi = positions[0];
  for (std::uint32_t v = 1; v < count; ++v) {
    lo = min(lo, positions[v]);
    hi = max(hi, positions[v]);
  }
  box_min = to_float(lo);
  box_max = to_float(hi);
}

}  // namespace facet::soft

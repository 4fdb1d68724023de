// The precision of CPU deformation (backends/soft/deform.h) in whichever build
// this is: random skinned and morphed vertices (4 influences on 8 joints of
// random rotation, scale and translation; 2 morph targets of weights in
// [-0.5, 1]) deformed by deform_vertices, against the mesh as create_mesh
// keeps it (the fixed build's Q16.16 coordinates are the mesh's own
// precision, whatever deforms them) deformed in double by the draw's float
// matrices and weights. The float and the fixed-point builds are separate
// binaries, so each is held to its own bounds, those deform.h states; the
// measured errors are printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "backends/soft/deform.h"
#include "backends/soft/soft_mesh.h"
#include "runtime/core/random.h"
#include "runtime/math/transform.h"

namespace facet {
namespace {

struct Case {
  const char* name;
  float extent;                             // coordinates and joint translations within +-extent
  float scale;                              // the joints' uniform scale
  bool non_uniform;                         // a non-uniform scale (x2, y1, z0.5) on top
  double float_bound;                       // positions, float build
  double fixed_bound, fixed_morphed_bound;  // positions, fixed build, without and with morphing
};

#if FACET_FIXED_POINT
double to_double_of(real x) { return math::to_double(x); }
#else
double to_double_of(real x) { return double(x); }
#endif

float uniform(Random& r, float lo, float hi) { return lo + (hi - lo) * r.next_float01(); }

glm::vec3 random_vec(Random& r, float extent) {
  return {uniform(r, -extent, extent), uniform(r, -extent, extent), uniform(r, -extent, extent)};
}

glm::vec3 random_unit(Random& r) {
  for (;;) {
    const glm::vec3 v = random_vec(r, 1.0f);
    const float len = std::sqrt(glm::dot(v, v));
    if (len > 0.1f && len <= 1.0f) return v / len;
  }
}

// The inputs of one case, as MeshDesc and DrawDesc take them.
struct Inputs {
  static constexpr std::uint32_t vertices = 4000, joints = 8, targets = 2;
  std::vector<float> positions, normals, weights, displaced[targets], displaced_normals[targets];
  std::vector<std::uint16_t> joint_indices;
  MorphTargetDesc target_descs[targets];
  glm::mat4 matrices[joints];
  float morph_weights[targets];

  Inputs(const Case& c, std::uint64_t seed) {
    Random r(seed);
    for (std::uint32_t v = 0; v < vertices; ++v) {
      const glm::vec3 p = random_vec(r, c.extent), n = random_unit(r);
      positions.insert(positions.end(), {p.x, p.y, p.z});
      normals.insert(normals.end(), {n.x, n.y, n.z});
      float w[4], sum = 0;
      for (float& x : w) sum += x = uniform(r, 0.05f, 1.0f);
      for (int i = 0; i < 4; ++i) {
        weights.push_back(w[i] / sum);
        joint_indices.push_back(std::uint16_t(r.next_below(joints)));
      }
      for (std::uint32_t t = 0; t < targets; ++t) {
        const glm::vec3 dp = random_vec(r, 0.1f * c.extent), dn = random_vec(r, 0.3f);
        displaced[t].insert(displaced[t].end(), {dp.x, dp.y, dp.z});
        displaced_normals[t].insert(displaced_normals[t].end(), {dn.x, dn.y, dn.z});
      }
    }
    for (glm::mat4& m : matrices) {
      // One draw a statement: the order of a call's arguments is the
      // compiler's, and every CPU must test the same inputs.
      const glm::vec3 translation = random_vec(r, c.extent);
      const float angle = uniform(r, -3, 3);
      const glm::vec3 axis = random_unit(r);
      m = glm::translate(glm::mat4(1.0f), translation) * math::rotate(angle, axis) *
          glm::scale(glm::mat4(1.0f), glm::vec3(c.scale));
      if (c.non_uniform) m = m * glm::scale(glm::mat4(1.0f), glm::vec3(2.0f, 1.0f, 0.5f));
    }
    for (float& w : morph_weights) w = uniform(r, -0.5f, 1.0f);
    for (std::uint32_t t = 0; t < targets; ++t) target_descs[t] = {displaced[t].data(), displaced_normals[t].data()};
  }

  MeshDesc mesh() const {
    MeshDesc d;
    d.positions = positions.data();
    d.normals = normals.data();
    d.vertex_count = vertices;
    d.topology = PrimitiveTopology::points;
    d.joints = joint_indices.data();
    d.weights = weights.data();
    d.joint_count = joints;
    d.morph_targets = target_descs;
    d.morph_target_count = targets;
    return d;
  }

  // Vertex v of `mesh` (these inputs as create_mesh keeps them) deformed in
  // double by these matrices and weights: morphed, then skinned (deform.h).
  void reference(const soft::SoftMesh& mesh, std::uint32_t v, bool morphed, double (&p)[3], double (&n)[3]) const {
    for (int k = 0; k < 3; ++k) {
      p[k] = to_double_of(mesh.positions[v][k]);
      n[k] = to_double_of(mesh.normals[v][k]);
      for (std::uint32_t t = 0; morphed && t < targets; ++t) {
        p[k] += double(morph_weights[t]) * to_double_of(mesh.morph_targets[t].positions[v][k]);
        n[k] += double(morph_weights[t]) * to_double_of(mesh.morph_targets[t].normals[v][k]);
      }
    }
    double sp[3] = {}, sn[3] = {};
    for (int i = 0; i < 4; ++i) {
      const double w = weights[4 * v + i];
      const glm::mat4& m = matrices[joint_indices[4 * v + i]];
      for (int r = 0; r < 3; ++r) {
        sp[r] += w * (double(m[0][r]) * p[0] + double(m[1][r]) * p[1] + double(m[2][r]) * p[2] + double(m[3][r]));
        sn[r] += w * (double(m[0][r]) * n[0] + double(m[1][r]) * n[1] + double(m[2][r]) * n[2]);
      }
    }
    std::copy(sp, sp + 3, p);
    std::copy(sn, sn + 3, n);
  }
};

// Largest difference of two directions, per component of the unit vectors.
double direction_error(const double (&a)[3], const rvec3& b) {
  const double bx = to_double_of(b.x), by = to_double_of(b.y), bz = to_double_of(b.z);
  const double la = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]), lb = std::sqrt(bx * bx + by * by + bz * bz);
  if (la < 1e-3) return 0;  // a normal that morphing all but cancelled has no direction to keep
  return std::max({std::fabs(a[0] / la - bx / lb), std::fabs(a[1] / la - by / lb), std::fabs(a[2] / la - bz / lb)});
}

class DeformPrecision : public ::testing::TestWithParam<Case> {};

TEST_P(DeformPrecision, PositionsAndNormalsAgainstDouble) {
  const Case& c = GetParam();
  for (const bool morphed : {false, true}) {
    const Inputs in(c, 17 + std::uint64_t(c.extent));
    Result<soft::SoftMesh> mesh = soft::make_soft_mesh(in.mesh());
    ASSERT_TRUE(mesh.ok()) << mesh.error().message;
    DrawDesc draw;
    draw.joint_matrices = in.matrices;
    draw.morph_weights = morphed ? in.morph_weights : nullptr;
    draw.morph_weight_count = morphed ? Inputs::targets : 0;
    std::vector<soft::JointMatrix> joints(Inputs::joints);
    const soft::DrawDeformation d = soft::prepare_deformation(*mesh, draw, joints.data());
    std::vector<rvec3> positions(Inputs::vertices), normals(Inputs::vertices);
    soft::deform_vertices(*mesh, d, positions.data(), normals.data());
    double position_error = 0, normal_error = 0;
    for (std::uint32_t v = 0; v < Inputs::vertices; ++v) {
      double p[3], n[3];
      in.reference(*mesh, v, morphed, p, n);
      for (int k = 0; k < 3; ++k)
        position_error = std::max(position_error, std::fabs(p[k] - to_double_of(positions[v][k])));
      normal_error = std::max(normal_error, direction_error(n, normals[v]));
    }
    const double bound = !real_is_fixed ? c.float_bound : morphed ? c.fixed_morphed_bound : c.fixed_bound;
    // A morphed normal n + sum w dn may come out short (the displacements nearly
    // cancel it), which magnifies its Q16.16 rounding in direction.
    const double normal_bound = !real_is_fixed ? 2e-6 : morphed ? 5e-4 : 2e-5;
    std::printf("%-28s %s %-9s positions %.3g (bound %.3g), normals %.3g (bound %.3g)\n", c.name,
                real_is_fixed ? "fixed" : "float", morphed ? "morphed" : "unmorphed", position_error, bound,
                normal_error, normal_bound);
    EXPECT_LE(position_error, bound) << c.name << (morphed ? " morphed" : "");
    EXPECT_LE(normal_error, normal_bound) << c.name << (morphed ? " morphed" : "");
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, DeformPrecision,
                         ::testing::Values(Case{"within 1, scale 1", 1, 1, false, 1e-6, 2e-5, 3e-5},
                                           Case{"within 100, scale 1", 100, 1, false, 4e-5, 2e-5, 3e-5},
                                           Case{"within 1000, scale 1", 1000, 1, false, 4e-4, 2e-5, 3e-5},
                                           Case{"within 1, scale 100", 1, 100, false, 4e-5, 2e-5, 2e-3},
                                           Case{"within 100, scale 0.01", 100, 0.01f, false, 2e-5, 2e-5, 3e-5},
                                           Case{"within 100, non-uniform", 100, 1, true, 5e-5, 2e-5, 4e-5}),
                         [](const auto& info) { return "case" + std::to_string(info.index); });

// Face normals of deformed triangles: in the float build SoftMesh's own (bit
// for bit), in the fixed build within 2e-5 per component of the exact unit
// normal, for triangles of 1e-2 to 1e3 units.
TEST(DeformPrecision, FaceNormalsAgainstDouble) {
  Random r(5);
  double largest = 0;
  for (int i = 0; i < 20000; ++i) {
    const float extent = std::pow(10.0f, uniform(r, -2, 3));
    const glm::vec3 o = random_vec(r, 100), p[3] = {o, o + random_vec(r, extent), o + random_vec(r, extent)};
    const rvec3 q[3] = {to_real(p[0]), to_real(p[1]), to_real(p[2])};
    const rvec3 n = soft::face_normal(q[0], q[1], q[2]);
    double e1[3], e2[3];
    for (int k = 0; k < 3; ++k)
      e1[k] = to_double_of(q[1][k]) - to_double_of(q[0][k]), e2[k] = to_double_of(q[2][k]) - to_double_of(q[0][k]);
    const double c[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    const double len = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
    const double e1_len = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    const double e2_len = std::sqrt(e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2]);
    if (len < 0.05 * e1_len * e2_len) continue;  // nearly degenerate: its normal is ill-conditioned
    for (int k = 0; k < 3; ++k) largest = std::max(largest, std::fabs(c[k] / len - to_double_of(n[k])));
    if (!real_is_fixed) {
      ASSERT_EQ(to_float(n), soft::unit_face_normal(p[0], p[1], p[2]));
    }
  }
  std::printf("face normals: %s %.3g\n", real_is_fixed ? "fixed" : "float", largest);
  EXPECT_LE(largest, real_is_fixed ? 2e-5 : 1e-6);
}

#if FACET_FIXED_POINT
// deform_math.h's short per-vertex rounding is fixed.h's rounding (ties away
// from zero, saturated), for every shift it is used with.
TEST(DeformPrecision, PerVertexRoundingIsFixedPointRounding) {
  Random r(11);
  for (int i = 0; i < 200000; ++i) {
    const int shift = int(r.next_in(1, 31));
    std::int64_t x = (std::int64_t(r.next_u32()) << 31) ^ std::int64_t(r.next_u32());
    x >>= 1 + r.next_below(40);  // below 2^62: the precondition
    if (r.next_below(8) == 0) x = (x >> shift) << shift | (std::int64_t{1} << (shift - 1));  // a tie
    if (r.next_below(2)) x = -x;
    ASSERT_EQ(soft::deform_detail::saturated(soft::deform_detail::rounded_shift(x, shift)),
              math::detail::round_shift(x, shift))
        << x << " >> " << shift;
  }
}
#endif

}  // namespace
}  // namespace facet

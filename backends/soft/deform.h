// Vertex deformation on the CPU, once per draw (book 6.3; glTF 2.0 "Skins" and
// "Morph Targets"), as backend.h's MeshDesc defines it: morph targets first,
//   p' = p + sum_t w_t dp_t,  n' = n + sum_t w_t dn_t,
// the draw's morph weights w_t (those past morph_weight_count are 0), then
// linear-blend skinning with the draw's joint matrices J (affine, bottom row
// taken as 0 0 0 1) and the vertex's four influences,
//   p'' = M p',  n'' = upper3x3(M) n',  M = sum_i w_i J[j_i],
// an influence of weight 0 ignored whatever its joint. Both builds compute in
// facet::real; deform_math.h gives the formats and the order of operations.
//
// Normals go through the blended joint matrix itself, not its inverse
// transpose: exact for rotations and uniform scales (the vertex stage
// normalizes every normal it lights with), an approximation under non-uniform
// scale, as glTF viewers and GPU skinning shaders do it in practice, so a
// shader does the same: (M * vec4(n, 0.0)).xyz in GLSL ES 1.00, which has no
// mat3(mat4). Face normals (flat
// shading, meshes without normals) come from the deformed positions, per face
// when the face is drawn (face_normal).
//
// Precision, against the mesh as create_mesh keeps it deformed in double by
// the draw's float matrices and weights (tests/soft/deform_precision_test.cpp:
// 4 influences of random rotations, translations and scales, 2 morph targets):
// - float build: about an ulp of the result: 2e-7 for coordinates and joint
//   translations within +-1, 2.3e-5 within +-100, 2.2e-4 within +-1000;
//   normals' directions within 1.2e-6;
// - fixed build: a skinned position within one Q16.16 step (1.5e-5) for
//   coordinates and joint translations within +-1000 and joint scales from
//   0.01 to 100. Morphing rounds p' to Q16.16 first, as the mesh's own
//   coordinates are, and the joints then scale that rounding: within 2.3e-5
//   under rotations, 1e-3 under a scale of 100. Normals' directions within
//   1e-5, morphed 2.7e-4 (the morphed normal's rounding grows where the
//   displacements or the blend of joints shorten it).
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>

#include "backends/soft/deform_math.h"
#include "backends/soft/soft_mesh.h"
#include "runtime/backend/backend.h"

namespace facet::soft {

// A deformed draw's vertices, object space (positions null: the draw is not
// deformed; normals null: the mesh has none).
struct DeformedVertices {
  const rvec3* positions = nullptr;
  const rvec3* normals = nullptr;
};

// What a draw deforms its mesh by, prepared once per draw: the converted joint
// matrices, and the morph targets with a non-zero weight (positions and
// normals apart, since a target may displace only one of them).
struct DrawDeformation {
  JointPalette joints;  // matrices null: not skinned
  std::uint32_t position_targets = 0;
  MorphWeight position_weights[max_morph_targets] = {};
  const rvec3* position_displacements[max_morph_targets] = {};
  std::uint32_t normal_targets = 0;
  MorphWeight normal_weights[max_morph_targets] = {};
  const rvec3* normal_displacements[max_morph_targets] = {};

  // Whether any vertex moves: a morphed mesh drawn with zero weights draws as
  // the base mesh, through the path of meshes that do not deform.
  bool deforms() const { return joints.matrices || position_targets || normal_targets; }
};

// The draw was checked (check_draw, validate.h). joint_scratch: room for the
// mesh's joint_count matrices, which it converts (float -> real, once per draw).
DrawDeformation prepare_deformation(const SoftMesh& mesh, const DrawDesc& draw, JointMatrix* joint_scratch);

// Every vertex of the mesh deformed into positions (vertex_count of them) and,
// where the mesh has normals, normals.
void deform_vertices(const SoftMesh& mesh, const DrawDeformation& deformation, rvec3* positions, rvec3* normals);

// A triangle's unit normal, zero when degenerate: in the float build exactly
// SoftMesh's face normal of the same positions (unit_face_normal); in the fixed
// build from exact 64-bit edge products, normalized (within a step).
rvec3 face_normal(const rvec3& p0, const rvec3& p1, const rvec3& p2);

// The object-space box of count positions (the rows a recorded draw may reach).
void bounds_of(const rvec3* positions, std::uint32_t count, glm::vec3& box_min, glm::vec3& box_max);

}  // namespace facet::soft

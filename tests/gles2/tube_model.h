// A generated skinned and morphed model for the deformation tests: a tube along
// x of `segments` segments, each with a joint of its own, every ring of
// vertices weighted over its segment's joint and both neighbours' (and a
// fourth influence of weight 0 whose joint is out of range, to be ignored), 4
// morph targets displacing positions and normals; a pose bends it into a
// snake by turning each joint a little against the one before. Also the
// contract's deformation written out on the CPU (backend.h, MeshDesc), to draw
// the same picture from a plain mesh.
#pragma once

#include <array>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <vector>

#include "runtime/backend/backend.h"

namespace facet::gles2::test {

constexpr std::uint32_t tube_targets = 4;

struct TubeModel {
  std::vector<float> positions, normals, colors, weights;
  std::vector<std::uint16_t> joints;
  std::vector<std::uint32_t> indices;
  std::array<std::vector<float>, tube_targets> target_positions, target_normals;
  std::array<MorphTargetDesc, tube_targets> targets{};
  std::uint32_t vertex_count = 0, joint_count = 0;
  float segment_length = 0.0f, start_x = 0.0f;

  // The mesh, pointing into this model (which must outlive the call).
  MeshDesc desc(const char* label = "tube");
};

// segments x ring vertices around, radius 0.08, from x = -0.9 to 0.9.
TubeModel make_tube(std::uint32_t segments = 200, std::uint32_t ring = 8);

// Joint matrices of the pose at `phase` (0: the snake of the tests; others
// move it, for frames that differ): world(joint) x inverse bind matrix, the
// joints a chain, each turned about z and y against the one before.
void tube_pose(const TubeModel& tube, float phase, std::vector<glm::mat4>& out);

// The morph weights the tests draw with.
constexpr std::array<float, tube_targets> tube_weights = {0.6f, 0.35f, 0.5f, 0.8f};

// The deformed positions and normals of `desc`'s vertices as backend.h defines
// them (morph, then linear-blend skinning; normals not normalized), computed
// here from the descriptor alone. joints null: not skinned.
void deform_on_cpu(const MeshDesc& desc, const glm::mat4* joints, const float* weights, std::uint32_t weight_count,
                   std::vector<float>& positions, std::vector<float>& normals);

}  // namespace facet::gles2::test

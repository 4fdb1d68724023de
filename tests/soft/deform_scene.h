// A scene of skinned and morphed draws for the deformation tests and the
// allocation test: an arm (a strip of Gouraud-lit quads with normals) bent by
// two joints at its elbow and bulged by two morph targets (one of positions
// and normals, one of normals only), drawn twice a frame in two poses from the
// same joint array, rewritten between the draws (the backend must have taken
// the first pose at the first draw); the arm again without normals, lit per
// face (face normals from the deformed positions), morphed only; its outline
// as skinned lines; and the arm undeformed (no weights: the base mesh). Its
// zero-weight influences name joints out of range, which must not matter.
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <vector>

#include "runtime/backend/backend.h"

namespace facet::test {

class DeformScene {
 public:
  // Creates the meshes and materials in `backend`, which must outlive it.
  explicit DeformScene(Backend& backend);

  // A perspective camera 3 units back, a directional and an ambient light.
  const FrameDesc& frame() const { return frame_; }
  // Frame f's draws, between the caller's begin_frame and end_frame.
  void draw(int f);

  std::uint32_t arm_vertices() const { return arm_vertices_; }
  static constexpr std::uint32_t joints = 3;
  // The deformed draws a frame makes and the vertices they deform.
  static constexpr std::uint32_t deformed_draws = 4;
  std::uint32_t deformed_vertices() const;

 private:
  void pose(float angle, float lift);

  Backend& backend_;
  FrameDesc frame_;
  std::uint32_t arm_vertices_ = 0, outline_vertices_ = 0;
  MeshHandle arm_, facets_, outline_;
  MaterialHandle gouraud_, flat_, wire_;
  glm::mat4 joint_matrices_[joints];
};

}  // namespace facet::test

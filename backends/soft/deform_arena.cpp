#include "backends/soft/deform_arena.h"

namespace facet::soft {

DeformArena::DeformArena(std::uint32_t max_vertices, bool recorded_only)
    : max_vertices_(max_vertices), recorded_only_(recorded_only) {
  if (!recorded_only || max_vertices == 0) return;
  arena_positions_.resize(max_vertices);
  arena_normals_.resize(max_vertices);
}

// Exactly the room asked for (reserve, then resize): the scratch is the
// largest mesh's, as docs/MEMORY.md's formula says.
void DeformArena::reserve_mesh(const SoftMesh& mesh) {
  if (!mesh.deformable()) return;
  if (joints_.size() < mesh.joint_count) {
    joints_.reserve(mesh.joint_count);
    joints_.resize(mesh.joint_count);
  }
  const std::uint32_t n = mesh.vertex_count();
  if (recorded_only_ || scratch_positions_.size() >= n) return;
  for (std::vector<rvec3>* scratch : {&scratch_positions_, &scratch_normals_}) {
    scratch->reserve(n);
    scratch->resize(n);
  }
}

DeformedVertices DeformArena::scratch(bool normals) const {
  return {scratch_positions_.data(), normals ? scratch_normals_.data() : nullptr};
}

void DeformArena::begin_frame() {
  used_ = 0;
  overflowed_ = false;
}

std::uint32_t DeformArena::take(std::uint32_t vertices) {
  const std::uint64_t end = std::uint64_t(used_) + vertices;
  if (overflowed_ || (max_vertices_ && end > max_vertices_) || end >= none) {
    overflowed_ = true;
    return none;
  }
  if (end > arena_positions_.size()) {  // a frame needing more than any before (or full mode's first)
    arena_positions_.resize(end);
    arena_normals_.resize(end);
  }
  const std::uint32_t start = used_;
  used_ = std::uint32_t(end);
  return start;
}

DeformedVertices DeformArena::at(std::uint32_t start, bool normals) const {
  return {arena_positions_.data() + start, normals ? arena_normals_.data() + start : nullptr};
}

std::size_t DeformArena::bytes() const {
  return joints_.capacity() * sizeof(JointMatrix) + (scratch_positions_.capacity() + scratch_normals_.capacity() +
                                                     arena_positions_.capacity() + arena_normals_.capacity()) *
                                                        sizeof(rvec3);
}

}  // namespace facet::soft

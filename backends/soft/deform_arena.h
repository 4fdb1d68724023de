// Where deformed vertices live until their draw is drawn (deform.h; memory in
// docs/MEMORY.md):
// - the scratch: the vertices of the one draw being drawn, in frames that draw
//   as they go (full mode without anti-aliasing), sized when a deformable mesh
//   is created by the largest one, and reused by every deformed draw;
// - the arena: a recorded frame's (band and scanline modes, anti-aliased
//   frames), which draws at end_frame, so each deformed draw keeps its own
//   vertices until then, a run of the arena each. Its capacity in vertices (the
//   sum of the deformed draws' vertex counts) is SoftBackendDesc's
//   max_deformed_vertices, reserved at construction in the band modes; a frame
//   needing more fails at end_frame. 0: it grows on a frame needing more than
//   any before, and never in a frame like an earlier one;
// - the joints: a draw's joint matrices converted to real, sized by the most
//   joints a mesh has.
// Each run has room for a position and a normal a vertex.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "backends/soft/deform.h"

namespace facet::soft {

class DeformArena {
 public:
  static constexpr std::uint32_t none = UINT32_MAX;

  // recorded_only: every frame is recorded (band modes), so no scratch.
  DeformArena(std::uint32_t max_vertices, bool recorded_only);

  // create_mesh: room for drawing this mesh deformed, if it is deformable.
  void reserve_mesh(const SoftMesh& mesh);
  JointMatrix* joints() { return joints_.data(); }
  rvec3* scratch_positions() { return scratch_positions_.data(); }
  rvec3* scratch_normals() { return scratch_normals_.data(); }
  DeformedVertices scratch(bool normals) const;

  // A recorded frame's begin: the arena empty again.
  void begin_frame();
  // A recorded draw's run of `vertices`: its start, or none once the capacity
  // is spent (overflowed() then says so until the next frame).
  std::uint32_t take(std::uint32_t vertices);
  rvec3* positions_at(std::uint32_t start) { return arena_positions_.data() + start; }
  rvec3* normals_at(std::uint32_t start) { return arena_normals_.data() + start; }
  DeformedVertices at(std::uint32_t start, bool normals) const;
  bool overflowed() const { return overflowed_; }
  std::uint32_t capacity() const { return max_vertices_; }

  std::size_t bytes() const;

 private:
  const std::uint32_t max_vertices_;  // 0: grows
  const bool recorded_only_;
  std::vector<JointMatrix> joints_;
  std::vector<rvec3> scratch_positions_, scratch_normals_;
  std::vector<rvec3> arena_positions_, arena_normals_;
  std::uint32_t used_ = 0;
  bool overflowed_ = false;
};

}  // namespace facet::soft

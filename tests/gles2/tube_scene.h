// The deformation tests' picture: the tube of tube_model.h posed and morphed,
// lit by a directional and an ambient light from a perspective camera, drawn
// by any backend. `reference` draws the same picture from a plain mesh of the
// vertices deform_on_cpu computes, which a backend draws without deforming.
#pragma once

#include <cstdint>

#include "runtime/backend/backend.h"
#include "runtime/backend/image.h"
#include "runtime/core/error.h"
#include "tests/gles2/tube_model.h"

namespace facet::gles2::test {

struct TubeFrame {
  Shading shading = Shading::gouraud;
  bool reference = false;      // drawn from deform_on_cpu's vertices, undeformed
  bool morphed = true;         // the morph weights tube_weights (false: none, the base mesh)
  float phase = 0.0f;          // tube_pose's
  std::uint32_t split_at = 0;  // not 0: two draws, of the indices before it and from it on
  std::int32_t width = 160, height = 120;
};

// The picture (XRGB8888), or the first failure; the resources it made are
// destroyed again.
Result<Image> render_tube(Backend& backend, TubeModel& tube, const TubeFrame& frame);

}  // namespace facet::gles2::test

// The per-pixel stage (book 4.2.4-4.2.5: scanline fill with a Z-buffer, 4.4.1
// Gouraud interpolation): walks a set-up triangle row by row, finds each row's
// span exactly from the edge functions, tests and writes depth, interpolates the
// varyings with perspective correction (via the per-vertex weights q = w_min/w),
// and encodes colour into the target. Integer arithmetic only.
#pragma once

#include <cstdint>

#include "backends/soft/raster_target.h"
#include "backends/soft/texture_sampler.h"
#include "backends/soft/triangle_setup.h"

namespace facet::soft {

struct TriangleInterpolants;  // span_interpolation.h

// A draw's way of rasterizing its triangles, chosen once per draw from what is
// the same for all of them: the span loop compiled for the target's pixel and
// depth formats, depth test and blending, the varyings its fragments read and
// the texture's fast path. Between calls only the state's flat colour may
// change; anything else needs a new TriangleRasterizer.
class TriangleRasterizer {
 public:
  TriangleRasterizer(const RasterState& state, const RasterTarget& target);

  // Returns the number of pixels written.
  std::uint64_t operator()(const TriangleSetup& tri, const RasterState& state, const RasterTarget& target) const;

  using Loop = std::uint64_t (*)(const TriangleSetup&, const TriangleInterpolants&, const RasterState&,
                                 const RasterTarget&, const RepeatPow2Nearest*);

 private:
  Loop loop_;
  std::uint32_t groups_;
  bool fast_;
  RepeatPow2Nearest fast_texels_;
  bool per_triangle_state_;  // a filtered texture's level of detail, or per-pixel lighting's side
};

// One triangle of a draw of its own: TriangleRasterizer(state, target)(tri, ...).
std::uint64_t rasterize_triangle(const TriangleSetup& tri, const RasterState& state, const RasterTarget& target);

}  // namespace facet::soft

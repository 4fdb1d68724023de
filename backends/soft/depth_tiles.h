// A coarse depth buffer: the largest stored depth of each 8x8 tile of a region
// of the depth buffer, so that a triangle lying behind everything already drawn
// over its bounding box is dropped whole, before setup (one level of Greene,
// Kass and Miller's hierarchical Z-buffer, 1993). The software backend builds
// it for the back faces of a double-sided draw, which it draws after the front
// faces (soft_backend.cpp): of a closed mesh they are all hidden.
//
// It is built from the depth buffer once and not updated: a draw that tests
// `less` or `lequal` and writes depth only lowers depths, so while that draw
// goes on a tile's recorded maximum stays at or above every depth in the tile,
// and a triangle it calls hidden is hidden.
#pragma once

#include <cstdint>
#include <vector>

#include "backends/soft/raster_target.h"
#include "backends/soft/raster_types.h"

namespace facet::soft {

class DepthTiles {
 public:
  static constexpr int tile_bits = 3;  // 8 x 8 pixels
  static constexpr int tile_size = 1 << tile_bits;

  // Room for the tiles of every region inside `bounds`: called once per frame,
  // so that build() never allocates (the storage grows only with the target).
  void reserve(const Rect& bounds);

  // Records each tile's largest stored depth over `region` (logical pixels,
  // clipped here to the target's bounds: only those pixels are ever written).
  void build(const RasterTarget& target, const Rect& region);

  // Whether a triangle whose pixels all lie in `box` (logical pixels) and whose
  // fragments' depths (unsigned 0.32) are all at least z fails a `compare`
  // depth test (less or lequal) at every pixel it covers. False where box
  // reaches outside the built region (not known).
  bool hidden(const Rect& box, std::uint32_t z, CompareFunc compare) const;

  // hidden() for the triangle of snapped vertices a, b, c: its pixels lie in
  // the bounding box of their sub-pixel positions, and its fragments' depths
  // are no nearer than its nearest vertex less the stray of a stepped depth
  // (raster_types.h's depth_stray).
  bool hidden(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c, CompareFunc compare) const;

  std::size_t bytes() const { return max_.capacity() * sizeof(std::uint32_t); }

 private:
  std::vector<std::uint32_t> max_;  // row after row of tiles, stored depths
  Rect bounds_;                     // the target's bounds when built
  Rect region_;                     // the built region, inside bounds_
  std::int32_t columns_ = 0;        // tiles per row of the region
  int depth_shift_ = 0;             // 0.32 depth >> depth_shift_ = stored depth
};

}  // namespace facet::soft

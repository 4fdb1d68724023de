#include "backends/soft/depth_tiles.h"

#include <algorithm>

namespace facet::soft {
namespace {

std::int32_t tiles_for(std::int32_t pixels) { return (pixels + DepthTiles::tile_size - 1) >> DepthTiles::tile_bits; }

// Each tile's largest depth so far raised to the largest of its pixels in one
// row of `width` pixels: eight at a time, as pairs, then the tile's part of
// the row's end.
template <class Depth>
void record_row(const Depth* pixels, std::int32_t width, std::uint32_t* tiles) {
  static_assert(DepthTiles::tile_size == 8, "eight pixels a tile row, written out");
  const auto larger = [](std::uint32_t a, std::uint32_t b) { return a < b ? b : a; };
  std::int32_t x = 0;
  for (; x + DepthTiles::tile_size <= width; x += DepthTiles::tile_size, pixels += DepthTiles::tile_size, ++tiles) {
    const std::uint32_t a = larger(pixels[0], pixels[1]), b = larger(pixels[2], pixels[3]);
    const std::uint32_t c = larger(pixels[4], pixels[5]), d = larger(pixels[6], pixels[7]);
    *tiles = larger(*tiles, larger(larger(a, b), larger(c, d)));
  }
  for (std::int32_t k = 0; x + k < width; ++k) *tiles = larger(*tiles, pixels[k]);
}

// The pixels whose centres lie in the sub-pixel box [x0, x1] x [y0, y1] (the
// bounds triangle_setup.h gives a triangle's covered pixels).
Rect covered_pixels(std::int32_t x0, std::int32_t y0, std::int32_t x1, std::int32_t y1) {
  const std::int32_t px0 = first_pixel_at_or_after(x0), py0 = first_pixel_at_or_after(y0);
  return {px0, py0, last_pixel_at_or_before(x1) - px0 + 1, last_pixel_at_or_before(y1) - py0 + 1};
}

}  // namespace

void DepthTiles::reserve(const Rect& bounds) {
  const std::size_t tiles = std::size_t(tiles_for(bounds.width) + 1) * std::size_t(tiles_for(bounds.height) + 1);
  if (max_.size() < tiles) max_.resize(tiles);
}

void DepthTiles::build(const RasterTarget& target, const Rect& region) {
  bounds_ = target.bounds;
  region_ = intersect(region, target.bounds);
  columns_ = tiles_for(region_.width);
  const bool d16 = target.depth_format == DepthFormat::d16;
  depth_shift_ = d16 ? 16 : 0;
  const std::size_t tiles = std::size_t(columns_) * std::size_t(tiles_for(region_.height));
  if (region_.empty() || tiles > max_.size()) {  // unreserved: nothing is called hidden
    region_ = {};
    return;
  }
  std::fill(max_.begin(), max_.begin() + std::ptrdiff_t(tiles), 0u);
  for (std::int32_t y = 0; y < region_.height; ++y) {
    const std::uint8_t* row = target.depth + std::int64_t(region_.y + y - target.origin_y) * target.depth_stride;
    const std::int64_t x = region_.x - target.origin_x;
    std::uint32_t* tile_row = max_.data() + std::size_t(y >> tile_bits) * std::size_t(columns_);
    if (d16) {
      record_row(reinterpret_cast<const std::uint16_t*>(row) + x, region_.width, tile_row);
    } else {
      record_row(reinterpret_cast<const std::uint32_t*>(row) + x, region_.width, tile_row);
    }
  }
}

bool DepthTiles::hidden(const Rect& box, std::uint32_t z, CompareFunc compare) const {
  // Only the pixels inside the bounds are ever written.
  const std::int32_t x0 = std::max(box.x, bounds_.x), y0 = std::max(box.y, bounds_.y);
  const std::int32_t x1 = std::min(box.x + box.width, bounds_.x + bounds_.width);
  const std::int32_t y1 = std::min(box.y + box.height, bounds_.y + bounds_.height);
  if (x0 >= x1 || y0 >= y1) return true;
  if (x0 < region_.x || y0 < region_.y || x1 > region_.x + region_.width || y1 > region_.y + region_.height)
    return false;
  // A fragment passes `less` where stored < held, `lequal` where stored <= held:
  // hidden where every tile holds at most stored (less) or stored - 1 (lequal).
  const std::uint32_t stored = z >> depth_shift_;
  if (compare == CompareFunc::lequal && stored == 0) return false;
  const std::uint32_t limit = compare == CompareFunc::lequal ? stored - 1 : stored;
  const std::int32_t tx0 = (x0 - region_.x) >> tile_bits, tx1 = (x1 - 1 - region_.x) >> tile_bits;
  const std::int32_t ty0 = (y0 - region_.y) >> tile_bits, ty1 = (y1 - 1 - region_.y) >> tile_bits;
  for (std::int32_t ty = ty0; ty <= ty1; ++ty) {
    const std::uint32_t* row = max_.data() + std::size_t(ty) * std::size_t(columns_);
    for (std::int32_t tx = tx0; tx <= tx1; ++tx)
      if (row[tx] > limit) return false;
  }
  return true;
}

bool DepthTiles::hidden(const ScreenVertex& a, const ScreenVertex& b, const ScreenVertex& c,
                        CompareFunc compare) const {
  const Rect box = covered_pixels(std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y}), std::max({a.x, b.x, c.x}),
                                  std::max({a.y, b.y, c.y}));
  const std::uint32_t z = std::min({a.z, b.z, c.z});
  return hidden(box, z > depth_stray ? z - depth_stray : 0u, compare);
}

}  // namespace facet::soft

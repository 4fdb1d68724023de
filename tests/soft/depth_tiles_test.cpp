// The coarse depth buffer (depth_tiles.h): each tile's recorded maximum is
// exactly the largest depth of its pixels inside the built region and the
// target's bounds, for both depth formats, a surface origin and a region that
// is not a whole number of tiles; a triangle is tested from its nearest vertex
// less the stray of a stepped depth; and a triangle it calls hidden writes
// nothing when rasterized, over seeded random depth buffers and triangles.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "backends/soft/depth_tiles.h"
#include "backends/soft/snap.h"
#include "backends/soft/span_rasterizer.h"
#include "backends/soft/triangle_setup.h"

namespace facet::test {
namespace {

constexpr int width = 45, height = 37;

struct DepthTarget {
  std::vector<std::uint8_t> color, depth;
  soft::RasterTarget raster;

  DepthTarget(DepthFormat format, std::int32_t origin_x, std::int32_t origin_y, Rect bounds) {
    const int bytes = format == DepthFormat::d16 ? 2 : 4;
    color.assign(std::size_t(width) * height * 4, 0);
    depth.assign(std::size_t(width) * height * std::size_t(bytes), 0xFF);
    raster.color = color.data();
    raster.color_stride = width * 4;
    raster.depth = depth.data();
    raster.depth_stride = width * bytes;
    raster.depth_format = format;
    raster.origin_x = origin_x, raster.origin_y = origin_y;
    raster.bounds = bounds;
  }

  bool d16() const { return raster.depth_format == DepthFormat::d16; }
  // The stored depth at logical pixel (x, y).
  std::uint32_t at(std::int32_t x, std::int32_t y) const {
    const std::size_t i = std::size_t(y - raster.origin_y) * width + std::size_t(x - raster.origin_x);
    return d16() ? std::uint32_t(reinterpret_cast<const std::uint16_t*>(depth.data())[i])
                 : reinterpret_cast<const std::uint32_t*>(depth.data())[i];
  }
  void set(std::int32_t x, std::int32_t y, std::uint32_t z) {
    const std::size_t i = std::size_t(y - raster.origin_y) * width + std::size_t(x - raster.origin_x);
    if (d16()) reinterpret_cast<std::uint16_t*>(depth.data())[i] = std::uint16_t(z);
    else reinterpret_cast<std::uint32_t*>(depth.data())[i] = z;
  }
  // A stored depth as the 0.32 depth hidden() takes.
  std::uint32_t full(std::uint32_t stored) const { return d16() ? stored << 16 : stored; }
};

TEST(DepthTiles, EachTileHoldsTheLargestDepthOfItsPixels) {
  for (DepthFormat format : {DepthFormat::d32, DepthFormat::d16}) {
    SCOPED_TRACE(format == DepthFormat::d16 ? "d16" : "d32");
    const Rect bounds{6, -1, 36, 33};  // the surface spans x 4..48, y -3..33
    DepthTarget target(format, 4, -3, bounds);
    std::mt19937 random(7);
    const std::uint32_t far = target.d16() ? 0xFFFFu : 0xFFFFFFFFu;
    for (std::int32_t y = -3; y < height - 3; ++y)
      for (std::int32_t x = 4; x < width + 4; ++x)
        target.set(x, y, std::uniform_int_distribution<std::uint32_t>(1, far - 1)(random));
    const Rect region{3, 2, 29, 23};  // reaches left of the bounds; 29 x 23 is not whole tiles
    soft::DepthTiles tiles;
    tiles.reserve(bounds);
    tiles.build(target.raster, region);
    const Rect built = intersect(region, bounds);
    int checked = 0;
    for (std::int32_t ty = built.y; ty < built.y + built.height; ty += soft::DepthTiles::tile_size)
      for (std::int32_t tx = built.x; tx < built.x + built.width; tx += soft::DepthTiles::tile_size) {
        const Rect tile = intersect({tx, ty, soft::DepthTiles::tile_size, soft::DepthTiles::tile_size}, built);
        std::uint32_t largest = 0;
        for (std::int32_t y = tile.y; y < tile.y + tile.height; ++y)
          for (std::int32_t x = tile.x; x < tile.x + tile.width; ++x) largest = std::max(largest, target.at(x, y));
        // `less` fails everywhere from the largest depth on; `lequal` only beyond it.
        EXPECT_TRUE(tiles.hidden(tile, target.full(largest), CompareFunc::less));
        EXPECT_FALSE(tiles.hidden(tile, target.full(largest - 1), CompareFunc::less));
        EXPECT_FALSE(tiles.hidden(tile, target.full(largest), CompareFunc::lequal));
        EXPECT_TRUE(tiles.hidden(tile, target.full(largest + 1), CompareFunc::lequal));
        ++checked;
      }
    EXPECT_EQ(checked, 4 * 3);
    // Beyond the built region nothing is known; outside the bounds nothing is drawn.
    EXPECT_FALSE(tiles.hidden({built.x + built.width - 2, built.y, 4, 4}, 0xFFFFFFFFu, CompareFunc::less));
    EXPECT_TRUE(tiles.hidden({bounds.x + bounds.width, 0, 5, 5}, 0, CompareFunc::less));
  }
}

TEST(DepthTiles, NoReservationCallsNothingHidden) {
  DepthTarget target(DepthFormat::d32, 0, 0, {0, 0, width, height});
  soft::DepthTiles tiles;
  tiles.build(target.raster, {0, 0, 16, 16});
  EXPECT_FALSE(tiles.hidden({0, 0, 4, 4}, 0xFFFFFFFFu, CompareFunc::less));
}

// Seeded random triangles over a depth buffer of random depths in the same
// band: whenever the tiles call a triangle hidden (from its vertices, as the
// backend asks), rasterizing it with the same compare writes no pixel.
TEST(DepthTiles, ATriangleCalledHiddenWritesNothing) {
  int hidden = 0, shown = 0;
  for (DepthFormat format : {DepthFormat::d32, DepthFormat::d16})
    for (CompareFunc compare : {CompareFunc::less, CompareFunc::lequal}) {
      const Rect bounds{0, 0, width, height};
      DepthTarget target(format, 0, 0, bounds);
      std::mt19937 random(11 + int(compare));
      const auto between = [&](std::uint32_t lo, std::uint32_t hi) {
        return std::uniform_int_distribution<std::uint32_t>(lo, hi)(random);
      };
      for (std::int32_t y = 0; y < height; ++y)
        for (std::int32_t x = 0; x < width; ++x) {
          const std::uint32_t z = between(0x5000'0000u, 0x6000'0000u);
          target.set(x, y, target.d16() ? z >> 16 : z);
        }
      soft::DepthTiles tiles;
      tiles.reserve(bounds);
      tiles.build(target.raster, bounds);
      soft::RasterState state;
      state.depth_compare = compare;
      for (int i = 0; i < 400; ++i) {
        soft::SnappedVertex v[3];
        for (soft::SnappedVertex& s : v) {
          s.screen.x = std::int32_t(between(0, 16 * width));
          s.screen.y = std::int32_t(between(0, 16 * height));
          s.screen.z = between(0x5800'0000u, 0x7000'0000u);
          for (int c = 0; c < 4; ++c) s.screen.varyings[c] = std::int32_t(between(0, 255u << 16));
          s.q = 1u << soft::perspective_bits;
          soft::mark_unclamped(s.screen);
        }
        soft::TriangleSetup t;
        if (!soft::setup_triangle(v[0], v[1], v[2], CullMode::none, t)) continue;
        if (!tiles.hidden(v[0].screen, v[1].screen, v[2].screen, compare)) {
          ++shown;
          continue;
        }
        ++hidden;
        const std::vector<std::uint8_t> before = target.depth;
        EXPECT_EQ(soft::rasterize_triangle(t, state, target.raster), 0u) << "triangle " << i;
        EXPECT_EQ(target.depth, before) << "triangle " << i;
      }
    }
  EXPECT_GT(hidden, 100);  // both answers are exercised
  EXPECT_GT(shown, 100);
}

// The bound a triangle is tested with: its nearest vertex less depth_stray
// (span_interpolation.h: no stepped depth strays further from the vertices'
// range). Over a buffer holding one depth everywhere, `less` calls the
// triangle hidden exactly when that bound is at or beyond the held depth.
TEST(DepthTiles, ATriangleIsTestedFromItsNearestVertexLessTheStray) {
  const Rect bounds{0, 0, width, height};
  DepthTarget target(DepthFormat::d32, 0, 0, bounds);
  const std::uint32_t held = 0x6000'0000u;
  for (std::int32_t y = 0; y < height; ++y)
    for (std::int32_t x = 0; x < width; ++x) target.set(x, y, held);
  soft::DepthTiles tiles;
  tiles.reserve(bounds);
  tiles.build(target.raster, bounds);
  const auto vertex = [](std::int32_t x, std::int32_t y, std::uint32_t z) {
    soft::ScreenVertex v;
    v.x = x, v.y = y, v.z = z;
    return v;
  };
  for (std::uint32_t nearest = 0; nearest < 3; ++nearest) {
    const auto triangle_with = [&](std::uint32_t z) {
      soft::ScreenVertex v[3] = {vertex(40, 40, 0x7000'0000u), vertex(400, 60, 0x7100'0000u),
                                 vertex(200, 500, 0x7200'0000u)};
      v[nearest].z = z;
      return tiles.hidden(v[0], v[1], v[2], CompareFunc::less);
    };
    EXPECT_TRUE(triangle_with(held + soft::depth_stray));
    EXPECT_FALSE(triangle_with(held + soft::depth_stray - 1));
    EXPECT_FALSE(triangle_with(held));
  }
}

}  // namespace
}  // namespace facet::test

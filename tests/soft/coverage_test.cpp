// Coverage of the scanline rasterizer against an independent reference: exact
// edge functions at pixel centres with the top-left rule (book 4.2.5's fill,
// made exact). Also watertightness: triangles sharing edges cover each pixel
// exactly once, with no gaps.
#include <gtest/gtest.h>

#include <set>

#include "raster_test_util.h"
#include "runtime/core/random.h"

namespace facet::test {
namespace {

constexpr std::int32_t kSize = 32;

// Compares one triangle's coverage with the reference; returns covered pixel count.
int expect_coverage_matches(const FlatTriangle& t, const char* what) {
  BackendStats stats;
  const Canvas canvas = draw_flat({t}, kSize, kSize, &stats);
  int covered = 0;
  for (std::int32_t y = 0; y < kSize; ++y)
    for (std::int32_t x = 0; x < kSize; ++x) {
      const bool expected = reference_covers(t.v, x, y);
      const bool actual = canvas.at(x, y) != 0;
      covered += expected;
      EXPECT_EQ(actual, expected) << what << ": pixel (" << x << ", " << y << ") triangle (" << t.v[0].x << ","
                                  << t.v[0].y << ") (" << t.v[1].x << "," << t.v[1].y << ") (" << t.v[2].x << ","
                                  << t.v[2].y << ")";
      if (actual != expected) return covered;
    }
  EXPECT_EQ(stats.pixels_written, std::uint64_t(covered)) << what;
  return covered;
}

TEST(Coverage, RandomTrianglesMatchReference) {
  Random rng(7);
  int total = 0;
  for (int i = 0; i < 300; ++i) {
    FlatTriangle t;
    for (SubPixel& p : t.v) p = {rng.next_in(-64, kSize * 16 + 64), rng.next_in(-64, kSize * 16 + 64)};
    total += expect_coverage_matches(t, "random");
  }
  EXPECT_GT(total, 1000) << "the random triangles should cover something";
}

TEST(Coverage, VerticesOnPixelCentres) {
  Random rng(11);
  for (int i = 0; i < 200; ++i) {
    FlatTriangle t;
    for (SubPixel& p : t.v) p = {16 * rng.next_in(0, kSize - 1) + 8, 16 * rng.next_in(0, kSize - 1) + 8};
    expect_coverage_matches(t, "on centres");
  }
}

TEST(Coverage, VerticesOnPixelEdges) {
  Random rng(13);
  for (int i = 0; i < 200; ++i) {
    FlatTriangle t;
    for (SubPixel& p : t.v) p = {16 * rng.next_in(0, kSize), 16 * rng.next_in(0, kSize)};
    expect_coverage_matches(t, "on edges");
  }
}

TEST(Coverage, AxisAlignedRightTriangleFollowsTopLeftRule) {
  // Legs along pixel-centre lines: the top edge (y = 8.5) and left edge (x = 4.5)
  // include their centres; the hypotenuse excludes centres exactly on it.
  const FlatTriangle t{{{16 * 4 + 8, 16 * 8 + 8}, {16 * 12 + 8, 16 * 8 + 8}, {16 * 4 + 8, 16 * 16 + 8}}};
  const int covered = expect_coverage_matches(t, "right triangle");
  // Rows 8..15 at columns 4..(11 - k): 8 + 7 + ... + 1 = 36 centres strictly or on top/left.
  EXPECT_EQ(covered, 36);
}

TEST(Coverage, SliversAndSubPixelTriangles) {
  Random rng(17);
  for (int i = 0; i < 300; ++i) {
    const SubPixel a{rng.next_in(0, kSize * 16), rng.next_in(0, kSize * 16)};
    FlatTriangle sliver{{a,
                         {a.x + rng.next_in(-300, 300), a.y + rng.next_in(-300, 300)},
                         {a.x + rng.next_in(-2, 2), a.y + rng.next_in(-2, 2)}}};
    expect_coverage_matches(sliver, "sliver");
    FlatTriangle tiny{{a,
                       {a.x + rng.next_in(-16, 16), a.y + rng.next_in(-16, 16)},
                       {a.x + rng.next_in(-16, 16), a.y + rng.next_in(-16, 16)}}};
    expect_coverage_matches(tiny, "sub-pixel");
  }
}

// A fan of triangles around a centre: the union is covered once, no gaps.
TEST(Watertight, FanCoversEachPixelOnce) {
  const SubPixel centre{16 * 16 + 3, 16 * 16 + 5};
  const SubPixel rim[] = {{20, 30}, {260, 2}, {500, 40}, {510, 260}, {490, 500}, {250, 509}, {7, 480}, {3, 250}};
  std::vector<FlatTriangle> fan;
  for (int i = 0; i < 8; ++i)
    fan.push_back({{centre, rim[i], rim[(i + 1) % 8]}, 0x010101u * std::uint32_t(20 + 25 * i)});
  BackendStats stats;
  const Canvas canvas = draw_flat(fan, kSize, kSize, &stats);
  std::uint64_t covered = 0, expected = 0;
  for (std::int32_t y = 0; y < kSize; ++y)
    for (std::int32_t x = 0; x < kSize; ++x) {
      int owners = 0;
      for (const FlatTriangle& t : fan) owners += reference_covers(t.v, x, y);
      EXPECT_LE(owners, 1) << "reference: pixel owned twice";
      expected += owners;
      covered += canvas.at(x, y) != 0;
    }
  EXPECT_EQ(covered, expected);
  EXPECT_EQ(stats.pixels_written, covered) << "a pixel was written twice";
  EXPECT_GT(covered, 800u);
}

// A jittered grid larger than the viewport: every pixel is covered exactly once.
TEST(Watertight, JitteredGridCoversEveryPixelOnce) {
  Random rng(23);
  constexpr int n = 9;
  SubPixel grid[n][n];
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const bool border = i == 0 || j == 0 || i == n - 1 || j == n - 1;
      const std::int64_t jitter_x = border ? 0 : rng.next_in(-20, 20), jitter_y = border ? 0 : rng.next_in(-20, 20);
      grid[j][i] = {-40 + i * 74 + jitter_x, -40 + j * 74 + jitter_y};
    }
  std::vector<FlatTriangle> tris;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      tris.push_back({{grid[j][i], grid[j][i + 1], grid[j + 1][i]}, 0xFF0000});
      tris.push_back({{grid[j][i + 1], grid[j + 1][i + 1], grid[j + 1][i]}, 0x00FF00});
    }
  BackendStats stats;
  const Canvas canvas = draw_flat(tris, kSize, kSize, &stats);
  for (std::int32_t y = 0; y < kSize; ++y)
    for (std::int32_t x = 0; x < kSize; ++x) ASSERT_NE(canvas.at(x, y), 0u) << "gap at " << x << ", " << y;
  EXPECT_EQ(stats.pixels_written, std::uint64_t(kSize * kSize)) << "some pixel was drawn twice";
}

TEST(Culling, WindingSelectsFaces) {
  // Image coordinates, y down: a -> c -> b runs down, right, back up-left, which
  // is counter-clockwise on the screen and in NDC: front-facing.
  const SubPixel a{16, 16}, b{400, 16}, c{16, 400};
  const FlatTriangle front{{a, c, b}}, back{{a, b, c}};
  auto drawn = [](const FlatTriangle& t, CullMode cull) {
    BackendStats stats;
    draw_flat({t}, kSize, kSize, &stats, cull);
    return stats.pixels_written > 0;
  };
  EXPECT_TRUE(drawn(front, CullMode::back));
  EXPECT_FALSE(drawn(back, CullMode::back));
  EXPECT_FALSE(drawn(front, CullMode::front));
  EXPECT_TRUE(drawn(back, CullMode::front));
  EXPECT_TRUE(drawn(front, CullMode::none));
  EXPECT_TRUE(drawn(back, CullMode::none));
}

}  // namespace
}  // namespace facet::test

// setup_triangle (triangle_setup.h) in place and from copies: a clockwise-in-NDC
// (negative area) triangle is reordered, and both forms give the same setup.
#include <gtest/gtest.h>

#include <cstdint>

#include "backends/soft/triangle_setup.h"

namespace facet::soft {
namespace {

SnappedVertex vertex(std::int32_t x, std::int32_t y, std::uint32_t q) {
  SnappedVertex v;
  v.screen.x = x, v.screen.y = y, v.q = q;
  return v;
}

void expect_same_edge(const EdgeFunction& e, std::int64_t a, std::int64_t b, std::int64_t c, bool top_left) {
  EXPECT_EQ(e.a, a);
  EXPECT_EQ(e.b, b);
  EXPECT_EQ(e.c, c);
  EXPECT_EQ(e.top_left, top_left);
}

// (0, 0), (0, 2), (2, 0) pixels in 28.4: area (0)(0) - (32)(32) = -1024, so
// v[1] and v[2] swap places and every edge is worked out by hand from the
// swapped order (edge i joins v[i + 1] to v[i + 2]).
TEST(TriangleSetup, InPlaceSwapsANegativeAreaAndSetsEveryField) {
  TriangleSetup t;
  t.v[0] = vertex(0, 0, 100);
  t.v[1] = vertex(0, 32, 200);
  t.v[2] = vertex(32, 0, 300);
  ASSERT_TRUE(setup_triangle(CullMode::none, t));
  EXPECT_EQ(t.v[1].q, 300u);
  EXPECT_EQ(t.v[2].q, 200u);
  EXPECT_EQ(t.area2, 1024);
  expect_same_edge(t.edge[0], -32, -32, 1024, false);
  expect_same_edge(t.edge[1], 32, 0, 0, true);
  expect_same_edge(t.edge[2], 0, 32, 0, true);
  EXPECT_EQ(t.inv_area, std::uint64_t(1) << 50);
  EXPECT_TRUE(t.front_facing);
  EXPECT_EQ(t.min_x, 0);
  EXPECT_EQ(t.max_x, 1);
  EXPECT_EQ(t.min_y, 0);
  EXPECT_EQ(t.max_y, 1);
  EXPECT_FALSE(setup_triangle(CullMode::back, t));  // now a positive area: its back, culled
}

TEST(TriangleSetup, InPlaceMatchesTheCopyingForm) {
  const SnappedVertex a = vertex(17, 5, 65536), b = vertex(301, 77, 40000), c = vertex(90, 260, 512);
  for (int order = 0; order < 2; ++order) {
    TriangleSetup copied, in_place;
    const SnappedVertex& v1 = order ? c : b;
    const SnappedVertex& v2 = order ? b : c;
    ASSERT_TRUE(setup_triangle(a, v1, v2, CullMode::none, copied));
    in_place.v[0] = a, in_place.v[1] = v1, in_place.v[2] = v2;
    ASSERT_TRUE(setup_triangle(CullMode::none, in_place));
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(in_place.v[i].q, copied.v[i].q);
      expect_same_edge(in_place.edge[i], copied.edge[i].a, copied.edge[i].b, copied.edge[i].c, copied.edge[i].top_left);
    }
    EXPECT_EQ(in_place.area2, copied.area2);
    EXPECT_EQ(in_place.inv_area, copied.inv_area);
    EXPECT_EQ(in_place.front_facing, order == 1);
    EXPECT_EQ(in_place.front_facing, copied.front_facing);
    EXPECT_EQ(in_place.max_x, copied.max_x);
    EXPECT_EQ(in_place.max_y, copied.max_y);
  }
}

}  // namespace
}  // namespace facet::soft

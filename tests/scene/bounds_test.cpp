// Bounds, frusta and 16-bit index narrowing.
#include "runtime/scene/bounds.h"

#include <gtest/gtest.h>

#include "runtime/math/transform.h"
#include "runtime/scene/index_narrowing.h"

namespace facet {
namespace {

TEST(Bounds, BoxOfPointsHoldsThemExactly) {
  const float points[] = {1, -2, 3, -4, 5, 0, 2, 2, -6};
  const Aabb box = aabb_of_points(points, 3);
  EXPECT_EQ(box.min, glm::vec3(-4, -2, -6));
  EXPECT_EQ(box.max, glm::vec3(2, 5, 3));
}

TEST(Bounds, TransformedBoxHoldsTheTransformedCorners) {
  // A quarter turn about Z (x -> y, y -> -x), exact, then a move by (10, 0, 1).
  const glm::mat4 m(glm::vec4(0, 1, 0, 0), glm::vec4(-1, 0, 0, 0), glm::vec4(0, 0, 1, 0), glm::vec4(10, 0, 1, 1));
  const Aabb box = transform_aabb({{0, 0, 0}, {2, 1, 0}}, m);
  EXPECT_EQ(box.min, glm::vec3(9, 0, 1));
  EXPECT_EQ(box.max, glm::vec3(10, 2, 1));
}

TEST(Bounds, FrustumKeepsInsideAndStraddlingBoxesAndRejectsOutsideOnes) {
  // 90 degrees, square: at distance d the view is [-d, d] in x and y.
  const Frustum f = frustum_from_matrix(math::perspective(1.5707963f, 1.0f, 1.0f, 10.0f));
  EXPECT_FALSE(outside_frustum(f, {{-1, -1, -6}, {1, 1, -4}}));    // inside
  EXPECT_FALSE(outside_frustum(f, {{4, -1, -6}, {6, 1, -4}}));     // across the right plane
  EXPECT_FALSE(outside_frustum(f, {{-1, -1, -1.5f}, {1, 1, 0}}));  // across the near plane
  EXPECT_TRUE(outside_frustum(f, {{7, -1, -6}, {9, 1, -4}}));      // right of it
  EXPECT_TRUE(outside_frustum(f, {{-1, 7, -6}, {1, 9, -4}}));      // above it
  EXPECT_TRUE(outside_frustum(f, {{-1, -1, 4}, {1, 1, 6}}));       // behind the eye
  EXPECT_TRUE(outside_frustum(f, {{-1, -1, -13}, {1, 1, -11}}));   // beyond the far plane
}

TEST(IndexNarrowing, IndicesUpTo0xFFFFBecome16Bit) {
  MeshData data;
  data.indices32 = {0, 65535, 7};
  EXPECT_TRUE(narrow_indices(data));
  EXPECT_EQ(data.indices16, (std::vector<std::uint16_t>{0, 65535, 7}));
  EXPECT_TRUE(data.indices32.empty());
}

TEST(IndexNarrowing, A17BitIndexKeeps32Bits) {
  MeshData data;
  data.indices32 = {0, 65536, 7};
  EXPECT_FALSE(narrow_indices(data));
  EXPECT_EQ(data.indices32, (std::vector<std::uint32_t>{0, 65536, 7}));
  EXPECT_TRUE(data.indices16.empty());
}

TEST(IndexNarrowing, NothingToNarrowWithout32BitIndices) {
  MeshData data;
  data.indices16 = {0, 1, 2};
  EXPECT_FALSE(narrow_indices(data));
  EXPECT_EQ(data.indices16.size(), 3u);
}

}  // namespace
}  // namespace facet

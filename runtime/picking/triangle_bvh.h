// A bounding-volume hierarchy over one primitive's triangles (book 5.3): a
// binary tree of axis-aligned boxes, built once, that lets a ray test the few
// triangles whose boxes it crosses instead of all of them. Built top down,
// splitting at the median centroid along the longest axis (balanced, so its
// depth is about log2(triangles / leaf size)); refitted in place, without
// allocating, when the vertices move under the same triangles (a skinned or
// morphed primitive posed again), since its topology stays valid, only its boxes
// grow or shrink.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "runtime/scene/bounds.h"

namespace facet {

// Triangle k has the vertices indices[3k], indices[3k + 1], indices[3k + 2] of the
// xyz array `positions`.
struct TriangleSoup {
  const float* positions = nullptr;
  const std::uint32_t* indices = nullptr;
  std::uint32_t triangle_count = 0;

  glm::vec3 vertex(std::uint32_t triangle, int corner) const {
    const float* p = positions + 3 * std::size_t(indices[3 * std::size_t(triangle) + corner]);
    return {p[0], p[1], p[2]};
  }
};

class TriangleBvh {
 public:
  static constexpr std::uint32_t leaf_triangles = 4;
  static constexpr std::uint32_t max_depth = 64;  // the fixed traversal stack (pick allocates nothing)

  struct Node {
    Aabb box;
    // Leaf (count > 0): triangles order()[first, first + count). Inner: children
    // first and first + 1, both after this node in nodes().
    std::uint32_t first = 0;
    std::uint32_t count = 0;
  };

  TriangleBvh() = default;
  // Builds over `soup` (allocates: once, at PickScene creation).
  explicit TriangleBvh(const TriangleSoup& soup);

  // New boxes for moved vertices of the same triangles, bottom up; allocates nothing.
  void refit(const TriangleSoup& soup);

  const std::vector<Node>& nodes() const { return nodes_; }
  const std::vector<std::uint32_t>& order() const { return order_; }
  std::uint32_t depth() const { return depth_; }
  bool empty() const { return nodes_.empty(); }

 private:
  std::vector<Node> nodes_;
  std::vector<std::uint32_t> order_;  // triangle indices, grouped by leaf
  std::uint32_t depth_ = 0;
};

}  // namespace facet

#include "runtime/picking/triangle_bvh.h"

#include <algorithm>
#include <glm/common.hpp>

#include "runtime/core/check.h"

namespace facet {
namespace {

Aabb empty_box() {
  const float big = 3.0e38f;
  return {{big, big, big}, {-big, -big, -big}};
}

void grow(Aabb& box, const glm::vec3& p) {
  box.min = glm::min(box.min, p);
  box.max = glm::max(box.max, p);
}

void grow(Aabb& box, const Aabb& other) {
  box.min = glm::min(box.min, other.min);
  box.max = glm::max(box.max, other.max);
}

Aabb triangles_box(const TriangleSoup& soup, const std::uint32_t* triangles, std::uint32_t count) {
  Aabb box = empty_box();
  for (std::uint32_t i = 0; i < count; ++i)
    for (int c = 0; c < 3; ++c) grow(box, soup.vertex(triangles[i], c));
  return box;
}

glm::vec3 centroid(const TriangleSoup& soup, std::uint32_t triangle) {
  return (soup.vertex(triangle, 0) + soup.vertex(triangle, 1) + soup.vertex(triangle, 2)) / 3.0f;
}

int longest_axis(const Aabb& box) {
  const glm::vec3 e = box.max - box.min;
  return e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
}

struct Pending {
  std::uint32_t node, first, count, depth;
};

}  // namespace

// Top down (book 5.3): a node's triangles split at the median centroid of its
// longest centroid axis, so that every level halves the work and the depth stays
// about log2(n / leaf_triangles).
TriangleBvh::TriangleBvh(const TriangleSoup& soup) {
  if (soup.triangle_count == 0) return;
  order_.resize(soup.triangle_count);
  for (std::uint32_t i = 0; i < soup.triangle_count; ++i) order_[i] = i;
  nodes_.reserve(2 * std::size_t(soup.triangle_count / leaf_triangles + 1));
  nodes_.push_back({});
  std::vector<Pending> work{{0, 0, soup.triangle_count, 1}};
  while (!work.empty()) {
    const Pending p = work.back();
    work.pop_back();
    depth_ = std::max(depth_, p.depth);
    std::uint32_t* tris = order_.data() + p.first;
    nodes_[p.node].box = triangles_box(soup, tris, p.count);
    if (p.count <= leaf_triangles) {
      nodes_[p.node].first = p.first;
      nodes_[p.node].count = p.count;
      continue;
    }
    Aabb centres = empty_box();
    for (std::uint32_t i = 0; i < p.count; ++i) grow(centres, centroid(soup, tris[i]));
    const int axis = longest_axis(centres);
    const std::uint32_t half = p.count / 2;
    std::nth_element(tris, tris + half, tris + p.count, [&](std::uint32_t a, std::uint32_t b) {
      return centroid(soup, a)[axis] < centroid(soup, b)[axis];
    });
    const std::uint32_t children = static_cast<std::uint32_t>(nodes_.size());
    nodes_[p.node].first = children;
    nodes_.push_back({});
    nodes_.push_back({});
    work.push_back({children, p.first, half, p.depth + 1});
    work.push_back({children + 1, p.first + half, p.count - half, p.depth + 1});
  }
  FACET_CHECK(depth_ <= max_depth, "TriangleBvh: deeper than the traversal stack");
}

// Children come after their parent in nodes_, so one backward pass sees every
// child before its parent.
void TriangleBvh::refit(const TriangleSoup& soup) {
  for (std::size_t i = nodes_.size(); i-- > 0;) {
    Node& node = nodes_[i];
    if (node.count > 0) {
      node.box = triangles_box(soup, order_.data() + node.first, node.count);
    } else {
      node.box = nodes_[node.first].box;
      grow(node.box, nodes_[node.first + 1].box);
    }
  }
}

}  // namespace facet

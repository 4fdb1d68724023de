// Axis-aligned bounding boxes and view frusta, for culling whole primitives before
// any vertex is transformed: book 4.2.7 (L2347) names frustum culling of bounds,
// before clipping, the biggest saving it leaves out of scope. Float and GLM, with
// + - * / only, as all per-object setup (docs/CONTRIBUTING.md).
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

namespace facet {

struct Aabb {
  glm::vec3 min = {0, 0, 0};
  glm::vec3 max = {0, 0, 0};

  glm::vec3 center() const { return 0.5f * (min + max); }
  glm::vec3 half_extent() const { return 0.5f * (max - min); }
};

// The smallest box holding `count` points stored as xyz triples; count 0 gives the
// empty box at the origin.
Aabb aabb_of_points(const float* xyz, std::uint32_t count);

// The smallest box holding the transformed box's corners when M is affine (Arvo's
// bound): centre M c, half extent |M3x3| e.
Aabb transform_aabb(const Aabb& box, const glm::mat4& m);

// Six planes (a, b, c, d), inside where a x + b y + c z + d >= 0, extracted from a
// view-projection matrix by adding and subtracting its rows (Gribb and Hartmann):
// left, right, bottom, top, near, far. An infinite projection's far plane comes out
// as (0, 0, 0, positive): every point is inside it.
struct Frustum {
  glm::vec4 planes[6];
};

Frustum frustum_from_matrix(const glm::mat4& view_projection);

// True when the box lies wholly outside one of the planes, so nothing of it can be
// seen. Conservative: a box near a frustum corner may be kept although it is
// outside; a box straddling a plane is always kept.
bool outside_frustum(const Frustum& frustum, const Aabb& box);

}  // namespace facet

#include "runtime/scene/bounds.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace facet {

Aabb aabb_of_points(const float* xyz, std::uint32_t count) {
  if (count == 0) return {};
  Aabb box{{xyz[0], xyz[1], xyz[2]}, {xyz[0], xyz[1], xyz[2]}};
  for (std::uint32_t i = 1; i < count; ++i) {
    const glm::vec3 p(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    box.min = glm::min(box.min, p);
    box.max = glm::max(box.max, p);
  }
  return box;
}

Aabb transform_aabb(const Aabb& box, const glm::mat4& m) {
  const glm::vec3 c = glm::vec3(m * glm::vec4(box.center(), 1.0f));
  const glm::vec3 e = box.half_extent();
  glm::vec3 extent(0.0f);
  for (int column = 0; column < 3; ++column) extent += glm::abs(glm::vec3(m[column])) * e[column];
  return {c - extent, c + extent};
}

Frustum frustum_from_matrix(const glm::mat4& view_projection) {
  // clip = M p; a point is inside when -w <= x, y, z <= w, i.e. row3 +- row_i >= 0.
  glm::vec4 row[4];
  for (int r = 0; r < 4; ++r)
    row[r] = {view_projection[0][r], view_projection[1][r], view_projection[2][r], view_projection[3][r]};
  return {{row[3] + row[0], row[3] - row[0], row[3] + row[1], row[3] - row[1], row[3] + row[2], row[3] - row[2]}};
}

bool outside_frustum(const Frustum& frustum, const Aabb& box) {
  const glm::vec3 c = box.center();
  const glm::vec3 e = box.half_extent();
  for (const glm::vec4& plane : frustum.planes) {
    const glm::vec3 n(plane);
    // The box corner furthest along the plane's normal is c + e * sign(n).
    if (glm::dot(n, c) + glm::dot(glm::abs(n), e) + plane.w < 0.0f) return true;
  }
  return false;
}

}  // namespace facet

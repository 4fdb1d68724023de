#include "runtime/picking/intersect.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <limits>

namespace facet {

BoxRay box_ray(const glm::vec3& origin, const glm::vec3& direction) {
  const float inf = std::numeric_limits<float>::infinity();
  BoxRay ray{origin, {}};
  for (int a = 0; a < 3; ++a)
    ray.inverse_direction[a] = direction[a] != 0.0f ? 1.0f / direction[a] : (std::signbit(direction[a]) ? -inf : inf);
  return ray;
}

// The slab test (book 2.9): the ray is inside the box where it is inside all three
// pairs of planes at once. An axis the ray does not move along gives 0 * inf
// (NaN) only when the origin lies on that slab's plane; max/min below drop a NaN
// operand, so that such a ray is kept, not lost.
bool ray_hits_box(const BoxRay& ray, const Aabb& box, float t_min, float t_max, float* t_entry) {
  float enter = t_min, leave = t_max;
  for (int a = 0; a < 3; ++a) {
    float t0 = (box.min[a] - ray.origin[a]) * ray.inverse_direction[a];
    float t1 = (box.max[a] - ray.origin[a]) * ray.inverse_direction[a];
    if (t0 > t1) std::swap(t0, t1);
    enter = t0 > enter ? t0 : enter;
    leave = t1 < leave ? t1 : leave;
    if (enter > leave) return false;
  }
  *t_entry = enter;
  return true;
}

// Moller-Trumbore (book 2.8): solve origin + t d = p0 + u e1 + v e2 by Cramer's
// rule. det = e1 . (d x e2) = -d . (e1 x e2): positive when the ray runs against
// the counter-clockwise normal, that is when it meets the front face.
bool ray_hits_triangle(const glm::vec3& origin, const glm::vec3& direction, const glm::vec3& p0, const glm::vec3& p1,
                       const glm::vec3& p2, float t_min, float t_max, TriangleHit* hit) {
  const glm::vec3 e1 = p1 - p0, e2 = p2 - p0;
  const glm::vec3 pvec = glm::cross(direction, e2);
  const float det = glm::dot(e1, pvec);
  if (det == 0.0f || !std::isfinite(det)) return false;
  const float inv_det = 1.0f / det;
  const glm::vec3 tvec = origin - p0;
  const float u = glm::dot(tvec, pvec) * inv_det;
  if (!(u >= 0.0f && u <= 1.0f)) return false;
  const glm::vec3 qvec = glm::cross(tvec, e1);
  const float v = glm::dot(direction, qvec) * inv_det;
  if (!(v >= 0.0f && u + v <= 1.0f)) return false;
  const float t = glm::dot(e2, qvec) * inv_det;
  if (!(t >= t_min && t <= t_max)) return false;
  *hit = {t, u, v, det > 0.0f};
  return true;
}

}  // namespace facet

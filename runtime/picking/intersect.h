// Ray-box and ray-triangle intersection, the two tests a pick is made of: the
// slab test against axis-aligned boxes (book 2.9, bounding volumes) to skip
// whole primitives and hierarchy nodes, and the exact ray-triangle test (book
// 2.8, in the Moller-Trumbore form: barycentrics and distance from one 3x3
// determinant, Cramer's rule, without the triangle's plane). Float and GLM, like
// all per-object setup (docs/CONTRIBUTING.md). The ray here need not have unit
// direction: t is in units of its direction's length.
#pragma once

#include <glm/vec3.hpp>

#include "runtime/scene/bounds.h"

namespace facet {

// A ray prepared for many box tests: 1 / direction per axis (+-infinity on an
// axis the ray does not move along).
struct BoxRay {
  glm::vec3 origin;
  glm::vec3 inverse_direction;
};

BoxRay box_ray(const glm::vec3& origin, const glm::vec3& direction);

// True when origin + t direction meets the box for some t in [t_min, t_max];
// *t_entry is then the first such t. Boundaries count as inside.
bool ray_hits_box(const BoxRay& ray, const Aabb& box, float t_min, float t_max, float* t_entry);

struct TriangleHit {
  float t = 0.0f;
  float u = 0.0f, v = 0.0f;  // the point is (1 - u - v) p0 + u p1 + v p2
  bool front = false;        // the ray meets the side where p0 p1 p2 turn counter-clockwise
};

// The ray's hit on triangle p0 p1 p2 with t in [t_min, t_max], edges and
// vertices included (u, v >= 0, u + v <= 1). A ray in the triangle's plane
// (determinant 0, the grazing case) and a degenerate triangle are not hit.
bool ray_hits_triangle(const glm::vec3& origin, const glm::vec3& direction, const glm::vec3& p0, const glm::vec3& p1,
                       const glm::vec3& p2, float t_min, float t_max, TriangleHit* hit);

}  // namespace facet

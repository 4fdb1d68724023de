// See transform.h. Every entry is built from + - * /, sqrt (correctly rounded by
// IEEE 754, so the same everywhere) and facet's own sin, cos and tan.
#include "runtime/math/transform.h"

#include <glm/geometric.hpp>

#include "runtime/core/check.h"
#include "runtime/math/trig.h"

namespace facet::math {

glm::mat4 perspective(float fovy_radians, float aspect, float near, float far) {
  FACET_CHECK(fovy_radians > 0.0f && fovy_radians < 3.14159265f, "perspective: fovy must be in (0, pi)");
  FACET_CHECK(aspect > 0.0f, "perspective: aspect must be positive");
  FACET_CHECK(near > 0.0f && far > near, "perspective: needs 0 < near < far");
  const float focal = 1.0f / math::tan(0.5f * fovy_radians);
  glm::mat4 m(0.0f);
  m[0][0] = focal / aspect;
  m[1][1] = focal;
  m[2][2] = -(far + near) / (far - near);
  m[2][3] = -1.0f;
  m[3][2] = -(2.0f * far * near) / (far - near);
  return m;
}

glm::mat4 orthographic(float left, float right, float bottom, float top, float near, float far) {
  FACET_CHECK(left != right && bottom != top && near != far, "orthographic: the box is empty");
  glm::mat4 m(1.0f);
  m[0][0] = 2.0f / (right - left);
  m[1][1] = 2.0f / (top - bottom);
  m[2][2] = -2.0f / (far - near);
  m[3][0] = -(right + left) / (right - left);
  m[3][1] = -(top + bottom) / (top - bottom);
  m[3][2] = -(far + near) / (far - near);
  return m;
}

bool look_at_defined(const glm::vec3& eye, const glm::vec3& center, const glm::vec3& up) {
  const glm::vec3 view = center - eye;
  if (!(glm::dot(view, view) > 0.0f)) return false;  // false for NaN too
  const glm::vec3 side_unnormalized = glm::cross(glm::normalize(view), up);
  return glm::dot(side_unnormalized, side_unnormalized) > 0.0f;
}

glm::mat4 look_at(const glm::vec3& eye, const glm::vec3& center, const glm::vec3& up) {
  const glm::vec3 view = center - eye;
  FACET_CHECK(glm::dot(view, view) > 0.0f, "look_at: eye and center are the same point");
  const glm::vec3 forward = glm::normalize(view);
  const glm::vec3 side_unnormalized = glm::cross(forward, up);
  FACET_CHECK(glm::dot(side_unnormalized, side_unnormalized) > 0.0f, "look_at: up is parallel to the view");
  const glm::vec3 side = glm::normalize(side_unnormalized);
  const glm::vec3 camera_up = glm::cross(side, forward);
  // Rows are the camera's axes (side, up, -forward); the last column moves eye to the origin.
  glm::mat4 m(1.0f);
  for (int i = 0; i < 3; ++i) {
    m[i][0] = side[i];
    m[i][1] = camera_up[i];
    m[i][2] = -forward[i];
  }
  m[3][0] = -glm::dot(side, eye);
  m[3][1] = -glm::dot(camera_up, eye);
  m[3][2] = glm::dot(forward, eye);
  return m;
}

glm::mat4 rotate(float angle_radians, const glm::vec3& axis) {
  FACET_CHECK(glm::dot(axis, axis) > 0.0f, "rotate: the axis is zero");
  const glm::vec3 a = glm::normalize(axis);
  const float c = math::cos(angle_radians);
  const float s = math::sin(angle_radians);
  const float t = 1.0f - c;
  // R = c I + s [a]x + (1 - c) a a^T, written out by columns.
  glm::mat4 m(1.0f);
  m[0][0] = t * a.x * a.x + c;
  m[0][1] = t * a.x * a.y + s * a.z;
  m[0][2] = t * a.x * a.z - s * a.y;
  m[1][0] = t * a.x * a.y - s * a.z;
  m[1][1] = t * a.y * a.y + c;
  m[1][2] = t * a.y * a.z + s * a.x;
  m[2][0] = t * a.x * a.z + s * a.y;
  m[2][1] = t * a.y * a.z - s * a.x;
  m[2][2] = t * a.z * a.z + c;
  return m;
}

}  // namespace facet::math

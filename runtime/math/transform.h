// Float 4x4 transforms for per-object setup, in OpenGL's conventions: right-handed,
// column vectors (p' = M p, book 2.12), the camera looking down -Z, NDC z in
// [-1, 1]. They match glm::perspective, glm::ortho, glm::lookAt and glm::rotate,
// but take their trig from math/trig.h instead of libm, so that the matrices are
// the same bits on every CPU. (glm::translate and glm::scale use no trig and can
// be used as they are.) Nonsensical arguments (a zero axis, near == far) are the
// caller's bug and fail FACET_CHECK.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace facet::math {

// fovy_radians in (0, pi), aspect = width / height > 0, 0 < near < far.
glm::mat4 perspective(float fovy_radians, float aspect, float near, float far);

// Maps the box [left, right] x [bottom, top] x [-near, -far] to NDC.
glm::mat4 orthographic(float left, float right, float bottom, float top, float near, float far);

// World to view: eye at the origin, center on -Z, up in the Y-Z half plane.
// eye != center, and up not parallel to center - eye (FACET_CHECK: a caller
// whose eye comes from data asks look_at_defined first).
glm::mat4 look_at(const glm::vec3& eye, const glm::vec3& center, const glm::vec3& up);

// Whether look_at(eye, center, up) meets its conditions, by the same float
// expressions it checks: false where the two points round to one, where up is
// parallel to the view in float, or where either is not finite.
bool look_at_defined(const glm::vec3& eye, const glm::vec3& center, const glm::vec3& up);

// Counter-clockwise rotation by angle_radians about axis (any non-zero length),
// looking from the axis tip towards the origin: Rodrigues' formula, book 2.12.5.
glm::mat4 rotate(float angle_radians, const glm::vec3& axis);

}  // namespace facet::math

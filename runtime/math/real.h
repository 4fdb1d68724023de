// facet::real is the number type of everything per vertex and per frame
// (transforms, vertex lighting, clipping; later skinning, animation, particles):
// float, or Q16.16 fixed point when built with FACET_FIXED_POINT. Scene code is
// written once over real, rvec2..4 and rmat3/rmat4, whose shape follows GLM's
// (members x y z w, column-major matrices m[column][row], free dot/cross/normalize).
// Per-object setup (building matrices, inverses) stays in float and GLM in both
// builds and converts with to_real() once per object.
#pragma once

#include <glm/common.hpp>  // mix, min, max, clamp on rvecs in float builds
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#if FACET_FIXED_POINT
#include "runtime/math/fixed.h"
#include "runtime/math/fixed_vec.h"
#endif

namespace facet {

#if FACET_FIXED_POINT
using real = math::Fixed16;
using rvec2 = math::FixedVec2;
using rvec3 = math::FixedVec3;
using rvec4 = math::FixedVec4;
using rmat3 = math::FixedMat3;
using rmat4 = math::FixedMat4;
constexpr bool real_is_fixed = true;

// Conversions round to nearest and saturate to Q16.16's range (fixed.h).
inline real to_real(float v) { return real(v); }
inline rvec2 to_real(const glm::vec2& v) { return {real(v.x), real(v.y)}; }
inline rvec3 to_real(const glm::vec3& v) { return {real(v.x), real(v.y), real(v.z)}; }
inline rvec4 to_real(const glm::vec4& v) { return {real(v.x), real(v.y), real(v.z), real(v.w)}; }
inline rmat3 to_real(const glm::mat3& m) { return {to_real(m[0]), to_real(m[1]), to_real(m[2])}; }
inline rmat4 to_real(const glm::mat4& m) { return {to_real(m[0]), to_real(m[1]), to_real(m[2]), to_real(m[3])}; }
inline float to_float(real v) { return math::to_float(v); }
inline glm::vec3 to_float(const rvec3& v) { return {to_float(v.x), to_float(v.y), to_float(v.z)}; }
inline glm::vec4 to_float(const rvec4& v) { return {to_float(v.x), to_float(v.y), to_float(v.z), to_float(v.w)}; }
#else
using real = float;
using rvec2 = glm::vec2;
using rvec3 = glm::vec3;
using rvec4 = glm::vec4;
using rmat3 = glm::mat3;
using rmat4 = glm::mat4;
constexpr bool real_is_fixed = false;

inline real to_real(float v) { return v; }
inline rvec2 to_real(const glm::vec2& v) { return v; }
inline rvec3 to_real(const glm::vec3& v) { return v; }
inline rvec4 to_real(const glm::vec4& v) { return v; }
inline rmat3 to_real(const glm::mat3& m) { return m; }
inline rmat4 to_real(const glm::mat4& m) { return m; }
inline float to_float(real v) { return v; }
inline glm::vec3 to_float(const rvec3& v) { return v; }
inline glm::vec4 to_float(const rvec4& v) { return v; }
#endif

}  // namespace facet

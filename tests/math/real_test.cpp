// real.h in whichever build this is (float or FACET_FIXED_POINT): conversions,
// and vertex-stage code written once over real / rvec / rmat, compiled and
// checked against a float GLM reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

#include "runtime/core/random.h"
#include "runtime/math/real.h"
#include "runtime/math/transform.h"
#include "tests/math/test_support.h"

namespace facet {
namespace {

static_assert(real_is_fixed == (FACET_FIXED_POINT != 0));

// The tolerance of a float build is float's; a fixed build's is a few Q16.16 steps.
constexpr float tolerance = real_is_fixed ? 2e-4f : 1e-5f;

TEST(Real, ConversionsRoundTripRepresentableValues) {
  EXPECT_EQ(to_float(to_real(1.5f)), 1.5f);
  EXPECT_EQ(to_float(to_real(-0.25f)), -0.25f);
  const glm::vec3 v3(1.0f, -2.5f, 1000.125f);
  EXPECT_EQ(to_float(to_real(v3)), v3);
  const glm::vec4 v4(0.5f, -3.0f, 2.0f, 1.0f);
  EXPECT_EQ(to_float(to_real(v4)), v4);
  const rvec2 v2 = to_real(glm::vec2(4.0f, -8.0f));
  EXPECT_EQ(to_float(v2.x), 4.0f);
  EXPECT_EQ(to_float(v2.y), -8.0f);
  const glm::mat4 m(glm::vec4(1, 2, 3, 4), glm::vec4(5, 6, 7, 8), glm::vec4(-1, -2, -3, -4), glm::vec4(0.5f));
  const rmat4 rm = to_real(m);
  for (int c = 0; c < 4; ++c) EXPECT_EQ(to_float(rm[c]), m[c]);
  const rmat3 r3 = to_real(glm::mat3(m));
  for (int c = 0; c < 3; ++c) EXPECT_EQ(to_float(r3[c]), glm::vec3(m[c]));
}

TEST(Real, FixedBuildsSaturateFloatBuildsDoNot) {
  const float big = 1e6f;
  if constexpr (real_is_fixed) {
    EXPECT_EQ(to_real(big), to_real(32768.0f));
    EXPECT_LT(to_real(32767.99f), to_real(big));
    EXPECT_EQ(to_float(to_real(big)), 32768.0f);  // the largest raw, rounded to a float
    EXPECT_EQ(to_float(to_real(-big)), -32768.0f);
    EXPECT_EQ(to_float(to_real(0x1p-17f)), 0x1p-16f);  // half a step rounds away from zero
  } else {
    EXPECT_EQ(to_float(to_real(big)), big);
    EXPECT_EQ(to_float(to_real(0x1p-17f)), 0x1p-17f);
  }
}

// --- Generic code, written once over real.h as the software vertex stage is. ---

struct ShadedVertex {
  rvec4 clip;
  real lambert;
};

ShadedVertex shade(const rmat4& mvp, const rmat3& normal_matrix, const rvec3& to_light, const rvec3& position,
                   const rvec3& normal) {
  const rvec3 n = normalize(normal_matrix * normal);
  return {mvp * rvec4(position, real(1)), std::max(dot(n, to_light), real(0))};
}

// The point where edge a-b crosses a clip plane, from signed distances d0, d1.
rvec4 clip_crossing(const rvec4& a, const rvec4& b, real d0, real d1) { return mix(a, b, d0 / (d0 - d1)); }

rvec3 face_normal(const rvec3& p0, const rvec3& p1, const rvec3& p2) { return normalize(cross(p1 - p0, p2 - p0)); }

TEST(Real, GenericVertexCodeMatchesFloat) {
  const glm::mat4 model = math::rotate(0.6f, glm::vec3(0.3f, 1.0f, 0.2f));
  const glm::mat4 view = math::look_at({2.0f, 3.0f, 6.0f}, {0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f});
  const glm::mat4 mvp = math::perspective(1.0f, 4.0f / 3.0f, 0.5f, 50.0f) * view * model;
  const glm::mat3 normal_matrix = glm::mat3(model);
  const glm::vec3 to_light = glm::normalize(glm::vec3(1.0f, 2.0f, 0.5f));
  Random rng(41);
  for (int i = 0; i < 2000; ++i) {
    const glm::vec3 p(rng.next_float01() * 4 - 2, rng.next_float01() * 4 - 2, rng.next_float01() * 4 - 2);
    const glm::vec3 n(rng.next_float01() * 2 - 1, rng.next_float01() * 2 - 1, rng.next_float01() * 2 - 1);
    if (glm::length(n) < 0.05f) continue;
    const ShadedVertex got = shade(to_real(mvp), to_real(normal_matrix), to_real(to_light), to_real(p), to_real(n));
    const glm::vec4 clip = mvp * glm::vec4(p, 1.0f);
    const float lambert = std::max(glm::dot(glm::normalize(normal_matrix * n), to_light), 0.0f);
    for (int k = 0; k < 4; ++k) ASSERT_NEAR(to_float(got.clip)[k], clip[k], tolerance * 10.0f);
    ASSERT_NEAR(to_float(got.lambert), lambert, tolerance);
  }
}

TEST(Real, GenericClippingAndNormals) {
  const rvec4 a = to_real(glm::vec4(-3.0f, 1.0f, 2.0f, 1.0f));
  const rvec4 b = to_real(glm::vec4(5.0f, -1.0f, -6.0f, 3.0f));
  // Crossing of x = w: d = w - x is 4 at a and -2 at b, so t = 2/3.
  const glm::vec4 crossing = to_float(clip_crossing(a, b, to_real(4.0f), to_real(-2.0f)));
  EXPECT_NEAR(crossing.x, crossing.w, tolerance);
  EXPECT_NEAR(crossing.x, 7.0f / 3.0f, tolerance);
  EXPECT_NEAR(crossing.z, -10.0f / 3.0f, tolerance);
  const glm::vec3 n =
      to_float(face_normal(to_real(glm::vec3(0, 0, 0)), to_real(glm::vec3(2, 0, 0)), to_real(glm::vec3(0, 3, 0))));
  EXPECT_NEAR(n.x, 0.0f, tolerance);
  EXPECT_NEAR(n.y, 0.0f, tolerance);
  EXPECT_NEAR(n.z, 1.0f, tolerance);
}

}  // namespace
}  // namespace facet

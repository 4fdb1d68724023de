// facet's perspective, orthographic, look_at and rotate against GLM's own
// versions (which use libm), plus analytic checks of what each one maps where.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "runtime/core/random.h"
#include "runtime/math/transform.h"
#include "tests/math/test_support.h"

namespace facet::math {
namespace {

// Entry-wise, relative to the matrix's largest entry: a few float ulps.
void expect_near_matrix(const glm::mat4& got, const glm::mat4& expected, float relative = 4e-7f) {
  float scale = 0.0f;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) scale = std::fmax(scale, std::fabs(expected[c][r]));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      EXPECT_NEAR(got[c][r], expected[c][r], relative * scale) << "m[" << c << "][" << r << "]";
}

glm::vec3 project(const glm::mat4& m, const glm::vec3& p) {
  const glm::vec4 clip = m * glm::vec4(p, 1.0f);
  return glm::vec3(clip) / clip.w;
}

TEST(Transform, PerspectiveMatchesGlm) {
  for (float fovy : {0.1f, 0.8f, 1.0471976f, 2.0f, 3.0f}) {
    for (float aspect : {0.5f, 1.0f, 16.0f / 9.0f}) {
      expect_near_matrix(perspective(fovy, aspect, 0.1f, 100.0f), glm::perspective(fovy, aspect, 0.1f, 100.0f));
      expect_near_matrix(perspective(fovy, aspect, 2.0f, 3.0f), glm::perspective(fovy, aspect, 2.0f, 3.0f));
    }
  }
}

TEST(Transform, PerspectiveMapsTheFrustumToNdc) {
  const glm::mat4 m = perspective(1.5707964f, 2.0f, 1.0f, 10.0f);  // 90 degrees: tan(fovy / 2) = 1
  EXPECT_NEAR(project(m, {0.0f, 0.0f, -1.0f}).z, -1.0f, 1e-6f);
  EXPECT_NEAR(project(m, {0.0f, 0.0f, -10.0f}).z, 1.0f, 1e-6f);
  const glm::vec3 corner = project(m, {-10.0f, 5.0f, -5.0f});  // x = -aspect * |z|, y = |z|
  EXPECT_NEAR(corner.x, -1.0f, 1e-6f);
  EXPECT_NEAR(corner.y, 1.0f, 1e-6f);
}

TEST(Transform, OrthographicMatchesGlmAndMapsTheBox) {
  const glm::mat4 m = orthographic(-4.0f, 2.0f, -1.0f, 3.0f, 0.5f, 20.0f);
  expect_near_matrix(m, glm::ortho(-4.0f, 2.0f, -1.0f, 3.0f, 0.5f, 20.0f));
  EXPECT_NEAR(project(m, {-4.0f, -1.0f, -0.5f}).x, -1.0f, 1e-6f);
  EXPECT_NEAR(project(m, {-4.0f, -1.0f, -0.5f}).y, -1.0f, 1e-6f);
  EXPECT_NEAR(project(m, {-4.0f, -1.0f, -0.5f}).z, -1.0f, 1e-6f);
  EXPECT_NEAR(project(m, {2.0f, 3.0f, -20.0f}).x, 1.0f, 1e-6f);
  EXPECT_NEAR(project(m, {2.0f, 3.0f, -20.0f}).z, 1.0f, 1e-6f);
}

TEST(Transform, LookAtMatchesGlm) {
  Random rng(31);
  for (int i = 0; i < 1000; ++i) {
    const glm::vec3 eye(rng.next_float01() * 20 - 10, rng.next_float01() * 20 - 10, rng.next_float01() * 20 - 10);
    const glm::vec3 center(rng.next_float01() * 2 - 1, rng.next_float01() * 2 - 1, rng.next_float01() * 2 - 1);
    const glm::vec3 up(0.0f, 1.0f, 0.0f);
    if (glm::length(glm::cross(center - eye, up)) < 1e-2f) continue;
    expect_near_matrix(look_at(eye, center, up), glm::lookAt(eye, center, up), 2e-6f);
  }
}

TEST(Transform, LookAtPutsTheCenterOnMinusZ) {
  const glm::mat4 view = look_at({3.0f, 4.0f, 5.0f}, {1.0f, 1.0f, 1.0f}, {0.0f, 1.0f, 0.0f});
  const glm::vec4 eye = view * glm::vec4(3.0f, 4.0f, 5.0f, 1.0f);
  const glm::vec4 center = view * glm::vec4(1.0f, 1.0f, 1.0f, 1.0f);
  EXPECT_NEAR(glm::length(glm::vec3(eye)), 0.0f, 1e-5f);
  EXPECT_NEAR(center.x, 0.0f, 1e-5f);
  EXPECT_NEAR(center.y, 0.0f, 1e-5f);
  EXPECT_NEAR(center.z, -std::sqrt(29.0f), 1e-5f);
}

TEST(Transform, RotateMatchesGlm) {
  Random rng(32);
  for (int i = 0; i < 2000; ++i) {
    const float angle = (rng.next_float01() - 0.5f) * 20.0f;
    const glm::vec3 axis(rng.next_float01() - 0.5f, rng.next_float01() - 0.5f, rng.next_float01() - 0.5f);
    if (glm::length(axis) < 1e-2f) continue;
    expect_near_matrix(rotate(angle, axis), glm::rotate(glm::mat4(1.0f), angle, axis), 1e-6f);
  }
}

TEST(Transform, RotateIsCounterClockwiseAboutTheAxis) {
  const glm::vec4 y = rotate(1.5707964f, {0.0f, 0.0f, 3.0f}) * glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
  EXPECT_NEAR(y.x, 0.0f, 1e-7f);
  EXPECT_NEAR(y.y, 1.0f, 1e-7f);
  EXPECT_NEAR(y.z, 0.0f, 1e-7f);
  EXPECT_EQ(y.w, 1.0f);
  const glm::mat4 r = rotate(0.7f, {1.0f, 2.0f, -2.0f});
  const glm::mat3 orthogonal = glm::mat3(r) * glm::transpose(glm::mat3(r));
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(orthogonal[c][k], c == k ? 1.0f : 0.0f, 3e-7f);
}

TEST(Transform, NonsenseArgumentsFailTheCheck) {
  test::ScopedThrowingChecks checks;
  EXPECT_THROW(perspective(0.0f, 1.0f, 0.1f, 10.0f), test::CheckFailure);
  EXPECT_THROW(perspective(1.0f, 0.0f, 0.1f, 10.0f), test::CheckFailure);
  EXPECT_THROW(perspective(1.0f, 1.0f, 0.0f, 10.0f), test::CheckFailure);
  EXPECT_THROW(perspective(1.0f, 1.0f, 2.0f, 2.0f), test::CheckFailure);
  EXPECT_THROW(orthographic(1.0f, 1.0f, 0.0f, 1.0f, 0.0f, 1.0f), test::CheckFailure);
  EXPECT_THROW(look_at({1, 2, 3}, {1, 2, 3}, {0, 1, 0}), test::CheckFailure);
  EXPECT_THROW(look_at({0, 0, 0}, {0, 5, 0}, {0, 1, 0}), test::CheckFailure);
  EXPECT_THROW(rotate(1.0f, {0, 0, 0}), test::CheckFailure);
}

// look_at_defined says beforehand, for eyes that come from data, whether
// look_at's check would fail: exactly where it does.
TEST(Transform, LookAtDefinedAnswersAsTheCheckWould) {
  test::ScopedThrowingChecks checks;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const glm::vec3 up(0, 1, 0);
  const glm::vec3 cases[][2] = {
      {{1, 2, 3}, {1, 2, 3}}, {{0, 0, 0}, {0, 5, 0}},   {{1e8f, 0, 0}, {1e8f + 2, 0, 0}}, {{0, 0, 0}, {0, 0, -1}},
      {{3, 4, 5}, {1, 1, 1}}, {{nan, 0, 0}, {0, 0, 0}}, {{0, 0, 0}, {1e-30f, 0, 0}},      {{0, 0, 0}, {0, 1, 1e-30f}}};
  int defined = 0;
  for (const auto& c : cases) {
    const bool ok = look_at_defined(c[0], c[1], up);
    defined += ok;
    if (ok) EXPECT_NO_THROW(look_at(c[0], c[1], up));
    else EXPECT_THROW(look_at(c[0], c[1], up), test::CheckFailure);
  }
  EXPECT_EQ(defined, 2);  // the squares of 1e-30 underflow to 0 in float
}

}  // namespace
}  // namespace facet::math

// Keyframe sampling against hand-computed values: ticks, key search, the three
// interpolations, clamping, and slerp's edge cases (book 2.18.7's errata).
#include "runtime/animation/sampling.h"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/quaternion.hpp>

#include "runtime/math/trig.h"

namespace facet {
namespace {

AnimationSampler track(std::vector<double> seconds, std::vector<float> values, std::uint32_t components,
                       Interpolation interpolation) {
  AnimationSampler s;
  for (double t : seconds) s.times.push_back(ticks_from_seconds(t));
  s.values = std::move(values);
  s.components = components;
  s.interpolation = interpolation;
  return s;
}

// The rotation angle between a and b, from the chord between the quaternions
// (q and -q alike), which keeps its precision for small angles as acos of
// their dot product would not.
float angle_between(const glm::quat& a, const glm::quat& b) {
  auto chord = [&](double sign) {
    const double dw = a.w - sign * b.w, dx = a.x - sign * b.x, dy = a.y - sign * b.y, dz = a.z - sign * b.z;
    return std::sqrt(dw * dw + dx * dx + dy * dy + dz * dz);
  };
  return float(4.0 * std::asin(std::min(1.0, std::min(chord(1), chord(-1)) / 2)));
}

TEST(Ticks, RoundToNearestHalvesAwayFromZero) {
  EXPECT_EQ(ticks_from_seconds(1.0), 48000);
  EXPECT_EQ(ticks_from_seconds(1.0 / 60.0), 800);
  EXPECT_EQ(ticks_from_seconds(1.0 / 24.0), 2000);
  EXPECT_EQ(ticks_from_seconds(0.5 / 48000.0), 1);  // exactly half a tick: away from zero
  EXPECT_EQ(ticks_from_seconds(-0.5 / 48000.0), -1);
  EXPECT_EQ(ticks_from_seconds(0.49 / 48000.0), 0);
  EXPECT_EQ(ticks_from_seconds(double(0.1f)), 4800);  // a float key time, rounded once
  EXPECT_EQ(ticks_from_seconds(std::nan("")), 0);
  EXPECT_EQ(ticks_from_seconds(1e300), Ticks(1) << 62);
  EXPECT_DOUBLE_EQ(seconds_from_ticks(24000), 0.5);
}

TEST(FindKey, LastKeyAtOrBeforeTheTime) {
  const AnimationSampler s = track({0, 1, 2, 3}, {0, 1, 2, 3}, 1, Interpolation::linear);
  EXPECT_EQ(find_key(s, -100), 0u);
  EXPECT_EQ(find_key(s, 0), 0u);
  EXPECT_EQ(find_key(s, 47999), 0u);
  EXPECT_EQ(find_key(s, 48000), 1u);
  EXPECT_EQ(find_key(s, 2 * 48000 + 5), 2u);
  EXPECT_EQ(find_key(s, 10 * 48000), 3u);
  // Any hint finds the same key.
  for (std::uint32_t hint = 0; hint < 4; ++hint) EXPECT_EQ(find_key(s, 100000, hint), 2u) << hint;
}

TEST(Sample, StepHoldsTheKeyAtOrBefore) {
  const AnimationSampler s = track({0, 1, 2}, {10, 20, 30}, 1, Interpolation::step);
  float v = 0;
  sample(s, AnimationPath::weights, ticks_from_seconds(0.999), &v);
  EXPECT_EQ(v, 10.0f);
  sample(s, AnimationPath::weights, ticks_from_seconds(1.0), &v);
  EXPECT_EQ(v, 20.0f);
  sample(s, AnimationPath::weights, ticks_from_seconds(5.0), &v);
  EXPECT_EQ(v, 30.0f);
}

TEST(Sample, LinearLerpsAndClampsAtBothEnds) {
  const AnimationSampler s = track({1, 3}, {0, 0, 0, 2, 4, -6}, 3, Interpolation::linear);
  float v[3];
  sample(s, AnimationPath::translation, ticks_from_seconds(2.5), v);
  EXPECT_FLOAT_EQ(v[0], 1.5f);
  EXPECT_FLOAT_EQ(v[1], 3.0f);
  EXPECT_FLOAT_EQ(v[2], -4.5f);
  sample(s, AnimationPath::translation, 0, v);  // before the first key: the first value
  EXPECT_EQ(v[0], 0.0f);
  sample(s, AnimationPath::translation, ticks_from_seconds(9), v);  // after the last: the last
  EXPECT_EQ(v[1], 4.0f);
}

TEST(Sample, CubicSplineScalesTangentsByTheInterval) {
  // One component, keys at 0 s and 2 s: values 0 and 1, out-tangent of key 0 is
  // 3/s, in-tangent of key 1 is -1/s. p(u) = h00 0 + h10 (2 s) 3 + h01 1 + h11 (2 s) (-1).
  const AnimationSampler s =
      track({0, 2}, {/*a0*/ 9, /*v0*/ 0, /*b0*/ 3, /*a1*/ -1, /*v1*/ 1, /*b1*/ 9}, 1, Interpolation::cubic_spline);
  for (double u : {0.0, 0.25, 0.5, 0.75}) {
    const double h10 = u * u * u - 2 * u * u + u, h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
    const double expected = h10 * 2 * 3 + h01 * 1 + h11 * 2 * -1;
    float v = 0;
    sample(s, AnimationPath::weights, ticks_from_seconds(2 * u), &v);
    EXPECT_NEAR(v, expected, 1e-6) << u;
  }
  float v = 0;
  sample(s, AnimationPath::weights, ticks_from_seconds(3), &v);  // clamped: the value, not a tangent
  EXPECT_EQ(v, 1.0f);
}

TEST(Sample, RotationsAreUnitAndTakeTheShorterArc) {
  // Identity, then 90 degrees about z stored negated (-q is the same rotation).
  const float h = std::sqrt(0.5f);
  const AnimationSampler s = track({0, 1}, {0, 0, 0, 1, 0, 0, -h, -h}, 4, Interpolation::linear);
  float v[4];
  sample(s, AnimationPath::rotation, ticks_from_seconds(0.5), v);
  const glm::quat q(v[3], v[0], v[1], v[2]);
  const glm::quat expected = glm::angleAxis(float(M_PI / 4), glm::vec3(0, 0, 1));
  EXPECT_LT(angle_between(q, expected), 1e-6f);
  EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
}

TEST(Slerp, EdgeCases) {
  const glm::quat a = glm::angleAxis(0.3f, glm::normalize(glm::vec3(1, 2, 3)));
  // Opposite quaternions are the same rotation: no motion at all.
  const glm::quat neg(-a.w, -a.x, -a.y, -a.z);
  for (float u : {0.0f, 0.5f, 1.0f}) EXPECT_LT(angle_between(slerp(a, neg, u), a), 1e-6f) << u;
  // Nearly equal (1e-5 rad apart): the lerp path, still unit and in between.
  const glm::quat b = glm::angleAxis(0.3f + 1e-5f, glm::normalize(glm::vec3(1, 2, 3)));
  const glm::quat m = slerp(a, b, 0.5f);
  EXPECT_NEAR(glm::length(m), 1.0f, 1e-6f);
  EXPECT_LT(angle_between(m, a), 2e-5f);
  // Half a turn apart (dot 0): the midpoint is a quarter turn.
  const glm::quat x180(0, 1, 0, 0);
  const glm::quat mid = slerp(glm::quat(1, 0, 0, 0), x180, 0.5f);
  EXPECT_LT(angle_between(mid, glm::angleAxis(float(M_PI / 2), glm::vec3(1, 0, 0))), 1e-6f);
  // Constant angular speed: a third of the way is a third of the angle.
  const glm::quat z120 = glm::angleAxis(float(2 * M_PI / 3), glm::vec3(0, 0, 1));
  EXPECT_LT(angle_between(slerp(glm::quat(1, 0, 0, 0), z120, 1.0f / 3),
                          glm::angleAxis(float(2 * M_PI / 9), glm::vec3(0, 0, 1))),
            1e-6f);
  // The ends are the ends.
  EXPECT_LT(angle_between(slerp(a, z120, 0.0f), a), 1e-6f);
  EXPECT_LT(angle_between(slerp(a, z120, 1.0f), z120), 1e-6f);
}

TEST(Acos, WithinTenMillionthsOfARadian) {
  for (int i = -1000; i <= 1000; ++i) {
    const float x = float(i) / 1000.0f;
    EXPECT_NEAR(math::acos(x), std::acos(double(x)), 2e-7) << x;
  }
  EXPECT_TRUE(std::isnan(math::acos(1.0001f)));
  EXPECT_TRUE(std::isnan(math::acos(std::nanf(""))));
}

}  // namespace
}  // namespace facet

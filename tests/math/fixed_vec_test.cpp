// FixedVec / FixedMat: GLM's shape, exact single-rounding sums, saturation, and
// results against GLM (float) and double references within stated bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec4.hpp>

#include "runtime/core/random.h"
#include "runtime/math/fixed_vec.h"
#include "tests/math/test_support.h"

namespace facet::math {
namespace {

constexpr double step = 1.0 / 65536.0;

Fixed16 raw16(std::int32_t r) { return Fixed16::from_raw(r); }
Fixed16 f16(float v) { return Fixed16(v); }

float uniform(Random& rng, float lo, float hi) { return lo + (hi - lo) * rng.next_float01(); }

FixedVec3 random_vec3(Random& rng, float range) {
  return {f16(uniform(rng, -range, range)), f16(uniform(rng, -range, range)), f16(uniform(rng, -range, range))};
}
FixedVec4 random_vec4(Random& rng, float range) { return {random_vec3(rng, range), f16(uniform(rng, -range, range))}; }
FixedMat4 random_mat4(Random& rng, float range) {
  return {random_vec4(rng, range), random_vec4(rng, range), random_vec4(rng, range), random_vec4(rng, range)};
}

glm::dvec4 to_dvec(const FixedVec4& v) { return {to_double(v.x), to_double(v.y), to_double(v.z), to_double(v.w)}; }
glm::vec4 to_vec(const FixedVec4& v) { return {to_float(v.x), to_float(v.y), to_float(v.z), to_float(v.w)}; }
glm::dmat4 to_dmat(const FixedMat4& m) { return {to_dvec(m[0]), to_dvec(m[1]), to_dvec(m[2]), to_dvec(m[3])}; }
glm::mat4 to_mat(const FixedMat4& m) { return {to_vec(m[0]), to_vec(m[1]), to_vec(m[2]), to_vec(m[3])}; }

TEST(FixedVecShape, MembersIndexingAndGlmStyleConstructors) {
  FixedVec4 v(f16(1), f16(2), f16(3), f16(4));
  EXPECT_EQ(v[0], v.x);
  EXPECT_EQ(v[3], f16(4));
  v[2] = f16(-5);
  EXPECT_EQ(v.z, f16(-5));
  EXPECT_EQ(FixedVec4(FixedVec3(f16(1), f16(2), f16(3)), f16(1)), FixedVec4(f16(1), f16(2), f16(3), f16(1)));
  EXPECT_EQ(FixedVec4(FixedVec2(f16(1), f16(2)), f16(3), f16(4)), FixedVec4(f16(1), f16(2), f16(3), f16(4)));
  EXPECT_EQ(FixedVec3(v), FixedVec3(f16(1), f16(2), f16(-5)));
  EXPECT_EQ(FixedVec2(v), FixedVec2(f16(1), f16(2)));
  EXPECT_EQ(FixedVec3(f16(7)), FixedVec3(f16(7), f16(7), f16(7)));
  EXPECT_EQ(FixedVec3(), FixedVec3(f16(0)));
  EXPECT_EQ(FixedVec4::length(), 4);
}

TEST(FixedVecShape, IndexOutOfRangeFailsTheCheck) {
  test::ScopedThrowingChecks checks;
  FixedVec3 v;
  EXPECT_THROW(v[3], test::CheckFailure);
  EXPECT_THROW(v[-1], test::CheckFailure);
  FixedMat4 m;
  EXPECT_THROW(m[4], test::CheckFailure);
}

TEST(FixedVecArithmetic, ComponentWiseLikeTheScalars) {
  const FixedVec3 a(f16(1.5f), f16(-2), f16(100));
  const FixedVec3 b(f16(0.25f), f16(4), f16(-3));
  EXPECT_EQ(a + b, FixedVec3(f16(1.75f), f16(2), f16(97)));
  EXPECT_EQ(a - b, FixedVec3(f16(1.25f), f16(-6), f16(103)));
  EXPECT_EQ(-a, FixedVec3(f16(-1.5f), f16(2), f16(-100)));
  EXPECT_EQ(a * b, FixedVec3(f16(0.375f), f16(-8), f16(-300)));
  EXPECT_EQ(a * f16(2), FixedVec3(f16(3), f16(-4), f16(200)));
  EXPECT_EQ(f16(2) * a, a * f16(2));
  EXPECT_EQ(a / f16(2), FixedVec3(f16(0.75f), f16(-1), f16(50)));
  EXPECT_EQ(a / b, FixedVec3(f16(6), f16(-0.5f), a.z / b.z));
  FixedVec3 c = a;
  c += b;
  c -= a;
  EXPECT_EQ(c, b);
  c *= f16(4);
  EXPECT_EQ(c, FixedVec3(f16(1), f16(16), f16(-12)));
  c *= FixedVec3(f16(2), f16(0.5f), f16(1));
  EXPECT_EQ(c, FixedVec3(f16(2), f16(8), f16(-12)));
  c /= f16(4);
  EXPECT_EQ(c, FixedVec3(f16(0.5f), f16(2), f16(-3)));
  EXPECT_EQ(FixedVec2(f16(30000), f16(-30000)) + FixedVec2(f16(30000), f16(-30000)),
            FixedVec2(Fixed16::max_value(), Fixed16::min_value()));
}

TEST(FixedVecFunctions, MinMaxClampMix) {
  const FixedVec3 a(f16(1), f16(-2), f16(3));
  const FixedVec3 b(f16(0), f16(5), f16(3));
  EXPECT_EQ(min(a, b), FixedVec3(f16(0), f16(-2), f16(3)));
  EXPECT_EQ(max(a, b), FixedVec3(f16(1), f16(5), f16(3)));
  EXPECT_EQ(clamp(a, f16(0), f16(2)), FixedVec3(f16(1), f16(0), f16(2)));
  const FixedVec4 p(f16(-30000), f16(0), f16(30000), f16(1));
  const FixedVec4 q(f16(30000), f16(8), f16(-30000), f16(2));
  EXPECT_EQ(mix(p, q, f16(0)), p);
  EXPECT_EQ(mix(p, q, f16(1)), q);
  EXPECT_EQ(mix(p, q, f16(0.5f)), FixedVec4(f16(0), f16(4), f16(0), f16(1.5f)));
}

// One rounding of the exact sum: two products of half a step each make exactly one step.
TEST(FixedVecDot, RoundsTheExactSumOnce) {
  const FixedVec2 tiny(raw16(1), raw16(1));
  const FixedVec2 half(f16(0.5f), f16(0.5f));
  EXPECT_EQ(dot(tiny, half), raw16(1));
  EXPECT_EQ(raw16(1) * f16(0.5f) + raw16(1) * f16(0.5f), raw16(2));  // per-product rounding differs
  Random rng(11);
  for (int i = 0; i < 100000; ++i) {
    const FixedVec4 a = random_vec4(rng, 1000.0f);
    const FixedVec4 b = random_vec4(rng, 30.0f);
    std::int64_t exact = 0;  // |products| < 2^51: the sum fits
    for (int k = 0; k < 4; ++k) exact += std::int64_t{a[k].raw()} * b[k].raw();
    ASSERT_EQ(dot(a, b).raw(), test::clamp_to_int32(test::divide_nearest(exact, 65536)));
  }
}

TEST(FixedVecDot, SaturatesAndSurvivesIntermediateOverflow) {
  const Fixed16 hi = Fixed16::max_value();
  const Fixed16 lo = Fixed16::min_value();
  EXPECT_EQ(dot(FixedVec3(hi, hi, hi), FixedVec3(hi, hi, hi)), hi);
  EXPECT_EQ(dot(FixedVec3(hi, hi, hi), FixedVec3(lo, lo, lo)), lo);
  // 2^62 + 2^62 leaves int64 before the last two products bring the sum back to
  // 2^62 * 2 - (2^62 - 2^31) * 2 = 2^32, exactly 1.0 in Q32.32.
  EXPECT_EQ(dot(FixedVec4(lo, lo, lo, lo), FixedVec4(lo, lo, hi, hi)), f16(1));
  EXPECT_EQ(dot(FixedVec4(lo, lo, lo, lo), FixedVec4(lo, lo, lo, lo)), hi);
}

TEST(FixedVecCross, ExactForAxesAndAntiCommutative) {
  const FixedVec3 x(f16(1), f16(0), f16(0)), y(f16(0), f16(1), f16(0)), z(f16(0), f16(0), f16(1));
  EXPECT_EQ(cross(x, y), z);
  EXPECT_EQ(cross(y, z), x);
  EXPECT_EQ(cross(z, x), y);
  Random rng(12);
  for (int i = 0; i < 20000; ++i) {
    const FixedVec3 a = random_vec3(rng, 100.0f);
    const FixedVec3 b = random_vec3(rng, 100.0f);
    ASSERT_EQ(cross(a, b), -cross(b, a));
    const glm::dvec3 ad(to_double(a.x), to_double(a.y), to_double(a.z));
    const glm::dvec3 bd(to_double(b.x), to_double(b.y), to_double(b.z));
    const glm::dvec3 expected = glm::cross(ad, bd);
    const FixedVec3 c = cross(a, b);
    for (int k = 0; k < 3; ++k) ASSERT_LE(std::fabs(to_double(c[k]) - expected[k]), 0.5 * step + 1e-9);
  }
  const Fixed16 hi = Fixed16::max_value();
  EXPECT_EQ(cross(FixedVec3(hi, f16(0), f16(0)), FixedVec3(f16(0), hi, f16(0))).z, hi);
}

TEST(FixedVecLength, CorrectlyRoundedAndSaturating) {
  EXPECT_EQ(length(FixedVec3(f16(3), f16(4), f16(0))), f16(5));
  EXPECT_EQ(length(FixedVec2(raw16(1), raw16(1))), raw16(1));  // sqrt(2) steps rounds to 1
  EXPECT_EQ(length(FixedVec2(raw16(2), raw16(2))), raw16(3));  // 2.83 steps
  EXPECT_EQ(length(FixedVec3(f16(30000), f16(30000), f16(0))), Fixed16::max_value());
  const Fixed16 lo = Fixed16::min_value();
  EXPECT_EQ(length(FixedVec4(lo, lo, lo, lo)), Fixed16::max_value());
  Random rng(13);
  for (int i = 0; i < 50000; ++i) {
    const FixedVec4 v = random_vec4(rng, 10000.0f);
    const glm::dvec4 d = to_dvec(v);
    const double exact = std::sqrt(glm::dot(d, d));
    if (exact >= 32768.0) continue;
    ASSERT_LE(std::fabs(to_double(length(v)) - exact), 0.5 * step + 1e-9);
  }
}

// Each component within 0.51 step of the double-precision unit vector, for
// vectors whose components run from one step to 30000.
TEST(FixedVecNormalize, WithinHalfAStepForTinyAndLargeVectors) {
  Random rng(14);
  for (int i = 0; i < 60000; ++i) {
    const int magnitude_bits = static_cast<int>(rng.next_below(31));  // 2^0 .. 2^30 raw
    FixedVec3 v;
    for (int k = 0; k < 3; ++k) {
      const auto span = static_cast<std::int32_t>((std::int64_t{1} << magnitude_bits) - 1);
      v[k] = raw16(rng.next_in(-span, span));
    }
    if (v == FixedVec3()) continue;
    const glm::dvec3 d(to_double(v.x), to_double(v.y), to_double(v.z));
    const glm::dvec3 expected = d / std::sqrt(glm::dot(d, d));
    const FixedVec3 n = normalize(v);
    for (int k = 0; k < 3; ++k) ASSERT_LE(std::fabs(to_double(n[k]) - expected[k]), 0.51 * step) << magnitude_bits;
  }
}

TEST(FixedVecNormalize, EdgeCases) {
  EXPECT_EQ(normalize(FixedVec3()), FixedVec3());
  EXPECT_EQ(normalize(FixedVec3(raw16(1), raw16(0), raw16(0))), FixedVec3(f16(1), f16(0), f16(0)));
  EXPECT_EQ(normalize(FixedVec3(raw16(0), raw16(-3), raw16(4))), FixedVec3(f16(0), f16(-0.6f), f16(0.8f)));
  const Fixed16 hi = Fixed16::max_value();
  const Fixed16 lo = Fixed16::min_value();
  const Fixed16 third_root = f16(0.57735026f);
  const FixedVec3 big = normalize(FixedVec3(hi, hi, hi));
  for (int k = 0; k < 3; ++k) EXPECT_LE(std::abs(big[k].raw() - third_root.raw()), 1);
  EXPECT_EQ(normalize(FixedVec4(lo, lo, lo, lo)), FixedVec4(f16(-0.5f)));
  EXPECT_EQ(normalize(FixedVec2(f16(-20000), f16(0))), FixedVec2(f16(-1), f16(0)));
}

TEST(FixedMat, GlmStyleConstructionAndIdentity) {
  const FixedMat4 identity(f16(1));
  Random rng(15);
  const FixedVec4 v = random_vec4(rng, 1000.0f);
  EXPECT_EQ(identity * v, v);
  EXPECT_EQ(identity[2][2], f16(1));
  EXPECT_EQ(identity[2][1], f16(0));
  EXPECT_EQ(FixedMat4(), FixedMat4(f16(0)));
  const FixedMat4 m = random_mat4(rng, 5.0f);
  EXPECT_EQ(m * identity, m);
  EXPECT_EQ(identity * m, m);
  const FixedMat3 upper(m);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) EXPECT_EQ(upper[c][r], m[c][r]);
  const FixedMat4 back(upper);
  EXPECT_EQ(back[3], FixedVec4(f16(0), f16(0), f16(0), f16(1)));
  EXPECT_EQ(back[0], FixedVec4(FixedVec3(m[0]), f16(0)));
  EXPECT_EQ(FixedMat3::length(), 3);
}

TEST(FixedMat, TransposeSwapsRowsAndColumns) {
  Random rng(16);
  const FixedMat4 m = random_mat4(rng, 100.0f);
  const FixedMat4 t = transpose(m);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_EQ(t[c][r], m[r][c]);
  EXPECT_EQ(transpose(t), m);
  const glm::mat4 expected = glm::transpose(to_mat(m));
  EXPECT_EQ(to_mat(t), expected);
}

// mat * vec: within half a step of the exact (double) product, i.e. rounded once;
// against GLM's float product within half a step plus float's own error.
TEST(FixedMat, MatVecRoundsOnceAndMatchesGlm) {
  Random rng(17);
  for (int i = 0; i < 20000; ++i) {
    const FixedMat4 m = random_mat4(rng, 4.0f);
    const FixedVec4 v = random_vec4(rng, 1000.0f);
    const FixedVec4 got = m * v;
    const glm::dvec4 exact = to_dmat(m) * to_dvec(v);
    const glm::vec4 glm_float = to_mat(m) * to_vec(v);
    for (int r = 0; r < 4; ++r) {
      ASSERT_LE(std::fabs(to_double(got[r]) - exact[r]), 0.5 * step + 1e-9);
      // Float's sum of four products of size <= 4000 errs by at most 4 ulps of 4000 * 4.
      ASSERT_LE(std::fabs(to_double(got[r]) - glm_float[r]), 0.5 * step + 16000.0 * 4 * 0x1p-24);
    }
  }
}

// mat * mat: rounded once against double; against GLM's float within half a step
// plus float's error on sums of four products of size <= 100.
TEST(FixedMat, MatMatMatchesGlm) {
  Random rng(18);
  for (int i = 0; i < 5000; ++i) {
    const FixedMat4 a = random_mat4(rng, 10.0f);
    const FixedMat4 b = random_mat4(rng, 10.0f);
    const FixedMat4 got = a * b;
    const glm::dmat4 exact = to_dmat(a) * to_dmat(b);
    const glm::mat4 glm_float = to_mat(a) * to_mat(b);
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) {
        ASSERT_LE(std::fabs(to_double(got[c][r]) - exact[c][r]), 0.5 * step + 1e-9);
        ASSERT_LE(std::fabs(to_double(got[c][r]) - glm_float[c][r]), 0.5 * step + 400.0 * 4 * 0x1p-24);
      }
    }
    FixedMat4 product = a;
    product *= b;
    ASSERT_EQ(product, got);
  }
  const FixedMat3 scale(f16(2));
  EXPECT_EQ(scale * FixedVec3(f16(1), f16(-2), f16(3)), FixedVec3(f16(2), f16(-4), f16(6)));
  EXPECT_EQ(scale * scale, FixedMat3(f16(4)));
}

}  // namespace
}  // namespace facet::math

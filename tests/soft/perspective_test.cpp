// The span loop's interpolation (span_interpolation.h) against exact values:
// texture coordinates on a floor seen at a grazing angle, per pixel, against the
// analytic perspective-correct value from the exact edge functions; stepping
// along a span against starting afresh at each pixel; and depth's slope.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "backends/soft/span_interpolation.h"
#include "backends/soft/triangle_setup.h"

namespace facet::soft {
namespace {

SnappedVertex vertex(std::int32_t x, std::int32_t y, std::uint32_t z, std::uint32_t q, std::int32_t u, std::int32_t v) {
  SnappedVertex s;
  s.screen.x = x;
  s.screen.y = y;
  s.screen.z = z;
  s.screen.varyings[varying_u] = u;
  s.screen.varyings[varying_v] = v;
  s.q = q;
  return s;
}

bool covers(const TriangleSetup& t, std::int64_t x, std::int64_t y) {
  for (const EdgeFunction& e : t.edge)
    if (e.at(x, y) - (e.top_left ? 0 : 1) < 0) return false;
  return true;
}

// The exact perspective-correct varying i at sub-pixel (x, y): sum E_k q_k f_k / sum E_k q_k.
double exact_varying(const TriangleSetup& t, std::int64_t x, std::int64_t y, int i) {
  double num = 0, den = 0;
  for (int k = 0; k < 3; ++k) {
    const double eq = double(t.edge[k].at(x, y)) * t.v[k].q;
    num += eq * t.v[k].screen.varyings[i];
    den += eq;
  }
  return num / den;
}

// A floor from the bottom of an 800x480 view (w = 1) to near the horizon (w = 64):
// q falls from 1.0 to 1/64, v runs over 8 texture repeats, u over 4.
struct GrazingFloor {
  TriangleSetup tri[2];
  GrazingFloor() {
    constexpr std::uint32_t near_q = 1 << 16, far_q = (1 << 16) / 64;
    const SnappedVertex a = vertex(0, 480 * 16, 0, near_q, 0, 0);
    const SnappedVertex b = vertex(800 * 16, 480 * 16, 0, near_q, 4 << 16, 0);
    const SnappedVertex c = vertex(390 * 16 + 5, 40 * 16 + 3, 0, far_q, 4 << 16, 8 << 16);
    const SnappedVertex d = vertex(410 * 16 - 7, 40 * 16 + 3, 0, far_q, 0, 8 << 16);
    EXPECT_TRUE(setup_triangle(a, b, c, CullMode::none, tri[0]));
    EXPECT_TRUE(setup_triangle(a, c, d, CullMode::none, tri[1]));
  }
};

TEST(Perspective, TexcoordsOnAGrazingFloorMatchTheExactValueAtEveryPixel) {
  const GrazingFloor floor;
  int pixels = 0;
  double worst = 0;
  for (const TriangleSetup& t : floor.tri) {
    const TriangleInterpolants ip = setup_interpolants(t, varyings_texcoord);
    ASSERT_EQ(ip.varying_groups, std::uint32_t(varyings_texcoord));
    for (std::int32_t py = 0; py < 480; ++py) {
      for (std::int32_t px = 0; px < 800; ++px) {
        const std::int64_t x = 16 * px + 8, y = 16 * py + 8;
        if (!covers(t, x, y)) continue;
        const SpanCursor at = SpanCursor::at_centre(t, ip, x, y);
        const PixelWeights w = at.weights(ip);
        for (int i : {varying_u, varying_v}) {
          const double error = std::abs(double(interpolate_varying(ip, w, i)) - exact_varying(t, x, y, i));
          worst = std::max(worst, error);
          ASSERT_LE(error, 2.0) << "pixel " << px << ", " << py << " varying " << i;
        }
        ++pixels;
      }
    }
  }
  // The floor covers the trapezoid's pixels: most of the lower view.
  EXPECT_GT(pixels, 150000);
  // 2 units of 16.16 are 1/32768 of a texture repeat: at 256 texels, 1/128 texel.
  EXPECT_LE(worst, 2.0);
}

TEST(Perspective, SteppingAlongASpanEqualsStartingAtEachPixel) {
  const GrazingFloor floor;
  const TriangleSetup& t = floor.tri[0];
  const TriangleInterpolants ip = setup_interpolants(t, varyings_texcoord);
  const std::int64_t y = 16 * 400 + 8;
  std::int32_t first = 0;
  while (!covers(t, 16 * first + 8, y)) ++first;
  SpanCursor stepped = SpanCursor::at_centre(t, ip, 16 * first + 8, y);
  int steps = 0;
  for (std::int32_t px = first; covers(t, 16 * px + 8, y); ++px, ++steps, stepped.step(ip)) {
    const SpanCursor fresh = SpanCursor::at_centre(t, ip, 16 * px + 8, y);
    const PixelWeights a = stepped.weights(ip), b = fresh.weights(ip);
    ASSERT_EQ(a.t1, b.t1) << px;  // M_i and S step exactly
    ASSERT_EQ(a.t2, b.t2) << px;
  }
  EXPECT_GT(steps, 600);
}

TEST(Perspective, EqualWeightsGiveTheAffineBarycentrics) {
  // No perspective: t_i = E_i / area2, in 0.28, within two units (two truncations).
  TriangleSetup t;
  ASSERT_TRUE(setup_triangle(vertex(3, 5, 0, 40000, 0, 0), vertex(1601, 37, 0, 40000, 0, 0),
                             vertex(811, 1203, 0, 40000, 0, 0), CullMode::none, t));
  const TriangleInterpolants ip = setup_interpolants(t, 0);
  for (std::int64_t y = 8; y < 1203; y += 16) {
    for (std::int64_t x = 8; x < 1601; x += 16) {
      if (!covers(t, x, y)) continue;
      const PixelWeights w = SpanCursor::at_centre(t, ip, x, y).weights(ip);
      const double t1 = double(t.edge[1].at(x, y)) / double(t.area2) * (1 << barycentric_bits);
      const double t2 = double(t.edge[2].at(x, y)) / double(t.area2) * (1 << barycentric_bits);
      ASSERT_LT(std::abs(double(w.t1) - t1), 2.0);
      ASSERT_LT(std::abs(double(w.t2) - t2), 2.0);
    }
  }
}

TEST(Perspective, DepthStepsWithinTheBoundOfTheExactPlane) {
  // A slanted plane: depth 0 at the left, 2^32 - 1 at the right of a 700 px span.
  TriangleSetup t;
  ASSERT_TRUE(setup_triangle(vertex(0, 0, 0, 1 << 16, 0, 0), vertex(700 * 16, 0, 0xFFFFFFFFu, 1 << 16, 0, 0),
                             vertex(0, 64 * 16, 0, 1 << 16, 0, 0), CullMode::none, t));
  const TriangleInterpolants ip = setup_interpolants(t, 0);
  const std::int64_t y = 8;
  SpanCursor at = SpanCursor::at_centre(t, ip, 8, y);
  for (std::int32_t px = 0; covers(t, 16 * px + 8, y); ++px, at.step(ip)) {
    const double exact = (16.0 * px + 8) / (700.0 * 16) * 4294967295.0;
    // The span starts from 0.28 barycentrics (an error up to dz / 2^28 = 16) and
    // steps with a slope rounded towards zero (under 700 / 2^16 more).
    ASSERT_LE(std::abs(double(at.depth()) - exact), 17.0) << px;
  }
}

}  // namespace
}  // namespace facet::soft

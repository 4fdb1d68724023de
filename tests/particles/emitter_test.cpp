// The emitter's shapes and distributions against their expected statistics
// (fixed seeds; each bound is 5 standard errors of the statistic, so the checks
// are honest yet cannot fail by chance: the draws are the same on every run),
// its validation messages, and its determinism: the same seed gives the same
// bits, here and on every CPU CI runs this on (goldens below).
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "runtime/core/random.h"
#include "runtime/particles/emitter.h"

namespace glm {
// Failures print vectors as numbers (internal linkage: other tests may print too).
[[maybe_unused]] static void PrintTo(const vec3& v, std::ostream* os) {
  *os << "(" << v.x << ", " << v.y << ", " << v.z << ")";
}
}  // namespace glm

namespace facet {
namespace {

constexpr int samples = 100000;
constexpr double sigmas = 5.0;
constexpr float pi = 3.14159265358979f;

Emitter make_emitter(const EmitterDesc& desc) {
  Result<Emitter> e = Emitter::create(desc, "test");
  EXPECT_TRUE(e.ok()) << (e.ok() ? "" : e.error().message);
  return e.ok() ? std::move(*e) : Emitter{};
}

EmitterDesc with_shape(EmitterShape shape) {
  EmitterDesc d;
  d.shape = std::move(shape);
  return d;
}

struct ShapeDraw {
  glm::vec3 position, direction;
};

std::vector<ShapeDraw> draw_shapes(const Emitter& emitter, std::uint64_t seed, int n = samples) {
  Random random(seed);
  std::vector<ShapeDraw> out(static_cast<std::size_t>(n));
  for (ShapeDraw& s : out) emitter.sample_shape(random, s.position, s.direction);
  return out;
}

// Values that should be uniform on [lo, hi]: all inside (give or take `slack`
// for rounding), the mean and variance within 5 standard errors (for U(lo, hi):
// variance w^2 / 12, and the variance of (x - mean)^2 is w^4 / 180), and each of
// ten equal bins within 5 binomial standard deviations of a tenth.
void expect_uniform(const std::vector<double>& x, double lo, double hi, double slack, const char* what) {
  const double n = static_cast<double>(x.size());
  const double w = hi - lo;
  const double mean = (lo + hi) / 2;
  double sum = 0, sum2 = 0;
  std::vector<double> bins(10, 0.0);
  for (double v : x) {
    ASSERT_GE(v, lo - slack) << what;
    ASSERT_LE(v, hi + slack) << what;
    sum += v;
    sum2 += (v - mean) * (v - mean);
    const int b = static_cast<int>((v - lo) / w * 10);
    bins[static_cast<std::size_t>(b < 0 ? 0 : b > 9 ? 9 : b)] += 1;
  }
  EXPECT_NEAR(sum / n, mean, sigmas * w / std::sqrt(12 * n)) << what;
  EXPECT_NEAR(sum2 / n, w * w / 12, sigmas * w * w / std::sqrt(180 * n)) << what;
  const double bin_sigma = std::sqrt(n * 0.1 * 0.9);
  for (double count : bins) EXPECT_NEAR(count, n * 0.1, sigmas * bin_sigma) << what;
}

// A fraction with expected probability p over n trials, within 5 binomial sigmas.
void expect_fraction(double hits, double n, double p, const char* what) {
  EXPECT_NEAR(hits / n, p, sigmas * std::sqrt(p * (1 - p) / n)) << what;
}

std::uint32_t bits(float v) { return std::bit_cast<std::uint32_t>(v); }

std::vector<std::uint32_t> spawn_bits(const ParticleSpawn& s) {
  return {bits(s.position.x), bits(s.position.y), bits(s.position.z), bits(s.velocity.x), bits(s.velocity.y),
          bits(s.velocity.z), bits(s.life),       bits(s.size),       bits(s.rotation),   bits(s.spin),
          bits(s.color.r),    bits(s.color.g),    bits(s.color.b),    bits(s.color.a)};
}

// ---- ranges and caps ------------------------------------------------------------

TEST(SampleRange, EqualEndsGiveExactlyThatValue) {
  Random random(3);
  for (float v : {0.0f, 1.0f, -2.5f, 0.1f, 1e-30f, 3.4e38f}) {
    for (int i = 0; i < 1000; ++i) ASSERT_EQ(bits(sample_range(random, {v, v})), bits(v)) << v;
  }
}

TEST(SampleRange, UniformBetweenTheEnds) {
  Random random(4);
  std::vector<double> x(samples);
  for (double& v : x) v = sample_range(random, {2.0f, 5.0f});
  expect_uniform(x, 2.0, 5.0, 0.0, "range [2, 5]");
}

TEST(SampleRange, AlwaysOneDraw) {
  for (FloatRange r : {FloatRange{1, 1}, FloatRange{0, 10}}) {
    Random a(5), b(5);
    (void)sample_range(a, r);
    (void)b.next_u32();
    EXPECT_EQ(a.next_u32(), b.next_u32());
  }
}

TEST(SampleCapDirection, UniformOverTheCapAroundAnyAxis) {
  const glm::vec3 axes[] = {{0, 1, 0}, {0, 0, -1}, {0, 0, 1}, glm::normalize(glm::vec3(1, -2, 0.5f)), {-1, 0, 0}};
  for (const glm::vec3& axis : axes) {
    for (float angle : {0.05f, 0.7f, 2.0f}) {
      Random random(6);
      std::vector<double> cosines(samples / 10);
      for (double& c : cosines) {
        const glm::vec3 d = sample_cap_direction(random, axis, angle);
        ASSERT_NEAR(glm::length(d), 1.0f, 1e-6f);
        c = glm::dot(d, axis);
      }
      // Archimedes: uniform over a cap is uniform in cos theta.
      expect_uniform(cosines, std::cos(double(angle)), 1.0, 1e-6, "cap cos theta");
    }
  }
}

TEST(SampleCapDirection, AzimuthIsUniformToo) {
  // Around +Z the basis is (x, y): the cap's directions must not favour a side.
  Random random(7);
  double sx = 0, sy = 0, quadrant = 0;
  for (int i = 0; i < samples; ++i) {
    const glm::vec3 d = sample_cap_direction(random, {0, 0, 1}, 1.0f);
    sx += d.x;
    sy += d.y;
    if (d.x > 0 && d.y > 0) quadrant += 1;
  }
  EXPECT_NEAR(sx / samples, 0.0, sigmas / std::sqrt(double(samples)));
  EXPECT_NEAR(sy / samples, 0.0, sigmas / std::sqrt(double(samples)));
  expect_fraction(quadrant, samples, 0.25, "first quadrant");
}

TEST(SampleCapDirection, ZeroAngleIsTheAxisAndPiTheWholeSphere) {
  Random random(8);
  const glm::vec3 axis = glm::normalize(glm::vec3(0.3f, -0.4f, 0.8f));
  for (int i = 0; i < 100; ++i) {
    const glm::vec3 d = sample_cap_direction(random, axis, 0.0f);
    ASSERT_EQ(d, axis);
  }
  std::vector<double> cosines(samples);
  for (double& c : cosines) c = glm::dot(sample_cap_direction(random, axis, pi), axis);
  expect_uniform(cosines, -1.0, 1.0, 1e-6, "sphere cos theta");
}

// ---- shapes ----------------------------------------------------------------------

TEST(EmitterShape, PointIsTheOriginGoingUp) {
  const Emitter e = make_emitter(with_shape(PointShape{}));
  for (const ShapeDraw& s : draw_shapes(e, 1, 100)) {
    EXPECT_EQ(s.position, glm::vec3(0, 0, 0));
    EXPECT_EQ(s.direction, glm::vec3(0, 1, 0));
  }
}

TEST(EmitterShape, BoxIsUniformPerAxis) {
  const glm::vec3 half = {0.5f, 2.0f, 0.125f};
  const Emitter e = make_emitter(with_shape(BoxShape{half}));
  const std::vector<ShapeDraw> draws = draw_shapes(e, 11);
  for (int axis = 0; axis < 3; ++axis) {
    std::vector<double> x;
    for (const ShapeDraw& s : draws) x.push_back(s.position[axis]);
    expect_uniform(x, -half[axis], half[axis], 0.0, "box axis");
  }
  for (const ShapeDraw& s : draws) ASSERT_EQ(s.direction, glm::vec3(0, 1, 0));
}

TEST(EmitterShape, SphereVolumeIsUniform) {
  const float radius = 2.0f;
  const Emitter e = make_emitter(with_shape(SphereShape{radius, false}));
  const std::vector<ShapeDraw> draws = draw_shapes(e, 12);
  std::vector<double> cubes;  // (r / R)^3: the volume fraction inside r, uniform on [0, 1]
  double inside_half = 0;
  double mean[3] = {0, 0, 0};
  for (const ShapeDraw& s : draws) {
    const double r = glm::length(s.position);
    ASSERT_LE(r, radius * (1 + 1e-6));
    ASSERT_NEAR(glm::length(s.direction), 1.0, 1e-6);
    ASSERT_NEAR(glm::dot(s.direction, s.position), r, 1e-5);  // radial
    cubes.push_back((r / radius) * (r / radius) * (r / radius));
    if (r < radius / 2) inside_half += 1;
    for (int i = 0; i < 3; ++i) mean[i] += s.position[i];
  }
  expect_fraction(inside_half, samples, 1.0 / 8.0, "P(r < R/2)");
  expect_uniform(cubes, 0.0, 1.0, 1e-6, "(r/R)^3");
  // Each coordinate has variance R^2 / 5 over the ball.
  for (double m : mean) EXPECT_NEAR(m / samples, 0.0, sigmas * radius / std::sqrt(5.0 * samples));
}

TEST(EmitterShape, SphereSurfaceIsOnTheSphereAndUniform) {
  const float radius = 1.5f;
  const Emitter e = make_emitter(with_shape(SphereShape{radius, true}));
  const std::vector<ShapeDraw> draws = draw_shapes(e, 13);
  std::vector<double> heights[3];
  for (const ShapeDraw& s : draws) {
    ASSERT_NEAR(glm::length(s.position), radius, 1e-5 * radius);
    ASSERT_EQ(s.position, s.direction * radius);
    for (int i = 0; i < 3; ++i) heights[i].push_back(s.position[i] / radius);
  }
  // Each coordinate of a uniform point on the sphere is uniform on [-1, 1].
  for (const auto& h : heights) expect_uniform(h, -1.0, 1.0, 1e-5, "sphere surface coordinate");
}

TEST(EmitterShape, ConeWithoutRadiusIsUniformOverItsCap) {
  const float angle = 0.6f;
  const Emitter e = make_emitter(with_shape(ConeShape{angle, 0.0f}));
  std::vector<double> cosines;
  for (const ShapeDraw& s : draw_shapes(e, 14)) {
    ASSERT_EQ(s.position, glm::vec3(0, 0, 0));
    ASSERT_NEAR(glm::length(s.direction), 1.0, 1e-6);
    cosines.push_back(s.direction.y);
  }
  expect_uniform(cosines, std::cos(double(angle)), 1.0, 1e-6, "cone cos theta");
}

TEST(EmitterShape, ConeWithRadiusLeavesTheDiscOutwardsByItsDistance) {
  for (float angle : {0.0f, 0.5f, pi / 2}) {
    const float radius = 0.8f;
    const Emitter e = make_emitter(with_shape(ConeShape{angle, radius}));
    std::vector<double> areas;  // (r / radius)^2, uniform on [0, 1] for a uniform disc
    for (const ShapeDraw& s : draw_shapes(e, 15, samples / 4)) {
      ASSERT_EQ(s.position.y, 0.0f);
      const double r = glm::length(s.position);
      ASSERT_LE(r, radius * (1 + 1e-6));
      ASSERT_NEAR(glm::length(s.direction), 1.0, 1e-6);
      // The angle from +Y is (r / radius) * angle (never beyond the cone), ...
      const double theta = std::acos(std::min(1.0, double(s.direction.y)));
      ASSERT_NEAR(theta, r / radius * angle, 2e-3 * (r / radius) + 1e-5) << angle;  // acos is steep near 1
      ASSERT_LE(theta, angle + 1e-5);
      // ... in the point's own azimuth, outwards.
      if (angle > 0 && r > 1e-3) {
        const glm::vec2 h = glm::normalize(glm::vec2(s.direction.x, s.direction.z));
        const glm::vec2 p = glm::normalize(glm::vec2(s.position.x, s.position.z));
        ASSERT_NEAR(glm::dot(h, p), 1.0f, 1e-4f);
      }
      areas.push_back((r / radius) * (r / radius));
    }
    expect_uniform(areas, 0.0, 1.0, 1e-6, "cone disc area");
  }
}

TEST(EmitterShape, RingIsWithinItsThicknessGoingOutwards) {
  const float radius = 1.0f, thickness = 0.2f;
  const Emitter e = make_emitter(with_shape(RingShape{radius, thickness}));
  std::vector<double> squares;  // r^2, uniform over [inner^2, outer^2] for a uniform annulus
  for (const ShapeDraw& s : draw_shapes(e, 16)) {
    ASSERT_EQ(s.position.y, 0.0f);
    ASSERT_EQ(s.direction.y, 0.0f);
    ASSERT_NEAR(glm::length(s.direction), 1.0, 1e-6);
    const double r = glm::length(s.position);
    ASSERT_GE(r, radius - thickness - 1e-6);
    ASSERT_LE(r, radius + thickness + 1e-6);
    ASSERT_NEAR(glm::dot(s.direction, s.position), r, 1e-5);  // radial, outwards
    squares.push_back(r * r);
  }
  const double inner = radius - thickness, outer = radius + thickness;
  expect_uniform(squares, inner * inner, outer * outer, 1e-5, "ring r^2");
}

TEST(EmitterShape, ThinRingIsOnTheCircleAndThickerThanItsRadiusReachesTheCentre) {
  const Emitter thin = make_emitter(with_shape(RingShape{0.75f, 0.0f}));
  for (const ShapeDraw& s : draw_shapes(thin, 17, 10000)) ASSERT_NEAR(glm::length(s.position), 0.75f, 1e-6f);
  const Emitter thick = make_emitter(with_shape(RingShape{0.25f, 0.5f}));
  std::vector<double> squares;
  for (const ShapeDraw& s : draw_shapes(thick, 18)) squares.push_back(glm::dot(s.position, s.position));
  expect_uniform(squares, 0.0, 0.75 * 0.75, 1e-6, "thick ring r^2");  // the disc of radius 0.75
}

// Two triangles of area 1 (z = 0, normal +Z) and 3 (y = 4, normal +Y), and a
// degenerate one between them, by index.
MeshSurfaceShape two_triangles() {
  MeshSurfaceShape m;
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 4, 0}, {0, 4, 2}, {3, 4, 0}, {5, 5, 5}};
  m.indices = {0, 1, 2, 6, 6, 6, 3, 4, 5};
  return m;
}

TEST(EmitterShape, MeshSurfaceIsAreaWeightedAndOnItsTriangles) {
  const Emitter e = make_emitter(with_shape(two_triangles()));
  double big = 0;
  std::vector<double> small_x, big_x, big_z;
  for (const ShapeDraw& s : draw_shapes(e, 19)) {
    if (s.direction == glm::vec3(0, 1, 0)) {
      big += 1;
      ASSERT_EQ(s.position.y, 4.0f);  // on the plane y = 4, inside x/3 + z/2 <= 1
      ASSERT_GE(s.position.x, 0.0f);
      ASSERT_GE(s.position.z, 0.0f);
      ASSERT_LE(s.position.x / 3 + s.position.z / 2, 1.0f + 1e-6f);
      big_x.push_back(s.position.x);
      big_z.push_back(s.position.z);
    } else {
      ASSERT_EQ(s.direction, glm::vec3(0, 0, 1));  // never the degenerate triangle
      ASSERT_EQ(s.position.z, 0.0f);
      ASSERT_GE(s.position.x, 0.0f);
      ASSERT_GE(s.position.y, 0.0f);
      ASSERT_LE(s.position.x + s.position.y / 2, 1.0f + 1e-6f);
      small_x.push_back(s.position.x);
    }
  }
  expect_fraction(big, samples, 0.75, "hits on the area-3 triangle");
  // Uniform over a triangle: a coordinate's mean is the vertices' mean and its
  // variance (a^2 + b^2 + c^2 - ab - bc - ca) / 18.
  const auto expect_mean = [](const std::vector<double>& x, double mean, double variance) {
    double sum = 0;
    for (double v : x) sum += v;
    EXPECT_NEAR(sum / double(x.size()), mean, sigmas * std::sqrt(variance / double(x.size())));
  };
  expect_mean(small_x, 1.0 / 3, 1.0 / 18);
  expect_mean(big_x, 1.0, 9.0 / 18);
  expect_mean(big_z, 2.0 / 3, 4.0 / 18);
}

TEST(EmitterShape, MeshWithoutIndicesUsesThePositionsAsAList) {
  MeshSurfaceShape m;
  m.positions = {{0, 0, 0}, {0, 0, 1}, {1, 0, 0}};  // normal +Y
  const Emitter e = make_emitter(with_shape(m));
  for (const ShapeDraw& s : draw_shapes(e, 20, 1000)) {
    ASSERT_EQ(s.direction, glm::vec3(0, 1, 0));
    ASSERT_EQ(s.position.y, 0.0f);
    ASSERT_LE(s.position.x + s.position.z, 1.0f + 1e-6f);
  }
}

// ---- spawn ----------------------------------------------------------------------

TEST(EmitterSpawn, SpreadZeroKeepsExactlyTheShapeDirection) {
  EmitterDesc d = with_shape(SphereShape{1.0f, true});
  const Emitter e = make_emitter(d);
  Random a(21), b(21);
  for (int i = 0; i < 1000; ++i) {
    const ParticleSpawn s = e.spawn(a);
    glm::vec3 position, direction;
    e.sample_shape(b, position, direction);
    for (int k = 0; k < 8; ++k) (void)b.next_u32();  // the rest of the spawn's draws
    ASSERT_EQ(s.position, position);
    ASSERT_EQ(s.velocity, direction);  // speed 1
  }
}

TEST(EmitterSpawn, SpreadBendsWithinItsCapUniformly) {
  EmitterDesc d;  // a point: direction +Y before the spread
  d.spread = 0.4f;
  const Emitter e = make_emitter(d);
  Random random(22);
  std::vector<double> cosines(samples);
  for (double& c : cosines) c = e.spawn(random).velocity.y;
  expect_uniform(cosines, std::cos(0.4), 1.0, 1e-6, "spread cos theta");
}

TEST(EmitterSpawn, AxisBlendOneWithoutSpreadIsStraightUp) {
  EmitterDesc d = with_shape(SphereShape{1.0f, false});
  d.axis_blend = 1.0f;
  d.speed = {2.0f, 3.0f};
  const Emitter e = make_emitter(d);
  Random random(23);
  for (int i = 0; i < 1000; ++i) {
    const ParticleSpawn s = e.spawn(random);
    ASSERT_EQ(s.velocity.x, 0.0f);
    ASSERT_EQ(s.velocity.z, 0.0f);
    ASSERT_GE(s.velocity.y, 2.0f);
    ASSERT_LE(s.velocity.y, 3.0f);
  }
}

TEST(EmitterSpawn, AxisBlendMixesAndSurvivesTheZeroVector) {
  MeshSurfaceShape sideways;  // normal +X
  sideways.positions = {{0, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  MeshSurfaceShape down;  // normal -Y
  down.positions = {{0, 0, 0}, {1, 0, 0}, {0, 0, 1}};
  ASSERT_EQ(glm::normalize(glm::cross(down.positions[1] - down.positions[0], down.positions[2] - down.positions[0])),
            glm::vec3(0, -1, 0));
  EmitterDesc d = with_shape(sideways);
  d.axis_blend = 0.5f;
  Random random(24);
  const glm::vec3 v = make_emitter(d).spawn(random).velocity;
  EXPECT_NEAR(v.x, std::sqrt(0.5f), 1e-6f);
  EXPECT_NEAR(v.y, std::sqrt(0.5f), 1e-6f);
  EXPECT_EQ(v.z, 0.0f);
  d.shape = down;  // halfway between -Y and +Y: the mix is zero, and the axis is taken
  EXPECT_EQ(make_emitter(d).spawn(random).velocity, glm::vec3(0, 1, 0));
}

TEST(EmitterSpawn, RangesAreSampledAndConstantsExact) {
  EmitterDesc d;
  d.speed = {1.0f, 4.0f};
  d.life = {0.5f, 0.5f};
  d.size = {0.1f, 0.3f};
  d.rotation = {-pi, pi};
  d.spin = {2.0f, 2.0f};
  const Emitter e = make_emitter(d);
  Random random(25);
  std::vector<double> speed, size, rotation;
  for (int i = 0; i < samples; ++i) {
    const ParticleSpawn s = e.spawn(random);
    ASSERT_EQ(s.life, 0.5f);
    ASSERT_EQ(s.spin, 2.0f);
    speed.push_back(glm::length(s.velocity));
    size.push_back(s.size);
    rotation.push_back(s.rotation);
  }
  expect_uniform(speed, 1.0, 4.0, 1e-5, "speed");
  expect_uniform(size, 0.1, 0.3, 1e-7, "size");
  expect_uniform(rotation, -pi, pi, 1e-6, "rotation");
}

TEST(EmitterSpawn, OneColourBlendForAllChannels) {
  EmitterDesc d;
  d.color = {{0, 0, 1, 0}, {1, 2, 0, 8}};
  const Emitter e = make_emitter(d);
  Random random(26);
  std::vector<double> t;
  for (int i = 0; i < samples; ++i) {
    const glm::vec4 c = e.spawn(random).color;
    // With the same t: g = 2t and a = 8t exactly (powers of two), b = 1 - t.
    ASSERT_EQ(c.g, 2 * c.r);
    ASSERT_EQ(c.a, 8 * c.r);
    ASSERT_EQ(c.b + c.r, 1.0f);
    t.push_back(c.r);
  }
  expect_uniform(t, 0.0, 1.0, 0.0, "colour t");
}

// The draws each shape takes, and a spawn's eight more (spread 2, five ranges,
// the colour): the order the goldens below rely on.
TEST(EmitterSpawn, FixedDrawCounts) {
  const std::pair<EmitterShape, int> cases[] = {
      {PointShape{}, 0},          {BoxShape{}, 3},
      {SphereShape{1, true}, 2},  {SphereShape{1, false}, 3},
      {ConeShape{0.5f, 0.0f}, 2}, {ConeShape{0.5f, 1.0f}, 2},
      {RingShape{1, 0.1f}, 2},    {two_triangles(), 3},
  };
  for (const auto& [shape, draws] : cases) {
    const Emitter e = make_emitter(with_shape(shape));
    Random a(27), b(27);
    (void)e.spawn(a);
    for (int k = 0; k < draws + 8; ++k) (void)b.next_u32();
    EXPECT_EQ(a.next_u32(), b.next_u32()) << "shape " << shape.index();
  }
}

// ---- determinism ------------------------------------------------------------------

// One desc that uses every draw: a volume sphere (the cube root), spread, a
// blend, every range and a colour.
EmitterDesc golden_desc() {
  EmitterDesc d = with_shape(SphereShape{0.5f, false});
  d.spread = 0.3f;
  d.axis_blend = 0.25f;
  d.speed = {1.0f, 3.0f};
  d.life = {0.5f, 2.0f};
  d.size = {0.05f, 0.2f};
  d.rotation = {-pi, pi};
  d.spin = {-1.0f, 1.0f};
  d.color = {{1.0f, 0.5f, 0.0f, 1.0f}, {0.2f, 0.1f, 0.9f, 0.0f}};
  return d;
}

// Every shape with a spread and ranges, for the per-shape hashes.
std::vector<EmitterDesc> shape_descs() {
  std::vector<EmitterDesc> out;
  for (const EmitterShape& shape :
       {EmitterShape{PointShape{}}, EmitterShape{BoxShape{{1.0f, 0.5f, 0.25f}}}, EmitterShape{SphereShape{0.7f, true}},
        EmitterShape{SphereShape{0.7f, false}}, EmitterShape{ConeShape{0.5f, 0.0f}},
        EmitterShape{ConeShape{1.2f, 0.3f}}, EmitterShape{RingShape{1.0f, 0.2f}}, EmitterShape{two_triangles()}}) {
    EmitterDesc d = golden_desc();
    d.shape = shape;
    out.push_back(d);
  }
  return out;
}

// FNV-1a over the bits of the first n spawns.
std::uint64_t spawn_hash(const EmitterDesc& d, std::uint64_t seed, int n) {
  const Emitter e = make_emitter(d);
  Random random(seed);
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (int i = 0; i < n; ++i)
    for (std::uint32_t word : spawn_bits(e.spawn(random)))
      for (int byte = 0; byte < 4; ++byte) h = (h ^ ((word >> (8 * byte)) & 0xFFu)) * 0x100000001b3ULL;
  return h;
}

TEST(EmitterDeterminism, SameSeedSameBitsDifferentSeedDifferent) {
  for (const EmitterDesc& d : shape_descs()) {
    EXPECT_EQ(spawn_hash(d, 99, 500), spawn_hash(d, 99, 500)) << d.shape.index();
    EXPECT_NE(spawn_hash(d, 99, 500), spawn_hash(d, 100, 500)) << d.shape.index();
  }
}

// Computed once on x86-64 (regenerate with --gtest_also_run_disabled_tests
// --gtest_filter=*PrintGoldens). A CPU, compiler or libm that changes a bit of
// a spawn fails here: the particles would differ from the reference renders.
constexpr std::uint32_t golden_spawns[3][14] = {
    // position xyz, velocity xyz, life, size, rotation, spin, colour rgba
    {0x3e56461d, 0xbce71563, 0x3ed1b90b, 0x3f8ce3a8, 0x3f4b21ee, 0x3fa519b9, 0x3f21c6b4, 0x3db44c90, 0xbf874fb8,
     0x3dbcbf90, 0x3f3d10a2, 0x3ebd10a2, 0x3e969a92, 0x3f2c54cb},
    {0xbeb6395f, 0xbdac7bc5, 0xbe8e2de2, 0xbf4a3e40, 0x3e51857d, 0xbf237fd2, 0x3f57107c, 0x3dc85f71, 0x3fea0aa2,
     0x3dfea850, 0x3f1c8ada, 0x3e9c8ada, 0x3edfc794, 0x3f03ad91},
    {0x3e2c027d, 0x3cc1e7c2, 0xbe200712, 0x3fa59e5c, 0x3f9872dc, 0xc0113369, 0x3f5a401a, 0x3dfa002a, 0x40155791,
     0xbe9458a0, 0x3e8be342, 0x3e0be342, 0x3f51502b, 0x3dbb7048},
};
// In shape_descs() order: point, box, sphere surface, sphere volume, cone
// without and with a radius, ring, mesh surface.
constexpr std::uint64_t golden_shape_hashes[8] = {
    0x853fa0133c17b423ULL, 0x5a51a7c843476900ULL, 0xcb32d0c3181bbce9ULL, 0x1121afcdcd21f643ULL,
    0x86772d2f96009a9bULL, 0x09853564d3c15642ULL, 0xda52e3046e3e6db9ULL, 0x5d20ccdca129b2b7ULL,
};
constexpr std::uint64_t golden_seed = 20240531;

TEST(EmitterDeterminism, FirstSpawnsMatchTheGoldenBits) {
  const Emitter e = make_emitter(golden_desc());
  Random random(golden_seed);
  for (int i = 0; i < 3; ++i) {
    const std::vector<std::uint32_t> got = spawn_bits(e.spawn(random));
    for (int k = 0; k < 14; ++k)
      EXPECT_EQ(got[static_cast<std::size_t>(k)], golden_spawns[i][k]) << "spawn " << i << " value " << k;
  }
}

TEST(EmitterDeterminism, EveryShapeMatchesItsGoldenHash) {
  const std::vector<EmitterDesc> descs = shape_descs();
  for (std::size_t i = 0; i < descs.size(); ++i)
    EXPECT_EQ(spawn_hash(descs[i], golden_seed, 256), golden_shape_hashes[i]) << "shape " << descs[i].shape.index();
}

TEST(EmitterDeterminism, DISABLED_PrintGoldens) {
  const Emitter e = make_emitter(golden_desc());
  Random random(golden_seed);
  for (int i = 0; i < 3; ++i) {
    std::printf("    {");
    for (std::uint32_t word : spawn_bits(e.spawn(random))) std::printf("0x%08x, ", word);
    std::printf("},\n");
  }
  for (const EmitterDesc& d : shape_descs())
    std::printf("0x%016llxULL, ", static_cast<unsigned long long>(spawn_hash(d, golden_seed, 256)));
  std::printf("\n");
}

// ---- validation and bytes ----------------------------------------------------------

struct BadCase {
  const char* field;  // named in the message
  std::function<void(EmitterDesc&)> spoil;
};

TEST(EmitterCreate, TheDocumentedMessage) {
  Result<Emitter> e = Emitter::create(with_shape(SphereShape{-1.0f, false}), "fountain");
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(e.error().message, "fountain: emitter.shape.sphere.radius is -1; it must be >= 0");
  Result<Emitter> unnamed = Emitter::create(with_shape(SphereShape{-1.0f, false}), nullptr);
  ASSERT_FALSE(unnamed.ok());
  EXPECT_EQ(unnamed.code(), ErrorCode::invalid_argument);
  EXPECT_EQ(unnamed.error().message.rfind("particle system: ", 0), 0u) << unnamed.error().message;
}

TEST(EmitterCreate, EachBadFieldIsNamed) {
  const float nan = std::nanf("");
  const float inf = INFINITY;
  const BadCase cases[] = {
      {"emitter.shape.box.half_extents.y",
       [](EmitterDesc& d) {
         d.shape = BoxShape{{1.0f, -0.5f, 1.0f}};
       }},
      {"emitter.shape.box.half_extents.z",
       [=](EmitterDesc& d) {
         d.shape = BoxShape{{1.0f, 1.0f, inf}};
       }},
      {"emitter.shape.sphere.radius is nan",
       [=](EmitterDesc& d) {
         d.shape = SphereShape{nan, true};
       }},
      {"emitter.shape.cone.angle is 4",
       [](EmitterDesc& d) {
         d.shape = ConeShape{4.0f, 0.0f};
       }},
      {"emitter.shape.cone.angle is -0.1",
       [](EmitterDesc& d) {
         d.shape = ConeShape{-0.1f, 0.0f};
       }},
      {"emitter.shape.cone.radius",
       [](EmitterDesc& d) {
         d.shape = ConeShape{0.5f, -1.0f};
       }},
      {"emitter.shape.ring.radius",
       [](EmitterDesc& d) {
         d.shape = RingShape{-1.0f, 0.0f};
       }},
      {"emitter.shape.ring.thickness",
       [](EmitterDesc& d) {
         d.shape = RingShape{1.0f, -0.1f};
       }},
      {"emitter.shape.mesh_surface.positions is empty", [](EmitterDesc& d) { d.shape = MeshSurfaceShape{}; }},
      {"emitter.shape.mesh_surface.positions (no indices: a triangle list) has 4 entries",
       [](EmitterDesc& d) {
         d.shape = MeshSurfaceShape{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, {}};
       }},
      {"emitter.shape.mesh_surface.indices has 4 entries",
       [](EmitterDesc& d) {
         d.shape = MeshSurfaceShape{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 2, 0}};
       }},
      {"emitter.shape.mesh_surface.indices[2] is 3; it must be < 3",
       [](EmitterDesc& d) {
         d.shape = MeshSurfaceShape{{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {0, 1, 3}};
       }},
      {"emitter.shape.mesh_surface.positions[1].y",
       [=](EmitterDesc& d) {
         d.shape = MeshSurfaceShape{{{0, 0, 0}, {1, nan, 0}, {0, 1, 0}}, {}};
       }},
      {"emitter.shape.mesh_surface has a total area of 0",
       [](EmitterDesc& d) {
         d.shape = MeshSurfaceShape{{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {}};
       }},
      {"emitter.spread is -0.5", [](EmitterDesc& d) { d.spread = -0.5f; }},
      {"emitter.spread is nan", [=](EmitterDesc& d) { d.spread = nan; }},
      {"emitter.axis_blend is 1.5; it must be in [0, 1]", [](EmitterDesc& d) { d.axis_blend = 1.5f; }},
      {"emitter.speed.min is 3 and emitter.speed.max 1",
       [](EmitterDesc& d) {
         d.speed = {3.0f, 1.0f};
       }},
      {"emitter.life.min is -1",
       [](EmitterDesc& d) {
         d.life = {-1.0f, 1.0f};
       }},
      {"emitter.size.min is -0.1",
       [](EmitterDesc& d) {
         d.size = {-0.1f, 1.0f};
       }},
      {"emitter.rotation.max is inf",
       [=](EmitterDesc& d) {
         d.rotation = {0.0f, inf};
       }},
      {"emitter.spin.min is nan",
       [=](EmitterDesc& d) {
         d.spin = {nan, 1.0f};
       }},
      {"emitter.color.max.w is nan", [=](EmitterDesc& d) { d.color.max.w = nan; }},
  };
  for (const BadCase& c : cases) {
    EmitterDesc d;
    c.spoil(d);
    Result<Emitter> e = Emitter::create(d, "fountain");
    ASSERT_FALSE(e.ok()) << c.field;
    EXPECT_EQ(e.code(), ErrorCode::invalid_argument) << c.field;
    EXPECT_EQ(e.error().message.rfind("fountain: ", 0), 0u) << e.error().message;
    EXPECT_NE(e.error().message.find(c.field), std::string::npos) << e.error().message << "\n  wanted: " << c.field;
  }
}

TEST(EmitterCreate, EdgesThatAreFine) {
  for (const EmitterShape& shape :
       {EmitterShape{BoxShape{{0, 0, 0}}}, EmitterShape{SphereShape{0.0f, false}}, EmitterShape{ConeShape{pi, 0.0f}},
        EmitterShape{ConeShape{0.0f, 0.0f}}, EmitterShape{RingShape{0.0f, 0.0f}}}) {
    EmitterDesc d = with_shape(shape);
    d.axis_blend = 1.0f;
    d.spread = 10.0f;                        // beyond pi: the whole sphere
    d.color = {{1, 0, 0, 1}, {0, 1, 0, 0}};  // colour ends in any order
    EXPECT_TRUE(Emitter::create(d, "fine").ok()) << shape.index();
  }
}

TEST(EmitterCreate, BytesCountTheTables) {
  EXPECT_EQ(make_emitter(EmitterDesc{}).bytes(), 0u);
  const Emitter mesh = make_emitter(with_shape(two_triangles()));
  EXPECT_GE(mesh.bytes(), 3 * sizeof(float) + 7 * sizeof(glm::vec3) + 9 * sizeof(std::uint32_t));
}

}  // namespace
}  // namespace facet

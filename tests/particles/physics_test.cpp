// Affectors against closed forms (book 6.5): a projectile under gravity, with
// linear drag, bounce heights with restitution, and the over-life curves at
// exact ages. Tolerances are the integrators' own truncation error plus the
// number type's rounding (Q16.16 in the fixed build).
#include <gtest/gtest.h>

#include <cmath>

#include "runtime/particles/affectors.h"
#include "tests/particles/particle_scenes.h"

namespace facet {
namespace {

constexpr double g = 9.81;
// Rounding on top of the truncation error: a Q16.16 step is 1.5e-5 m, and a
// few hundred steps each round a little.
constexpr double rounding = real_is_fixed ? 2e-3 : 1e-4;

glm::vec3 position_of(const ParticleSystem& s) { return to_float(s.pool().position[0]); }
glm::vec3 velocity_of(const ParticleSystem& s) { return to_float(s.pool().velocity[0]); }

// Fired at 45 degrees (the emitter turned about z), gravity only. Semi-implicit
// Euler's discrete solution is p_n = v0 n dt - g dt^2 n (n + 1) / 2, which
// trails the parabola by g dt t / 2; velocity Verlet lies on it.
TEST(ParticlePhysics, ProjectileUnderGravity) {
  for (Integrator integrator : {Integrator::euler, Integrator::verlet}) {
    ParticleSystemDesc desc = test::one_particle(10.0f, integrator);
    desc.affectors = {GravityAffector{}};
    ParticleSystem s = *ParticleSystem::create(desc);
    const glm::mat4 world = test::turned_about_z(-0.78539816f);
    const int steps = 120;  // one second
    for (int i = 0; i < steps; ++i) s.step(world);
    ASSERT_EQ(s.pool().count, 1u);
    const double dt = 1.0 / 120.0, t = steps * dt, v0 = 10.0 / std::sqrt(2.0);
    const glm::vec3 p = position_of(s);
    const double x = v0 * t;
    const double z = v0 * t - 0.5 * g * t * t;  // the parabola
    const double lag = integrator == Integrator::euler ? 0.5 * g * dt * t : 0.0;
    EXPECT_NEAR(p.x, x, rounding * 10) << int(integrator);
    EXPECT_NEAR(p.y, z - lag, rounding * 10) << int(integrator);
    EXPECT_NEAR(velocity_of(s).y, v0 - g * t, rounding * 10) << int(integrator);
    // The range of the closed form, book 6.5.3: it lands at V^2 sin(2 a) / g.
    const double flight = 2 * v0 / g;
    EXPECT_NEAR(v0 * flight, 100.0 / g, 1e-9);
  }
}

// Linear drag k with gravity: v(t) = -g/k + (v0 + g/k) e^{-kt} upwards,
// y(t) = -g t / k + (v0 + g/k)(1 - e^{-kt}) / k. Euler's error is O(dt): its
// position trails by up to g dt t / 2 as without drag.
TEST(ParticlePhysics, ProjectileWithLinearDrag) {
  const double k = 0.8, v0 = 12.0;
  ParticleSystemDesc desc = test::one_particle(float(v0));
  desc.affectors = {GravityAffector{}, DragAffector{.coefficient = float(k)}};
  ParticleSystem s = *ParticleSystem::create(desc);
  for (int i = 0; i < 240; ++i) s.step(glm::mat4(1.0f));
  const double t = 2.0;
  const double v = -g / k + (v0 + g / k) * std::exp(-k * t);
  const double y = -g * t / k + (v0 + g / k) * (1 - std::exp(-k * t)) / k;
  const double dt = 1.0 / 120.0;
  EXPECT_NEAR(velocity_of(s).y, v, 0.05 + rounding * 10);
  EXPECT_NEAR(position_of(s).y, y, g * dt * t + rounding * 10);
  // Drag is what made it differ from the drag-free flight: v0 - g t = -7.62
  // against -7.37 with drag.
  EXPECT_GT(velocity_of(s).y, v0 - g * t + 0.15);
}

// Wind drags a particle at rest towards the wind's speed: v = w (1 - e^{-kt}).
TEST(ParticlePhysics, WindApproachesItsVelocity) {
  ParticleSystemDesc desc = test::one_particle(0.0f);
  desc.affectors = {WindAffector{.velocity = {2.0f, 0, 0}, .coefficient = 1.5f}};
  ParticleSystem s = *ParticleSystem::create(desc);
  for (int i = 0; i < 120; ++i) s.step(glm::mat4(1.0f));
  EXPECT_NEAR(velocity_of(s).x, 2.0 * (1 - std::exp(-1.5)), 0.02);
}

// Dropped from h onto a floor with restitution e: each apex is e^2 times the
// one before (book 6.5.2: d_i = mu^i d0 with mu = e^2).
TEST(ParticlePhysics, BounceHeightsFollowRestitution) {
  const float h = 2.0f, e = 0.7f;
  ParticleSystemDesc desc = test::one_particle(0.0f, Integrator::verlet);
  desc.step = 1.0f / 480.0f;
  desc.affectors = {GravityAffector{}, PlaneCollisionAffector{.restitution = e}};
  ParticleSystem s = *ParticleSystem::create(desc);
  const glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(0, h, 0));
  float apex[3] = {};
  int bounces = 0;
  float last_vy = 0.0f;
  for (int i = 0; i < 480 * 4 && bounces < 3; ++i) {
    s.step(world);
    const float vy = velocity_of(s).y;
    if (last_vy > 0.0f && vy <= 0.0f) apex[bounces++] = position_of(s).y;  // the top of a bounce
    last_vy = vy;
    EXPECT_GE(position_of(s).y, -1e-3f);  // never found under the floor after a step
  }
  ASSERT_EQ(bounces, 3);
  // A collision is found after the step that crossed the plane, so each bounce
  // carries an error of the order of g dt against the speed: a few per cent.
  const double relative = real_is_fixed ? 0.04 : 0.03;
  EXPECT_NEAR(apex[0], h * e * e, h * e * e * relative);
  EXPECT_NEAR(apex[1], h * e * e * e * e, h * e * e * e * e * relative);
  EXPECT_NEAR(apex[2] / apex[1], e * e, e * e * relative);
}

TEST(ParticlePhysics, FrictionSlowsTheTangentialVelocity) {
  ParticleSystemDesc desc = test::one_particle(3.0f);
  desc.affectors = {
      PlaneCollisionAffector{.normal = {1, 0, 0}, .offset = 0.05f, .restitution = 0.5f, .friction = 0.25f}};
  ParticleSystem s = *ParticleSystem::create(desc);
  // Fired from x = 0.2 along (-sin 2, cos 2, 0) = (-0.91, -0.42, 0): towards the
  // wall x = 0.05, which it meets after about 7 steps.
  const glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, 0, 0)) * test::turned_about_z(2.0f);
  s.step(world);
  const glm::vec3 v0 = velocity_of(s);
  ASSERT_LT(v0.x, 0.0f);
  for (int i = 0; i < 30; ++i) s.step(world);
  const glm::vec3 v = velocity_of(s);
  EXPECT_NEAR(v.x, -v0.x * 0.5f, 0.01f);  // reversed, times the restitution
  EXPECT_NEAR(v.y, v0.y * 0.75f, 0.01f);  // tangential, times 1 - friction
  EXPECT_GE(position_of(s).x, 0.05f - 1e-3f);
}

TEST(ParticlePhysics, KillPlaneRemovesParticles) {
  ParticleSystemDesc desc = test::one_particle(-1.0f);
  desc.affectors = {PlaneCollisionAffector{.offset = -0.5f, .kill = true}};
  ParticleSystem s = *ParticleSystem::create(desc);
  for (int i = 0; i < 50; ++i) s.step(glm::mat4(1.0f));  // 0.42 m down
  EXPECT_EQ(s.pool().count, 1u);
  for (int i = 0; i < 20; ++i) s.step(glm::mat4(1.0f));  // past 0.5 m
  EXPECT_EQ(s.pool().count, 0u);
  EXPECT_EQ(s.stats().died, 1u);
}

TEST(ParticlePhysics, AttractorPullsAndItsSinkKills) {
  ParticleSystemDesc desc = test::one_particle(0.0f);
  desc.affectors = {AttractorAffector{.position = {1, 0, 0}, .strength = 2.0f, .kill_distance = 0.05f}};
  ParticleSystem s = *ParticleSystem::create(desc);
  s.step(glm::mat4(1.0f));
  s.step(glm::mat4(1.0f));
  // At distance 1, the pull is strength / 1^2 = 2 m/s^2 along +X.
  EXPECT_NEAR(velocity_of(s).x, 2.0 * 2.0 / 120.0, 2e-3);
  for (int i = 0; i < 240 && s.pool().count; ++i) s.step(glm::mat4(1.0f));
  EXPECT_EQ(s.pool().count, 0u);
  // A repeller pushes the other way.
  desc.affectors = {AttractorAffector{.position = {1, 0, 0}, .strength = -2.0f}};
  ParticleSystem r = *ParticleSystem::create(desc);
  for (int i = 0; i < 10; ++i) r.step(glm::mat4(1.0f));
  EXPECT_LT(velocity_of(r).x, 0.0f);
}

// Colour and size over life at exact ages: a life of 1 s is 120 steps, so
// after 30 steps the particle is a quarter through.
TEST(ParticlePhysics, OverLifeCurvesAtKnownAges) {
  ParticleSystemDesc desc = test::one_particle(0.0f);
  desc.emitter.life = {1.0f, 1.0f};
  desc.emitter.size = {0.2f, 0.2f};
  desc.emitter.color = {{0.5f, 1, 1, 1}, {0.5f, 1, 1, 1}};
  desc.affectors = {
      ColorOverLifeAffector{.stops = {{0.0f, {1, 1, 1, 1}}, {0.5f, {1, 0, 0, 0.5f}}, {1.0f, {0, 0, 0, 0}}}},
      SizeOverLifeAffector{.stops = {{0.0f, 1.0f}, {1.0f, 3.0f}}},
      FlipbookAffector{.columns = 2, .rows = 2, .cycles = 2.0f}};
  ParticleSystem s = *ParticleSystem::create(desc);
  for (int i = 0; i < 30; ++i) s.step(glm::mat4(1.0f));
  // Over-life affectors act after the step's integration, before it ages the
  // particle: they saw 29 steps of age.
  const double f = 29.0 / 120.0;
  const glm::vec4 c = to_float(s.pool().color[0]);
  EXPECT_NEAR(c.r, 0.5, 1e-3);            // the initial colour times a stop colour of red 1
  EXPECT_NEAR(c.g, 1.0 - f / 0.5, 1e-3);  // green from 1 to 0 over the first half
  EXPECT_NEAR(c.a, 1.0 - 0.5 * f / 0.5, 1e-3);
  EXPECT_NEAR(to_float(s.pool().size[0]), 0.2 * (1 + 2 * f), 1e-3);
  EXPECT_EQ(s.pool().frame[0], 1u);  // 4 frames twice a life: frame floor(29 / 120 * 8) = 1
  for (int i = 0; i < 60; ++i) s.step(glm::mat4(1.0f));
  EXPECT_EQ(s.pool().frame[0], static_cast<std::uint16_t>((89 * 8 / 120) % 4));
  for (int i = 0; i < 30; ++i) s.step(glm::mat4(1.0f));
  EXPECT_EQ(s.pool().count, 0u);  // a life of exactly 120 steps
}

TEST(ParticlePhysics, SpinIsDampedAndTurnsTheParticle) {
  ParticleSystemDesc desc = test::one_particle(0.0f);
  desc.emitter.spin = {3.0f, 3.0f};
  desc.affectors = {RotationAffector{.damping = 1.0f}};
  ParticleSystem s = *ParticleSystem::create(desc);
  for (int i = 0; i < 120; ++i) s.step(glm::mat4(1.0f));
  EXPECT_NEAR(to_float(s.pool().spin[0]), 3.0 * std::exp(-1.0), 0.02);
  // The angle is the integral of the spin: 3 (1 - e^-1).
  EXPECT_NEAR(to_float(s.pool().rotation[0]), 3.0 * (1 - std::exp(-1.0)), 0.03);
}

TEST(ParticlePhysics, TurbulenceIsBoundedAndVaries) {
  ParticleSystemDesc desc = test::one_particle(0.0f);
  desc.capacity = 64;
  desc.emitter.shape = BoxShape{.half_extents = {2, 2, 2}};
  desc.emitter.bursts = {{.time = 0.0f, .count = 64}};
  desc.affectors = {TurbulenceAffector{.strength = 1.0f, .frequency = 1.0f}};
  ParticleSystem s = *ParticleSystem::create(desc);
  s.step(glm::mat4(1.0f));
  float lo = 1e9f, hi = -1e9f;
  for (std::uint32_t i = 0; i < s.pool().count; ++i) {
    const float a = to_float(s.pool().velocity[i].x) * 120.0f;  // the acceleration of one step
    lo = std::min(lo, a);
    hi = std::max(hi, a);
    EXPECT_LE(std::fabs(a), 2.0f + 1e-2f);  // the noise lies within [-2, 2]
  }
  EXPECT_GT(hi - lo, 0.2f);  // a field, not a constant
}

TEST(ParticlePhysics, AgeFractionIsExact) {
  EXPECT_EQ(to_float(age_fraction(0, 400)), 0.0f);
  EXPECT_EQ(to_float(age_fraction(200, 400)), 0.5f);
  EXPECT_EQ(to_float(age_fraction(400, 400)), 1.0f);
  EXPECT_EQ(to_float(age_fraction(100, 400)), 0.25f);
  EXPECT_EQ(to_float(age_fraction(48000 * 600, 48000 * 1200)), 0.5f);  // long lives do not overflow
}

}  // namespace
}  // namespace facet

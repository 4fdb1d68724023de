// The fixed-step simulation: the state at t is the same whatever steps of
// render time reached it (book 9.7.5's replay), the same twice and different
// for another seed; emission counts are exact; full pools behave as the desc
// says; emitters on moving nodes; validation.
#include <gtest/gtest.h>

#include <cstring>
#include <glm/gtc/matrix_transform.hpp>

#include "tests/particles/particle_scenes.h"

namespace facet {
namespace {

// Every property of every living particle, as bytes.
std::vector<std::uint8_t> state_bytes(const ParticleSystem& s) {
  const ParticlePool& p = s.pool();
  std::vector<std::uint8_t> out;
  const auto add = [&](const auto& array) {
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(array.data());
    out.insert(out.end(), bytes, bytes + p.count * sizeof(array[0]));
  };
  add(p.position);
  add(p.velocity);
  add(p.age);
  add(p.life);
  add(p.size);
  add(p.rotation);
  add(p.color);
  add(p.frame);
  return out;
}

std::vector<std::uint8_t> state_after_frames(const ParticleSystemDesc& desc, double seconds, double fps) {
  ParticleSystem s = *ParticleSystem::create(desc);
  const auto frames = static_cast<int>(seconds * fps + 0.5);
  for (int f = 1; f <= frames; ++f) s.advance_to(ticks_from_seconds(f / fps), glm::mat4(1.0f));
  return state_bytes(s);
}

TEST(ParticleSystem, StateAtTimeIgnoresTheFrameRate) {
  const ParticleSystemDesc desc = test::busy_system();
  const auto at_60 = state_after_frames(desc, 2.0, 60.0);
  const auto at_25 = state_after_frames(desc, 2.0, 25.0);
  const auto at_once = state_after_frames(desc, 2.0, 0.5);  // one jump to 2 s
  ASSERT_FALSE(at_60.empty());
  EXPECT_EQ(at_60, at_25);
  EXPECT_EQ(at_60, at_once);
}

TEST(ParticleSystem, VerletIsFrameRateIndependentToo) {
  ParticleSystemDesc desc = test::busy_system();
  desc.integrator = Integrator::verlet;
  EXPECT_EQ(state_after_frames(desc, 1.6, 60.0), state_after_frames(desc, 1.6, 25.0));  // 96 and 40 frames
}

TEST(ParticleSystem, SameSeedSameStateOtherSeedOther) {
  const auto a = state_after_frames(test::busy_system(7), 1.0, 60.0);
  const auto b = state_after_frames(test::busy_system(7), 1.0, 60.0);
  const auto c = state_after_frames(test::busy_system(8), 1.0, 60.0);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(ParticleSystem, ResetReplaysFromTheStart) {
  ParticleSystem s = *ParticleSystem::create(test::busy_system());
  s.advance_to(ticks_from_seconds(1.0), glm::mat4(1.0f));
  const auto first = state_bytes(s);
  s.reset();
  EXPECT_EQ(s.pool().count, 0u);
  EXPECT_EQ(s.time(), 0);
  s.advance_to(ticks_from_seconds(1.0), glm::mat4(1.0f));
  EXPECT_EQ(state_bytes(s), first);
}

TEST(ParticleSystem, TimeMovesInWholeSteps) {
  ParticleSystem s = *ParticleSystem::create(test::busy_system());
  EXPECT_EQ(s.step_ticks(), 400);  // 1/120 s
  s.advance_to(399, glm::mat4(1.0f));
  EXPECT_EQ(s.time(), 0);
  s.advance_to(1000, glm::mat4(1.0f));
  EXPECT_EQ(s.time(), 800);
  s.advance_to(500, glm::mat4(1.0f));  // backwards: nothing
  EXPECT_EQ(s.time(), 800);
}

TEST(ParticleSystem, RateEmitsExactCounts) {
  ParticleSystemDesc desc;
  desc.capacity = 1000;
  desc.emitter.life = {100.0f, 100.0f};
  desc.emitter.rate = 60.0f;
  ParticleSystem s = *ParticleSystem::create(desc);
  s.advance_to(ticks_per_second, glm::mat4(1.0f));
  EXPECT_EQ(s.stats().emitted, 60u);
  desc.emitter.rate = 0.5f;  // one every 2 s
  ParticleSystem slow = *ParticleSystem::create(desc);
  slow.advance_to(10 * ticks_per_second, glm::mat4(1.0f));
  EXPECT_EQ(slow.stats().emitted, 5u);
  desc.emitter.rate = 1000.0f;  // several a step: 8.33 on average
  desc.emitter.start = 0.5f;
  desc.emitter.duration = 0.25f;
  ParticleSystem windowed = *ParticleSystem::create(desc);
  windowed.advance_to(2 * ticks_per_second, glm::mat4(1.0f));
  EXPECT_EQ(windowed.stats().emitted, 250u);
}

TEST(ParticleSystem, BurstsFireOnTheirCycles) {
  ParticleSystemDesc desc;
  desc.capacity = 100;
  desc.emitter.life = {100.0f, 100.0f};
  desc.emitter.bursts = {{.time = 0.5f, .count = 7, .cycles = 3, .interval = 0.25f}};
  ParticleSystem s = *ParticleSystem::create(desc);
  s.advance_to(ticks_from_seconds(0.49), glm::mat4(1.0f));
  EXPECT_EQ(s.stats().emitted, 0u);
  s.advance_to(ticks_from_seconds(0.51), glm::mat4(1.0f));
  EXPECT_EQ(s.stats().emitted, 7u);
  s.advance_to(ticks_from_seconds(0.8), glm::mat4(1.0f));
  EXPECT_EQ(s.stats().emitted, 14u);
  s.advance_to(ticks_from_seconds(5.0), glm::mat4(1.0f));
  EXPECT_EQ(s.stats().emitted, 21u);  // three cycles only
  desc.emitter.bursts = {{.time = 0.0f, .count = 2, .cycles = 0, .interval = 1.0f}};
  ParticleSystem forever = *ParticleSystem::create(desc);
  forever.advance_to(ticks_from_seconds(9.99), glm::mat4(1.0f));
  EXPECT_EQ(forever.stats().emitted, 20u);
}

ParticleSystemDesc overflowing(PoolOverflow overflow) {
  ParticleSystemDesc desc;
  desc.capacity = 10;
  desc.overflow = overflow;
  desc.emitter.life = {100.0f, 100.0f};
  desc.emitter.bursts = {{.time = 0.0f, .count = 6}, {.time = 0.1f, .count = 9}};
  return desc;
}

TEST(ParticleSystem, FullPoolReplacesTheOldest) {
  ParticleSystem s = *ParticleSystem::create(overflowing(PoolOverflow::replace_oldest));
  s.advance_to(ticks_from_seconds(0.2), glm::mat4(1.0f));
  EXPECT_EQ(s.pool().count, 10u);
  EXPECT_EQ(s.stats().emitted, 15u);
  EXPECT_EQ(s.stats().replaced, 5u);
  // Survivors: one of the first six (the youngest of them), then the nine new
  // ones, oldest first.
  const std::int32_t old_age = s.pool().age[0];
  for (std::uint32_t i = 1; i < 10; ++i) EXPECT_LT(s.pool().age[i], old_age);
  EXPECT_EQ(s.pool().age[1], s.pool().age[9]);
}

TEST(ParticleSystem, FullPoolCapsEmission) {
  ParticleSystem s = *ParticleSystem::create(overflowing(PoolOverflow::cap));
  s.advance_to(ticks_from_seconds(0.2), glm::mat4(1.0f));
  EXPECT_EQ(s.pool().count, 10u);
  EXPECT_EQ(s.stats().emitted, 10u);
  EXPECT_EQ(s.stats().capped, 5u);
  for (std::uint32_t i = 0; i < 6; ++i) EXPECT_EQ(s.pool().age[i], s.pool().age[0]);  // the first six kept
}

TEST(ParticleSystem, BurstLargerThanThePool) {
  ParticleSystemDesc desc = overflowing(PoolOverflow::replace_oldest);
  desc.emitter.bursts = {{.time = 0.0f, .count = 25}};
  ParticleSystem s = *ParticleSystem::create(desc);
  s.step(glm::mat4(1.0f));
  EXPECT_EQ(s.pool().count, 10u);
  EXPECT_EQ(s.stats().emitted, 10u);
  EXPECT_EQ(s.stats().replaced, 15u);
}

TEST(ParticleSystem, DeadParticlesLeaveInOrder) {
  ParticleSystemDesc desc;
  desc.capacity = 64;
  desc.emitter.rate = 120.0f;
  desc.emitter.life = {0.1f, 0.5f};
  ParticleSystem s = *ParticleSystem::create(desc);
  s.advance_to(ticks_per_second, glm::mat4(1.0f));
  ASSERT_GT(s.pool().count, 5u);
  EXPECT_EQ(s.stats().emitted - s.stats().died, s.pool().count);
  for (std::uint32_t i = 1; i < s.pool().count; ++i) EXPECT_GE(s.pool().age[i - 1], s.pool().age[i]);
  for (std::uint32_t i = 0; i < s.pool().count; ++i) EXPECT_LT(s.pool().age[i], s.pool().life[i]);
}

// World space: particles keep moving from where they were born when the
// emitter moves on. Local space: they move with it.
TEST(ParticleSystem, WorldAndLocalSpace) {
  ParticleSystemDesc desc = test::one_particle(0.0f);
  for (ParticleSpace space : {ParticleSpace::world, ParticleSpace::local}) {
    desc.space = space;
    ParticleSystem s = *ParticleSystem::create(desc);
    s.step(glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0)));
    const glm::mat4 moved = glm::translate(glm::mat4(1.0f), glm::vec3(5, 0, 0));
    s.step(moved);
    const Aabb b = s.world_bounds();
    const float x = b.center().x;
    EXPECT_NEAR(x, space == ParticleSpace::world ? 1.0f : 5.0f, 1e-3f) << int(space);
  }
}

TEST(ParticleSystem, MovingEmitterSpreadsItsStepAndLendsVelocity) {
  ParticleSystemDesc desc;
  desc.capacity = 64;
  desc.emitter.rate = 1200.0f;  // 10 a step
  desc.emitter.speed = {0.0f, 0.0f};
  desc.emitter.life = {10.0f, 10.0f};
  desc.emitter.inherit_velocity = 1.0f;
  ParticleSystem s = *ParticleSystem::create(desc);
  s.step(glm::mat4(1.0f));
  s.step(glm::translate(glm::mat4(1.0f), glm::vec3(1, 0, 0)));  // 1 m in a step: 120 m/s
  const ParticlePool& p = s.pool();
  ASSERT_EQ(p.count, 20u);
  // The second step's ten were born along the path, 0.1 m apart, then moved
  // one step at the emitter's velocity.
  const float first = to_float(p.position[10].x), last = to_float(p.position[19].x);
  EXPECT_NEAR(last - first, 0.9f, 1e-2f);
  EXPECT_NEAR(to_float(p.velocity[10].x), 120.0f, 0.5f);
}

TEST(ParticleSystem, BoundsHoldEveryParticle) {
  ParticleSystem s = *ParticleSystem::create(test::busy_system());
  s.advance_to(ticks_from_seconds(1.2), glm::mat4(1.0f));
  const Aabb b = s.world_bounds();
  ASSERT_GT(s.pool().count, 0u);
  for (std::uint32_t i = 0; i < s.pool().count; ++i) {
    const glm::vec3 p = to_float(s.pool().position[i]);
    const float r = to_float(s.pool().size[i]);
    EXPECT_TRUE(glm::all(glm::lessThanEqual(b.min, p - r)) && glm::all(glm::greaterThanEqual(b.max, p + r)));
  }
}

TEST(ParticleSystem, ValidationNamesTheField) {
  const auto message = [](const ParticleSystemDesc& d) { return validate_particle_desc(d).message(); };
  ParticleSystemDesc d;
  d.label = "smoke";
  EXPECT_TRUE(validate_particle_desc(d).ok());
  d.capacity = 0;
  EXPECT_EQ(message(d), "smoke: capacity is 0; it must be 1 to 65536");
  d = {};
  d.label = "smoke";
  d.step = 1.0f / 90.0f;
  EXPECT_NE(message(d).find("step"), std::string::npos);
  d = {};
  d.label = "smoke";
  d.emitter.life = {2.0f, 1.0f};
  EXPECT_NE(message(d).find("emitter.life.min"), std::string::npos);
  d = {};
  d.label = "smoke";
  d.affectors = {GravityAffector{}, PlaneCollisionAffector{.restitution = 1.5f}};
  EXPECT_EQ(message(d), "smoke: affectors[1].restitution is 1.5; it must be within [0, 1]");
  d.affectors = {ColorOverLifeAffector{.stops = {{0.5f, {}}, {0.2f, {}}}}};
  EXPECT_NE(message(d).find("affectors[0].stops[1].at"), std::string::npos);
  d.affectors = {PlaneCollisionAffector{.normal = {0, 0, 0}}};
  EXPECT_NE(message(d).find("normal"), std::string::npos);
  EXPECT_EQ(ParticleSystem::create(d).code(), ErrorCode::invalid_argument);
}

}  // namespace
}  // namespace facet

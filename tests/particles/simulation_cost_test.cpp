// The work of reaching a time, estimated before a step (simulation_cost.h), and
// the particles' float-to-integer conversions with values a file may carry: a
// flipbook's fps of 3e38 and a turbulence field's scroll after a day of steps
// give defined frames and forces (saturate.h).
#include "runtime/particles/simulation_cost.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "runtime/particles/affectors.h"
#include "runtime/particles/presets.h"
#include "runtime/particles/scene_particles.h"
#include "runtime/scene/hierarchy.h"
#include "tests/particles/particle_scenes.h"

namespace facet {
namespace {

TEST(SimulationCost, IsCapacityTimesPassesTimesSteps) {
  const ParticleSystemDesc fountain = *particle_preset("fountain");  // 1024, 1/120 s, three plain affectors
  EXPECT_EQ(step_cost(fountain), 1024u * 5u);
  EXPECT_EQ(simulation_cost(fountain, 0, ticks_per_second), 120u * 1024u * 5u);
  EXPECT_EQ(simulation_cost(fountain, ticks_per_second, ticks_per_second), 0u);
  EXPECT_EQ(simulation_cost(fountain, ticks_per_second, 0), 0u);
  const ParticleSystemDesc snow = *particle_preset("snow");  // turbulence of two octaves: 48
  EXPECT_EQ(step_cost(snow), 1024u * (2u + 3u + 48u));
  // The tools' hour: the fountain fits the default budget, snow does not.
  EXPECT_LE(simulation_cost(fountain, 0, 3600 * ticks_per_second), default_simulation_budget);
  EXPECT_GT(simulation_cost(snow, 0, 3600 * ticks_per_second), default_simulation_budget);
}

TEST(SimulationCost, TheCostliestDescSaturates) {
  ParticleSystemDesc d = test::busy_system();
  d.capacity = max_particle_capacity;
  d.step = 1.0f / 48000.0f;
  d.affectors.assign(100000, TurbulenceAffector{1.0f, 1.0f, 1.0f, 4});
  EXPECT_GT(simulation_cost(d, 0, ticks_per_second), std::uint64_t{1} << 50);
  EXPECT_EQ(simulation_cost(d, 0, Ticks{1} << 62), std::numeric_limits<std::uint64_t>::max());
}

Scene scene_of(const ParticleSystemDesc& a, const ParticleSystemDesc& b) {
  Scene scene;
  scene.particle_emitters = {a, b};
  scene.nodes.resize(2);
  scene.nodes[0].particle_emitter = 0;
  scene.nodes[1].particle_emitter = 1;
  scene.scenes.push_back({"main", {0, 1}});
  EXPECT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
  return scene;
}

TEST(SimulationCost, TheBudgetCoversEverySystemFromItsTime) {
  Scene scene = scene_of(*particle_preset("fountain"), *particle_preset("snow"));
  SceneParticles particles = *SceneParticles::create(scene, 0);
  const Ticks hour = 3600 * ticks_per_second;
  const Status refused = check_simulation_budget(particles, hour);
  EXPECT_EQ(refused.code(), ErrorCode::out_of_range);
  EXPECT_NE(refused.message().find("costliest: snow"), std::string::npos) << refused.message();
  EXPECT_TRUE(check_simulation_budget(particles, 10 * ticks_per_second).ok());
  const std::uint64_t ten_seconds = simulation_cost(particles.systems()[0].system.desc(), 0, 10 * ticks_per_second) +
                                    simulation_cost(particles.systems()[1].system.desc(), 0, 10 * ticks_per_second);
  EXPECT_TRUE(check_simulation_budget(particles, 10 * ticks_per_second, ten_seconds).ok());
  const Status over = check_simulation_budget(particles, 10 * ticks_per_second, ten_seconds - 1);
  EXPECT_FALSE(over.ok());
  EXPECT_EQ(over.code(), ErrorCode::out_of_range) << over.message();
  // Stepped on to 5 s, only the steps after count.
  particles.advance_to(scene, 5 * ticks_per_second);
  EXPECT_TRUE(check_simulation_budget(particles, 10 * ticks_per_second, ten_seconds / 2 + 1024 * 53).ok());
}

// A flipbook of fps 3e38 overflowed int64 (llround out of range, then the
// product with the age); now its frame is defined, within the flipbook.
TEST(ParticleConversions, AFlipbookOfHugeFpsGivesAFrameInRange) {
  for (float fps : {3e38f, std::numeric_limits<float>::infinity(), 1e-30f}) {
    ParticleSystemDesc d = test::busy_system();
    FlipbookAffector flipbook;
    flipbook.columns = 4;
    flipbook.rows = 2;
    flipbook.fps = fps;
    d.affectors = {flipbook};
    Result<ParticleSystem> s = ParticleSystem::create(d);
    if (!s) continue;  // validation may refuse it: a defined outcome too
    s->advance_to(ticks_per_second, glm::mat4(1.0f));
    ASSERT_GT(s->pool().count, 0u) << fps;
    for (std::uint32_t i = 0; i < s->pool().count; ++i) EXPECT_LT(s->pool().frame[i], 8u) << fps;
  }
}

// The field's scroll at 2^50 ticks (some 745 years; the old product time x
// speed overflowed 64 bits past 2^46): the same force as 256 s of scroll at one
// cell a second earlier, its lattice's repeat (2^24 noise units), and finite.
rvec3 turbulence_at(Ticks t) {
  ParticlePool pool;
  pool.allocate(1);
  pool.count = 1;
  pool.position[0] = rvec3(real(0.3f), real(1.7f), real(-2.2f));
  pool.acceleration[0] = rvec3(real(0), real(0), real(0));
  const PerlinNoise noise(11);
  AffectorStep step{pool, real(1.0f / 120.0f), t, &noise};
  apply(TurbulenceAffector{1.0f, 1.0f, 1.0f, 4}, step);
  return pool.acceleration[0];
}

TEST(ParticleConversions, TurbulenceScrollsForAnyTime) {
  constexpr Ticks repeat = 256 * ticks_per_second;  // 2^24 units at 2^16 units a second
  const Ticks late = ((Ticks{1} << 50) / repeat) * repeat + 1234;
  const rvec3 early = turbulence_at(1234), far = turbulence_at(late);
  EXPECT_EQ(far.x, early.x);
  EXPECT_EQ(far.y, early.y);
  EXPECT_EQ(far.z, early.z);
  EXPECT_NE(turbulence_at(1234 + ticks_per_second).x, early.x);  // it does scroll
}

}  // namespace
}  // namespace facet

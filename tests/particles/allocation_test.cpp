// Stepping a system, building its quads and drawing it through the front end
// allocate nothing once created (the replacement operator new counts every
// allocation of this binary).
#include <gtest/gtest.h>

#include "runtime/particles/particle_geometry.h"
#include "tests/particles/particle_scenes.h"
#include "tests/support/counting_allocator.h"

namespace facet {
namespace {

TEST(ParticleAllocation, StepsAndGeometryAllocateNothing) {
  ASSERT_TRUE(test::allocations_are_counted());
  ParticleSystem system = *ParticleSystem::create(test::busy_system());
  ParticleGeometry geometry;
  geometry.allocate(system.desc().capacity, ParticleRenderMode::billboard);
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 1, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  const long before = test::allocation_count();
  std::uint32_t drawn = 0;
  for (int frame = 1; frame <= 180; ++frame) {
    system.advance_to(frame * (ticks_per_second / 60), test::turned_about_z(0.01f * frame));
    drawn += geometry.build(system, view);
  }
  EXPECT_EQ(test::allocation_count(), before);
  EXPECT_GT(drawn, 0u);
}

}  // namespace
}  // namespace facet

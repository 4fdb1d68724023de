// Billboards face the camera (book 7.5), stretched quads follow the on-screen
// velocity, alpha-blended systems are ordered back to front, additive ones in
// birth order, and atlas frames pick their texcoords.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "runtime/particles/particle_geometry.h"
#include "tests/particles/particle_scenes.h"

namespace facet {
namespace {

glm::vec3 vertex(const ParticleGeometry& g, std::uint32_t v) {
  return {g.positions()[v * 3], g.positions()[v * 3 + 1], g.positions()[v * 3 + 2]};
}

ParticleSystem line_of_particles(ParticleBlend blend, ParticleRenderMode mode = ParticleRenderMode::billboard) {
  ParticleSystemDesc d;
  d.capacity = 8;
  d.emitter.shape = BoxShape{.half_extents = {0.0f, 0.0f, 3.0f}};  // spread along z only
  d.emitter.bursts = {{.time = 0.0f, .count = 8}};
  d.emitter.speed = {0.0f, 0.0f};
  d.emitter.life = {10.0f, 10.0f};
  d.emitter.size = {0.25f, 0.25f};
  d.render.blend = blend;
  d.render.mode = mode;
  ParticleSystem s = *ParticleSystem::create(d);
  s.step(glm::mat4(1.0f));
  return s;
}

TEST(ParticleGeometry, BillboardsFaceTheCamera) {
  ParticleSystem s = line_of_particles(ParticleBlend::additive);
  ParticleGeometry g;
  g.allocate(8, ParticleRenderMode::billboard);
  const glm::mat4 view = glm::lookAt(glm::vec3(4, 3, 6), glm::vec3(0), glm::vec3(0, 1, 0));
  ASSERT_EQ(g.build(s, view), 32u);
  for (std::uint32_t q = 0; q < 8; ++q) {
    const glm::vec3 centre = to_float(s.pool().position[q]);
    const float depth = (view * glm::vec4(centre, 1)).z;
    for (std::uint32_t k = 0; k < 4; ++k) {
      const glm::vec4 in_view = view * glm::vec4(vertex(g, q * 4 + k), 1);
      EXPECT_NEAR(in_view.z, depth, 1e-4f);  // perpendicular to the viewing direction
      const glm::vec3 centre_view = glm::vec3(view * glm::vec4(centre, 1));
      EXPECT_NEAR(std::fabs(in_view.x - centre_view.x), 0.25f, 1e-4f);
      EXPECT_NEAR(std::fabs(in_view.y - centre_view.y), 0.25f, 1e-4f);
    }
    // Counter-clockwise on screen: corner 0 lower left, 1 lower right, 2 upper right.
    const glm::vec4 a = view * glm::vec4(vertex(g, q * 4), 1), b = view * glm::vec4(vertex(g, q * 4 + 1), 1);
    const glm::vec4 c = view * glm::vec4(vertex(g, q * 4 + 2), 1);
    EXPECT_GT((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x), 0.0f);
  }
  EXPECT_EQ(g.index_count(32), 48u);
  EXPECT_EQ(g.indices16().size(), 48u);
}

TEST(ParticleGeometry, AlphaSortsBackToFrontAdditiveKeepsBirthOrder) {
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 10), glm::vec3(0), glm::vec3(0, 1, 0));
  ParticleSystem alpha = line_of_particles(ParticleBlend::alpha);
  ParticleGeometry g;
  g.allocate(8, ParticleRenderMode::billboard);
  g.build(alpha, view);
  for (std::uint32_t slot = 1; slot < 8; ++slot) {
    const float before = to_float(alpha.pool().position[g.order()[slot - 1]].z);
    const float after = to_float(alpha.pool().position[g.order()[slot]].z);
    EXPECT_LE(before, after);  // farther (smaller z, the camera at +z) first
  }
  ParticleSystem additive = line_of_particles(ParticleBlend::additive);
  g.build(additive, view);
  for (std::uint32_t slot = 0; slot < 8; ++slot) EXPECT_EQ(g.order()[slot], slot);
}

TEST(ParticleGeometry, StretchedQuadsTrailTheirVelocity) {
  ParticleSystemDesc d = test::one_particle(4.0f);  // up +Y at 4 m/s
  d.emitter.size = {0.1f, 0.1f};
  d.render.mode = ParticleRenderMode::stretched;
  d.render.stretch = 0.5f;
  ParticleSystem s = *ParticleSystem::create(d);
  s.step(glm::mat4(1.0f));
  ParticleGeometry g;
  g.allocate(4, ParticleRenderMode::stretched);
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 5), glm::vec3(0), glm::vec3(0, 1, 0));
  ASSERT_EQ(g.build(s, view), 4u);
  const float y = to_float(s.pool().position[0].y);
  EXPECT_NEAR(vertex(g, 0).y, y - 0.1f - 2.0f, 1e-3f);  // the tail: stretch x speed behind
  EXPECT_NEAR(vertex(g, 2).y, y + 0.1f, 1e-3f);
  EXPECT_NEAR(std::fabs(vertex(g, 1).x - vertex(g, 0).x), 0.2f, 1e-4f);  // its width is the size
}

TEST(ParticleGeometry, PointsAreOneVertexEach) {
  ParticleSystem s = line_of_particles(ParticleBlend::additive, ParticleRenderMode::points);
  ParticleGeometry g;
  g.allocate(8, ParticleRenderMode::points);
  const glm::mat4 view = glm::lookAt(glm::vec3(0, 0, 10), glm::vec3(0), glm::vec3(0, 1, 0));
  ASSERT_EQ(g.build(s, view), 8u);
  for (std::uint32_t i = 0; i < 8; ++i) EXPECT_EQ(vertex(g, i), to_float(s.pool().position[i]));
  EXPECT_EQ(g.index_count(8), 8u);
}

TEST(ParticleGeometry, AtlasFramesPickTheirTexcoords) {
  ParticleSystemDesc d = test::one_particle(0.0f);
  d.emitter.life = {1.0f, 1.0f};
  d.render.atlas_columns = 4;
  d.render.atlas_rows = 2;
  d.affectors = {FlipbookAffector{.columns = 4, .rows = 2}};
  ParticleSystem s = *ParticleSystem::create(d);
  for (int i = 0; i < 91; ++i) s.step(glm::mat4(1.0f));  // age 90 steps of 120: frame 6
  ASSERT_EQ(s.pool().frame[0], 6u);
  ParticleGeometry g;
  g.allocate(4, ParticleRenderMode::billboard);
  g.build(s, glm::mat4(1.0f));
  // Frame 6 is column 2, row 1: u in [0.5, 0.75], v in [0.5, 1]; corner 0 is its lower left.
  EXPECT_FLOAT_EQ(g.texcoords()[0], 0.5f);
  EXPECT_FLOAT_EQ(g.texcoords()[1], 1.0f);
  EXPECT_FLOAT_EQ(g.texcoords()[4], 0.75f);
  EXPECT_FLOAT_EQ(g.texcoords()[5], 0.5f);
}

}  // namespace
}  // namespace facet

namespace facet {
namespace {

// The figures docs/MEMORY.md gives, per particle of capacity.
TEST(ParticleGeometry, BytesPerParticleAreTheDocumented) {
  ParticleGeometry quads, points;
  quads.allocate(1000, ParticleRenderMode::billboard);
  points.allocate(1000, ParticleRenderMode::points);
  EXPECT_EQ(quads.bytes(), 1000u * 172);
  EXPECT_EQ(points.bytes(), 1000u * 54);
  ParticlePool pool;
  pool.allocate(1000);
  EXPECT_EQ(pool.bytes(), 1000u * 95);
}

}  // namespace
}  // namespace facet

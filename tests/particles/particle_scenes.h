// Particle systems the tests share: one particle fired by a burst at time 0
// (for closed forms), and a busy system that uses every kind of affector.
#pragma once

#include <glm/gtc/matrix_transform.hpp>

#include "runtime/particles/particle_system.h"

namespace facet::test {

// One particle at the origin, speed `speed` straight up the emitter's +Y, a life
// of 100 s, born in the first step; no affectors.
inline ParticleSystemDesc one_particle(float speed, Integrator integrator = Integrator::euler) {
  ParticleSystemDesc d;
  d.label = "one";
  d.capacity = 4;
  d.integrator = integrator;
  d.emitter.bursts = {{.time = 0.0f, .count = 1}};
  d.emitter.speed = {speed, speed};
  d.emitter.life = {100.0f, 100.0f};
  return d;
}

// Continuous and burst emission into a sphere of directions, with gravity,
// drag, wind, turbulence, an attractor, a bouncing floor, colour, size,
// rotation and flipbook: the state depends on every part of a step.
inline ParticleSystemDesc busy_system(std::uint64_t seed = 7) {
  ParticleSystemDesc d;
  d.label = "busy";
  d.capacity = 300;
  d.seed = seed;
  d.emitter.shape = SphereShape{.radius = 0.3f};
  d.emitter.rate = 90.0f;
  d.emitter.bursts = {{.time = 0.25f, .count = 40, .cycles = 3, .interval = 0.5f}};
  d.emitter.spread = 0.8f;
  d.emitter.speed = {1.0f, 3.0f};
  d.emitter.life = {0.5f, 2.0f};
  d.emitter.size = {0.05f, 0.1f};
  d.emitter.spin = {-2.0f, 2.0f};
  d.emitter.color = {{1, 0.5f, 0.2f, 1}, {1, 1, 0.6f, 1}};
  d.affectors = {GravityAffector{},
                 DragAffector{.coefficient = 0.3f},
                 WindAffector{.velocity = {0.5f, 0, 0}, .coefficient = 0.2f},
                 TurbulenceAffector{.strength = 2.0f, .frequency = 1.5f, .octaves = 2},
                 AttractorAffector{.position = {0, 1, 0}, .strength = 0.5f},
                 PlaneCollisionAffector{.offset = -0.5f, .restitution = 0.6f, .friction = 0.1f},
                 ColorOverLifeAffector{.stops = {{0.0f, {1, 1, 1, 1}}, {1.0f, {0.2f, 0.2f, 0.2f, 0}}}},
                 SizeOverLifeAffector{.stops = {{0.0f, 0.5f}, {0.3f, 1.0f}, {1.0f, 2.0f}}},
                 RotationAffector{.damping = 0.5f},
                 FlipbookAffector{.columns = 4, .rows = 4}};
  return d;
}

inline glm::mat4 turned_about_z(float radians) { return glm::rotate(glm::mat4(1.0f), radians, glm::vec3(0, 0, 1)); }

}  // namespace facet::test

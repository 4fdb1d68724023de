// Where and how particles are born (book 6.7): a point on the emitter's shape
// and a direction, then speed, life, size, rotation, spin and colour drawn from
// the desc's distributions. Every draw comes from the system's own Random, in a
// fixed order and one statement at a time, and everything is float arithmetic
// with facet's own sin/cos and IEEE sqrt (no fused multiply-add: the build uses
// -ffp-contract=off), so a seed gives the same particle on every CPU; the
// particle system converts to facet::real once, at birth.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <vector>

#include "runtime/core/error.h"
#include "runtime/core/random.h"
#include "runtime/scene/particle_desc.h"

namespace facet {

// A newborn particle in the emitter's local space.
struct ParticleSpawn {
  glm::vec3 position = {0, 0, 0};
  glm::vec3 velocity = {0, 0, 0};
  float life = 1.0f;  // seconds
  float size = 0.1f;
  float rotation = 0.0f;
  float spin = 0.0f;
  glm::vec4 color = {1, 1, 1, 1};
};

// Uniform float in [range.min, range.max]. Always one draw, also when
// min == max (which returns min exactly).
float sample_range(Random& random, const FloatRange& range);
// A unit vector uniform over the spherical cap of half-angle `angle` around
// the unit vector `axis` (angle >= pi: the whole sphere; angle <= 0: exactly
// `axis`). Always two draws: cos theta, then the azimuth.
glm::vec3 sample_cap_direction(Random& random, const glm::vec3& axis, float angle);

class Emitter {
 public:
  // Checks the shape (invalid_argument naming `label` and the field: negative
  // or non-finite sizes, a cone angle outside [0, pi], a mesh shape without
  // triangles or of zero area, indices out of range) and the distributions it
  // samples (spread >= 0, axis_blend in [0, 1], finite ranges with min <= max,
  // life and size >= 0, finite colours; the timing fields are the particle
  // system's to check), and builds what sampling needs (a mesh shape's
  // cumulative area table). A null label reads "particle system".
  static Result<Emitter> create(const EmitterDesc& desc, const char* label);

  // A point on the shape and its outward direction, local space. A fixed
  // number of draws per shape: point 0, box 3, sphere 2 (surface) or 3
  // (volume), cone 2, ring 2, mesh surface 3. A cone with a radius sends a
  // point at distance r from its centre outwards at (r / radius) * angle from
  // +Y; a cone without one sends particles uniformly over its cap.
  void sample_shape(Random& random, glm::vec3& position, glm::vec3& direction) const;
  // A whole particle: sample_shape, then the direction's axis blend and spread,
  // speed, life, size, rotation, spin and colour, in that order (the shape's
  // draws and 8 more: 2 for the spread, one per range, one for the colour).
  ParticleSpawn spawn(Random& random) const;

  const EmitterDesc& desc() const { return desc_; }
  std::size_t bytes() const;

 private:
  EmitterDesc desc_;
  std::vector<float> cumulative_area_;  // mesh shape: running sum of triangle areas
};

}  // namespace facet

// One particle system running: a pool of particles (particle_pool.h), an
// emitter and its affectors (runtime/scene/particle_desc.h), advanced in fixed
// steps of integer ticks so that the state at time t is the same whatever frame rate
// reached it (book 7.5; book 9.7.5's replay: frame n is every step up to n,
// random numbers included). Each system draws from its own seeded facet::Random
// in a fixed order, and the per-particle arithmetic is facet::real, so in the
// fixed-point build a state is the same bits on every CPU.
//
// Memory is fixed at create(): the pool, the mesh shape's area table, the
// burst schedule. Stepping allocates nothing.
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>

#include "runtime/core/error.h"
#include "runtime/core/random.h"
#include "runtime/math/noise.h"
#include "runtime/particles/emitter.h"
#include "runtime/particles/particle_pool.h"
#include "runtime/scene/animation_clip.h"
#include "runtime/scene/bounds.h"
#include "runtime/scene/particle_desc.h"

namespace facet {

struct ParticleStats {
  std::uint64_t emitted = 0;   // born since creation (or reset)
  std::uint64_t died = 0;      // reached their life, or killed by an affector
  std::uint64_t replaced = 0;  // overflow replace_oldest: living particles dropped for new ones
  std::uint64_t capped = 0;    // overflow cap: particles not born because the pool was full
};

// Checks a desc: invalid_argument naming the label and the field for anything
// create() would refuse (a capacity out of range, a step that is not a whole
// number of ticks of at least 1, a negative rate or life, min > max, gradient
// stops out of order or too many, a zero plane normal, an empty mesh shape...).
Status validate_particle_desc(const ParticleSystemDesc& desc);

class ParticleSystem {
 public:
  // Validates and allocates. The desc is copied.
  static Result<ParticleSystem> create(const ParticleSystemDesc& desc);

  // Runs whole steps until time() + step_ticks() > t, each with the emitter at
  // `emitter_world` (the node's world transform). A t at or before time() does
  // nothing: going back needs reset(). For an emitter that moves, call it once
  // per step (advance_to(time() + step_ticks(), world at that time)): the
  // state then depends only on the steps, not on how they were grouped.
  void advance_to(Ticks t, const glm::mat4& emitter_world);
  // One step, the emitter at `emitter_world`.
  void step(const glm::mat4& emitter_world);
  // Back to time 0, no particles, the generator reseeded.
  void reset();

  Ticks time() const { return time_; }
  Ticks step_ticks() const { return step_ticks_; }
  const ParticleSystemDesc& desc() const { return desc_; }
  const ParticlePool& pool() const { return pool_; }
  const ParticleStats& stats() const { return stats_; }
  // The emitter's world transform at the last step (local-space particles are
  // drawn through it).
  const glm::mat4& emitter_world() const { return emitter_world_; }
  // World-space bounds of the living particles, each grown by its size (and a
  // stretched quad's length), updated by every step; meaningless when empty().
  Aabb world_bounds() const { return bounds_; }
  bool empty() const { return pool_.count == 0; }
  // The bytes the system holds (the pool and the emitter's tables).
  std::size_t bytes() const;

 private:
  ParticleSystem() = default;
  void emit(std::uint32_t count, const glm::mat4& world, const glm::mat4& previous_world);
  void born(const glm::vec3& position, const glm::vec3& velocity, const ParticleSpawn& spawn);
  std::uint32_t due_particles();
  void integrate();
  void apply_affectors(bool forces);
  void age_particles();
  void update_bounds();
  float max_speed() const;

  ParticleSystemDesc desc_;
  Emitter emitter_;
  ParticlePool pool_;
  Random random_{1};
  PerlinNoise noise_{1};  // turbulence's field, seeded from the system's seed
  Ticks time_ = 0;
  Ticks step_ticks_ = 400;
  real dt_ = real(0);
  std::int64_t rate_accumulator_ = 0;  // emission owed, in particles x ticks_per_second x 1000
  glm::mat4 emitter_world_ = glm::mat4(1.0f);
  glm::vec3 emitter_velocity_ = {0, 0, 0};  // m/s over the last step
  bool have_world_ = false;
  ParticleStats stats_;
  Aabb bounds_;
};

}  // namespace facet

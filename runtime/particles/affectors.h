// The affectors' step functions (book 6.7; Irrlicht's IParticleAffector): each
// acts on every living particle of a pool for one fixed step. The force
// affectors (gravity, drag, wind, turbulence, attractor) add to the pool's
// acceleration before the particles are integrated; the others (collision,
// colour, size, rotation, flipbook) act on the integrated state after. Within
// each group the desc's order is kept.
#pragma once

#include <cstdint>

#include "runtime/math/noise.h"
#include "runtime/math/real.h"
#include "runtime/particles/particle_pool.h"
#include "runtime/scene/particle_desc.h"

namespace facet {

struct AffectorStep {
  ParticlePool& pool;
  real dt;                             // seconds a step
  std::int64_t time_ticks = 0;         // the step's start
  const PerlinNoise* noise = nullptr;  // the system's, for turbulence
};

// Whether an affector adds a force (applied before integration).
bool is_force(const AffectorDesc& affector);

void apply(const GravityAffector& a, AffectorStep& step);
void apply(const DragAffector& a, AffectorStep& step);
void apply(const WindAffector& a, AffectorStep& step);
void apply(const TurbulenceAffector& a, AffectorStep& step);
void apply(const AttractorAffector& a, AffectorStep& step);

void apply(const PlaneCollisionAffector& a, AffectorStep& step);
void apply(const ColorOverLifeAffector& a, AffectorStep& step);
void apply(const SizeOverLifeAffector& a, AffectorStep& step);
void apply(const RotationAffector& a, AffectorStep& step);
void apply(const FlipbookAffector& a, AffectorStep& step);

// age / life in [0, 1], computed in integers so that it is exact for any life.
real age_fraction(std::int32_t age, std::int32_t life);

}  // namespace facet

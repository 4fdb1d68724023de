// What stepping particle systems to a time costs, worked out before any step
// is taken (docs/PARTICLES.md, "Time and steps"). A system always simulates
// from time 0 (particle_system.h: the state at t depends on every step before it), so the
// work of reaching t grows with t and with what the file chose: the smallest
// step (1/48000 s), the largest capacity (65536) and any number of affectors.
// A caller that takes t from a user (facet-render --time) checks the estimate
// against a budget first and refuses past it, instead of running for hours.
//
// The unit is one particle visited once by one pass of a step: each step costs
// capacity x (2 + the affectors' weights) units (integration and ageing are the
// 2; an affector weighs 1, turbulence 24 an octave: three noise lookups of
// eight gradients each, as measured against the fountain and snow samples).
// Capacity, not the living count, so the estimate is an upper bound known at
// load.
#pragma once

#include <cstdint>

#include "runtime/core/error.h"
#include "runtime/scene/animation_clip.h"
#include "runtime/scene/particle_desc.h"

namespace facet {

class SceneParticles;

// 2^32 units: about 15 s of one x86-64 core where it was measured (some 3e8
// units a second on the fountain and snow samples), several times that on an
// ARM board. The fountain sample (1024 particles, 120 steps a second, three
// plain affectors) reaches the tools' hour (frame_sequence.h) within it; snow
// (turbulence of two octaves) about 11 minutes.
inline constexpr std::uint64_t default_simulation_budget = std::uint64_t{1} << 32;

// Units of one step of a system with this desc; saturates at UINT64_MAX.
std::uint64_t step_cost(const ParticleSystemDesc& desc);

// Units of stepping the desc's system from `from` to `to` (the whole steps
// advance_to would run); 0 when to <= from. Saturates at UINT64_MAX.
std::uint64_t simulation_cost(const ParticleSystemDesc& desc, Ticks from, Ticks to);

// ok when stepping every system of `particles` from its time to t costs at
// most `budget` units in all; else out_of_range naming the costliest system,
// the estimate and the budget.
Status check_simulation_budget(const SceneParticles& particles, Ticks t,
                               std::uint64_t budget = default_simulation_budget);

}  // namespace facet

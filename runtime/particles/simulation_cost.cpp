#include "runtime/particles/simulation_cost.h"

#include <limits>
#include <string>
#include <type_traits>
#include <variant>

#include "runtime/particles/scene_particles.h"

namespace facet {
namespace {

constexpr std::uint64_t saturated = std::numeric_limits<std::uint64_t>::max();

std::uint64_t saturating_add(std::uint64_t a, std::uint64_t b) { return a > saturated - b ? saturated : a + b; }
std::uint64_t saturating_mul(std::uint64_t a, std::uint64_t b) {
  return (a != 0 && b > saturated / a) ? saturated : a * b;
}

std::uint64_t affector_weight(const AffectorDesc& affector) {
  if (const auto* t = std::get_if<TurbulenceAffector>(&affector)) return 24 * std::uint64_t{t->octaves};
  return 1;
}

std::string seconds_text(Ticks t) { return std::to_string(seconds_from_ticks(t)); }

}  // namespace

std::uint64_t step_cost(const ParticleSystemDesc& desc) {
  std::uint64_t per_particle = 2;
  for (const AffectorDesc& a : desc.affectors) per_particle = saturating_add(per_particle, affector_weight(a));
  return saturating_mul(per_particle, desc.capacity);
}

std::uint64_t simulation_cost(const ParticleSystemDesc& desc, Ticks from, Ticks to) {
  const Ticks step = ticks_from_seconds(desc.step);
  if (to <= from || step < 1) return 0;
  // Steps of [from, to]: whole steps from a time on the step grid (advance_to).
  const auto steps = static_cast<std::uint64_t>(to / step - from / step);
  return saturating_mul(steps, step_cost(desc));
}

Status check_simulation_budget(const SceneParticles& particles, Ticks t, std::uint64_t budget) {
  std::uint64_t total = 0, costliest = 0;
  const char* label = "particle system";
  for (const SceneParticles::Entry& e : particles.systems()) {
    const ParticleSystemDesc& desc = e.system.desc();
    const std::uint64_t cost = simulation_cost(desc, e.system.time(), t);
    total = saturating_add(total, cost);
    if (cost > costliest) {
      costliest = cost;
      if (desc.label) label = desc.label;
    }
  }
  if (total <= budget) return {};
  return make_error(ErrorCode::out_of_range,
                    "simulating the particles to " + seconds_text(t) + " s would take " +
                        (total == saturated ? std::string("more than 2^64") : std::to_string(total)) +
                        " particle updates, past the budget of " + std::to_string(budget) + " (costliest: " + label +
                        ", capacity x affectors x steps from time 0); ask for an earlier time");
}

}  // namespace facet

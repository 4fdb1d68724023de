#include "runtime/particles/particle_system.h"

#include <cmath>
#include <glm/mat3x3.hpp>
#include <string>

#include "runtime/particles/affectors.h"

namespace facet {
namespace {

// The emission owed by the continuous rate is kept in integers, in units of
// 1/1000 particle x ticks_per_second, so that no rounding drifts over time.
constexpr std::int64_t rate_scale = 1000;
constexpr std::int64_t particle_units = rate_scale * ticks_per_second;

std::int32_t life_ticks(float seconds) {
  const Ticks t = ticks_from_seconds(seconds);
  if (t < 1) return 1;
  if (t > 0x7FFFFFFF) return 0x7FFFFFFF;
  return static_cast<std::int32_t>(t);
}

// How many times a burst fires in [t0, t1).
std::uint32_t burst_fires(const Burst& burst, Ticks t0, Ticks t1) {
  const Ticks first = ticks_from_seconds(burst.time);
  const Ticks interval = ticks_from_seconds(burst.interval);
  if (t1 <= first) return 0;
  if (interval <= 0) return t0 <= first ? 1 : 0;  // cycles beyond the first need an interval
  // Fire k lies at first + k * interval; count the k in [0, cycles) inside [t0, t1).
  const auto index_at_or_after = [&](Ticks t) -> Ticks {
    if (t <= first) return 0;
    return (t - first + interval - 1) / interval;
  };
  Ticks begin = index_at_or_after(t0);
  Ticks end = index_at_or_after(t1);
  if (burst.cycles != 0) {
    begin = std::min<Ticks>(begin, burst.cycles);
    end = std::min<Ticks>(end, burst.cycles);
  }
  return static_cast<std::uint32_t>(end - begin);
}

glm::vec3 lerp_translation(const glm::mat4& from, const glm::mat4& to, float t) {
  return glm::vec3(from[3]) + (glm::vec3(to[3]) - glm::vec3(from[3])) * t;
}

}  // namespace

Result<ParticleSystem> ParticleSystem::create(const ParticleSystemDesc& desc) {
  if (Status status = validate_particle_desc(desc); !status) return status.error();
  Result<Emitter> emitter = Emitter::create(desc.emitter, desc.label);
  if (!emitter) return emitter.error();
  ParticleSystem system;
  system.desc_ = desc;
  system.emitter_ = std::move(*emitter);
  system.step_ticks_ = ticks_from_seconds(desc.step);
  system.dt_ = to_real(static_cast<float>(seconds_from_ticks(system.step_ticks_)));
  system.pool_.allocate(desc.capacity);
  system.noise_ = PerlinNoise(desc.seed ^ 0x9E3779B97F4A7C15ULL);
  system.reset();
  return system;
}

void ParticleSystem::reset() {
  random_ = Random(desc_.seed);
  pool_.count = 0;
  time_ = 0;
  rate_accumulator_ = 0;
  have_world_ = false;
  stats_ = {};
  bounds_ = {};
}

void ParticleSystem::advance_to(Ticks t, const glm::mat4& emitter_world) {
  while (time_ + step_ticks_ <= t) step(emitter_world);
}

void ParticleSystem::step(const glm::mat4& emitter_world) {
  const glm::mat4 previous_world = have_world_ ? emitter_world_ : emitter_world;
  emitter_velocity_ = (glm::vec3(emitter_world[3]) - glm::vec3(previous_world[3])) /
                      static_cast<float>(seconds_from_ticks(step_ticks_));
  emitter_world_ = emitter_world;
  have_world_ = true;
  emit(due_particles(), emitter_world, previous_world);
  apply_affectors(true);
  integrate();
  apply_affectors(false);
  age_particles();
  time_ += step_ticks_;
  update_bounds();
}

// Particles the rate and the bursts owe for the step [time_, time_ + step).
std::uint32_t ParticleSystem::due_particles() {
  const EmitterDesc& e = desc_.emitter;
  const Ticks start = ticks_from_seconds(e.start);
  const Ticks stop = e.duration > 0.0f ? start + ticks_from_seconds(e.duration) : Ticks(1) << 62;
  std::uint64_t due = 0;
  if (time_ >= start && time_ < stop && e.rate > 0.0f) {
    rate_accumulator_ += std::llround(double(e.rate) * rate_scale) * step_ticks_;
    const std::int64_t whole = rate_accumulator_ / particle_units;
    rate_accumulator_ -= whole * particle_units;
    due += static_cast<std::uint64_t>(whole);
  }
  for (const Burst& burst : e.bursts)
    due += std::uint64_t{burst_fires(burst, time_, time_ + step_ticks_)} * burst.count;
  return static_cast<std::uint32_t>(std::min<std::uint64_t>(due, 0xFFFFFFFFu));
}

// Births `count` particles, making room as desc.overflow says. Continuous
// particles of one step are spread along the emitter's path over the step
// (from previous_world to world), so a moving emitter leaves a trail, not clumps.
void ParticleSystem::emit(std::uint32_t count, const glm::mat4& world, const glm::mat4& previous_world) {
  if (count == 0) return;
  const std::uint32_t free = pool_.capacity - pool_.count;
  if (count > free) {
    if (desc_.overflow == PoolOverflow::cap) {
      stats_.capped += count - free;
      count = free;
    } else {
      const std::uint32_t make_room = std::min(count - free, pool_.count);
      pool_.drop_front(make_room);
      stats_.replaced += make_room;
      // More than the whole pool: the first newborns would be replaced at once.
      if (count > pool_.capacity) {
        stats_.replaced += count - pool_.capacity;
        count = pool_.capacity;
      }
    }
  }
  const glm::mat3 basis(world);
  const bool world_space = desc_.space == ParticleSpace::world;
  for (std::uint32_t i = 0; i < count; ++i) {
    const ParticleSpawn spawn = emitter_.spawn(random_);
    glm::vec3 position = spawn.position;
    glm::vec3 velocity = spawn.velocity;
    if (world_space) {
      const float along = static_cast<float>(i + 1) / static_cast<float>(count);
      position = basis * position + lerp_translation(previous_world, world, along);
      velocity = basis * velocity + emitter_velocity_ * desc_.emitter.inherit_velocity;
    }
    born(position, velocity, spawn);
  }
  stats_.emitted += count;
}

void ParticleSystem::born(const glm::vec3& position, const glm::vec3& velocity, const ParticleSpawn& spawn) {
  ParticlePool& p = pool_;
  const std::uint32_t i = p.count++;
  p.position[i] = to_real(position);
  p.velocity[i] = to_real(velocity);
  p.age[i] = 0;
  p.life[i] = life_ticks(spawn.life);
  p.size[i] = p.base_size[i] = to_real(spawn.size);
  p.rotation[i] = to_real(spawn.rotation);
  p.spin[i] = to_real(spawn.spin);
  p.color[i] = p.base_color[i] = to_real(spawn.color);
  p.frame[i] = 0;
  p.dead[i] = 0;
}

void ParticleSystem::apply_affectors(bool forces) {
  if (forces)
    for (std::uint32_t i = 0; i < pool_.count; ++i) pool_.acceleration[i] = rvec3(real(0));
  AffectorStep step{pool_, dt_, time_, &noise_};
  for (const AffectorDesc& affector : desc_.affectors) {
    if (is_force(affector) != forces) continue;
    std::visit([&](const auto& a) { apply(a, step); }, affector);
  }
}

// book 6.5/6.6: semi-implicit Euler, or velocity Verlet, whose position step
// p + v dt + a dt^2 / 2 is exact for constant acceleration (a projectile lands
// where the closed form says). Verlet's velocity form rather than its position
// form (p' = 2p - p_prev + a dt^2): in Q16.16 a dt^2 is only ~45 steps of the
// number, and the position form would carry that rounding in every velocity.
void ParticleSystem::integrate() {
  ParticlePool& p = pool_;
  const real dt = dt_;
  if (desc_.integrator == Integrator::euler) {
    for (std::uint32_t i = 0; i < p.count; ++i) {
      p.velocity[i] += p.acceleration[i] * dt;
      p.position[i] += p.velocity[i] * dt;
    }
    return;
  }
  const real half_dt = dt * real(0.5f);
  for (std::uint32_t i = 0; i < p.count; ++i) {
    const rvec3 dv = p.acceleration[i] * dt;
    p.position[i] += p.velocity[i] * dt + dv * half_dt;
    p.velocity[i] += dv;
  }
}

void ParticleSystem::age_particles() {
  ParticlePool& p = pool_;
  const auto step = static_cast<std::int32_t>(step_ticks_);
  std::uint32_t died = 0;
  for (std::uint32_t i = 0; i < p.count; ++i) {
    p.age[i] = p.age[i] > p.life[i] - step ? p.life[i] : p.age[i] + step;
    p.rotation[i] += p.spin[i] * dt_;
    if (p.age[i] >= p.life[i]) p.dead[i] = 1;
    died += p.dead[i];
  }
  if (died) p.remove_dead();
  stats_.died += died;
}

void ParticleSystem::update_bounds() {
  const ParticlePool& p = pool_;
  if (p.count == 0) {
    bounds_ = {};
    return;
  }
  glm::vec3 lo(to_float(p.position[0])), hi(lo);
  float grow = 0.0f;
  for (std::uint32_t i = 0; i < p.count; ++i) {
    const glm::vec3 q = to_float(p.position[i]);
    lo = glm::min(lo, q);
    hi = glm::max(hi, q);
    grow = std::max(grow, to_float(p.size[i]));
  }
  // A stretched quad reaches stretch x speed beyond its centre.
  if (desc_.render.mode == ParticleRenderMode::stretched) grow += desc_.render.stretch * max_speed();
  Aabb box{lo - glm::vec3(grow), hi + glm::vec3(grow)};
  bounds_ = desc_.space == ParticleSpace::local ? transform_aabb(box, emitter_world_) : box;
}

float ParticleSystem::max_speed() const {
  float fastest = 0.0f;
  for (std::uint32_t i = 0; i < pool_.count; ++i) fastest = std::max(fastest, glm::length(to_float(pool_.velocity[i])));
  return fastest;
}

std::size_t ParticleSystem::bytes() const { return pool_.bytes() + emitter_.bytes() + sizeof(*this); }

}  // namespace facet

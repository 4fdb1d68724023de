// The force affectors: each adds an acceleration to every living particle
// before the step integrates them (affectors.h).
#include <cmath>

#include "runtime/math/saturate.h"
#include "runtime/particles/affectors.h"
#include "runtime/scene/animation_clip.h"

namespace facet {
namespace {

// A real as Q16.16 noise coordinates: the fixed build's raw value, the float
// build's rounded to the same grid and held within +-2^42 (a particle 6.7e7
// cells out, or NaN, 0), so that the offsets and octave shifts below stay
// within the noise's |p| < 2^46.
std::int64_t to_noise_units(real v) {
#if FACET_FIXED_POINT
  return static_cast<std::int64_t>(v.raw());
#else
  return llround_clamped(static_cast<double>(v) * noise_one, std::int64_t{1} << 42);
#endif
}

// The lattice repeats every 256 cells (runtime/math/noise.h, period 0), 2^24 noise units, and
// so does every octave (a shift left keeps a multiple of 2^24 one).
constexpr std::uint64_t noise_repeat = std::uint64_t{1} << 24;

// time x speed / ticks_per_second (speed in noise units a second, truncated as
// a signed division would), reduced modulo the lattice's repeat: the same noise
// as the full product, which after a day of simulated time no longer fits 64
// bits. Unsigned arithmetic wraps modulo 2^64, a multiple of the repeat.
std::int64_t scroll_units(Ticks time, float speed) {
  const std::int64_t s = llround_clamped(double(speed) * noise_one, std::int64_t{1} << 31);
  const std::uint64_t magnitude = std::uint64_t(s < 0 ? -s : s);
  const std::uint64_t t = std::uint64_t(time < 0 ? 0 : time);  // simulation time starts at 0
  const std::uint64_t q = t / ticks_per_second, r = t % ticks_per_second;
  const std::uint64_t units = (q * magnitude + r * magnitude / ticks_per_second) % noise_repeat;
  return std::int64_t(s < 0 ? (noise_repeat - units) % noise_repeat : units);
}

real from_noise_units(std::int32_t n) {
#if FACET_FIXED_POINT
  return real::from_raw(n);
#else
  return static_cast<float>(n) / static_cast<float>(noise_one);
#endif
}

// Octaves of signed gradient noise, each twice the frequency and half the weight.
std::int32_t noise_octaves(const PerlinNoise& noise, NoisePoint p, std::uint32_t octaves) {
  std::int64_t sum = 0;
  for (std::uint32_t k = 0; k < octaves; ++k) {
    sum += noise.noise({p.x << k, p.y << k, p.z << k}) >> k;
  }
  return static_cast<std::int32_t>(sum);
}

}  // namespace

bool is_force(const AffectorDesc& affector) {
  return std::holds_alternative<GravityAffector>(affector) || std::holds_alternative<DragAffector>(affector) ||
         std::holds_alternative<WindAffector>(affector) || std::holds_alternative<TurbulenceAffector>(affector) ||
         std::holds_alternative<AttractorAffector>(affector);
}

void apply(const GravityAffector& a, AffectorStep& step) {
  const rvec3 g = to_real(a.acceleration);
  ParticlePool& p = step.pool;
  for (std::uint32_t i = 0; i < p.count; ++i) p.acceleration[i] += g;
}

void apply(const DragAffector& a, AffectorStep& step) {
  const real k = to_real(a.coefficient);
  ParticlePool& p = step.pool;
  for (std::uint32_t i = 0; i < p.count; ++i) p.acceleration[i] -= p.velocity[i] * k;
}

void apply(const WindAffector& a, AffectorStep& step) {
  const rvec3 wind = to_real(a.velocity);
  const real k = to_real(a.coefficient);
  ParticlePool& p = step.pool;
  for (std::uint32_t i = 0; i < p.count; ++i) p.acceleration[i] += (wind - p.velocity[i]) * k;
}

// The field is sampled at position x frequency, scrolled along its own diagonal
// over time; the three axes read the noise at points far apart (37, 71, 113
// cells), so they are uncorrelated (book 4.7's noise, 11.1's octaves).
void apply(const TurbulenceAffector& a, AffectorStep& step) {
  if (step.noise == nullptr) return;
  const real frequency = to_real(a.frequency);
  const real strength = to_real(a.strength);
  const std::int64_t scroll = scroll_units(step.time_ticks, a.scroll);
  const std::uint32_t octaves = a.octaves < 1 ? 1 : (a.octaves > 4 ? 4 : a.octaves);
  constexpr std::int64_t apart[3] = {37 * noise_one, 71 * noise_one, 113 * noise_one};
  ParticlePool& p = step.pool;
  for (std::uint32_t i = 0; i < p.count; ++i) {
    const rvec3 q = p.position[i] * frequency;
    const NoisePoint base{to_noise_units(q.x) + scroll, to_noise_units(q.y) + scroll, to_noise_units(q.z) + scroll};
    rvec3 force;
    force.x = from_noise_units(noise_octaves(*step.noise, {base.x + apart[0], base.y, base.z}, octaves));
    force.y = from_noise_units(noise_octaves(*step.noise, {base.x, base.y + apart[1], base.z}, octaves));
    force.z = from_noise_units(noise_octaves(*step.noise, {base.x, base.y, base.z + apart[2]}, octaves));
    p.acceleration[i] += force * strength;
  }
}

void apply(const AttractorAffector& a, AffectorStep& step) {
  const rvec3 centre = to_real(a.position);
  const real strength = to_real(a.strength);
  const real radius = to_real(a.radius);
  const real min_distance = to_real(a.min_distance > 0.0f ? a.min_distance : 1e-3f);
  const real kill = to_real(a.kill_distance);
  const real zero = real(0);
  ParticlePool& p = step.pool;
  for (std::uint32_t i = 0; i < p.count; ++i) {
    const rvec3 towards = centre - p.position[i];
    const real d = length(towards);
    if (radius > zero && d > radius) continue;
    if (kill > zero && d < kill) {
      p.dead[i] = 1;
      continue;
    }
    if (d == zero) continue;
    const real r = d < min_distance ? min_distance : d;
    p.acceleration[i] += towards * (strength / (r * r * d));
  }
}

}  // namespace facet

// The affectors of a particle's age: colour and size over life, spin damping,
// the flipbook frame (affectors.h). They act after the step's integration.
#include <algorithm>

#include "runtime/math/saturate.h"
#include "runtime/particles/affectors.h"
#include "runtime/scene/animation_clip.h"

namespace facet {
namespace {

// A piecewise-linear curve over normalized age, from a desc's stops converted
// to real once per step; before the first stop and after the last the end
// stops hold.
template <class Value>
struct LifeCurve {
  real at[max_gradient_stops];
  Value value[max_gradient_stops];
  std::size_t n = 0;

  Value operator()(real f) const {
    if (n == 1 || f <= at[0]) return value[0];
    if (f >= at[n - 1]) return value[n - 1];
    std::size_t i = 0;
    while (f > at[i + 1]) ++i;
    const real span = at[i + 1] - at[i];
    const real t = span > real(0) ? (f - at[i]) / span : real(1);
    return value[i] + (value[i + 1] - value[i]) * t;
  }
};

template <class Stop, class Value, class Read>
LifeCurve<Value> curve_of(const std::vector<Stop>& stops, Read read) {
  LifeCurve<Value> curve;
  curve.n = std::min<std::size_t>(stops.size(), max_gradient_stops);
  for (std::size_t s = 0; s < curve.n; ++s) {
    curve.at[s] = to_real(stops[s].at);
    curve.value[s] = read(stops[s]);
  }
  return curve;
}

}  // namespace

real age_fraction(std::int32_t age, std::int32_t life) {
  if (life <= 0 || age >= life) return real(1);
  if (age <= 0) return real(0);
#if FACET_FIXED_POINT
  return real::from_raw(static_cast<std::int32_t>((std::int64_t{age} << 16) / life));
#else
  return static_cast<float>(static_cast<double>(age) / static_cast<double>(life));
#endif
}

void apply(const ColorOverLifeAffector& a, AffectorStep& step) {
  if (a.stops.empty()) return;
  const auto curve = curve_of<ColorStop, rvec4>(a.stops, [](const ColorStop& s) { return to_real(s.color); });
  ParticlePool& p = step.pool;
  for (std::uint32_t i = 0; i < p.count; ++i) p.color[i] = p.base_color[i] * curve(age_fraction(p.age[i], p.life[i]));
}

void apply(const SizeOverLifeAffector& a, AffectorStep& step) {
  if (a.stops.empty()) return;
  const auto curve = curve_of<SizeStop, real>(a.stops, [](const SizeStop& s) { return to_real(s.scale); });
  ParticlePool& p = step.pool;
  for (std::uint32_t i = 0; i < p.count; ++i) p.size[i] = p.base_size[i] * curve(age_fraction(p.age[i], p.life[i]));
}

// d(spin)/dt = -damping spin, stepped implicitly (spin / (1 + damping dt)):
// stable for any damping and never reversing the spin.
void apply(const RotationAffector& a, AffectorStep& step) {
  if (a.damping <= 0.0f) return;
  const real factor = real(1) / (real(1) + to_real(a.damping) * step.dt);
  ParticlePool& p = step.pool;
  for (std::uint32_t i = 0; i < p.count; ++i) p.spin[i] = p.spin[i] * factor;
}

// The frame from the age in integer ticks, so that it changes at exact times.
void apply(const FlipbookAffector& a, AffectorStep& step) {
  const std::uint32_t frames = a.frames ? a.frames : a.columns * a.rows;
  if (frames <= 1) return;
  ParticlePool& p = step.pool;
  if (a.fps > 0.0f) {
    // Held to 2^31 (2 million frames a second, far past any tick): an age of
    // at most 2^31 ticks times it fits 64 bits, where fps 3e38 would not.
    const std::int64_t fps_milli = llround_clamped(double(a.fps) * 1000.0, std::int64_t{1} << 31);
    for (std::uint32_t i = 0; i < p.count; ++i) {
      const std::int64_t frame = std::int64_t{p.age[i]} * fps_milli / (ticks_per_second * 1000);
      p.frame[i] = static_cast<std::uint16_t>(frame % frames);
    }
    return;
  }
  const std::int64_t per_life_milli =
      llround_clamped(double(frames) * double(a.cycles) * 1000.0, std::int64_t{1} << 31);
  for (std::uint32_t i = 0; i < p.count; ++i) {
    const std::int64_t frame = std::int64_t{p.age[i]} * per_life_milli / (std::int64_t{p.life[i]} * 1000);
    p.frame[i] = static_cast<std::uint16_t>(std::min<std::int64_t>(frame, frames * 65535LL) % frames);
  }
}

}  // namespace facet

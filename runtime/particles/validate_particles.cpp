// validate_particle_desc (particle_system.h): everything create() refuses, each
// with the system's label and the field at fault. The emitter's shape is
// checked by Emitter::create.
#include <cmath>
#include <cstdio>
#include <string>

#include "runtime/particles/particle_system.h"

namespace facet {
namespace {

class DescCheck {
 public:
  explicit DescCheck(const ParticleSystemDesc& desc) : label_(desc.label ? desc.label : "particle system") {}

  // Fails with "label: field is value; it must be rule" unless ok.
  void require(bool ok, const std::string& field, double value, const char* rule) {
    if (ok || !status_.ok()) return;
    char number[32];
    std::snprintf(number, sizeof number, "%g", value);
    status_ = make_error(ErrorCode::invalid_argument, label_ + ": " + field + " is " + number + "; it must be " + rule);
  }
  void range(const FloatRange& r, const std::string& field, bool non_negative) {
    require(std::isfinite(r.min) && std::isfinite(r.max), field + ".min", r.min, "finite");
    require(r.min <= r.max, field + ".min", r.min, "<= its max");
    if (non_negative) require(r.min >= 0.0f, field + ".min", r.min, ">= 0");
  }
  Status status() const { return status_; }

 private:
  std::string label_;
  Status status_;
};

template <class Stop>
void check_stops(DescCheck& check, const std::vector<Stop>& stops, const std::string& field) {
  check.require(!stops.empty() && stops.size() <= max_gradient_stops, field + " count", double(stops.size()), "1 to 8");
  for (std::size_t i = 0; i < stops.size(); ++i) {
    const std::string at = field + "[" + std::to_string(i) + "].at";
    check.require(stops[i].at >= 0.0f && stops[i].at <= 1.0f, at, stops[i].at, "within [0, 1]");
    if (i > 0) check.require(stops[i].at >= stops[i - 1].at, at, stops[i].at, "at least the previous stop's");
  }
}

void check_affector(DescCheck& check, const AffectorDesc& affector, std::size_t index) {
  const std::string field = "affectors[" + std::to_string(index) + "]";
  if (const auto* drag = std::get_if<DragAffector>(&affector)) {
    check.require(drag->coefficient >= 0.0f, field + ".coefficient", drag->coefficient, ">= 0");
  } else if (const auto* wind = std::get_if<WindAffector>(&affector)) {
    check.require(wind->coefficient >= 0.0f, field + ".coefficient", wind->coefficient, ">= 0");
  } else if (const auto* t = std::get_if<TurbulenceAffector>(&affector)) {
    check.require(t->octaves >= 1 && t->octaves <= 4, field + ".octaves", t->octaves, "1 to 4");
    check.require(t->frequency >= 0.0f && t->frequency <= 1000.0f, field + ".frequency", t->frequency,
                  "within [0, 1000]");
  } else if (const auto* attractor = std::get_if<AttractorAffector>(&affector)) {
    check.require(attractor->radius >= 0.0f, field + ".radius", attractor->radius, ">= 0");
    check.require(attractor->min_distance > 0.0f, field + ".min_distance", attractor->min_distance, "> 0");
  } else if (const auto* color = std::get_if<ColorOverLifeAffector>(&affector)) {
    check_stops(check, color->stops, field + ".stops");
  } else if (const auto* size = std::get_if<SizeOverLifeAffector>(&affector)) {
    check_stops(check, size->stops, field + ".stops");
  } else if (const auto* rotation = std::get_if<RotationAffector>(&affector)) {
    check.require(rotation->damping >= 0.0f, field + ".damping", rotation->damping, ">= 0");
  } else if (const auto* flipbook = std::get_if<FlipbookAffector>(&affector)) {
    check.require(flipbook->columns >= 1 && flipbook->rows >= 1, field + ".columns", flipbook->columns,
                  ">= 1, as rows");
    const std::uint64_t cells = std::uint64_t{flipbook->columns} * flipbook->rows;
    check.require(cells <= 65536, field + ".columns", flipbook->columns, "such that columns x rows <= 65536");
    check.require(flipbook->frames <= cells, field + ".frames", flipbook->frames, "at most columns x rows");
    check.require(flipbook->fps >= 0.0f && flipbook->cycles >= 0.0f, field + ".fps", flipbook->fps, ">= 0, as cycles");
  } else if (const auto* plane = std::get_if<PlaneCollisionAffector>(&affector)) {
    const float length = std::sqrt(glm::dot(plane->normal, plane->normal));
    check.require(std::fabs(length - 1.0f) < 1e-3f, field + ".normal length", length, "1");
    check.require(plane->restitution >= 0.0f && plane->restitution <= 1.0f, field + ".restitution", plane->restitution,
                  "within [0, 1]");
    check.require(plane->friction >= 0.0f && plane->friction <= 1.0f, field + ".friction", plane->friction,
                  "within [0, 1]");
  }
}

void check_emitter(DescCheck& check, const EmitterDesc& e) {
  check.require(std::isfinite(e.rate) && e.rate >= 0.0f && e.rate <= 1e6f, "emitter.rate", e.rate, "within [0, 1e6]");
  check.require(e.start >= 0.0f, "emitter.start", e.start, ">= 0");
  check.require(e.duration >= 0.0f, "emitter.duration", e.duration, ">= 0");
  check.require(e.spread >= 0.0f, "emitter.spread", e.spread, ">= 0");
  check.require(e.axis_blend >= 0.0f && e.axis_blend <= 1.0f, "emitter.axis_blend", e.axis_blend, "within [0, 1]");
  check.range(e.speed, "emitter.speed", false);
  check.range(e.life, "emitter.life", true);
  check.require(e.life.max > 0.0f, "emitter.life.max", e.life.max, "> 0");
  check.range(e.size, "emitter.size", true);
  check.range(e.rotation, "emitter.rotation", false);
  check.range(e.spin, "emitter.spin", false);
  for (std::size_t i = 0; i < e.bursts.size(); ++i) {
    const Burst& b = e.bursts[i];
    const std::string field = "emitter.bursts[" + std::to_string(i) + "]";
    check.require(b.time >= 0.0f, field + ".time", b.time, ">= 0");
    check.require(b.cycles == 1 || b.interval > 0.0f, field + ".interval", b.interval, "> 0 when it repeats");
  }
}

}  // namespace

Status validate_particle_desc(const ParticleSystemDesc& desc) {
  DescCheck check(desc);
  check.require(desc.capacity >= 1 && desc.capacity <= max_particle_capacity, "capacity", desc.capacity, "1 to 65536");
  const Ticks step = ticks_from_seconds(desc.step);
  check.require(step >= 1 && step <= ticks_per_second, "step", desc.step, "1/48000 s to 1 s");
  check.require(std::fabs(double(step) - double(desc.step) * ticks_per_second) < 1e-3 * ticks_per_second * 1e-3, "step",
                desc.step, "a whole number of ticks (1/48000 s)");
  check_emitter(check, desc.emitter);
  for (std::size_t i = 0; i < desc.affectors.size(); ++i) check_affector(check, desc.affectors[i], i);
  check.require(desc.render.atlas_columns >= 1 && desc.render.atlas_rows >= 1, "render.atlas_columns",
                desc.render.atlas_columns, ">= 1, as atlas_rows");
  check.require(std::uint64_t{desc.render.atlas_columns} * desc.render.atlas_rows <= 65536, "render.atlas_columns",
                desc.render.atlas_columns, "such that atlas_columns x atlas_rows <= 65536");
  check.require(desc.render.stretch >= 0.0f, "render.stretch", desc.render.stretch, ">= 0");
  return check.status();
}

}  // namespace facet

// Emitter shapes and initial distributions (see emitter.h). Every function here
// is a fixed sequence of draws, each in its own statement (the order in which a
// compiler evaluates the operands of one expression is unspecified), and float
// + - * / with IEEE sqrt and facet's own sin and cos, so that a seed gives
// the same bits on every CPU. No libm transcendental (cbrt, pow, atan2...) is
// used: C libraries round those differently.
#include "runtime/particles/emitter.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <initializer_list>
#include <string>
#include <type_traits>

#include "runtime/math/trig.h"

namespace facet {
namespace {

constexpr float pi = 3.14159265358979f;
constexpr float two_pi = 6.28318530717959f;
constexpr glm::vec3 axis_y = {0.0f, 1.0f, 0.0f};

// ---- validation ---------------------------------------------------------------

// The shortest decimal that reads back as v ("-1", "0.1", "nan").
std::string number(float v) {
  char buffer[32];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

Error invalid(const std::string& label, const std::string& what) {
  return make_error(ErrorCode::invalid_argument, label + ": " + what);
}

// Each check answers an empty string when the value is fine, else why not; the
// caller prefixes the label.
std::string need_finite(const std::string& field, float v) {
  if (std::isfinite(v)) return {};
  return field + " is " + number(v) + "; it must be finite";
}

std::string need_nonnegative(const std::string& field, float v) {
  if (!std::isfinite(v)) return need_finite(field, v);
  if (v >= 0.0f) return {};
  return field + " is " + number(v) + "; it must be >= 0";
}

std::string need_between(const std::string& field, float v, float lo, float hi, const char* bounds) {
  if (!std::isfinite(v)) return need_finite(field, v);
  if (v >= lo && v <= hi) return {};
  return field + " is " + number(v) + "; it must be in " + bounds;
}

// The first of the reasons that is not empty (the checks run in list order).
std::string first(std::initializer_list<std::string> reasons) {
  for (const std::string& why : reasons)
    if (!why.empty()) return why;
  return {};
}

std::string need_range(const std::string& field, const FloatRange& r) {
  std::string why = first({need_finite(field + ".min", r.min), need_finite(field + ".max", r.max)});
  if (!why.empty() || r.min <= r.max) return why;
  return field + ".min is " + number(r.min) + " and " + field + ".max " + number(r.max) + "; min must be <= max";
}

std::string need_finite_vec4(const std::string& field, const glm::vec4& v) {
  return first({need_finite(field + ".x", v.x), need_finite(field + ".y", v.y), need_finite(field + ".z", v.z),
                need_finite(field + ".w", v.w)});
}

std::string check_shape(const PointShape&) { return {}; }

std::string check_shape(const BoxShape& s) {
  const std::string field = "emitter.shape.box.half_extents";
  return first({need_nonnegative(field + ".x", s.half_extents.x), need_nonnegative(field + ".y", s.half_extents.y),
                need_nonnegative(field + ".z", s.half_extents.z)});
}

std::string check_shape(const SphereShape& s) { return need_nonnegative("emitter.shape.sphere.radius", s.radius); }

std::string check_shape(const ConeShape& s) {
  return first({need_between("emitter.shape.cone.angle", s.angle, 0.0f, pi, "[0, pi]"),
                need_nonnegative("emitter.shape.cone.radius", s.radius)});
}

std::string check_shape(const RingShape& s) {
  return first({need_nonnegative("emitter.shape.ring.radius", s.radius),
                need_nonnegative("emitter.shape.ring.thickness", s.thickness)});
}

// Finite positions, a whole number of triangles and indices in range (the area
// is checked once the table is built).
std::string check_shape(const MeshSurfaceShape& s) {
  const std::string field = "emitter.shape.mesh_surface.";
  for (std::size_t i = 0; i < s.positions.size(); ++i) {
    const glm::vec3& p = s.positions[i];
    const std::string at = field + "positions[" + std::to_string(i) + "]";
    std::string why = first({need_finite(at + ".x", p.x), need_finite(at + ".y", p.y), need_finite(at + ".z", p.z)});
    if (!why.empty()) return why;
  }
  const bool listed = !s.indices.empty();
  const std::size_t n = listed ? s.indices.size() : s.positions.size();
  const std::string counted = listed ? "indices" : "positions (no indices: a triangle list)";
  if (n == 0) return field + "positions is empty; the shape needs at least one triangle";
  if (n % 3 != 0) return field + counted + " has " + std::to_string(n) + " entries; it must be a multiple of 3";
  for (std::size_t i = 0; i < s.indices.size(); ++i)
    if (s.indices[i] >= s.positions.size())
      return field + "indices[" + std::to_string(i) + "] is " + std::to_string(s.indices[i]) + "; it must be < " +
             std::to_string(s.positions.size()) + " (the number of positions)";
  return {};
}

// The spawn distributions the emitter samples. The timing fields (rate, bursts,
// start, duration) and inherit_velocity are the particle system's, which checks
// them (validate_particle_desc).
std::string check_distributions(const EmitterDesc& d) {
  return first({
      need_nonnegative("emitter.spread", d.spread),
      need_between("emitter.axis_blend", d.axis_blend, 0.0f, 1.0f, "[0, 1]"),
      need_range("emitter.speed", d.speed),
      need_range("emitter.life", d.life),
      need_nonnegative("emitter.life.min", d.life.min),
      need_range("emitter.size", d.size),
      need_nonnegative("emitter.size.min", d.size.min),
      need_range("emitter.rotation", d.rotation),
      need_range("emitter.spin", d.spin),
      need_finite_vec4("emitter.color.min", d.color.min),
      need_finite_vec4("emitter.color.max", d.color.max),
  });
}

// ---- mesh triangles -----------------------------------------------------------

std::size_t triangle_count(const MeshSurfaceShape& s) {
  return (s.indices.empty() ? s.positions.size() : s.indices.size()) / 3;
}

struct Triangle {
  glm::vec3 a, b, c;
};

Triangle triangle(const MeshSurfaceShape& s, std::size_t t) {
  if (s.indices.empty()) return {s.positions[3 * t], s.positions[3 * t + 1], s.positions[3 * t + 2]};
  return {s.positions[s.indices[3 * t]], s.positions[s.indices[3 * t + 1]], s.positions[s.indices[3 * t + 2]]};
}

// Vector helpers written out rather than taken from glm, so that the order of
// every operation is fixed here and not by the glm version a sysroot ships.
float dot3(const glm::vec3& a, const glm::vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

glm::vec3 cross3(const glm::vec3& a, const glm::vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

glm::vec3 unit(const glm::vec3& v) { return v / std::sqrt(dot3(v, v)); }

// Twice the area times the unit normal (counter-clockwise front).
glm::vec3 area_normal(const Triangle& t) { return cross3(t.b - t.a, t.c - t.a); }

// The running sum of triangle areas. The sum is kept in double so that small
// triangles after large ones still add their share (double + - * / and sqrt are
// IEEE, the same bits everywhere); each entry is then rounded to float, which
// keeps the table non-decreasing.
std::vector<float> cumulative_areas(const MeshSurfaceShape& s) {
  std::vector<float> table(triangle_count(s));
  double sum = 0.0;
  for (std::size_t t = 0; t < table.size(); ++t) {
    const glm::vec3 n = area_normal(triangle(s, t));
    const double twice = std::sqrt(double(n.x) * n.x + double(n.y) * n.y + double(n.z) * n.z);
    sum += 0.5 * twice;
    table[t] = static_cast<float>(sum);
  }
  return table;
}

// ---- sampling helpers ---------------------------------------------------------

// A uniform float in (0, 1]: 1 - [0, 1) is exact for 24-bit values, and never 0.
float next_float_open0(Random& random) { return 1.0f - random.next_float01(); }

// u^(1/3) for u in (0, 1], by Newton's method with + - * / only (std::cbrt is
// not correctly rounded, and libms differ). u is first scaled by powers of 8
// (exact) into [1/8, 1], where a chord through (1/8, 1/2) and (1, 1) starts
// within 11% of the root; Newton squares the relative error each step, and four
// steps reach a float's precision (within 8e-8 relative of the exact root for
// every u a 24-bit draw gives, checked against double cbrt).
float unit_cube_root(float u) {
  float scale = 1.0f;
  while (u < 0.125f) {  // at most 8 times: u >= 2^-24 for a drawn value
    u *= 8.0f;
    scale *= 0.5f;
  }
  float y = 0.428571429f + 0.571428571f * u;
  for (int i = 0; i < 4; ++i) y = y - (y * y * y - u) / (3.0f * y * y);
  return y * scale;
}

// Two unit vectors completing the unit vector n to a right-handed orthonormal
// basis (t1, t2, n), without branches on n's direction beyond its z sign (Duff
// et al. 2017, "Building an orthonormal basis, revisited"): + - * / only.
void orthonormal_basis(const glm::vec3& n, glm::vec3& t1, glm::vec3& t2) {
  const float sign = std::copysign(1.0f, n.z);
  const float a = -1.0f / (sign + n.z);
  const float b = n.x * n.y * a;
  t1 = {1.0f + sign * n.x * n.x * a, sign * b, -sign * n.x};
  t2 = {b, sign + n.y * n.y * a, -n.y};
}

// The unit vector at angle phi around +Y, in the XZ plane.
glm::vec3 around_y(float phi) { return {math::cos(phi), 0.0f, math::sin(phi)}; }

// ---- shapes ---------------------------------------------------------------------

struct ShapeSample {
  glm::vec3 position = {0.0f, 0.0f, 0.0f};
  glm::vec3 direction = axis_y;
};

// Draws: none.
ShapeSample sample(Random&, const PointShape&) { return {}; }

// Draws: x, y, z, each uniform over [-half, half).
ShapeSample sample(Random& random, const BoxShape& s) {
  ShapeSample out;
  const float x = random.next_float01();
  const float y = random.next_float01();
  const float z = random.next_float01();
  out.position = glm::vec3(2.0f * x - 1.0f, 2.0f * y - 1.0f, 2.0f * z - 1.0f) * s.half_extents;
  return out;
}

// Draws: the direction (two, uniform over the sphere), then for the volume the
// radius: R * cbrt(u) makes the volume inside r proportional to u.
ShapeSample sample(Random& random, const SphereShape& s) {
  ShapeSample out;
  out.direction = sample_cap_direction(random, axis_y, pi);
  float r = s.radius;
  if (!s.surface_only) {
    const float u = next_float_open0(random);
    r = s.radius * unit_cube_root(u);
  }
  out.position = out.direction * r;
  return out;
}

// Radius > 0: a point uniform on the base disc (r = radius sqrt(u), the sqrt
// making it uniform in area) leaves outwards at the angle (r / radius) * angle
// from +Y, in its own azimuth: the centre shoots straight up and the rim at the
// cone's angle, as if the particles came from an apex below the disc. Radius 0:
// the direction is uniform over the cone's cap instead. Either way two draws:
// radius 0: the cap's cos theta and phi; else the disc's u, then phi.
ShapeSample sample(Random& random, const ConeShape& s) {
  ShapeSample out;
  if (s.radius == 0.0f) {
    out.direction = sample_cap_direction(random, axis_y, s.angle);
    return out;
  }
  const float u = random.next_float01();
  const float phi_u = random.next_float01();
  const float fraction = std::sqrt(u);  // r / radius
  const glm::vec3 outward = around_y(two_pi * phi_u);
  const float theta = fraction * s.angle;
  const float sin_theta = math::sin(theta);
  out.position = outward * (s.radius * fraction);
  out.direction = outward * sin_theta + axis_y * math::cos(theta);
  return out;
}

// Draws: the distance from the centre, uniform in area over the annulus
// [radius - thickness, radius + thickness] (clipped at 0; drawn even for
// thickness 0, to keep the count), then phi, as the cone's disc.
ShapeSample sample(Random& random, const RingShape& s) {
  ShapeSample out;
  const float u = random.next_float01();
  const float phi_u = random.next_float01();
  out.direction = around_y(two_pi * phi_u);
  float r = s.radius;
  if (s.thickness > 0.0f) {
    const float inner = std::max(0.0f, s.radius - s.thickness);
    const float outer = s.radius + s.thickness;
    r = std::sqrt(inner * inner + (outer * outer - inner * inner) * u);
  }
  out.position = out.direction * r;
  return out;
}

// Draws: the triangle (one uniform over the total area, found by binary search
// in the cumulative table), then the two barycentric draws of the sqrt method
// (Osada et al.): p = (1 - sqrt(u)) a + sqrt(u) (1 - v) b + sqrt(u) v c is
// uniform over the triangle.
ShapeSample sample(Random& random, const MeshSurfaceShape& s, const std::vector<float>& cumulative) {
  const float pick = random.next_float01();
  const float u = random.next_float01();
  const float v = random.next_float01();
  const float total = cumulative.back();
  // The first triangle whose running sum passes the target: zero-area triangles
  // have an empty interval and are never picked. target can round up to total;
  // then the first triangle that reaches total (which has area) is taken.
  const float target = pick * total;
  auto it = std::upper_bound(cumulative.begin(), cumulative.end(), target);
  if (it == cumulative.end()) it = std::lower_bound(cumulative.begin(), cumulative.end(), total);
  const Triangle t = triangle(s, static_cast<std::size_t>(it - cumulative.begin()));
  const float root = std::sqrt(u);
  const float wb = root * (1.0f - v);
  const float wc = root * v;
  ShapeSample out;
  // a + wb (b - a) + wc (c - a): the same point, written from a corner so that a
  // triangle in a coordinate plane keeps that coordinate exactly.
  out.position = t.a + (t.b - t.a) * wb + (t.c - t.a) * wc;
  out.direction = unit(area_normal(t));
  return out;
}

// normalize(mix(direction, +Y, blend)); +Y where the mix vanishes (a direction
// straight down blended half way), and the ends exact.
glm::vec3 blend_towards_axis(const glm::vec3& direction, float blend) {
  if (blend <= 0.0f) return direction;
  if (blend >= 1.0f) return axis_y;
  const glm::vec3 mixed = direction * (1.0f - blend) + axis_y * blend;
  const float length2 = dot3(mixed, mixed);
  if (!(length2 > 1e-12f)) return axis_y;
  return mixed / std::sqrt(length2);
}

}  // namespace

float sample_range(Random& random, const FloatRange& range) {
  // Always one draw, so that making a range constant does not shift the draws
  // after it; min == max returns min exactly, and rounding never leaves the range.
  const float u = random.next_float01();
  if (range.min == range.max) return range.min;
  const float v = range.min + (range.max - range.min) * u;
  return std::clamp(v, std::min(range.min, range.max), std::max(range.min, range.max));
}

glm::vec3 sample_cap_direction(Random& random, const glm::vec3& axis, float angle) {
  // Archimedes: on the sphere, area is uniform in cos theta, so cos theta
  // uniform in [cos angle, 1] and phi uniform in [0, 2 pi) cover the cap
  // uniformly. Always two draws, whatever the angle.
  const float height_u = random.next_float01();
  const float phi_u = random.next_float01();
  if (!(angle > 0.0f)) return axis;  // exactly the axis, not a rounding of it
  const float cos_max = angle >= pi ? -1.0f : math::cos(angle);
  // 1 - (1 - cos_max) u lies in (cos_max, 1]: the axis itself can be drawn.
  const float z = std::max(cos_max, 1.0f - (1.0f - cos_max) * height_u);
  const float sin_theta = std::sqrt(std::max(0.0f, (1.0f - z) * (1.0f + z)));  // no cancellation near z = 1
  const float phi = two_pi * phi_u;
  glm::vec3 t1, t2;
  orthonormal_basis(axis, t1, t2);
  return t1 * (sin_theta * math::cos(phi)) + t2 * (sin_theta * math::sin(phi)) + axis * z;
}

Result<Emitter> Emitter::create(const EmitterDesc& desc, const char* label) {
  const std::string name = label ? label : "particle system";
  std::string why = std::visit([](const auto& shape) { return check_shape(shape); }, desc.shape);
  if (why.empty()) why = check_distributions(desc);
  if (!why.empty()) return invalid(name, why);
  Emitter emitter;
  emitter.desc_ = desc;
  if (const auto* mesh = std::get_if<MeshSurfaceShape>(&desc.shape)) {
    emitter.cumulative_area_ = cumulative_areas(*mesh);
    const float total = emitter.cumulative_area_.back();
    if (!(total > 0.0f) || !std::isfinite(total))
      return invalid(name, "emitter.shape.mesh_surface has a total area of " + number(total) +
                               "; it must be > 0 and finite (every triangle is degenerate)");
  }
  return emitter;
}

void Emitter::sample_shape(Random& random, glm::vec3& position, glm::vec3& direction) const {
  const ShapeSample s = std::visit(
      [&](const auto& shape) {
        if constexpr (std::is_same_v<std::decay_t<decltype(shape)>, MeshSurfaceShape>)
          return sample(random, shape, cumulative_area_);
        else return sample(random, shape);
      },
      desc_.shape);
  position = s.position;
  direction = s.direction;
}

ParticleSpawn Emitter::spawn(Random& random) const {
  ParticleSpawn p;
  glm::vec3 direction;
  sample_shape(random, p.position, direction);
  direction = blend_towards_axis(direction, desc_.axis_blend);
  direction = sample_cap_direction(random, direction, desc_.spread);
  const float speed = sample_range(random, desc_.speed);
  p.velocity = direction * speed;
  p.life = sample_range(random, desc_.life);
  p.size = sample_range(random, desc_.size);
  p.rotation = sample_range(random, desc_.rotation);
  p.spin = sample_range(random, desc_.spin);
  const float t = random.next_float01();  // one t for every channel: a blend between the two colours
  p.color = desc_.color.min + (desc_.color.max - desc_.color.min) * t;
  return p;
}

std::size_t Emitter::bytes() const {
  // What the emitter holds on the heap: its area table and the vectors of its
  // desc copy (the mesh shape, the bursts). The Emitter object itself is counted
  // by whoever holds it.
  std::size_t n = cumulative_area_.capacity() * sizeof(float) + desc_.bursts.capacity() * sizeof(Burst);
  if (const auto* mesh = std::get_if<MeshSurfaceShape>(&desc_.shape))
    n += mesh->positions.capacity() * sizeof(glm::vec3) + mesh->indices.capacity() * sizeof(std::uint32_t);
  return n;
}

}  // namespace facet

// FACET_particle_emitter (docs/PARTICLES.md): a node's particle emitter, read
// into a ParticleSystemDesc (runtime/scene/particle_desc.h). The desc starts
// from the named preset (runtime/particles/presets.h) or from particle_desc.h's
// defaults, and each field the file gives replaces the start's: a shape,
// a range, a colour, the bursts and the affectors whole, the other fields one by
// one. Every key, type, enum string, range and index is checked here with its
// JSON pointer; the finished desc must then pass validate_particle_desc and
// Emitter::create, as ParticleSystem::create will ask.
//
// The extension is read from the document's JSON itself, not from tinygltf's
// Value tree: tinygltf 2.7.0 casts every integer to int (4294967297 would be 1),
// drops null members and empty arrays and objects (an "affectors": [] that
// clears a preset's list would vanish) and skips an extension that is not an
// object, none of which could be reported. The text is parsed again only for a
// file that names the extension; the estimate charged for parsing
// (gltf_loader.cpp) holds, since the earlier parses' documents are gone by then.
#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstdio>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <initializer_list>
#include <new>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>

#include "runtime/assets/gltf/gltf_import.h"
#include "runtime/core/checked_arithmetic.h"
#include "runtime/particles/emitter.h"
#include "runtime/particles/particle_system.h"
#include "runtime/particles/presets.h"
#include "runtime/scene/animation_clip.h"

namespace facet::gltf {
namespace {

using json = nlohmann::json;

constexpr const char* extension_name = "FACET_particle_emitter";
constexpr double pi = 3.14159265358979323846;
constexpr double float_max = FLT_MAX;
constexpr std::uint64_t uint32_max = 0xFFFFFFFFu;
constexpr std::uint64_t max_atlas_frames = 65536;  // a particle's frame is 16 bits
// What one particle of capacity costs once its system runs, rounded up: the
// pool's arrays (ParticlePool, about 100 bytes), its billboard's four vertices
// and six indices with the draw-order keys (ParticleGeometry, about 200) and the
// backend's copy of the dynamic mesh.
constexpr std::uint64_t particle_bytes = 512;

std::string format(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

// A key as a JSON pointer token (RFC 6901: "~" is "~0", "/" is "~1").
std::string token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

const char* type_phrase(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::object:
      return "an object";
    case json::value_t::array:
      return "an array";
    case json::value_t::string:
      return "a string";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float:
      return "a number";
    default:
      return "not a JSON value";
  }
}

// A number or string as a message shows it.
std::string shown(const json& v) {
  if (v.is_number_float()) return format(v.get<double>());
  if (v.is_number()) return v.dump();
  if (v.is_string()) {
    std::string s = v.get<std::string>();
    if (s.size() > 40) s = s.substr(0, 40) + "...";
    for (char& c : s)
      if (static_cast<unsigned char>(c) < 0x20) c = ' ';
    return "'" + s + "'";
  }
  return type_phrase(v);
}

// [lo, hi], or (lo, hi] when open_lo; hi = float_max: no upper bound.
struct Range {
  double lo, hi;
  bool open_lo = false;
};
constexpr Range any_float{-float_max, float_max};
constexpr Range at_least_0{0.0, float_max};
constexpr Range above_0{0.0, float_max, true};
constexpr Range unit_interval{0.0, 1.0};

std::string rule(const Range& r) {
  if (r.lo == -float_max && r.hi == float_max) return "a finite number within a 32-bit float's range";
  if (r.hi == float_max) return (r.open_lo ? "> " : ">= ") + format(r.lo);
  return std::string("within ") + (r.open_lo ? "(" : "[") + format(r.lo) + ", " + format(r.hi) + "]";
}

bool in(const Range& r, double v) { return v >= r.lo && v <= r.hi && !(r.open_lo && v == r.lo); }

std::string join(std::initializer_list<std::string_view> words) {
  std::string out;
  for (std::string_view w : words) {
    if (!out.empty()) out += ", ";
    out += w;
  }
  return out;
}

// The member `key` of object `o`, or null.
const json* member(const json& o, const char* key) {
  const auto it = o.find(key);
  return it == o.end() ? nullptr : &*it;
}

// Reads values with their pointers; the first failure sticks, and every read
// after it does nothing.
class Reader {
 public:
  explicit Reader(const ImportContext& ctx) : ctx_(ctx) {}
  bool ok() const { return status_.ok(); }
  const Status& status() const { return status_; }
  const ImportContext& ctx() const { return ctx_; }

  bool fail(const std::string& at, const std::string& why) {
    if (status_.ok()) status_ = ctx_.fail(at, why);
    return false;
  }
  // A failure from elsewhere (the memory budget), kept as it is.
  bool fail_with(const Status& s) {
    if (status_.ok()) status_ = s;
    return false;
  }
  bool wrong_type(const json& v, const std::string& at, const char* wanted) {
    return fail(at, std::string("is ") + type_phrase(v) + "; it must be " + wanted);
  }

  // An object whose every key is one of `keys` (`what` names it in messages).
  bool object(const json& v, const std::string& at, const char* what, std::initializer_list<std::string_view> keys) {
    if (!ok()) return false;
    if (!v.is_object()) return wrong_type(v, at, "an object");
    for (const auto& [key, value] : v.items()) {
      if (std::find(keys.begin(), keys.end(), std::string_view(key)) == keys.end())
        return fail(at + "/" + token(key), std::string("unknown key; ") + what + " takes " + join(keys));
    }
    return true;
  }

  bool number(const json& v, const std::string& at, const Range& r, float& out) {
    if (!ok()) return false;
    if (!v.is_number()) return wrong_type(v, at, "a number");
    const double d = v.get<double>();
    if (!std::isfinite(d) || !in(r, d)) return fail(at, "is " + shown(v) + "; it must be " + rule(r));
    // Once a float, against the bounds as floats: pi stays within [0, pi], and
    // 1e-50 becomes 0, which (0, ...] refuses.
    const float x = float(d);
    if (!in(Range{double(float(r.lo)), double(float(r.hi)), r.open_lo}, double(x)))
      return fail(at, "is " + shown(v) + "; it must be " + rule(r));
    out = x;
    return true;
  }

  // A whole number in [lo, hi] (a float with no fraction counts, as in JSON Schema).
  bool integer(const json& v, const std::string& at, std::uint64_t lo, std::uint64_t hi, std::uint64_t& out) {
    if (!ok()) return false;
    if (!v.is_number()) return wrong_type(v, at, "an integer");
    const std::string range = "; it must be within [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
    std::uint64_t x = 0;
    if (v.is_number_unsigned()) {
      x = v.get<std::uint64_t>();
    } else if (v.is_number_integer()) {
      if (v.get<std::int64_t>() < 0) return fail(at, "is " + shown(v) + range);
      x = std::uint64_t(v.get<std::int64_t>());
    } else {
      const double d = v.get<double>();
      if (!std::isfinite(d) || std::floor(d) != d) return fail(at, "is " + shown(v) + "; it must be an integer");
      if (d < 0.0 || d >= 18446744073709551616.0) return fail(at, "is " + shown(v) + range);
      x = std::uint64_t(d);
    }
    if (x < lo || x > hi) return fail(at, "is " + shown(v) + range);
    out = x;
    return true;
  }
  bool integer32(const json& v, const std::string& at, std::uint64_t lo, std::uint64_t hi, std::uint32_t& out) {
    std::uint64_t x = 0;
    if (!integer(v, at, lo, std::min(hi, uint32_max), x)) return false;
    out = std::uint32_t(x);
    return true;
  }

  bool boolean(const json& v, const std::string& at, bool& out) {
    if (!ok()) return false;
    if (!v.is_boolean()) return wrong_type(v, at, "true or false");
    out = v.get<bool>();
    return true;
  }

  // One of `names` (their order is the enum's): the enum value.
  template <class Enum>
  bool choice(const json& v, const std::string& at, std::initializer_list<std::string_view> names, Enum& out) {
    if (!ok()) return false;
    if (!v.is_string()) return wrong_type(v, at, "a string");
    const std::string s = v.get<std::string>();
    const auto it = std::find(names.begin(), names.end(), std::string_view(s));
    if (it == names.end()) return fail(at, shown(v) + " is not one of " + join(names));
    out = static_cast<Enum>(it - names.begin());
    return true;
  }

  // An array of exactly `count` elements.
  bool array(const json& v, const std::string& at, std::size_t count, const char* wanted) {
    if (!ok()) return false;
    if (!v.is_array()) return wrong_type(v, at, wanted);
    if (v.size() != count) return fail(at, "has " + std::to_string(v.size()) + " elements; it must be " + wanted);
    return true;
  }

  bool vec3(const json& v, const std::string& at, const Range& r, glm::vec3& out) {
    if (!array(v, at, 3, "an array of 3 numbers")) return false;
    glm::vec3 read;
    for (int i = 0; i < 3; ++i)
      if (!number(v[std::size_t(i)], at + "/" + std::to_string(i), r, read[i])) return false;
    out = read;
    return true;
  }

  // [r, g, b, a], linear: r, g, b >= 0, a within [0, 1].
  bool rgba(const json& v, const std::string& at, glm::vec4& out) {
    if (!array(v, at, 4, "an array of 4 numbers (linear r, g, b, a)")) return false;
    glm::vec4 read;
    for (int i = 0; i < 4; ++i)
      if (!number(v[std::size_t(i)], at + "/" + std::to_string(i), i < 3 ? at_least_0 : unit_interval, read[i]))
        return false;
    out = read;
    return true;
  }

  // A number (min = max) or [min, max], each in `r`, min <= max.
  bool range(const json& v, const std::string& at, const Range& r, FloatRange& out) {
    if (!ok()) return false;
    FloatRange read;
    if (v.is_number()) {
      if (!number(v, at, r, read.min)) return false;
      read.max = read.min;
    } else {
      if (!v.is_array()) return wrong_type(v, at, "a number or an array [min, max]");
      if (!array(v, at, 2, "a number or an array [min, max]")) return false;
      if (!number(v[0], at + "/0", r, read.min) || !number(v[1], at + "/1", r, read.max)) return false;
      if (read.min > read.max)
        return fail(at, "is [" + shown(v[0]) + ", " + shown(v[1]) + "]; min must not be above max");
    }
    out = read;
    return true;
  }

 private:
  const ImportContext& ctx_;
  Status status_;
};

// ---- the emitter ---------------------------------------------------------------

// POSITION and the triangles of every triangle primitive of scene mesh `m`, in
// the mesh's frame (bind pose, no morph targets), one index list.
bool mesh_shape(Reader& r, std::size_t m, const std::string& at, MeshSurfaceShape& out) {
  const SceneMesh& mesh = r.ctx().out.scene.meshes[m];
  MeshSurfaceShape shape;
  std::uint64_t indices = 0, vertices = 0;
  for (const ScenePrimitive& p : mesh.primitives) {
    if (p.data.triangle_count() == 0) continue;
    indices += 3ull * p.data.triangle_count();
    vertices += p.data.vertex_count();
  }
  if (indices == 0)
    return r.fail(
        at, "mesh " + std::to_string(m) + " has no triangles (an emitter's mesh shape needs a triangle primitive)");
  if (vertices > uint32_max) return r.fail(at, "mesh " + std::to_string(m) + " has too many vertices for a mesh shape");
  if (Status s = r.ctx().charge(vertices * sizeof(glm::vec3) + indices * sizeof(std::uint32_t), at); !s)
    return r.fail_with(s);
  shape.positions.reserve(std::size_t(vertices));
  shape.indices.reserve(std::size_t(indices));
  double area = 0.0;
  for (const ScenePrimitive& p : mesh.primitives) {
    const MeshData& d = p.data;
    const std::uint32_t triangles = d.triangle_count();
    if (triangles == 0) continue;
    const std::uint32_t base = std::uint32_t(shape.positions.size());
    for (std::uint32_t v = 0; v < d.vertex_count(); ++v)
      shape.positions.emplace_back(d.positions[3 * v], d.positions[3 * v + 1], d.positions[3 * v + 2]);
    for (std::uint32_t k = 0; k < 3 * triangles; ++k) shape.indices.push_back(base + d.index(k));
    for (std::uint32_t t = 0; t < triangles; ++t) {
      const glm::dvec3 a(shape.positions[base + d.index(3 * t)]), b(shape.positions[base + d.index(3 * t + 1)]),
          c(shape.positions[base + d.index(3 * t + 2)]);
      area += 0.5 * glm::length(glm::cross(b - a, c - a));
    }
  }
  if (!(area > 0.0) || !std::isfinite(area))
    return r.fail(at, "mesh " + std::to_string(m) + "'s triangles have no area (every one is degenerate)");
  out = std::move(shape);
  return true;
}

bool shape(Reader& r, const json& v, const std::string& at, EmitterShape& out) {
  if (!r.ok()) return false;
  if (!v.is_object()) return r.wrong_type(v, at, "an object");
  const json* type = member(v, "type");
  if (!type) return r.fail(at, "needs a type (point, box, sphere, cone, ring or mesh)");
  enum Kind { point, box, sphere, cone, ring, mesh } kind = point;
  if (!r.choice(*type, at + "/type", {"point", "box", "sphere", "cone", "ring", "mesh"}, kind)) return false;
  auto field = [&](const char* key) { return member(v, key); };
  switch (kind) {
    case point:
      if (!r.object(v, at, "a point shape", {"type"})) return false;
      out = PointShape{};
      return true;
    case box: {
      if (!r.object(v, at, "a box shape", {"type", "half_extents"})) return false;
      BoxShape s;
      if (const json* e = field("half_extents")) r.vec3(*e, at + "/half_extents", at_least_0, s.half_extents);
      out = s;
      return r.ok();
    }
    case sphere: {
      if (!r.object(v, at, "a sphere shape", {"type", "radius", "surface_only"})) return false;
      SphereShape s;
      if (const json* e = field("radius")) r.number(*e, at + "/radius", at_least_0, s.radius);
      if (const json* e = field("surface_only")) r.boolean(*e, at + "/surface_only", s.surface_only);
      out = s;
      return r.ok();
    }
    case cone: {
      if (!r.object(v, at, "a cone shape", {"type", "angle", "radius"})) return false;
      ConeShape s;
      if (const json* e = field("angle")) r.number(*e, at + "/angle", Range{0.0, pi}, s.angle);
      if (const json* e = field("radius")) r.number(*e, at + "/radius", at_least_0, s.radius);
      out = s;
      return r.ok();
    }
    case ring: {
      if (!r.object(v, at, "a ring shape", {"type", "radius", "thickness"})) return false;
      RingShape s;
      if (const json* e = field("radius")) r.number(*e, at + "/radius", at_least_0, s.radius);
      if (const json* e = field("thickness")) r.number(*e, at + "/thickness", at_least_0, s.thickness);
      out = s;
      return r.ok();
    }
    case mesh: {
      if (!r.object(v, at, "a mesh shape", {"type", "mesh"})) return false;
      const json* e = field("mesh");
      if (!e) return r.fail(at, "a mesh shape needs a mesh (a glTF mesh index)");
      std::uint64_t index = 0;
      if (!r.integer(*e, at + "/mesh", 0, uint32_max, index)) return false;
      const std::size_t meshes = r.ctx().out.scene.meshes.size();
      if (index >= meshes)
        return r.fail(at + "/mesh", "mesh " + std::to_string(index) + " does not exist (the file has " +
                                        std::to_string(meshes) + ")");
      MeshSurfaceShape s;
      if (!mesh_shape(r, std::size_t(index), at + "/mesh", s)) return false;
      out = std::move(s);
      return true;
    }
  }
  return false;
}

bool burst(Reader& r, const json& v, const std::string& at, Burst& out) {
  if (!r.object(v, at, "a burst", {"time", "count", "cycles", "interval"})) return false;
  Burst b;
  if (const json* e = member(v, "time")) r.number(*e, at + "/time", at_least_0, b.time);
  if (const json* e = member(v, "count")) r.integer32(*e, at + "/count", 0, uint32_max, b.count);
  if (const json* e = member(v, "cycles")) r.integer32(*e, at + "/cycles", 0, uint32_max, b.cycles);
  if (const json* e = member(v, "interval")) r.number(*e, at + "/interval", at_least_0, b.interval);
  if (r.ok() && b.cycles != 1 && !(b.interval > 0.0f))
    return r.fail(at + "/interval",
                  "is " + format(b.interval) + "; it must be > 0 when the burst repeats (cycles 0 or above 1)");
  out = b;
  return r.ok();
}

// {"min": [r,g,b,a], "max": [...]} or [r,g,b,a].
bool color_range(Reader& r, const json& v, const std::string& at, ColorRange& out) {
  if (!r.ok()) return false;
  ColorRange c;
  if (v.is_array()) {
    if (!r.rgba(v, at, c.min)) return false;
    c.max = c.min;
  } else {
    if (!v.is_object()) return r.wrong_type(v, at, "an array [r, g, b, a] or an object {min, max}");
    if (!r.object(v, at, "a colour range", {"min", "max"})) return false;
    const json* min = member(v, "min");
    const json* max = member(v, "max");
    if (!min || !max) return r.fail(at, "a colour range needs both min and max");
    if (!r.rgba(*min, at + "/min", c.min) || !r.rgba(*max, at + "/max", c.max)) return false;
  }
  out = c;
  return true;
}

bool emitter(Reader& r, const json& v, const std::string& at, EmitterDesc& e) {
  if (!r.object(v, at, "emitter",
                {"shape", "rate", "bursts", "start", "duration", "spread", "axis_blend", "speed", "life", "size",
                 "rotation", "spin", "color", "inherit_velocity"}))
    return false;
  if (const json* f = member(v, "shape")) shape(r, *f, at + "/shape", e.shape);
  if (const json* f = member(v, "rate")) r.number(*f, at + "/rate", Range{0.0, 1e6}, e.rate);
  if (const json* f = member(v, "bursts"); f && r.ok()) {
    if (!f->is_array()) return r.wrong_type(*f, at + "/bursts", "an array of bursts");
    if (Status s = r.ctx().charge(std::uint64_t(f->size()) * sizeof(Burst), at + "/bursts"); !s)
      return r.fail_with(s);
    std::vector<Burst> bursts(f->size());
    for (std::size_t i = 0; i < f->size() && r.ok(); ++i)
      burst(r, (*f)[i], at + "/bursts/" + std::to_string(i), bursts[i]);
    if (r.ok()) e.bursts = std::move(bursts);
  }
  if (const json* f = member(v, "start")) r.number(*f, at + "/start", at_least_0, e.start);
  if (const json* f = member(v, "duration")) r.number(*f, at + "/duration", at_least_0, e.duration);
  if (const json* f = member(v, "spread")) r.number(*f, at + "/spread", Range{0.0, pi}, e.spread);
  if (const json* f = member(v, "axis_blend")) r.number(*f, at + "/axis_blend", unit_interval, e.axis_blend);
  if (const json* f = member(v, "speed")) r.range(*f, at + "/speed", any_float, e.speed);
  if (const json* f = member(v, "life"); f && r.ok()) {
    FloatRange life;
    if (r.range(*f, at + "/life", at_least_0, life)) {
      if (!(life.max > 0.0f)) return r.fail(at + "/life", "is " + shown(*f) + "; a particle must live > 0 s");
      e.life = life;
    }
  }
  if (const json* f = member(v, "size")) r.range(*f, at + "/size", at_least_0, e.size);
  if (const json* f = member(v, "rotation")) r.range(*f, at + "/rotation", any_float, e.rotation);
  if (const json* f = member(v, "spin")) r.range(*f, at + "/spin", any_float, e.spin);
  if (const json* f = member(v, "color")) color_range(r, *f, at + "/color", e.color);
  if (const json* f = member(v, "inherit_velocity"))
    r.number(*f, at + "/inherit_velocity", unit_interval, e.inherit_velocity);
  return r.ok();
}

// ---- affectors ----------------------------------------------------------------

// Stops for a gradient: 1..max_gradient_stops objects {at, <value>}, `at` in
// [0, 1] and never below the stop before it.
template <class Stop, class ReadValue>
bool stops(Reader& r, const json& v, const std::string& at, const char* value_key, ReadValue read_value,
           std::vector<Stop>& out) {
  if (!r.ok()) return false;
  if (!v.is_array()) return r.wrong_type(v, at, "an array of stops");
  if (v.empty() || v.size() > max_gradient_stops)
    return r.fail(
        at, "has " + std::to_string(v.size()) + " stops; it must have 1 to " + std::to_string(max_gradient_stops));
  std::vector<Stop> read(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string where = at + "/" + std::to_string(i);
    if (!r.object(v[i], where, "a stop", {"at", value_key})) return false;
    const json* t = member(v[i], "at");
    const json* value = member(v[i], value_key);
    if (!t || !value) return r.fail(where, std::string("a stop needs at and ") + value_key);
    if (!r.number(*t, where + "/at", unit_interval, read[i].at) ||
        !read_value(*value, where + "/" + value_key, read[i]))
      return false;
    if (i > 0 && read[i].at < read[i - 1].at)
      return r.fail(where + "/at",
                    "is " + shown(*t) + "; it must not be below the stop before it (" + format(read[i - 1].at) + ")");
  }
  out = std::move(read);
  return true;
}

bool affector(Reader& r, const json& v, const std::string& at, AffectorDesc& out) {
  if (!r.ok()) return false;
  if (!v.is_object()) return r.wrong_type(v, at, "an object");
  const json* type = member(v, "type");
  if (!type)
    return r.fail(at,
                  "needs a type (gravity, drag, wind, turbulence, attractor, color_over_life, size_over_life, "
                  "rotation, flipbook or plane_collision)");
  enum Kind { gravity, drag, wind, turbulence, attractor, color, size, rotation, flipbook, plane } kind = gravity;
  if (!r.choice(*type, at + "/type",
                {"gravity", "drag", "wind", "turbulence", "attractor", "color_over_life", "size_over_life", "rotation",
                 "flipbook", "plane_collision"},
                kind))
    return false;
  auto field = [&](const char* key) { return member(v, key); };
  switch (kind) {
    case gravity: {
      GravityAffector a;
      if (r.object(v, at, "a gravity affector", {"type", "acceleration"}))
        if (const json* f = field("acceleration")) r.vec3(*f, at + "/acceleration", any_float, a.acceleration);
      out = a;
      break;
    }
    case drag: {
      DragAffector a;
      if (r.object(v, at, "a drag affector", {"type", "coefficient"}))
        if (const json* f = field("coefficient")) r.number(*f, at + "/coefficient", at_least_0, a.coefficient);
      out = a;
      break;
    }
    case wind: {
      WindAffector a;
      if (r.object(v, at, "a wind affector", {"type", "velocity", "coefficient"})) {
        if (const json* f = field("velocity")) r.vec3(*f, at + "/velocity", any_float, a.velocity);
        if (const json* f = field("coefficient")) r.number(*f, at + "/coefficient", at_least_0, a.coefficient);
      }
      out = a;
      break;
    }
    case turbulence: {
      TurbulenceAffector a;
      if (r.object(v, at, "a turbulence affector", {"type", "strength", "frequency", "scroll", "octaves"})) {
        if (const json* f = field("strength")) r.number(*f, at + "/strength", at_least_0, a.strength);
        if (const json* f = field("frequency")) r.number(*f, at + "/frequency", Range{0.0, 1000.0}, a.frequency);
        if (const json* f = field("scroll")) r.number(*f, at + "/scroll", any_float, a.scroll);
        if (const json* f = field("octaves")) r.integer32(*f, at + "/octaves", 1, 4, a.octaves);
      }
      out = a;
      break;
    }
    case attractor: {
      AttractorAffector a;
      if (r.object(v, at, "an attractor affector",
                   {"type", "position", "strength", "radius", "min_distance", "kill_distance"})) {
        if (const json* f = field("position")) r.vec3(*f, at + "/position", any_float, a.position);
        if (const json* f = field("strength")) r.number(*f, at + "/strength", any_float, a.strength);
        if (const json* f = field("radius")) r.number(*f, at + "/radius", at_least_0, a.radius);
        if (const json* f = field("min_distance")) r.number(*f, at + "/min_distance", above_0, a.min_distance);
        if (const json* f = field("kill_distance")) r.number(*f, at + "/kill_distance", at_least_0, a.kill_distance);
      }
      out = a;
      break;
    }
    case color: {
      ColorOverLifeAffector a;
      if (r.object(v, at, "a color_over_life affector", {"type", "stops"})) {
        const json* f = field("stops");
        if (!f) return r.fail(at, "a color_over_life affector needs stops");
        stops(
            r, *f, at + "/stops", "color",
            [&](const json& c, const std::string& where, ColorStop& s) { return r.rgba(c, where, s.color); }, a.stops);
      }
      out = std::move(a);
      break;
    }
    case size: {
      SizeOverLifeAffector a;
      if (r.object(v, at, "a size_over_life affector", {"type", "stops"})) {
        const json* f = field("stops");
        if (!f) return r.fail(at, "a size_over_life affector needs stops");
        stops(
            r, *f, at + "/stops", "scale",
            [&](const json& c, const std::string& where, SizeStop& s) {
              return r.number(c, where, at_least_0, s.scale);
            },
            a.stops);
      }
      out = std::move(a);
      break;
    }
    case rotation: {
      RotationAffector a;
      if (r.object(v, at, "a rotation affector", {"type", "damping"}))
        if (const json* f = field("damping")) r.number(*f, at + "/damping", at_least_0, a.damping);
      out = a;
      break;
    }
    case flipbook: {
      FlipbookAffector a;
      if (r.object(v, at, "a flipbook affector", {"type", "columns", "rows", "frames", "cycles", "fps"})) {
        if (const json* f = field("columns")) r.integer32(*f, at + "/columns", 1, max_atlas_frames, a.columns);
        if (const json* f = field("rows")) r.integer32(*f, at + "/rows", 1, max_atlas_frames, a.rows);
        if (r.ok() && std::uint64_t(a.columns) * a.rows > max_atlas_frames)
          return r.fail(at, "has " + std::to_string(a.columns) + " x " + std::to_string(a.rows) +
                                " frames; columns x rows must be at most " + std::to_string(max_atlas_frames));
        if (const json* f = field("frames"))
          r.integer32(*f, at + "/frames", 0, std::uint64_t(a.columns) * a.rows, a.frames);
        if (const json* f = field("cycles")) r.number(*f, at + "/cycles", at_least_0, a.cycles);
        if (const json* f = field("fps")) r.number(*f, at + "/fps", at_least_0, a.fps);
      }
      out = a;
      break;
    }
    case plane: {
      PlaneCollisionAffector a;
      if (r.object(v, at, "a plane_collision affector",
                   {"type", "normal", "offset", "kill", "restitution", "friction"})) {
        if (const json* f = field("normal"); f && r.vec3(*f, at + "/normal", any_float, a.normal)) {
          const double length = glm::length(glm::dvec3(a.normal));
          if (!(std::fabs(length - 1.0) < 1e-3))
            return r.fail(at + "/normal", "has length " + format(length) + "; it must be a unit vector (within 0.001)");
        }
        if (const json* f = field("offset")) r.number(*f, at + "/offset", any_float, a.offset);
        if (const json* f = field("kill")) r.boolean(*f, at + "/kill", a.kill);
        if (const json* f = field("restitution")) r.number(*f, at + "/restitution", unit_interval, a.restitution);
        if (const json* f = field("friction")) r.number(*f, at + "/friction", unit_interval, a.friction);
      }
      out = a;
      break;
    }
  }
  return r.ok();
}

bool render(Reader& r, const json& v, const std::string& at, ParticleRenderDesc& out) {
  if (!r.object(v, at, "render", {"mode", "blend", "sprite", "texture", "atlas", "stretch"})) return false;
  if (const json* f = member(v, "mode")) r.choice(*f, at + "/mode", {"billboard", "stretched", "points"}, out.mode);
  if (const json* f = member(v, "blend")) r.choice(*f, at + "/blend", {"alpha", "additive"}, out.blend);
  if (const json* f = member(v, "sprite")) r.choice(*f, at + "/sprite", {"soft_dot", "solid"}, out.sprite);
  if (const json* f = member(v, "texture"); f && r.ok()) {
    // glTF texture i is scene texture i (gltf_materials.cpp).
    std::uint64_t index = 0;
    if (r.integer(*f, at + "/texture", 0, uint32_max - 1, index)) {
      const std::size_t textures = r.ctx().model.textures.size();
      if (index >= textures)
        return r.fail(at + "/texture", "texture " + std::to_string(index) + " does not exist (the file has " +
                                           std::to_string(textures) + ")");
      out.texture = std::uint32_t(index);
    }
  }
  if (const json* f = member(v, "atlas"); f && r.ok()) {
    std::uint32_t columns = 1, rows = 1;
    if (r.array(*f, at + "/atlas", 2, "an array [columns, rows]") &&
        r.integer32((*f)[0], at + "/atlas/0", 1, max_atlas_frames, columns) &&
        r.integer32((*f)[1], at + "/atlas/1", 1, max_atlas_frames, rows)) {
      if (std::uint64_t(columns) * rows > max_atlas_frames)
        return r.fail(at + "/atlas", "has " + std::to_string(columns) + " x " + std::to_string(rows) +
                                         " frames; columns x rows must be at most " + std::to_string(max_atlas_frames));
      out.atlas_columns = columns, out.atlas_rows = rows;
    }
  }
  if (const json* f = member(v, "stretch")) r.number(*f, at + "/stretch", at_least_0, out.stretch);
  return r.ok();
}

// ---- the extension object -------------------------------------------------------

bool step(Reader& r, const json& v, const std::string& at, float& out) {
  if (!r.ok()) return false;
  if (!v.is_number()) return r.wrong_type(v, at, "a number (seconds)");
  const double s = v.get<double>();
  if (!std::isfinite(s) || !(s * double(ticks_per_second) >= 0.5) || !(s <= 1.0))
    return r.fail(at, "is " + shown(v) + "; it must be within [1/48000 s, 1 s]");
  const double ticks = s * double(ticks_per_second);
  // As validate_particle_desc: within a thousandth of a millisecond of whole ticks.
  if (!(std::fabs(ticks - std::round(ticks)) < 0.048))
    return r.fail(at, "is " + shown(v) + "; it must be a whole number of ticks of 1/48000 s (1/120 s is 400)");
  out = float(s);
  return true;
}

Result<ParticleSystemDesc> read_desc(Reader& r, const json& v, const std::string& at) {
  ParticleSystemDesc desc;
  if (!r.object(v, at, extension_name,
                {"preset", "capacity", "seed", "step", "integrator", "space", "overflow", "emitter", "affectors",
                 "render", "extensions", "extras"}))
    return r.status().error();
  if (const json* f = member(v, "preset")) {
    if (!f->is_string()) {
      r.wrong_type(*f, at + "/preset", "a string");
      return r.status().error();
    }
    std::optional<ParticleSystemDesc> preset = particle_preset(f->get<std::string>());
    if (!preset) {
      std::string names;
      for (std::string_view n : particle_preset_names()) names += (names.empty() ? "" : ", ") + std::string(n);
      return r.ctx().fail(at + "/preset", shown(*f) + " is not one of " + names);
    }
    desc = std::move(*preset);
  }
  // No label: a pointer to the node's name would dangle in any copy of the Scene.
  desc.label = nullptr;
  if (const json* f = member(v, "capacity")) r.integer32(*f, at + "/capacity", 1, max_particle_capacity, desc.capacity);
  if (const json* f = member(v, "seed")) r.integer(*f, at + "/seed", 0, ~std::uint64_t(0), desc.seed);
  if (const json* f = member(v, "step")) step(r, *f, at + "/step", desc.step);
  if (const json* f = member(v, "integrator")) r.choice(*f, at + "/integrator", {"euler", "verlet"}, desc.integrator);
  if (const json* f = member(v, "space")) r.choice(*f, at + "/space", {"world", "local"}, desc.space);
  if (const json* f = member(v, "overflow")) r.choice(*f, at + "/overflow", {"replace_oldest", "cap"}, desc.overflow);
  if (const json* f = member(v, "emitter")) emitter(r, *f, at + "/emitter", desc.emitter);
  if (const json* f = member(v, "affectors"); f && r.ok()) {
    if (!f->is_array()) {
      r.wrong_type(*f, at + "/affectors", "an array of affectors");
      return r.status().error();
    }
    if (Status s = r.ctx().charge(std::uint64_t(f->size()) * sizeof(AffectorDesc), at + "/affectors"); !s)
      return s.error();
    std::vector<AffectorDesc> affectors(f->size());
    for (std::size_t i = 0; i < f->size() && r.ok(); ++i)
      affector(r, (*f)[i], at + "/affectors/" + std::to_string(i), affectors[i]);
    if (r.ok()) desc.affectors = std::move(affectors);
  }
  if (const json* f = member(v, "render")) render(r, *f, at + "/render", desc.render);
  if (const json* f = member(v, "extensions"); f && r.ok() && !f->is_object())
    r.wrong_type(*f, at + "/extensions", "an object");
  if (!r.ok()) return r.status().error();
  // What the runtime checks beyond the fields one by one (a step of whole
  // ticks in float, the shape's own rules): refused here, at the extension.
  if (Status s = validate_particle_desc(desc); !s) return r.ctx().fail(at, s.message());
  if (Result<Emitter> e = Emitter::create(desc.emitter, nullptr); !e) return r.ctx().fail(at, e.error().message);
  return desc;
}

// Whether the file may name the extension at all: its name in the text (an
// escaped key would hide it there, but not from tinygltf's nodes).
bool mentions_extension(const ImportContext& ctx) {
  const std::string_view text(reinterpret_cast<const char*>(ctx.json_text), ctx.json_size);
  if (text.find(extension_name) != std::string_view::npos) return true;
  for (const tinygltf::Node& n : ctx.model.nodes)
    if (n.extensions.count(extension_name) != 0) return true;
  return false;
}

}  // namespace

Status import_particle_emitters(ImportContext& ctx) {
  if (ctx.json_text == nullptr || !mentions_extension(ctx)) return {};
  json doc;
  try {
    doc = json::parse(ctx.json_text, ctx.json_text + ctx.json_size);
  } catch (const std::bad_alloc&) {
    return make_error(ErrorCode::out_of_memory, ctx.file + ": out of memory while reading " + extension_name);
  } catch (const json::exception& e) {
    return make_error(ErrorCode::bad_format, ctx.file + ": not valid JSON (" + e.what() + ")");
  }
  const auto nodes = doc.find("nodes");
  if (!doc.is_object() || nodes == doc.end() || !nodes->is_array()) return {};
  const std::vector<std::string>& used = ctx.model.extensionsUsed;
  const bool listed = std::find(used.begin(), used.end(), extension_name) != used.end();
  Scene& scene = ctx.out.scene;
  for (std::size_t i = 0; i < nodes->size() && i < scene.nodes.size(); ++i) {
    const json& node = (*nodes)[i];
    if (!node.is_object()) continue;
    const json* extensions = member(node, "extensions");
    if (!extensions || !extensions->is_object()) continue;
    const json* ext = member(*extensions, extension_name);
    if (!ext) continue;
    const std::string at = ptr("nodes", i) + "/extensions/" + extension_name;
    if (!listed) ctx.warn(at, std::string(extension_name) + " is not listed in extensionsUsed");
    Reader reader(ctx);
    Result<ParticleSystemDesc> desc = read_desc(reader, *ext, at);
    if (!desc) return desc.error();
    // The system the desc becomes allocates its whole capacity at creation
    // (SceneParticles, the render front end): charged now, so that a file of
    // many large emitters is refused at load rather than by bad_alloc later.
    ByteTally bytes;
    bytes.add(1, sizeof(ParticleSystemDesc)).add(desc->capacity, particle_bytes);
    if (Status s = ctx.charge(bytes.total(), at, "capacity " + std::to_string(desc->capacity) + " particles"); !s)
      return s;
    scene.nodes[i].particle_emitter = std::uint32_t(scene.particle_emitters.size());
    scene.particle_emitters.push_back(std::move(*desc));
  }
  return {};
}

}  // namespace facet::gltf

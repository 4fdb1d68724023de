// FACET_particle_emitter (docs/PARTICLES.md): a node's particle emitter, read
// into a ParticleSystemDesc (runtime/scene/particle_desc.h). The desc starts
// from the named preset (runtime/particles/presets.h) or from particle_desc.h's
// defaults, and each field the file gives replaces the start's: a shape,
// a range, a colour, the bursts and the affectors whole, the other fields one by
// one. Every key, type, enum string, range and index is checked here with its
// JSON pointer (json_reader.h), each object read from a table of its fields;
// the finished desc must then pass validate_particle_desc and Emitter::create,
// as ParticleSystem::create will ask.
//
// The extension is read from the document's JSON itself, not from tinygltf's
// Value tree: tinygltf 2.7.0 casts every integer to int (4294967297 would be 1),
// drops null members and empty arrays and objects (an "affectors": [] that
// clears a preset's list would vanish) and skips an extension that is not an
// object, none of which could be reported. The text is parsed again only for a
// file that names the extension; the estimate charged for parsing
// (gltf_loader.cpp) holds, since the earlier parses' documents are gone by then.
#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <new>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "runtime/assets/gltf/gltf_import.h"
#include "runtime/assets/gltf/json_reader.h"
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
constexpr std::uint64_t uint32_max = 0xFFFFFFFFu;
constexpr std::uint64_t max_atlas_frames = 65536;  // a particle's frame is 16 bits
// What one particle of capacity costs once its system runs, rounded up: the
// pool's arrays (ParticlePool, about 100 bytes), its billboard's four vertices
// and six indices with the draw-order keys (ParticleGeometry, about 200) and the
// backend's copy of the dynamic mesh.
constexpr std::uint64_t particle_bytes = 512;

// What the extension's readers share: checked JSON reads, and the import they
// read for (its scene's meshes, its textures, its memory budget).
struct ExtensionReader : JsonReader {
  explicit ExtensionReader(const ImportContext& c) : JsonReader(c.file), ctx(c) {}
  const ImportContext& ctx;
};

// A number (min = max) or [min, max], each in `r`, min <= max.
Status read_span(const JsonReader& r, const json& v, const std::string& at, const NumberRange& range, FloatRange& out) {
  FloatRange read;
  if (v.is_number()) {
    if (Status s = r.number(v, at, range, read.min); !s) return s;
    read.max = read.min;
  } else {
    if (Status s = r.array(v, at, 2, "a number or an array [min, max]"); !s) return s;
    if (Status s = r.number(v[0], at + "/0", range, read.min); !s) return s;
    if (Status s = r.number(v[1], at + "/1", range, read.max); !s) return s;
    if (read.min > read.max)
      return r.fail(at, "is [" + shown(v[0]) + ", " + shown(v[1]) + "]; min must not be above max");
  }
  out = read;
  return {};
}

// [r, g, b, a], linear: r, g, b >= 0, a within [0, 1].
Status read_rgba(const JsonReader& r, const json& v, const std::string& at, glm::vec4& out) {
  if (Status s = r.array(v, at, 4, "an array of 4 numbers (linear r, g, b, a)"); !s) return s;
  glm::vec4 read;
  for (int i = 0; i < 4; ++i)
    if (Status s =
            r.number(v[std::size_t(i)], at + "/" + std::to_string(i), i < 3 ? at_least_0 : unit_interval, read[i]);
        !s)
      return s;
  out = read;
  return {};
}

// ---- objects read from a table of their fields ----------------------------------

// One key of an object and the member of T it is read into: a number, a
// [min, max] span, a vector or a whole number within its bounds, a flag, or
// what `custom` reads. Absent keys leave the member as it was.
template <class T>
struct Field {
  const char* key;
  float T::*number = nullptr;
  FloatRange T::*span = nullptr;
  glm::vec3 T::*vector = nullptr;
  std::uint32_t T::*whole = nullptr;
  bool T::*flag = nullptr;
  NumberRange range = any_float;
  std::uint64_t lo = 0, hi = uint32_max;
  Status (*custom)(const ExtensionReader&, const json&, const std::string&, T&) = nullptr;
};

template <class T>
Status read_field(const ExtensionReader& r, const Field<T>& f, const json& v, const std::string& at, T& out) {
  if (f.number) return r.number(v, at, f.range, out.*f.number);
  if (f.span) return read_span(r, v, at, f.range, out.*f.span);
  if (f.vector) return r.vec3(v, at, f.range, out.*f.vector);
  if (f.whole) return r.integer32(v, at, f.lo, f.hi, out.*f.whole);
  if (f.flag) return r.boolean(v, at, out.*f.flag);
  return f.custom(r, v, at, out);
}

// An object of `fields` (and "type" first, for an object chosen by its type):
// unknown keys refused, each present key read in the table's order.
template <class T, std::size_t N>
Status read_fields(const ExtensionReader& r, const json& v, const std::string& at, const char* what,
                   const Field<T> (&fields)[N], bool typed, T& out) {
  std::array<std::string_view, N + 1> keys{"type"};
  for (std::size_t i = 0; i < N; ++i) keys[i + 1] = fields[i].key;
  if (Status s = r.object(v, at, what, std::span<const std::string_view>(keys).subspan(typed ? 0 : 1)); !s) return s;
  for (const Field<T>& f : fields)
    if (const json* e = member(v, f.key))
      if (Status s = read_field(r, f, *e, at + "/" + f.key, out); !s) return s;
  return {};
}

// One of the types of an object chosen by its "type" (a shape, an affector):
// the object's fields, then what holds between them, into a T stored in `Out`.
template <class Out>
struct Variant {
  const char* type;
  const char* what;  // "a box shape"
  Status (*read)(const ExtensionReader&, const json&, const std::string&, const char* what, Out&);
};

template <class T, auto& fields, Status (*finish)(const ExtensionReader&, const std::string&, const T&) = nullptr>
struct Read {
  template <class Out>
  static Status into(const ExtensionReader& r, const json& v, const std::string& at, const char* what, Out& out) {
    T read;
    if (Status s = read_fields(r, v, at, what, fields, true, read); !s) return s;
    if constexpr (finish != nullptr)
      if (Status s = finish(r, at, read); !s) return s;
    out = std::move(read);
    return {};
  }
};

// The object's "type" among `variants` (`types` lists them in the message for
// a missing one), and its fields by that type's table.
template <class Out, std::size_t N>
Status read_variant(const ExtensionReader& r, const json& v, const std::string& at, const Variant<Out> (&variants)[N],
                    const char* types, Out& out) {
  if (!v.is_object()) return r.wrong_type(v, at, "an object");
  const json* type = member(v, "type");
  if (!type) return r.fail(at, std::string("needs a type (") + types + ")");
  std::array<std::string_view, N> names;
  for (std::size_t i = 0; i < N; ++i) names[i] = variants[i].type;
  std::size_t kind = 0;
  if (Status s = r.choice(*type, at + "/type", names, kind); !s) return s;
  return variants[kind].read(r, v, at, variants[kind].what, out);
}

// ---- the emitter's shape --------------------------------------------------------

// POSITION and the triangles of every triangle primitive of scene mesh `m`, in
// the mesh's frame (bind pose, no morph targets), one index list.
Status mesh_shape(const ExtensionReader& r, std::size_t m, const std::string& at, MeshSurfaceShape& out) {
  const SceneMesh& mesh = r.ctx.out.scene.meshes[m];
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
  if (Status s = r.ctx.charge(vertices * sizeof(glm::vec3) + indices * sizeof(std::uint32_t), at); !s) return s;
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
  return {};
}

Status read_mesh_shape(const ExtensionReader& r, const json& v, const std::string& at, const char* what,
                       EmitterShape& out) {
  if (Status s = r.object(v, at, what, {"type", "mesh"}); !s) return s;
  const json* e = member(v, "mesh");
  if (!e) return r.fail(at, "a mesh shape needs a mesh (a glTF mesh index)");
  std::uint64_t index = 0;
  if (Status s = r.integer(*e, at + "/mesh", 0, uint32_max, index); !s) return s;
  const std::size_t meshes = r.ctx.out.scene.meshes.size();
  if (index >= meshes)
    return r.fail(at + "/mesh",
                  "mesh " + std::to_string(index) + " does not exist (the file has " + std::to_string(meshes) + ")");
  MeshSurfaceShape s;
  if (Status st = mesh_shape(r, std::size_t(index), at + "/mesh", s); !st) return st;
  out = std::move(s);
  return {};
}

Status read_point_shape(const ExtensionReader& r, const json& v, const std::string& at, const char* what,
                        EmitterShape& out) {
  if (Status s = r.object(v, at, what, {"type"}); !s) return s;
  out = PointShape{};
  return {};
}

constexpr Field<BoxShape> box_fields[] = {
    {.key = "half_extents", .vector = &BoxShape::half_extents, .range = at_least_0}};
constexpr Field<SphereShape> sphere_fields[] = {{.key = "radius", .number = &SphereShape::radius, .range = at_least_0},
                                                {.key = "surface_only", .flag = &SphereShape::surface_only}};
constexpr Field<ConeShape> cone_fields[] = {{.key = "angle", .number = &ConeShape::angle, .range = {0.0, pi}},
                                            {.key = "radius", .number = &ConeShape::radius, .range = at_least_0}};
constexpr Field<RingShape> ring_fields[] = {{.key = "radius", .number = &RingShape::radius, .range = at_least_0},
                                            {.key = "thickness", .number = &RingShape::thickness, .range = at_least_0}};

constexpr Variant<EmitterShape> shapes[] = {
    {"point", "a point shape", &read_point_shape},
    {"box", "a box shape", &Read<BoxShape, box_fields>::into<EmitterShape>},
    {"sphere", "a sphere shape", &Read<SphereShape, sphere_fields>::into<EmitterShape>},
    {"cone", "a cone shape", &Read<ConeShape, cone_fields>::into<EmitterShape>},
    {"ring", "a ring shape", &Read<RingShape, ring_fields>::into<EmitterShape>},
    {"mesh", "a mesh shape", &read_mesh_shape},
};

Status read_shape(const ExtensionReader& r, const json& v, const std::string& at, EmitterDesc& e) {
  return read_variant(r, v, at, shapes, "point, box, sphere, cone, ring or mesh", e.shape);
}

// ---- the emitter ---------------------------------------------------------------

Status check_burst(const ExtensionReader& r, const std::string& at, const Burst& b) {
  if (b.cycles != 1 && !(b.interval > 0.0f))
    return r.fail(at + "/interval",
                  "is " + format_number(b.interval) + "; it must be > 0 when the burst repeats (cycles 0 or above 1)");
  return {};
}

constexpr Field<Burst> burst_fields[] = {{.key = "time", .number = &Burst::time, .range = at_least_0},
                                         {.key = "count", .whole = &Burst::count},
                                         {.key = "cycles", .whole = &Burst::cycles},
                                         {.key = "interval", .number = &Burst::interval, .range = at_least_0}};

Status read_bursts(const ExtensionReader& r, const json& v, const std::string& at, EmitterDesc& e) {
  if (!v.is_array()) return r.wrong_type(v, at, "an array of bursts");
  if (Status s = r.ctx.charge(std::uint64_t(v.size()) * sizeof(Burst), at); !s) return s;
  std::vector<Burst> bursts(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string where = at + "/" + std::to_string(i);
    if (Status s = read_fields(r, v[i], where, "a burst", burst_fields, false, bursts[i]); !s) return s;
    if (Status s = check_burst(r, where, bursts[i]); !s) return s;
  }
  e.bursts = std::move(bursts);
  return {};
}

Status read_life(const ExtensionReader& r, const json& v, const std::string& at, EmitterDesc& e) {
  FloatRange life;
  if (Status s = read_span(r, v, at, at_least_0, life); !s) return s;
  if (!(life.max > 0.0f)) return r.fail(at, "is " + shown(v) + "; a particle must live > 0 s");
  e.life = life;
  return {};
}

// {"min": [r,g,b,a], "max": [...]} or [r,g,b,a].
Status read_color_range(const ExtensionReader& r, const json& v, const std::string& at, EmitterDesc& e) {
  ColorRange c;
  if (v.is_array()) {
    if (Status s = read_rgba(r, v, at, c.min); !s) return s;
    c.max = c.min;
  } else {
    if (!v.is_object()) return r.wrong_type(v, at, "an array [r, g, b, a] or an object {min, max}");
    if (Status s = r.object(v, at, "a colour range", {"min", "max"}); !s) return s;
    const json* min = member(v, "min");
    const json* max = member(v, "max");
    if (!min || !max) return r.fail(at, "a colour range needs both min and max");
    if (Status s = read_rgba(r, *min, at + "/min", c.min); !s) return s;
    if (Status s = read_rgba(r, *max, at + "/max", c.max); !s) return s;
  }
  e.color = c;
  return {};
}

constexpr Field<EmitterDesc> emitter_fields[] = {
    {.key = "shape", .custom = &read_shape},
    {.key = "rate", .number = &EmitterDesc::rate, .range = {0.0, 1e6}},
    {.key = "bursts", .custom = &read_bursts},
    {.key = "start", .number = &EmitterDesc::start, .range = at_least_0},
    {.key = "duration", .number = &EmitterDesc::duration, .range = at_least_0},
    {.key = "spread", .number = &EmitterDesc::spread, .range = {0.0, pi}},
    {.key = "axis_blend", .number = &EmitterDesc::axis_blend, .range = unit_interval},
    {.key = "speed", .span = &EmitterDesc::speed, .range = any_float},
    {.key = "life", .custom = &read_life},
    {.key = "size", .span = &EmitterDesc::size, .range = at_least_0},
    {.key = "rotation", .span = &EmitterDesc::rotation, .range = any_float},
    {.key = "spin", .span = &EmitterDesc::spin, .range = any_float},
    {.key = "color", .custom = &read_color_range},
    {.key = "inherit_velocity", .number = &EmitterDesc::inherit_velocity, .range = unit_interval},
};

// ---- affectors ----------------------------------------------------------------

// Stops for a gradient: 1..max_gradient_stops objects {at, <value>}, `at` in
// [0, 1] and never below the stop before it.
template <class Stop, class ReadValue>
Status read_stops(const ExtensionReader& r, const json& v, const std::string& at, const char* value_key,
                  ReadValue read_value, std::vector<Stop>& out) {
  if (!v.is_array()) return r.wrong_type(v, at, "an array of stops");
  if (v.empty() || v.size() > max_gradient_stops)
    return r.fail(
        at, "has " + std::to_string(v.size()) + " stops; it must have 1 to " + std::to_string(max_gradient_stops));
  std::vector<Stop> read(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const std::string where = at + "/" + std::to_string(i);
    if (Status s = r.object(v[i], where, "a stop", {"at", value_key}); !s) return s;
    const json* t = member(v[i], "at");
    const json* value = member(v[i], value_key);
    if (!t || !value) return r.fail(where, std::string("a stop needs at and ") + value_key);
    if (Status s = r.number(*t, where + "/at", unit_interval, read[i].at); !s) return s;
    if (Status s = read_value(*value, where + "/" + value_key, read[i]); !s) return s;
    if (i > 0 && read[i].at < read[i - 1].at)
      return r.fail(where + "/at", "is " + shown(*t) + "; it must not be below the stop before it (" +
                                       format_number(read[i - 1].at) + ")");
  }
  out = std::move(read);
  return {};
}

Status read_color_stops(const ExtensionReader& r, const json& v, const std::string& at, ColorOverLifeAffector& a) {
  return read_stops(
      r, v, at, "color",
      [&](const json& c, const std::string& where, ColorStop& s) { return read_rgba(r, c, where, s.color); }, a.stops);
}

Status read_size_stops(const ExtensionReader& r, const json& v, const std::string& at, SizeOverLifeAffector& a) {
  return read_stops(
      r, v, at, "scale",
      [&](const json& c, const std::string& where, SizeStop& s) { return r.number(c, where, at_least_0, s.scale); },
      a.stops);
}

template <class A>
Status needs_stops(const ExtensionReader& r, const std::string& at, const A& a) {
  if (!a.stops.empty()) return {};
  return r.fail(at, std::string("a ") +
                        (std::is_same_v<A, ColorOverLifeAffector> ? "color_over_life" : "size_over_life") +
                        " affector needs stops");
}

Status check_flipbook(const ExtensionReader& r, const std::string& at, const FlipbookAffector& a) {
  if (std::uint64_t(a.columns) * a.rows > max_atlas_frames)
    return r.fail(at, "has " + std::to_string(a.columns) + " x " + std::to_string(a.rows) +
                          " frames; columns x rows must be at most " + std::to_string(max_atlas_frames));
  if (a.frames > std::uint64_t(a.columns) * a.rows)
    return r.fail(at + "/frames", "is " + std::to_string(a.frames) + "; it must be within [0, " +
                                      std::to_string(std::uint64_t(a.columns) * a.rows) + "]");
  return {};
}

Status check_plane(const ExtensionReader& r, const std::string& at, const PlaneCollisionAffector& a) {
  const double length = glm::length(glm::dvec3(a.normal));
  if (!(std::fabs(length - 1.0) < 1e-3))
    return r.fail(at + "/normal", "has length " + format_number(length) + "; it must be a unit vector (within 0.001)");
  return {};
}

constexpr Field<GravityAffector> gravity_fields[] = {{.key = "acceleration", .vector = &GravityAffector::acceleration}};
constexpr Field<DragAffector> drag_fields[] = {
    {.key = "coefficient", .number = &DragAffector::coefficient, .range = at_least_0}};
constexpr Field<WindAffector> wind_fields[] = {
    {.key = "velocity", .vector = &WindAffector::velocity},
    {.key = "coefficient", .number = &WindAffector::coefficient, .range = at_least_0}};
constexpr Field<TurbulenceAffector> turbulence_fields[] = {
    {.key = "strength", .number = &TurbulenceAffector::strength, .range = at_least_0},
    {.key = "frequency", .number = &TurbulenceAffector::frequency, .range = {0.0, 1000.0}},
    {.key = "scroll", .number = &TurbulenceAffector::scroll},
    {.key = "octaves", .whole = &TurbulenceAffector::octaves, .lo = 1, .hi = 4}};
constexpr Field<AttractorAffector> attractor_fields[] = {
    {.key = "position", .vector = &AttractorAffector::position},
    {.key = "strength", .number = &AttractorAffector::strength},
    {.key = "radius", .number = &AttractorAffector::radius, .range = at_least_0},
    {.key = "min_distance", .number = &AttractorAffector::min_distance, .range = above_0},
    {.key = "kill_distance", .number = &AttractorAffector::kill_distance, .range = at_least_0}};
constexpr Field<ColorOverLifeAffector> color_fields[] = {{.key = "stops", .custom = &read_color_stops}};
constexpr Field<SizeOverLifeAffector> size_fields[] = {{.key = "stops", .custom = &read_size_stops}};
constexpr Field<RotationAffector> rotation_fields[] = {
    {.key = "damping", .number = &RotationAffector::damping, .range = at_least_0}};
// frames is bounded by columns x rows, which check_flipbook knows once both are read.
constexpr Field<FlipbookAffector> flipbook_fields[] = {
    {.key = "columns", .whole = &FlipbookAffector::columns, .lo = 1, .hi = max_atlas_frames},
    {.key = "rows", .whole = &FlipbookAffector::rows, .lo = 1, .hi = max_atlas_frames},
    {.key = "frames", .whole = &FlipbookAffector::frames, .lo = 0, .hi = max_atlas_frames},
    {.key = "cycles", .number = &FlipbookAffector::cycles, .range = at_least_0},
    {.key = "fps", .number = &FlipbookAffector::fps, .range = at_least_0}};
constexpr Field<PlaneCollisionAffector> plane_fields[] = {
    {.key = "normal", .vector = &PlaneCollisionAffector::normal},
    {.key = "offset", .number = &PlaneCollisionAffector::offset},
    {.key = "kill", .flag = &PlaneCollisionAffector::kill},
    {.key = "restitution", .number = &PlaneCollisionAffector::restitution, .range = unit_interval},
    {.key = "friction", .number = &PlaneCollisionAffector::friction, .range = unit_interval}};

constexpr Variant<AffectorDesc> affectors[] = {
    {"gravity", "a gravity affector", &Read<GravityAffector, gravity_fields>::into<AffectorDesc>},
    {"drag", "a drag affector", &Read<DragAffector, drag_fields>::into<AffectorDesc>},
    {"wind", "a wind affector", &Read<WindAffector, wind_fields>::into<AffectorDesc>},
    {"turbulence", "a turbulence affector", &Read<TurbulenceAffector, turbulence_fields>::into<AffectorDesc>},
    {"attractor", "an attractor affector", &Read<AttractorAffector, attractor_fields>::into<AffectorDesc>},
    {"color_over_life", "a color_over_life affector",
     &Read<ColorOverLifeAffector, color_fields, &needs_stops<ColorOverLifeAffector>>::into<AffectorDesc>},
    {"size_over_life", "a size_over_life affector",
     &Read<SizeOverLifeAffector, size_fields, &needs_stops<SizeOverLifeAffector>>::into<AffectorDesc>},
    {"rotation", "a rotation affector", &Read<RotationAffector, rotation_fields>::into<AffectorDesc>},
    {"flipbook", "a flipbook affector", &Read<FlipbookAffector, flipbook_fields, &check_flipbook>::into<AffectorDesc>},
    {"plane_collision", "a plane_collision affector",
     &Read<PlaneCollisionAffector, plane_fields, &check_plane>::into<AffectorDesc>},
};

Status read_affectors(const ExtensionReader& r, const json& v, const std::string& at, ParticleSystemDesc& desc) {
  if (!v.is_array()) return r.wrong_type(v, at, "an array of affectors");
  if (Status s = r.ctx.charge(std::uint64_t(v.size()) * sizeof(AffectorDesc), at); !s) return s;
  std::vector<AffectorDesc> read(v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    if (Status s = read_variant(r, v[i], at + "/" + std::to_string(i), affectors,
                                "gravity, drag, wind, turbulence, attractor, color_over_life, size_over_life, "
                                "rotation, flipbook or plane_collision",
                                read[i]);
        !s)
      return s;
  desc.affectors = std::move(read);
  return {};
}

// ---- render ----------------------------------------------------------------------

// A field that names one of `names`, read into the enum `member` (the names in
// the enum's order).
template <class T, auto member, const auto& names>
Status read_choice(const ExtensionReader& r, const json& v, const std::string& at, T& out) {
  return r.choice(v, at, std::span<const std::string_view>(names), out.*member);
}

constexpr std::string_view render_modes[] = {"billboard", "stretched", "points"};
constexpr std::string_view render_blends[] = {"alpha", "additive"};
constexpr std::string_view render_sprites[] = {"soft_dot", "solid"};
constexpr std::string_view integrators[] = {"euler", "verlet"};
constexpr std::string_view spaces[] = {"world", "local"};
constexpr std::string_view overflows[] = {"replace_oldest", "cap"};

Status read_render_texture(const ExtensionReader& r, const json& v, const std::string& at, ParticleRenderDesc& out) {
  // glTF texture i is scene texture i (gltf_materials.cpp).
  std::uint64_t index = 0;
  if (Status s = r.integer(v, at, 0, uint32_max - 1, index); !s) return s;
  const std::size_t textures = r.ctx.model.textures.size();
  if (index >= textures)
    return r.fail(
        at, "texture " + std::to_string(index) + " does not exist (the file has " + std::to_string(textures) + ")");
  out.texture = std::uint32_t(index);
  return {};
}

Status read_atlas(const ExtensionReader& r, const json& v, const std::string& at, ParticleRenderDesc& out) {
  std::uint32_t columns = 1, rows = 1;
  if (Status s = r.array(v, at, 2, "an array [columns, rows]"); !s) return s;
  if (Status s = r.integer32(v[0], at + "/0", 1, max_atlas_frames, columns); !s) return s;
  if (Status s = r.integer32(v[1], at + "/1", 1, max_atlas_frames, rows); !s) return s;
  if (std::uint64_t(columns) * rows > max_atlas_frames)
    return r.fail(at, "has " + std::to_string(columns) + " x " + std::to_string(rows) +
                          " frames; columns x rows must be at most " + std::to_string(max_atlas_frames));
  out.atlas_columns = columns, out.atlas_rows = rows;
  return {};
}

constexpr Field<ParticleRenderDesc> render_fields[] = {
    {.key = "mode", .custom = &read_choice<ParticleRenderDesc, &ParticleRenderDesc::mode, render_modes>},
    {.key = "blend", .custom = &read_choice<ParticleRenderDesc, &ParticleRenderDesc::blend, render_blends>},
    {.key = "sprite", .custom = &read_choice<ParticleRenderDesc, &ParticleRenderDesc::sprite, render_sprites>},
    {.key = "texture", .custom = &read_render_texture},
    {.key = "atlas", .custom = &read_atlas},
    {.key = "stretch", .number = &ParticleRenderDesc::stretch, .range = at_least_0},
};

// ---- the extension object -------------------------------------------------------

Status read_step(const ExtensionReader& r, const json& v, const std::string& at, ParticleSystemDesc& desc) {
  if (!v.is_number()) return r.wrong_type(v, at, "a number (seconds)");
  const double s = v.get<double>();
  if (!std::isfinite(s) || !(s * double(ticks_per_second) >= 0.5) || !(s <= 1.0))
    return r.fail(at, "is " + shown(v) + "; it must be within [1/48000 s, 1 s]");
  const double ticks = s * double(ticks_per_second);
  // As validate_particle_desc: within a thousandth of a millisecond of whole ticks.
  if (!(std::fabs(ticks - std::round(ticks)) < 0.048))
    return r.fail(at, "is " + shown(v) + "; it must be a whole number of ticks of 1/48000 s (1/120 s is 400)");
  desc.step = float(s);
  return {};
}

// The preset the desc starts from, whole (particle_desc.h's defaults without
// one): first in the table, so that every other field replaces the preset's.
Status read_preset(const ExtensionReader& r, const json& v, const std::string& at, ParticleSystemDesc& desc) {
  if (!v.is_string()) return r.wrong_type(v, at, "a string");
  std::optional<ParticleSystemDesc> preset = particle_preset(v.get<std::string>());
  if (!preset) {
    std::string names;
    for (std::string_view n : particle_preset_names()) names += (names.empty() ? "" : ", ") + std::string(n);
    return r.fail(at, shown(v) + " is not one of " + names);
  }
  desc = std::move(*preset);
  // No label: a pointer to the node's name would dangle in any copy of the Scene.
  desc.label = nullptr;
  return {};
}

constexpr Field<ParticleSystemDesc> desc_fields[] = {
    {.key = "preset", .custom = &read_preset},
    {.key = "capacity", .whole = &ParticleSystemDesc::capacity, .lo = 1, .hi = max_particle_capacity},
    {.key = "seed",
     .custom = [](const ExtensionReader& r, const json& v, const std::string& at,
                  ParticleSystemDesc& d) { return r.integer(v, at, 0, ~std::uint64_t(0), d.seed); }},
    {.key = "step", .custom = &read_step},
    {.key = "integrator", .custom = &read_choice<ParticleSystemDesc, &ParticleSystemDesc::integrator, integrators>},
    {.key = "space", .custom = &read_choice<ParticleSystemDesc, &ParticleSystemDesc::space, spaces>},
    {.key = "overflow", .custom = &read_choice<ParticleSystemDesc, &ParticleSystemDesc::overflow, overflows>},
    {.key = "emitter",
     .custom =
         [](const ExtensionReader& r, const json& v, const std::string& at, ParticleSystemDesc& d) {
           return read_fields(r, v, at, "emitter", emitter_fields, false, d.emitter);
         }},
    {.key = "affectors", .custom = &read_affectors},
    {.key = "render",
     .custom = [](const ExtensionReader& r, const json& v, const std::string& at,
                  ParticleSystemDesc& d) { return read_fields(r, v, at, "render", render_fields, false, d.render); }},
    {.key = "extensions",
     .custom = [](const ExtensionReader& r, const json& v, const std::string& at,
                  ParticleSystemDesc&) { return v.is_object() ? Status{} : Status{r.wrong_type(v, at, "an object")}; }},
    {.key = "extras",
     .custom = [](const ExtensionReader&, const json&, const std::string&, ParticleSystemDesc&) { return Status{}; }},
};

Result<ParticleSystemDesc> read_desc(const ExtensionReader& r, const json& v, const std::string& at) {
  ParticleSystemDesc desc;
  if (Status s = read_fields(r, v, at, extension_name, desc_fields, false, desc); !s) return s.error();
  // What the runtime checks beyond the fields one by one (a step of whole
  // ticks in float, the shape's own rules): refused here, at the extension.
  if (Status s = validate_particle_desc(desc); !s) return r.fail(at, s.message());
  if (Result<Emitter> e = Emitter::create(desc.emitter, nullptr); !e) return r.fail(at, e.error().message);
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
    const ExtensionReader reader(ctx);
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

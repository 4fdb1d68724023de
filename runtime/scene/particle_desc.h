// A particle system described as plain data (book 6.7, 9.5.1): where particles
// are born (the emitter's shape, rate and bursts), what they start with (the
// initial distributions), what acts on them while they live (affectors, applied
// in list order every step, Irrlicht's split), how they are integrated and how
// they are drawn. The glTF extension FACET_particle_emitter (docs/PARTICLES.md)
// and the presets (runtime/particles/presets.h) fill it; ParticleSystem
// (runtime/particles/particle_system.h) runs it. It is scene data
// (Scene::particle_emitters), so it lives with the scene model, below the
// particle code that runs it.
//
// Units: metres, seconds, radians; colours linear rgba. Times in the desc are
// seconds and become integer ticks (runtime/scene/animation_clip.h) once, at create().
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <variant>
#include <vector>

namespace facet {

// ---- emitter shapes ---------------------------------------------------------
// Each shape gives a birth position and an outward direction in the emitter's
// local space; the emitter's axis is local +Y.

struct PointShape {};

struct BoxShape {
  glm::vec3 half_extents = {0.5f, 0.5f, 0.5f};  // uniform inside the box; direction +Y
};

struct SphereShape {
  float radius = 0.5f;
  bool surface_only = false;  // on the surface, else uniform in the volume; direction radial
};

// A cone whose apex is at the origin, opening up +Y by `angle` (0: a straight
// jet). Particles are born on the disc of `radius` at the base (0: at the apex)
// and leave along a direction within the cone. angle pi/2 with a radius is a disc
// emitting over the hemisphere.
struct ConeShape {
  float angle = 0.4f;
  float radius = 0.0f;
};

// A circle of `radius` in the XZ plane, born within `thickness` of it; the
// direction is radial, outwards in the plane.
struct RingShape {
  float radius = 0.5f;
  float thickness = 0.0f;
};

// The surface of a triangle mesh, area-weighted: a triangle is picked with
// probability proportional to its area, then a uniform point on it; the
// direction is the triangle's normal (counter-clockwise front).
struct MeshSurfaceShape {
  std::vector<glm::vec3> positions;
  std::vector<std::uint32_t> indices;  // a triangle list; empty: positions are the list
};

using EmitterShape = std::variant<PointShape, BoxShape, SphereShape, ConeShape, RingShape, MeshSurfaceShape>;

// ---- initial values ---------------------------------------------------------

// Uniform in [min, max] (min == max: always that value).
struct FloatRange {
  float min = 0.0f, max = 0.0f;
};

// Uniform between two colours (the same t for every channel), linear rgba.
struct ColorRange {
  glm::vec4 min = {1, 1, 1, 1}, max = {1, 1, 1, 1};
};

struct Burst {
  float time = 0.0f;         // seconds after the system starts
  std::uint32_t count = 0;   // particles emitted at once
  std::uint32_t cycles = 1;  // times it fires; 0: forever
  float interval = 1.0f;     // seconds between cycles
};

struct EmitterDesc {
  EmitterShape shape = PointShape{};
  float rate = 0.0f;  // particles a second, continuous
  std::vector<Burst> bursts;
  float start = 0.0f;     // seconds: the continuous rate runs from start ...
  float duration = 0.0f;  // ... for duration seconds; 0: forever
  // Direction: the shape's direction turned towards the emitter axis (+Y) by
  // `axis_blend` in [0, 1] (1: the axis), then bent by up to `spread` radians
  // (uniform over the spherical cap around it).
  float spread = 0.0f;
  float axis_blend = 0.0f;
  FloatRange speed = {1.0f, 1.0f};     // m/s along the direction
  FloatRange life = {1.0f, 1.0f};      // seconds
  FloatRange size = {0.1f, 0.1f};      // m, the billboard's half width
  FloatRange rotation = {0.0f, 0.0f};  // radians, the billboard's initial turn
  FloatRange spin = {0.0f, 0.0f};      // radians a second
  ColorRange color;
  // The emitter's own velocity (m/s) times this is added to each particle's:
  // sparks thrown from a moving object keep some of its motion.
  float inherit_velocity = 0.0f;
};

// ---- affectors (applied in list order each step) -----------------------------

struct GravityAffector {
  glm::vec3 acceleration = {0.0f, -9.81f, 0.0f};  // m/s^2
};

// Linear drag in still air: dv/dt = -k v (a WindAffector drags towards moving air).
struct DragAffector {
  float coefficient = 0.5f;  // 1/s
};

// Air moving at `velocity`: particles are pulled towards it at rate k,
// dv/dt = k (velocity - v).
struct WindAffector {
  glm::vec3 velocity = {1.0f, 0.0f, 0.0f};
  float coefficient = 1.0f;  // 1/s
};

// A Perlin noise force field (runtime/math/noise.h, book 4.7),
// drifting over time: an acceleration of up to `strength` m/s^2 per axis.
struct TurbulenceAffector {
  float strength = 1.0f;
  float frequency = 1.0f;     // noise cells per metre
  float scroll = 0.5f;        // noise cells per second the field drifts by
  std::uint32_t octaves = 1;  // 1..4
};

// Pulls (strength > 0) or pushes (< 0) particles toward a point, with an
// acceleration of strength / max(d, min_distance)^2 (d the distance), none
// beyond `radius` (0: everywhere). kill_distance > 0 kills a particle that
// comes that close (a sink).
struct AttractorAffector {
  glm::vec3 position = {0, 0, 0};
  float strength = 1.0f;
  float radius = 0.0f;
  float min_distance = 0.1f;
  float kill_distance = 0.0f;
};

// A colour gradient over normalized age (0 at birth, 1 at death); stops in
// increasing `at`, each a linear rgba that multiplies the particle's initial
// colour. Before the first stop and after the last the end stops hold.
struct ColorStop {
  float at = 0.0f;
  glm::vec4 color = {1, 1, 1, 1};
};
constexpr std::uint32_t max_gradient_stops = 8;
struct ColorOverLifeAffector {
  std::vector<ColorStop> stops;  // 1..max_gradient_stops
};

// Size multiplied by a curve over normalized age, piecewise linear.
struct SizeStop {
  float at = 0.0f;
  float scale = 1.0f;
};
struct SizeOverLifeAffector {
  std::vector<SizeStop> stops;  // 1..max_gradient_stops
};

// Spin slowed (or sped up) exponentially: d(spin)/dt = -damping * spin.
struct RotationAffector {
  float damping = 0.0f;  // 1/s
};

// Flipbook: the texture is an atlas of columns x rows frames, left to right
// then top to bottom; a particle shows frame floor(age_fraction * frames *
// cycles) mod frames, or (fps > 0) floor(age * fps) mod frames.
struct FlipbookAffector {
  std::uint32_t columns = 1, rows = 1;
  std::uint32_t frames = 0;  // 0: columns * rows
  float cycles = 1.0f;       // over a lifetime
  float fps = 0.0f;
};

// The plane dot(n, p) = offset, n the unit normal (the side particles live on).
// A particle crossing it is killed, or bounced: its normal velocity reversed and
// scaled by restitution, its tangential velocity scaled by (1 - friction).
struct PlaneCollisionAffector {
  glm::vec3 normal = {0, 1, 0};
  float offset = 0.0f;
  bool kill = false;
  float restitution = 0.5f;  // 0..1
  float friction = 0.0f;     // 0..1
};

using AffectorDesc = std::variant<GravityAffector, DragAffector, WindAffector, TurbulenceAffector, AttractorAffector,
                                  ColorOverLifeAffector, SizeOverLifeAffector, RotationAffector, FlipbookAffector,
                                  PlaneCollisionAffector>;

// ---- the system ----------------------------------------------------------------

// Semi-implicit Euler (v += a dt; p += v dt), or velocity Verlet
// (p += v dt + a dt^2 / 2; v += a dt; book 6.6's Verlet in its velocity form),
// exact for constant acceleration. The step's acceleration is the force
// affectors' sum at its start.
enum class Integrator : std::uint8_t { euler = 0, verlet };

// world: particles are born at the emitter's world transform and then move in
// world space, leaving a moving emitter behind (smoke trails). local: they live
// in the emitter's frame and move with it (a flame on a carried torch);
// affectors' vectors are then in that frame too.
enum class ParticleSpace : std::uint8_t { world = 0, local };

// When an emission finds the pool full.
enum class PoolOverflow : std::uint8_t {
  replace_oldest = 0,  // the oldest living particles make room
  cap,                 // the new particles are not born (counted in stats)
};

enum class ParticleBlend : std::uint8_t { alpha = 0, additive };

enum class ParticleRenderMode : std::uint8_t {
  billboard = 0,  // camera-facing quads (book 7.5), turned by each particle's rotation
  stretched,      // quads stretched along the on-screen velocity (sparks, rain)
  points,         // one pixel each
};

// Which image a quad shows: the scene texture `texture`, or a built-in sprite.
enum class ParticleSprite : std::uint8_t {
  soft_dot = 0,  // a round dot fading out to its edge (white, alpha falling off)
  solid,         // the whole quad, untextured
};

struct ParticleRenderDesc {
  ParticleRenderMode mode = ParticleRenderMode::billboard;
  ParticleBlend blend = ParticleBlend::alpha;
  ParticleSprite sprite = ParticleSprite::soft_dot;
  std::uint32_t texture = 0xFFFFFFFFu;              // a scene texture (scene.h), over `sprite`; none: the sprite
  std::uint32_t atlas_columns = 1, atlas_rows = 1;  // the texture's frames (FlipbookAffector)
  float stretch = 0.1f;                             // stretched: the quad's extra length is stretch * speed (seconds)
};

constexpr std::uint32_t max_particle_capacity = 65536;

struct ParticleSystemDesc {
  const char* label = nullptr;   // named in errors; the glTF node's name
  std::uint32_t capacity = 256;  // 1..max_particle_capacity, allocated at create()
  std::uint64_t seed = 1;
  float step = 1.0f / 120.0f;  // seconds a fixed step; whole ticks (animation_clip.h), at least 1
  Integrator integrator = Integrator::euler;
  ParticleSpace space = ParticleSpace::world;
  PoolOverflow overflow = PoolOverflow::replace_oldest;
  EmitterDesc emitter;
  std::vector<AffectorDesc> affectors;
  ParticleRenderDesc render;
};

}  // namespace facet

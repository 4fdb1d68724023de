// facet-particle-bench: the CPU cost of particles (runtime/particles/), in
// whichever build this is (float or Q16.16): one fixed step (1/120 s) of a
// system of capacity 1,000 kept full, and building its billboard quads for a
// camera (particle_geometry.h). Google Benchmark; one iteration is one step (or
// one build) of the 1,000 particles.
//
// The step cases run a steady pool: one particle born a step (120/s) with a
// 10 s life, overflow replace_oldest, so after the prefill (1,200 steps) the
// pool holds exactly 1,000 and each step replaces its oldest particle (the
// pool's order-keeping compaction, which a fountain's deaths cost as well).
//   step/gravity            Euler, gravity
//   step/busy               Euler, gravity + drag + turbulence (2 octaves) +
//                           plane collision (bounce) + colour and size over life
//   step/verlet_collision   Verlet, gravity + plane collision (bounce)
//   step/gravity_static     Euler, gravity, the pool filled by one burst of 1,000
//                           and nothing born or dying: the update alone (its
//                           difference to step/gravity is the birth and the shift)
//   geometry/alpha          billboards of the busy system, alpha-blended: the
//                           back-to-front radix sort, then the quads
//   geometry/additive       the same, additive: no sort
//
//   facet-particle-bench [Google Benchmark flags]
//   facet-particle-bench --loop CASE N   (the prefill, then exactly N steps or
//       builds of one case, for callgrind's instruction counts:
//       scripts/bench-particles.sh)
//
// Counters: particles (living, per iteration) and per_particle (time per
// particle); items/s is particles a second (particle-steps or quads).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <glm/gtc/matrix_transform.hpp>
#include <string_view>

#include "runtime/particles/particle_geometry.h"
#include "runtime/particles/particle_system.h"

namespace {

using namespace facet;

constexpr std::uint32_t capacity = 1000;
constexpr std::uint32_t prefill_steps = 1200;  // full at step 1,000, then 200 steps of replacement

enum class Kind { gravity, busy, verlet_collision, gravity_static };

PlaneCollisionAffector ground() {
  PlaneCollisionAffector p;
  p.restitution = 0.5f;
  p.friction = 0.1f;
  return p;
}

ParticleSystemDesc make_desc(Kind kind) {
  ParticleSystemDesc d;
  d.label = "bench";
  d.capacity = capacity;
  d.seed = 42;
  d.overflow = PoolOverflow::replace_oldest;
  d.emitter.shape = ConeShape{0.5f, 0.2f};
  d.emitter.speed = {3.0f, 6.0f};
  d.emitter.life = {10.0f, 10.0f};  // longer than the 1,000 steps a particle lives before it is replaced
  d.emitter.size = {0.05f, 0.1f};
  d.emitter.rotation = {0.0f, 6.2831853f};
  d.emitter.spin = {-2.0f, 2.0f};
  d.emitter.color = {{1.0f, 0.5f, 0.2f, 1.0f}, {1.0f, 1.0f, 0.6f, 1.0f}};
  if (kind == Kind::gravity_static) {
    d.emitter.bursts = {Burst{0.0f, capacity, 1, 1.0f}};
    d.emitter.life = {1.0e4f, 1.0e4f};
  } else {
    d.emitter.rate = 120.0f;  // one a step
  }
  switch (kind) {
    case Kind::gravity:
    case Kind::gravity_static: d.affectors = {GravityAffector{}}; break;
    case Kind::busy:
      d.affectors = {
          GravityAffector{},
          DragAffector{0.3f},
          TurbulenceAffector{2.0f, 1.5f, 0.5f, 2},
          ground(),
          ColorOverLifeAffector{{{0.0f, {1, 1, 1, 1}}, {0.5f, {1, 0.8f, 0.6f, 1}}, {1.0f, {0.2f, 0.2f, 0.2f, 0}}}},
          SizeOverLifeAffector{{{0.0f, 0.5f}, {0.3f, 1.0f}, {1.0f, 2.0f}}}};
      break;
    case Kind::verlet_collision:
      d.integrator = Integrator::verlet;
      d.affectors = {GravityAffector{}, ground()};
      break;
  }
  return d;
}

ParticleSystem prefilled(const ParticleSystemDesc& desc) {
  Result<ParticleSystem> made = ParticleSystem::create(desc);
  if (!made) {
    std::fprintf(stderr, "facet-particle-bench: %s\n", made.error().message.c_str());
    std::exit(1);
  }
  ParticleSystem system = std::move(*made);
  const glm::mat4 world(1.0f);
  for (std::uint32_t i = 0; i < prefill_steps; ++i) system.step(world);
  if (system.pool().count != capacity) {
    std::fprintf(stderr, "facet-particle-bench: prefill left %u particles, not %u\n", system.pool().count, capacity);
    std::exit(1);
  }
  return system;
}

glm::mat4 camera_view() { return glm::lookAt(glm::vec3(2, 3, 12), glm::vec3(0, 1, 0), glm::vec3(0, 1, 0)); }

void set_counters(benchmark::State& state, std::uint32_t living) {
  state.counters["particles"] = living;
  state.counters["per_particle"] =
      benchmark::Counter(living, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetItemsProcessed(std::int64_t(state.iterations()) * living);
}

void step_case(benchmark::State& state, Kind kind) {
  const ParticleSystem start = prefilled(make_desc(kind));
  ParticleSystem system = start;
  const glm::mat4 world(1.0f);
  std::uint32_t since_restart = 0;
  for (auto _ : state) {
    // The static pool falls forever: back to the prefilled state now and then,
    // before Q16.16 positions could run out of range (about 80 s of falling).
    if (kind == Kind::gravity_static && ++since_restart == 4096) {
      state.PauseTiming();
      system = start;
      since_restart = 0;
      state.ResumeTiming();
    }
    system.step(world);
    benchmark::DoNotOptimize(system.pool().position.data());
    benchmark::ClobberMemory();
  }
  set_counters(state, system.pool().count);
}

ParticleSystemDesc geometry_desc(ParticleBlend blend) {
  ParticleSystemDesc d = make_desc(Kind::busy);
  d.render.blend = blend;
  return d;
}

void geometry_case(benchmark::State& state, ParticleBlend blend) {
  const ParticleSystem system = prefilled(geometry_desc(blend));
  ParticleGeometry geometry;
  geometry.allocate(capacity, ParticleRenderMode::billboard);
  const glm::mat4 view = camera_view();
  for (auto _ : state) {
    benchmark::DoNotOptimize(geometry.build(system, view));
    benchmark::DoNotOptimize(geometry.positions());
    benchmark::ClobberMemory();
  }
  set_counters(state, system.pool().count);
}

struct LoopCase {
  const char* name;
  bool geometry;
  Kind kind;
  ParticleBlend blend;
};
constexpr LoopCase loop_cases[] = {
    {"step/gravity", false, Kind::gravity, ParticleBlend::alpha},
    {"step/busy", false, Kind::busy, ParticleBlend::alpha},
    {"step/verlet_collision", false, Kind::verlet_collision, ParticleBlend::alpha},
    {"step/gravity_static", false, Kind::gravity_static, ParticleBlend::alpha},
    {"geometry/alpha", true, Kind::busy, ParticleBlend::alpha},
    {"geometry/additive", true, Kind::busy, ParticleBlend::additive},
};

// --loop CASE N: the prefill, then N steps (or builds) of one case, nothing else.
int run_loop(const char* name, long count) {
  for (const LoopCase& c : loop_cases) {
    if (std::string_view(c.name) != name) continue;
    double sum = 0;
    if (c.geometry) {
      const ParticleSystem system = prefilled(geometry_desc(c.blend));
      ParticleGeometry geometry;
      geometry.allocate(capacity, ParticleRenderMode::billboard);
      const glm::mat4 view = camera_view();
      for (long i = 0; i < count; ++i) sum += geometry.build(system, view) + geometry.positions()[0];
    } else {
      ParticleSystem system = prefilled(make_desc(c.kind));
      const glm::mat4 world(1.0f);
      for (long i = 0; i < count; ++i) {
        system.step(world);
        sum += to_float(system.pool().position[0].y);
      }
    }
    std::printf("%s %ld iterations of %u particles (checksum %g)\n", name, count, capacity, sum);
    return 0;
  }
  std::fprintf(stderr, "facet-particle-bench: no case '%s' (cases:", name);
  for (const LoopCase& c : loop_cases) std::fprintf(stderr, " %s", c.name);
  std::fprintf(stderr, ")\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string_view(argv[1]) == "--loop") return run_loop(argv[2], std::atol(argv[3]));
  for (const LoopCase& c : loop_cases) {
    if (c.geometry) {
      benchmark::RegisterBenchmark(c.name, geometry_case, c.blend);
    } else {
      benchmark::RegisterBenchmark(c.name, step_case, c.kind);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

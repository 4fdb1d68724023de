// facet-animation-bench: the cost of sampling one animation channel, by
// interpolation and property, and of the player's blend of a clip of many
// channels into a scene. Google Benchmark; one iteration is one sample (or one
// apply). Keys are 30 a second over 10 s, times stepped forwards by 1/60 s as a
// player samples them, so the key search takes its O(1) path.
//
//   build/release/bench/facet-animation-bench
//   build/release/bench/facet-animation-bench --loop CASE N   (exactly N samples of one case, for
//       callgrind's instruction counts: scripts/bench-animation.sh)
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string_view>
#include <vector>

#include "runtime/animation/animation_player.h"
#include "runtime/animation/clip_builder.h"
#include "runtime/animation/sampling.h"
#include "runtime/scene/hierarchy.h"

namespace {

using namespace facet;

constexpr int keys = 300;  // 30 a second for 10 s

AnimationSampler make_sampler(AnimationPath path, Interpolation interpolation) {
  AnimationSampler s;
  s.interpolation = interpolation;
  s.components = path == AnimationPath::rotation ? 4 : 3;
  const std::uint32_t groups = interpolation == Interpolation::cubic_spline ? 3 : 1;
  for (int k = 0; k < keys; ++k) {
    s.times.push_back(ticks_from_seconds(k / 30.0));
    for (std::uint32_t g = 0; g < groups; ++g) {
      if (path == AnimationPath::rotation) {
        const float a = 0.1f * float(k);
        const float len = std::sqrt(1.0f + a * a);
        s.values.insert(s.values.end(), {0.0f, a / len, 0.0f, 1.0f / len});
      } else {
        s.values.insert(s.values.end(), {float(k), float(k % 7), -float(k)});
      }
    }
  }
  return s;
}

// Samples one channel `count` times, stepping time forwards by 1/60 s.
struct ChannelLoop {
  AnimationPath path;
  AnimationSampler sampler;
  std::uint32_t cursor = 0;
  Ticks t = 0;

  ChannelLoop(AnimationPath p, Interpolation i) : path(p), sampler(make_sampler(p, i)) {}
  void step(float* out) {
    sample(sampler, path, t, out, &cursor);
    const Ticks dt = ticks_per_second / 60;
    t = t + dt > sampler.times.back() ? 0 : t + dt;
  }
};

void sample_channel(benchmark::State& state, AnimationPath path, Interpolation interpolation) {
  ChannelLoop loop(path, interpolation);
  float out[4];
  for (auto _ : state) {
    loop.step(out);
    benchmark::DoNotOptimize(out);
  }
  state.SetItemsProcessed(state.iterations());
}

struct LoopCase {
  const char* name;
  AnimationPath path;
  Interpolation interpolation;
};
constexpr LoopCase loop_cases[] = {
    {"translation_step", AnimationPath::translation, Interpolation::step},
    {"translation_linear", AnimationPath::translation, Interpolation::linear},
    {"translation_cubic", AnimationPath::translation, Interpolation::cubic_spline},
    {"rotation_linear_slerp", AnimationPath::rotation, Interpolation::linear},
    {"rotation_cubic", AnimationPath::rotation, Interpolation::cubic_spline},
};

// --loop CASE N: N samples of one case, nothing else.
int run_loop(const char* name, long count) {
  for (const LoopCase& c : loop_cases) {
    if (std::string_view(c.name) != name) continue;
    ChannelLoop loop(c.path, c.interpolation);
    float out[4] = {};
    float sum = 0;
    for (long i = 0; i < count; ++i) {
      loop.step(out);
      sum += out[0];
    }
    std::printf("%s %ld samples (checksum %g)\n", name, count, double(sum));
    return 0;
  }
  std::fprintf(stderr, "facet-animation-bench: no case '%s'\n", name);
  return 2;
}

BENCHMARK_CAPTURE(sample_channel, translation_step, AnimationPath::translation, Interpolation::step);
BENCHMARK_CAPTURE(sample_channel, translation_linear, AnimationPath::translation, Interpolation::linear);
BENCHMARK_CAPTURE(sample_channel, translation_cubic, AnimationPath::translation, Interpolation::cubic_spline);
BENCHMARK_CAPTURE(sample_channel, rotation_linear_slerp, AnimationPath::rotation, Interpolation::linear);
BENCHMARK_CAPTURE(sample_channel, rotation_cubic, AnimationPath::rotation, Interpolation::cubic_spline);

// A skeleton of `joints` nodes, each with a translation and a rotation channel:
// one player layer blending the clip into the scene (2 x joints channels).
void player_apply(benchmark::State& state) {
  const auto joints = std::uint32_t(state.range(0));
  Scene scene;
  scene.nodes.resize(joints);
  std::vector<std::uint32_t> roots;
  for (std::uint32_t j = 0; j < joints; ++j) roots.push_back(j);
  scene.scenes.push_back({"main", roots});
  (void)link_node_hierarchy(scene);
  AnimationClip clip;
  for (std::uint32_t j = 0; j < joints; ++j) {
    clip.samplers.push_back(make_sampler(AnimationPath::translation, Interpolation::linear));
    clip.channels.push_back({j, AnimationPath::translation, 2 * j});
    clip.samplers.push_back(make_sampler(AnimationPath::rotation, Interpolation::linear));
    clip.channels.push_back({j, AnimationPath::rotation, 2 * j + 1});
  }
  clip.duration = clip.samplers[0].times.back();
  scene.animations.push_back(std::move(clip));
  AnimationPlayer player = *AnimationPlayer::create(scene);
  (void)player.play({.clip = 0});
  for (auto _ : state) {
    player.advance(ticks_per_second / 60);
    player.apply(scene);
    benchmark::DoNotOptimize(scene.nodes[0].rotation);
  }
  state.SetItemsProcessed(state.iterations() * 2 * joints);  // channels
}

BENCHMARK(player_apply)->Arg(20)->Arg(200);

}  // namespace

int main(int argc, char** argv) {
  if (argc == 4 && std::string_view(argv[1]) == "--loop") return run_loop(argv[2], std::atol(argv[3]));
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

// facet-skinning-bench: the software backend's CPU deformation per vertex
// (backends/soft/deform.h), in whichever build this is (float or Q16.16):
// linear-blend skinning with 4 or 1 non-zero influences on 32 joints of
// rotation and translation, morphing by 2 targets of positions and normals,
// and both, at 1,000 and 10,000 vertices with normals. One iteration is what a
// draw does: prepare_deformation (the joints converted to real) and
// deform_vertices over every vertex.
//
//   facet-skinning-bench [--iterations=N] [Google Benchmark flags]
//
// --iterations=N runs exactly N iterations of each case instead of timing it,
// so that callgrind's instruction counts of two runs differ by a known number
// of deformations (scripts/bench-skinning.sh).
#include <benchmark/benchmark.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <glm/gtc/matrix_transform.hpp>
#include <string>
#include <vector>

#include "backends/soft/deform.h"
#include "backends/soft/soft_mesh.h"
#include "runtime/core/random.h"
#include "runtime/math/transform.h"

namespace {

using facet::Random;

constexpr std::uint32_t joint_count = 32;

float uniform(Random& r, float lo, float hi) { return lo + (hi - lo) * r.next_float01(); }

// A mesh of `vertices` points within +-10 with unit-ish normals, skinned with
// `influences` non-zero weights (the rest 0) and/or morphed by 2 targets.
struct Case {
  std::uint32_t vertices = 1000;
  int influences = 4;  // 0: not skinned
  bool morphed = false;
};

struct Fixture {
  std::vector<float> positions, normals, weights, displaced[2], displaced_normals[2];
  std::vector<std::uint16_t> joints;
  facet::MorphTargetDesc targets[2];
  glm::mat4 matrices[joint_count];
  float morph_weights[2] = {0.6f, 0.3f};
  facet::soft::SoftMesh mesh;

  explicit Fixture(const Case& c) {
    Random r(c.vertices + std::uint64_t(c.influences));
    for (std::uint32_t v = 0; v < c.vertices; ++v) {
      for (int k = 0; k < 3; ++k) {
        positions.push_back(uniform(r, -10, 10));
        normals.push_back(uniform(r, -1, 1));
        for (int t = 0; t < 2; ++t)
          displaced[t].push_back(uniform(r, -1, 1)), displaced_normals[t].push_back(uniform(r, -0.2f, 0.2f));
      }
      for (int i = 0; i < 4; ++i) {
        joints.push_back(std::uint16_t(r.next_below(joint_count)));
        weights.push_back(i < c.influences ? 1.0f / float(c.influences) : 0.0f);
      }
    }
    for (glm::mat4& m : matrices)
      m = glm::translate(glm::mat4(1.0f), glm::vec3(uniform(r, -5, 5), uniform(r, -5, 5), uniform(r, -5, 5))) *
          facet::math::rotate(uniform(r, -3, 3), glm::vec3(uniform(r, 0.1f, 1), uniform(r, -1, 1), uniform(r, -1, 1)));
    for (int t = 0; t < 2; ++t) targets[t] = {displaced[t].data(), displaced_normals[t].data()};
    facet::MeshDesc d;
    d.positions = positions.data();
    d.normals = normals.data();
    d.vertex_count = c.vertices;
    d.topology = facet::PrimitiveTopology::points;
    if (c.influences) d.joints = joints.data(), d.weights = weights.data(), d.joint_count = joint_count;
    if (c.morphed) d.morph_targets = targets, d.morph_target_count = 2;
    mesh = *facet::soft::make_soft_mesh(d);
  }
};

void deform(benchmark::State& state, Case c) {
  const Fixture f(c);
  facet::DrawDesc draw;
  draw.joint_matrices = c.influences ? f.matrices : nullptr;
  draw.morph_weights = c.morphed ? f.morph_weights : nullptr;
  draw.morph_weight_count = c.morphed ? 2 : 0;
  std::vector<facet::soft::JointMatrix> joints(joint_count);
  std::vector<facet::rvec3> positions(c.vertices), normals(c.vertices);
  for (auto _ : state) {
    const facet::soft::DrawDeformation d = facet::soft::prepare_deformation(f.mesh, draw, joints.data());
    facet::soft::deform_vertices(f.mesh, d, positions.data(), normals.data());
    benchmark::DoNotOptimize(positions.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(std::int64_t(state.iterations()) * c.vertices);  // items/s: vertices a second
}

// Takes --iterations=N out of argv (0: none given).
std::int64_t take_iterations(int& argc, char** argv) {
  std::int64_t n = 0;
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--iterations=", 13) == 0) {
      n = std::strtoll(argv[i] + 13, nullptr, 10);
    } else {
      argv[out++] = argv[i];
    }
  }
  argc = out;
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  const std::int64_t iterations = take_iterations(argc, argv);
  for (const std::uint32_t vertices : {1000u, 10000u}) {
    const std::string n = std::to_string(vertices);
    struct Named {
      const char* name;
      Case c;
    };
    for (const Named& k : {Named{"skin/4", {vertices, 4, false}}, Named{"skin/1", {vertices, 1, false}},
                           Named{"morph/2", {vertices, 0, true}}, Named{"skin_morph/4/2", {vertices, 4, true}}}) {
      benchmark::internal::Benchmark* b =
          benchmark::RegisterBenchmark((std::string(k.name) + "/" + n).c_str(), deform, k.c);
      if (iterations > 0) b->Iterations(iterations);
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

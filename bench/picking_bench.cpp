// facet-picking-bench: picks a second on DamagedHelmet (the glTF corpus,
// tests/support/test_paths.h: FACET_GLTF_CORPUS or ../shared/gltf beside the
// checkout), through each primitive's bounding-volume hierarchy and through
// every triangle, and the cost of building the PickScene. One iteration is one
// pick of a pixel of a 320x240 view from the framing camera; the pixels step
// through a 16x12 grid over the middle half of the image (each way), where the
// model is, so that most picks hit and some miss. The same on a UV sphere of
// 99,904 triangles, the size the hierarchy is meant for. docs/PICKING.md has
// the figures.
//
//   build/release/bench/facet-picking-bench
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string>

#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/assets/primitives.h"
#include "runtime/picking/pick_scene.h"
#include "runtime/scene/hierarchy.h"
#include "runtime/scene/scene_query.h"
#include "tests/support/test_paths.h"

namespace {

using namespace facet;

constexpr std::uint32_t width = 320, height = 240;

struct Helmet {
  Scene scene;
  CameraDesc camera;
};

// Loaded once; the program stops with a message when the corpus is not there.
const Helmet& helmet() {
  static const Helmet loaded = [] {
    const std::string path = test::gltf_corpus_dir() + "/sample-assets/DamagedHelmet/glTF-Binary/DamagedHelmet.glb";
    Result<LoadedScene> file = load_gltf(path);
    if (!file) {
      std::fprintf(stderr, "facet-picking-bench: %s: %s\n", path.c_str(), file.error().message.c_str());
      std::exit(2);
    }
    Helmet h{std::move(file->scene), {}};
    const std::optional<Aabb> bounds = scene_world_bounds(h.scene, h.scene.default_scene);
    h.camera = *framing_camera(*bounds, float(width) / float(height));
    return h;
  }();
  return loaded;
}

// 224 bands x 224 slices: 99,904 triangles (the poles fan), at the origin.
const Helmet& sphere() {
  static const Helmet made = [] {
    Helmet h;
    ScenePrimitive p;
    p.data = uv_sphere(224, 224);
    p.bounds = aabb_of_points(p.data.positions.data(), p.data.vertex_count());
    h.scene.meshes.push_back({"sphere", {std::move(p)}, {}});
    SceneNode node;
    node.name = "sphere";
    node.mesh = 0;
    h.scene.nodes.push_back(node);
    h.scene.scenes.push_back({"", {0}});
    if (!link_node_hierarchy(h.scene)) std::exit(2);
    update_world_transforms(h.scene);
    h.camera = *framing_camera(*scene_world_bounds(h.scene, 0), float(width) / float(height));
    return h;
  }();
  return made;
}

void pick_grid(benchmark::State& state, const Helmet& h, PickMethod method) {
  const PickScene picks = *PickScene::create(h.scene, h.scene.default_scene);
  std::uint32_t cell = 0, hits = 0;
  for (auto _ : state) {
    const std::uint32_t x = width / 4 + (cell % 16) * (width / 32), y = height / 4 + (cell / 16 % 12) * (height / 24);
    const PickHit hit = picks.pick(*pixel_ray(h.camera, width, height, x, y), method);
    hits += hit.hit;
    benchmark::DoNotOptimize(hit);
    ++cell;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["hit_fraction"] = double(hits) / double(state.iterations());
  state.counters["triangles"] = double(picks.triangle_count());
}

void BM_PickHierarchy(benchmark::State& state) { pick_grid(state, helmet(), PickMethod::hierarchy); }
void BM_PickEveryTriangle(benchmark::State& state) { pick_grid(state, helmet(), PickMethod::every_triangle); }
void BM_PickSphere100kHierarchy(benchmark::State& state) { pick_grid(state, sphere(), PickMethod::hierarchy); }
void BM_PickSphere100kEveryTriangle(benchmark::State& state) { pick_grid(state, sphere(), PickMethod::every_triangle); }

void BM_PickSceneCreate(benchmark::State& state) {
  const Helmet& h = helmet();
  for (auto _ : state) benchmark::DoNotOptimize(PickScene::create(h.scene, h.scene.default_scene));
}

BENCHMARK(BM_PickHierarchy);
BENCHMARK(BM_PickEveryTriangle);
BENCHMARK(BM_PickSphere100kHierarchy);
BENCHMARK(BM_PickSphere100kEveryTriangle);
BENCHMARK(BM_PickSceneCreate)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

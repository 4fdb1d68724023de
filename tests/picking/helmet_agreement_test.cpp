// Picking by ray and by polygon id on a real model: DamagedHelmet from the
// glTF corpus (15,452 triangles), seen by the framing camera facet-render
// would use, in scanline mode. Every pixel's ray and id are compared; they may
// differ only near edges (the rasterizer's 1/16-pixel vertex snapping), so the
// differences are counted and bounded.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "backends/soft/soft_backend.h"
#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/picking/pick_scene.h"
#include "runtime/render/front_end.h"
#include "runtime/scene/scene_query.h"
#include "tests/picking/scanline_ids.h"
#include "tests/support/test_paths.h"

namespace facet {
namespace {

TEST(PickHelmet, RaysAndPolygonIdsAgreeButNearEdges) {
  const std::string path = test::gltf_corpus_dir() + "/sample-assets/DamagedHelmet/glTF-Binary/DamagedHelmet.glb";
  Result<LoadedScene> loaded = load_gltf(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Scene& scene = loaded->scene;
  constexpr std::int32_t width = 160, height = 120;
  soft::SoftBackend backend(test::scanline_with_polygon_ids());
  RenderFrontEnd front(backend);
  ASSERT_TRUE(front.upload(scene, scene.default_scene).ok());
  const PickScene picks = *PickScene::create(scene, scene.default_scene);
  FrameDesc frame;
  frame.camera = *framing_camera(*scene_world_bounds(scene, scene.default_scene), float(width) / float(height));
  const RenderTarget target = test::pixelless_target(width, height);
  ASSERT_TRUE(front.render(target, frame).ok());
  int covered = 0, hit_differs = 0, triangle_differs = 0;
  for (std::int32_t y = 0; y < height; ++y)
    for (std::int32_t x = 0; x < width; ++x) {
      const soft::SoftBackend::PolygonTriangle by_id = backend.polygon_triangle(backend.polygon_id_at(x, y));
      const PickHit hit = picks.pick(*pixel_ray(frame.camera, width, height, std::uint32_t(x), std::uint32_t(y)));
      covered += by_id.found;
      if (hit.hit != by_id.found) {
        ++hit_differs;
        continue;
      }
      if (hit.hit && (front.draw_source(by_id.draw).node != hit.node || by_id.triangle != hit.triangle))
        ++triangle_differs;
    }
  std::printf("%d pixels by id; hit or miss differs at %d, the triangle at %d more\n", covered, hit_differs,
              triangle_differs);
  EXPECT_GT(covered, width * height / 10);  // the framing camera leaves a margin: about 16 % is helmet
  EXPECT_LE(hit_differs, covered / 100);
  EXPECT_LE(triangle_differs, covered / 20);
}

}  // namespace
}  // namespace facet

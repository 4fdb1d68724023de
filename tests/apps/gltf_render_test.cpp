// glTF files from the corpus (FACET_GLTF_CORPUS) loaded and drawn the way the tools
// draw them (apps/common/gltf_view.h) on the software backend: the background is
// written unchanged where nothing is drawn and survives the PNG round trip, the
// box covers the centre, and the camera rules pick the file's cameras and scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "apps/common/gltf_view.h"
#include "backends/display/png/png_io.h"
#include "backends/soft/soft_backend.h"
#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/backend/image.h"
#include "runtime/scene/camera.h"
#include "runtime/scene/scene_query.h"
#include "tests/support/test_paths.h"

namespace facet::apps {
namespace {

std::string corpus(const std::string& model, const std::string& file) {
  return facet::test::gltf_corpus_dir() + "/sample-assets/" + model + "/" + file;
}

LoadedScene load(const std::string& path) {
  Result<LoadedScene> loaded = load_gltf(path);
  EXPECT_TRUE(loaded.ok()) << loaded.error().message;
  return loaded.ok() ? std::move(*loaded) : LoadedScene{};
}

constexpr Rgba8 background = {0x12, 0x34, 0x56, 0x78};  // four different bytes: a swap shows

// The corners are the background; the centre is the red box, opaque.
void expect_background_corners_and_drawn_centre(const Image& image) {
  const std::int32_t w = image.width - 1, h = image.height - 1;
  for (const auto& [x, y] : {std::pair{0, 0}, std::pair{w, 0}, std::pair{0, h}, std::pair{w, h}})
    EXPECT_EQ(image.pixel(x, y), background) << "corner " << x << "," << y;
  const Rgba8 centre = image.pixel(image.width / 2, image.height / 2);
  EXPECT_NE(centre, background);
  EXPECT_GT(centre.r, centre.g);  // Box's material is red
  EXPECT_EQ(centre.a, 0xFF);
}

TEST(GltfRender, BoxIsFramedOnTheBackgroundWrittenUnchanged) {
  const LoadedScene box = load(corpus("Box", "glTF/Box.gltf"));
  soft::SoftBackend backend;
  GltfView view(backend);
  GltfViewOptions options;
  options.background = background;
  ASSERT_TRUE(view.prepare(box.scene, options, 64.0f / 48.0f).ok());
  EXPECT_TRUE(view.lighting().headlight);  // Box brings no lights
  Result<Image> image = Image::create(64, 48, PixelFormat::argb8888);
  ASSERT_TRUE(image.ok());
  RenderTarget target;
  target.color = image->surface();
  ASSERT_TRUE(view.render(target).ok());
  expect_background_corners_and_drawn_centre(*image);

  const std::string png = (std::filesystem::temp_directory_path() / "facet_gltf_render_test_box.png").string();
  ASSERT_TRUE(write_png(png, image->surface()).ok());
  const Result<Image> read = read_png(png);
  std::filesystem::remove(png);
  ASSERT_TRUE(read.ok()) << read.error().message;
  expect_background_corners_and_drawn_centre(*read);
  EXPECT_EQ(read->pixel(32, 24), image->pixel(32, 24));
}

TEST(GltfRender, TheGlbDrawsTheSameAsTheGltf) {
  const LoadedScene gltf = load(corpus("Box", "glTF/Box.gltf"));
  const LoadedScene glb = load(corpus("Box", "glTF-Binary/Box.glb"));
  soft::SoftBackend backend;
  Image images[2];
  const LoadedScene* scenes[2] = {&gltf, &glb};
  for (int i = 0; i < 2; ++i) {
    GltfView view(backend);
    ASSERT_TRUE(view.prepare(scenes[i]->scene, {}, 1.0f).ok());
    images[i] = *Image::create(32, 32, PixelFormat::abgr8888);
    RenderTarget target;
    target.color = images[i].surface();
    ASSERT_TRUE(view.render(target).ok());
  }
  EXPECT_EQ(images[0].pixels, images[1].pixels);
}

TEST(GltfRender, CamerasAreTheFilesPerspectiveAndOrthographicOnes) {
  const LoadedScene cameras = load(corpus("Cameras", "glTF/Cameras.gltf"));
  const Scene& scene = cameras.scene;
  const Result<CameraDesc> perspective = choose_camera(scene, 0, 0u, 2.0f);
  ASSERT_TRUE(perspective.ok());
  EXPECT_NEAR(perspective->projection[1][1], 1.0 / std::tan(0.35), 1e-5);   // yfov 0.7
  EXPECT_EQ(perspective->projection[0][0], perspective->projection[1][1]);  // its own aspectRatio 1, not 2
  const Result<CameraDesc> orthographic = choose_camera(scene, 0, 1u, 2.0f);
  ASSERT_TRUE(orthographic.ok());
  EXPECT_EQ(orthographic->projection[0][0], 1.0f);  // xmag 1
  EXPECT_EQ(orthographic->projection[3][3], 1.0f);
  // Both sit at (0.5, 0.5, 3) looking down -Z.
  EXPECT_EQ(orthographic->view * glm::vec4(0.5f, 0.5f, 0, 1), glm::vec4(0, 0, -3, 1));
  // No --camera: the first camera node, node 1 with camera 0.
  EXPECT_EQ(choose_camera(scene, 0, std::nullopt, 2.0f)->projection, perspective->projection);
  EXPECT_EQ(choose_camera(scene, 0, 5u, 1.0f).code(), ErrorCode::invalid_argument);
}

TEST(GltfRender, DuckIsSeenFromItsOwnCamera) {
  const LoadedScene duck = load(corpus("Duck", "glTF-Binary/Duck.glb"));
  const std::uint32_t node = first_camera_node(duck.scene, 0);
  ASSERT_NE(node, scene_no_index);
  const Result<CameraDesc> camera = choose_camera(duck.scene, 0, std::nullopt, 1.0f);
  ASSERT_TRUE(camera.ok());
  EXPECT_EQ(camera->view, camera_view(duck.scene.nodes[node]));
}

TEST(GltfRender, MultipleScenesDrawsTheSceneAskedFor) {
  const LoadedScene file = load(corpus("MultipleScenes", "glTF/MultipleScenes.gltf"));
  soft::SoftBackend backend;
  for (const std::uint32_t index : {0u, 1u}) {
    GltfView view(backend);
    GltfViewOptions options;
    options.scene = index;
    ASSERT_TRUE(view.prepare(file.scene, options, 1.0f).ok());
    EXPECT_EQ(view.scene_index(), index);
    EXPECT_EQ(view.front_end().draw_capacity(), 1u);  // one mesh node in each
  }
  GltfView view(backend);
  GltfViewOptions options;
  options.scene = 2u;
  EXPECT_EQ(view.prepare(file.scene, options, 1.0f).code(), ErrorCode::invalid_argument);
}

}  // namespace
}  // namespace facet::apps

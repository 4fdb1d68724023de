// Images a scene does not sample (SceneImage::unsampled) and images whose pixels
// were freed once the backend held its copy (release_image_pixels): what
// validate_scene accepts, what the front end uploads, what the bytes say.
#include "runtime/scene/image_release.h"

#include <gtest/gtest.h>

#include <vector>

#include "backends/null/null_backend.h"
#include "runtime/assets/validate_scene.h"
#include "runtime/math/transform.h"
#include "runtime/render/front_end.h"
#include "runtime/scene/hierarchy.h"
#include "tests/scene/scene_builders.h"

namespace facet {
namespace {

// One textured node; image 0 (2x1 RGBA, 8 bytes) is its base colour, image 1
// an unsampled map (sized 64x64 in the file, nothing decoded) on texture 1.
Scene textured_scene() {
  Scene scene;
  scene.images.push_back({"checker", 2, 1, TextureFormat::rgba8, {255, 0, 0, 255, 0, 255, 0, 255}});
  SceneImage normals;
  normals.name = "normals";
  normals.source_width = normals.source_height = 64;
  normals.unsampled = true;
  scene.images.push_back(normals);
  scene.textures.push_back({0, scene_no_index});
  scene.textures.push_back({1, scene_no_index});
  const std::uint32_t material = test::add_material(scene, AlphaMode::opaque);
  scene.materials[material].base_color_texture = 0;
  scene.scenes.push_back({"", {test::add_node(scene, {0, 0, -5}, test::add_mesh(scene, {material}))}});
  EXPECT_TRUE(link_node_hierarchy(scene).ok());
  update_world_transforms(scene);
  return scene;
}

FrameDesc frame_at_origin() {
  FrameDesc frame;
  frame.camera.projection = math::perspective(1.5707963f, 1.0f, 0.1f, 100.0f);
  return frame;
}

TEST(UnsampledImages, AreValidAndGetNoBackendTexture) {
  Scene scene = textured_scene();
  ASSERT_TRUE(validate_scene(scene).ok()) << validate_scene(scene).message();
  null::NullBackend backend;
  RenderFrontEnd front(backend);
  ASSERT_TRUE(front.upload(scene, 0).ok());
  EXPECT_EQ(backend.live_textures(), 1u) << "only the sampled image is a backend texture";
  front.release();
  EXPECT_EQ(backend.live_textures(), 0u);
}

TEST(UnsampledImages, AMaterialSamplingOneIsRefused) {
  Scene scene = textured_scene();
  scene.materials[0].base_color_texture = 1;
  const Status s = validate_scene(scene);
  EXPECT_EQ(s.code(), ErrorCode::bad_format);
  EXPECT_NE(s.message().find("material 0: texture 1 has image 1"), std::string::npos) << s.message();
}

TEST(UnsampledImages, PixelsOnAnUnsampledImageAreRefused) {
  Scene scene = textured_scene();
  scene.images[1].pixels.resize(4);
  EXPECT_EQ(validate_scene(scene).code(), ErrorCode::bad_format);
}

TEST(ImageRelease, FreesTheDecodedPixelsAfterUploadAndTheFrameStillDraws) {
  Scene scene = textured_scene();
  null::NullBackend backend;
  RenderFrontEnd front(backend);
  ASSERT_TRUE(front.upload(scene, 0).ok());
  EXPECT_EQ(image_bytes(scene), 8u);
  EXPECT_EQ(release_image_pixels(scene), 8u);
  EXPECT_EQ(image_bytes(scene), 0u);
  EXPECT_EQ(scene.images[0].pixels.capacity(), 0u) << "freed, not only emptied";
  EXPECT_TRUE(scene.images[0].released);
  EXPECT_EQ(scene.images[0].width, 2u) << "the size stays";
  EXPECT_FALSE(scene.images[1].released) << "nothing was decoded to release";
  EXPECT_TRUE(validate_scene(scene).ok()) << validate_scene(scene).message();
  std::vector<std::uint32_t> pixels(8 * 8);
  RenderTarget target;
  target.color = {pixels.data(), 0, 8, 8, PixelFormat::argb8888};
  EXPECT_TRUE(front.render(target, frame_at_origin()).ok());
  EXPECT_EQ(backend.recorded_draws().size(), 1u);
  EXPECT_EQ(release_image_pixels(scene), 0u) << "a second release frees nothing";
}

TEST(ImageRelease, AReleasedSceneCannotBeUploadedAgain) {
  Scene scene = textured_scene();
  null::NullBackend backend;
  RenderFrontEnd front(backend);
  ASSERT_TRUE(front.upload(scene, 0).ok());
  release_image_pixels(scene);
  const Status again = front.upload(scene, 0);
  EXPECT_EQ(again.code(), ErrorCode::invalid_argument);
  EXPECT_NE(again.message().find("texture 0: image 0's pixels were released"), std::string::npos) << again.message();
  EXPECT_EQ(backend.live_textures(), 0u) << "nothing stays uploaded";
}

}  // namespace
}  // namespace facet

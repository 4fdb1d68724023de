// The camera texture without a camera (the host has none; the board tests have
// vivid): a missing node gives the placeholder in the texture, drawn by the
// software backend, one warning naming the device, and a retry at its interval
// that warns no more while the reason stays the same; a bad descriptor is
// refused.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "backends/camera/camera_texture.h"
#include "backends/soft/soft_backend.h"
#include "runtime/backend/image.h"

namespace facet::camera {
namespace {

void keep_line(void* user, const std::string& line) { static_cast<std::vector<std::string>*>(user)->push_back(line); }

CameraTextureDesc missing_camera(std::vector<std::string>& lines) {
  CameraTextureDesc d;
  d.camera.device = "/dev/facet-no-such-camera";
  d.camera.width = 64;
  d.camera.height = 32;
  d.log = {keep_line, &lines};
  return d;
}

// The texture over the whole 4x4 target, sampled at the texcoord (0, 0) corner.
Rgba8 drawn_texel(Backend& backend, TextureHandle texture) {
  Image image = std::move(Image::create(4, 4, PixelFormat::xrgb8888).value());
  const float triangle[9] = {-1, -1, 0, 3, -1, 0, -1, 3, 0};
  MeshDesc mesh;
  mesh.positions = triangle;
  mesh.vertex_count = 3;
  MaterialDesc material;
  material.unlit = true;
  material.base_color_texture = texture;
  DrawDesc draw;
  draw.mesh = backend.create_mesh(mesh).value();
  draw.material = backend.create_material(material).value();
  RenderTarget target;
  target.color = image.surface();
  EXPECT_TRUE(backend.begin_frame(target, {}).ok());
  backend.draw(draw);
  EXPECT_TRUE(backend.end_frame().ok());
  return image.pixel(1, 1);
}

TEST(CameraTexture, AMissingCameraShowsThePlaceholderAndWarnsOnceNamingIt) {
  soft::SoftBackend backend;
  std::vector<std::string> lines;
  auto texture = CameraTexture::create(backend, missing_camera(lines), 0);
  ASSERT_TRUE(texture.ok()) << texture.error().message;
  CameraTexture& camera = **texture;
  EXPECT_EQ(camera.state(), CameraState::placeholder);
  EXPECT_EQ(camera.camera(), nullptr);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].find("/dev/facet-no-such-camera"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("placeholder"), std::string::npos) << lines[0];
  EXPECT_EQ(drawn_texel(backend, camera.texture()), (Rgba8{255, 0, 255, 255})) << "the checkerboard's magenta corner";
  // Before the retry is due nothing is tried; after it, the same reason is not warned again.
  EXPECT_TRUE(camera.update(500'000'000).ok());
  EXPECT_TRUE(camera.update(1'000'000'001).ok());
  EXPECT_EQ(lines.size(), 1u);
  EXPECT_EQ(camera.state(), CameraState::placeholder);
  EXPECT_NE(camera.fault().find("/dev/facet-no-such-camera"), std::string::npos) << camera.fault();
}

TEST(CameraTexture, ACameraByANameNoNodeHasSaysSo) {
  soft::SoftBackend backend;
  std::vector<std::string> lines;
  CameraTextureDesc desc = missing_camera(lines);
  desc.camera.device = "no-such-driver";
  auto texture = CameraTexture::create(backend, desc, 0);
  ASSERT_TRUE(texture.ok());
  EXPECT_EQ((*texture)->fault(),
            "no streaming capture node under /dev/video0..63 has the driver or card 'no-such-driver'");
}

TEST(CameraTexture, ABadDescriptorIsRefused) {
  soft::SoftBackend backend;
  std::vector<std::string> lines;
  CameraTextureDesc desc = missing_camera(lines);
  desc.camera.width = 0;
  EXPECT_EQ(CameraTexture::create(backend, desc, 0).code(), ErrorCode::out_of_range);
  desc = missing_camera(lines);
  desc.format = TextureFormat::l8;
  EXPECT_EQ(CameraTexture::create(backend, desc, 0).code(), ErrorCode::invalid_argument);
}

}  // namespace
}  // namespace facet::camera

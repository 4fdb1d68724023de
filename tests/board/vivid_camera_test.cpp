// facet's camera texture (backends/camera/camera_texture.h) on vivid, drawn by
// the software backend: YUYV and NV12 at 640x480 converted on the CPU by
// facet's rule, the eight 75% colour bars found in the drawn picture (vivid's
// OSD text off, so the top rows too); and vivid's "Disconnect" control: the
// placeholder with a warning naming the node while the node is gone, then the
// camera picked up again, showing the bars, once its last user has closed it.
#include <poll.h>
#include <time.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "backends/camera/camera_texture.h"
#include "backends/soft/soft_backend.h"
#include "runtime/backend/image.h"
#include "tests/board/board_device.h"
#include "tests/board/vivid_bars.h"
#include "tests/board/vivid_controls.h"

namespace facet::board {
namespace {

using camera::CameraState;
using camera::CameraTexture;

// The picture: 80x60, each bar 10 pixels wide, the texture over all of it.
constexpr std::int32_t kPictureWidth = 80, kPictureHeight = 60;
// v4l2-tpg's own rounding, then facet's rule and the sRGB decode and encode of
// an unlit draw: within 4 levels of 191 or 0.
constexpr int kTolerance = 4;
constexpr int kWaitMs = 8000;

std::int64_t now_ns() {
  timespec t{};
  ::clock_gettime(CLOCK_MONOTONIC, &t);
  return std::int64_t(t.tv_sec) * 1000000000 + t.tv_nsec;
}

void keep_line(void* user, const std::string& line) { static_cast<std::vector<std::string>*>(user)->push_back(line); }

// A quad over the whole target, texcoord (0, 0) at the top left.
class Picture {
 public:
  explicit Picture(Backend& backend) : backend_(backend) {
    static const float positions[12] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    static const float texcoords[8] = {0, 1, 1, 1, 1, 0, 0, 0};
    static const std::uint16_t indices[6] = {0, 1, 2, 0, 2, 3};
    MeshDesc mesh;
    mesh.positions = positions;
    mesh.texcoords = texcoords;
    mesh.vertex_count = 4;
    mesh.indices16 = indices;
    mesh.index_count = 6;
    mesh_ = backend.create_mesh(mesh).value();
  }
  // Draws the texture; the picture's pixels, or an empty image on failure.
  const Image& draw(TextureHandle texture) {
    MaterialDesc material;
    material.unlit = true;
    material.base_color_texture = texture;
    DrawDesc draw;
    draw.mesh = mesh_;
    draw.material = backend_.create_material(material).value();
    RenderTarget target;
    target.color = image_.surface();
    EXPECT_TRUE(backend_.begin_frame(target, {}).ok());
    backend_.draw(draw);
    EXPECT_TRUE(backend_.end_frame().ok());
    backend_.destroy_material(draw.material);
    return image_;
  }

 private:
  Backend& backend_;
  MeshHandle mesh_;
  Image image_ = std::move(Image::create(kPictureWidth, kPictureHeight, PixelFormat::xrgb8888).value());
};

// Updates the texture until `done` holds, waiting on the camera's fd; false at the deadline.
template <class Done>
bool update_until(CameraTexture& camera, Done done) {
  const std::int64_t deadline = now_ns() + std::int64_t(kWaitMs) * 1000000;
  while (now_ns() < deadline) {
    if (!camera.update(now_ns()).ok()) return false;
    if (done()) return true;
    pollfd ready{camera.camera() ? camera.camera()->fd() : -1, POLLIN, 0};
    ::poll(&ready, 1, 20);
  }
  return false;
}

void expect_bars(const Image& picture, const std::string& what) {
  const auto& bars = colour_bars_75();
  for (std::int32_t row : {kPictureHeight / 8, kPictureHeight * 3 / 4})
    for (std::size_t i = 0; i < bars.size(); ++i) {
      const Rgba8 got = picture.pixel(std::int32_t(i) * 10 + 5, row);
      const Rgb8 want = bars[i].rgb;
      EXPECT_LE(std::abs(got.r - want.r), kTolerance) << what << ", " << bars[i].name << " bar, row " << row;
      EXPECT_LE(std::abs(got.g - want.g), kTolerance) << what << ", " << bars[i].name << " bar, row " << row;
      EXPECT_LE(std::abs(got.b - want.b), kTolerance) << what << ", " << bars[i].name << " bar, row " << row;
    }
}

struct Format {
  const char* name;
  std::uint32_t fourcc;
};

class VividCamera : public ::testing::TestWithParam<Format> {
 protected:
  // The camera texture on vivid in `format`, streaming, its OSD text off.
  void open(std::uint32_t fourcc) {
    camera::CameraTextureDesc desc;
    desc.camera.device = "vivid";
    desc.camera.fourcc = fourcc;
    desc.retry_ns = 100'000'000;
    desc.log = {keep_line, &log_};
    Result<std::unique_ptr<CameraTexture>> made = CameraTexture::create(backend_, desc, now_ns());
    ASSERT_TRUE(made.ok()) << made.error().message;
    camera_ = std::move(*made);
    FACET_REQUIRE_DEVICE(camera_->camera() != nullptr, camera_->fault());
    ASSERT_EQ(set_menu_control(camera_->camera()->format().path, "OSD Text Mode", "None"), "");
  }
  // Live, a few frames after the controls.
  bool live_for(std::uint64_t frames) {
    const std::uint64_t until = camera_->frames_shown() + frames;
    return update_until(*camera_, [&] { return camera_->frames_shown() >= until; });
  }

  soft::SoftBackend backend_;
  std::vector<std::string> log_;
  std::unique_ptr<CameraTexture> camera_;
};

TEST_P(VividCamera, TheColourBarsComeThroughTheConversion) {
  open(GetParam().fourcc);
  if (HasFatalFailure() || IsSkipped()) return;
  EXPECT_EQ(camera_->camera()->format().fourcc, GetParam().fourcc) << "the driver gave another format";
  ASSERT_TRUE(live_for(3)) << camera_->fault();
  Picture picture(backend_);
  expect_bars(picture.draw(camera_->texture()), GetParam().name);
}

INSTANTIATE_TEST_SUITE_P(Formats, VividCamera,
                         ::testing::Values(Format{"YUYV", camera::fourcc("YUYV")},
                                           Format{"NV12", camera::fourcc("NV12")}),
                         [](const ::testing::TestParamInfo<Format>& info) { return std::string(info.param.name); });

TEST(VividDisconnect, ThePlaceholderShowsUntilTheCameraComesBack) {
  soft::SoftBackend backend;
  std::vector<std::string> log;
  camera::CameraTextureDesc desc;
  desc.camera.device = "vivid";
  desc.retry_ns = 100'000'000;
  desc.log = {keep_line, &log};
  std::unique_ptr<CameraTexture> camera = std::move(CameraTexture::create(backend, desc, now_ns()).value());
  FACET_REQUIRE_DEVICE(camera->camera() != nullptr, camera->fault());
  const std::string path = camera->camera()->format().path;
  ASSERT_EQ(set_menu_control(path, "OSD Text Mode", "None"), "");
  ASSERT_TRUE(update_until(*camera, [&] { return camera->frames_shown() >= 2; })) << camera->fault();

  const std::size_t warnings_before = log.size();
  ASSERT_EQ(press_button_control(path, "Disconnect"), "");
  ASSERT_TRUE(update_until(*camera, [&] { return camera->state() == CameraState::placeholder; }));
  ASSERT_GT(log.size(), warnings_before);
  EXPECT_NE(log[warnings_before].find(path), std::string::npos) << log[warnings_before];
  Picture picture(backend);
  EXPECT_EQ(picture.draw(camera->texture()).pixel(2, 2), (Rgba8{255, 0, 255, 255})) << "the placeholder's magenta";

  // The camera texture closed the node, the control's fd is closed: vivid registers it again.
  const std::uint64_t shown = camera->frames_shown();
  ASSERT_TRUE(update_until(*camera, [&] { return camera->frames_shown() >= shown + 2; })) << camera->fault();
  EXPECT_EQ(camera->state(), CameraState::live);
  EXPECT_EQ(camera->reconnects(), 1u);
  ASSERT_EQ(set_menu_control(camera->camera()->format().path, "OSD Text Mode", "None"), "");
  ASSERT_TRUE(update_until(*camera, [&] { return camera->frames_shown() >= shown + 4; }));
  expect_bars(picture.draw(camera->texture()), "after the reconnect");
}

}  // namespace
}  // namespace facet::board

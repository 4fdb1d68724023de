// The GLES2 backend on vkms through facet's GBM display (backends/display/gbm):
// Mesa's kms_swrast in the guest (from the host's root, GBM_ALWAYS_SOFTWARE=1)
// draws frames of a demo scene on the display's EGL context, presented with
// eglSwapBuffers and a page flip with its event each. Every frame is read back
// with glReadPixels before its swap and held to the GLES2 agreement bar
// against the software backend's render of the same frame (the two differ
// at edges: vkms's CRC of the software bytes would not match); and vkms's CRC
// of what it scanned out at the frame's flip must be the CRC of those read
// bytes: the frame compared is the frame shown. llvmpipe under qemu-system
// takes seconds a frame, so kFrames frames, not sixty.
#include <GLES2/gl2.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <vector>

#include "apps/common/demo_scene.h"
#include "backends/display/gbm/gbm_display.h"
#include "backends/gles2/egl_target_context.h"
#include "backends/gles2/gles2_backend.h"
#include "bench/mesa_reference/image_diff.h"
#include "runtime/backend/image.h"
#include "tests/board/drm_card.h"
#include "tests/board/drm_crc_capture.h"
#include "tests/board/drm_display_board.h"
#include "tests/board/soft_scene_frames.h"
#include "tests/board/vkms_crc.h"

namespace facet::board {
namespace {

using GbmDisplayVkms = VkmsDisplayTest;

constexpr int kFrames = 6;
constexpr int kCrcTimeoutMs = 5000;
constexpr int kThreshold = 24;  // tests/gles2/agreement_test.cpp's bar
constexpr double kMaxOffPercent = 1.0, kMinPsnrDb = 35.0;

// The default framebuffer as XRGB8888 rows, top first (GL's rows go bottom-up).
std::vector<std::uint32_t> read_frame(std::int32_t width, std::int32_t height) {
  std::vector<std::uint8_t> rgba(std::size_t(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  std::vector<std::uint32_t> xrgb(std::size_t(width) * height);
  for (std::int32_t y = 0; y < height; ++y)
    for (std::int32_t x = 0; x < width; ++x) {
      const std::uint8_t* p = &rgba[(std::size_t(height - 1 - y) * width + x) * 4];
      xrgb[std::size_t(y) * width + x] = 0xFF000000u | std::uint32_t(p[0]) << 16 | std::uint32_t(p[1]) << 8 | p[2];
    }
  return xrgb;
}

// The GLES2 frame against the software backend's, held to the agreement bar.
void expect_agreement(const std::vector<std::uint32_t>& gles2, SoftSceneFrames& soft, std::int32_t width,
                      std::int32_t height, std::uint32_t frame) {
  Image expected = *Image::create(width, height, PixelFormat::xrgb8888);
  ASSERT_TRUE(soft.draw(expected.surface(), frame).ok());
  Image actual = *Image::create(width, height, PixelFormat::xrgb8888);
  std::memcpy(actual.pixels.data(), gles2.data(), gles2.size() * 4);
  const auto diff = mesa_reference::diff_images(actual, expected, kThreshold);
  ASSERT_TRUE(diff.ok()) << diff.error().message;
  std::printf("gbm: frame %u against the software backend: off>%d %.2f %% max %d psnr %.2f dB\n", frame, kThreshold,
              diff->off_percent(), diff->max_diff, diff->psnr_db);
  EXPECT_LE(diff->off_percent(), kMaxOffPercent) << "frame " << frame;
  EXPECT_GE(diff->psnr_db, kMinPsnrDb) << "frame " << frame;
}

TEST_F(GbmDisplayVkms, Gles2FramesArePresentedWithFlipEventsAndAgreeWithTheSoftwareBackend) {
  setenv("GBM_ALWAYS_SOFTWARE", "1", 0);  // vkms has no Mesa driver of its own: kms_swrast
  setenv("MESA_GLES_VERSION_OVERRIDE", "2.0", 0);
  auto opened = gbm::GbmDisplay::open(vkms_desc("640x480"));
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  gbm::GbmDisplay& display = **opened;
  const display::DisplayInfo& info = display.info();
  ASSERT_EQ(info.target, display::TargetKind::egl);
  SoftSceneFrames soft("cube");
  ASSERT_TRUE(soft.error().empty()) << soft.error();
  CrcCapture capture(card_minor(info.device), display.output().crtc.index, "auto");
  ASSERT_TRUE(capture.error().empty()) << capture.error();

  std::unique_ptr<gles2::EglTargetContext> context;
  std::unique_ptr<gles2::Gles2Backend> backend;
  std::unique_ptr<apps::DemoInstance> scene;
  std::vector<std::uint32_t> expected(kFrames + 1), sequence(kFrames + 1);
  std::map<std::uint32_t, std::uint32_t> crc_of_vblank;
  for (int frame = 1; frame <= kFrames; ++frame) {
    auto target = display.acquire();
    ASSERT_TRUE(target.ok()) << target.error().message;
    ASSERT_EQ(target->kind, display::TargetKind::egl);
    if (frame > 1) sequence[frame - 1] = std::uint32_t(display.timing().last.sequence);
    if (!backend) {
      const display::EglTarget& egl = target->egl;
      context = std::make_unique<gles2::EglTargetContext>(
          gles2::EglTargetContextDesc{egl.egl_display, egl.egl_surface, egl.egl_context,
                                      gles2::ScreenSurface{egl.width, egl.height, info.rotation}});
      gles2::Gles2BackendDesc desc;
      desc.context = context.get();
      auto made = gles2::Gles2Backend::create(desc);
      ASSERT_TRUE(made.ok()) << made.error().message;
      backend = std::move(*made);
      std::printf("gbm: GLES2 on %s, %s\n", backend->info().context.c_str(), backend->info().renderer.c_str());
      auto loaded = apps::find_demo_scene("cube")->load(*backend);
      ASSERT_TRUE(loaded.ok()) << loaded.error().message;
      scene = std::move(*loaded);
    }
    RenderTarget screen;
    screen.color = ColorSurface{nullptr, 0, info.width, info.height, info.format};
    const Status drawn = scene->render(screen, std::uint32_t(frame));
    ASSERT_TRUE(drawn.ok()) << drawn.message();
    const std::vector<std::uint32_t> pixels = read_frame(info.width, info.height);
    expected[frame] =
        vkms_frame_crc_xrgb8888(pixels, std::size_t(info.width), std::size_t(info.height), std::size_t(info.width));
    expect_agreement(pixels, soft, info.width, info.height, std::uint32_t(frame));
    while (auto entry = capture.next(0)) crc_of_vblank[entry->frame] = entry->crc;
    const Status presented = display.present();
    ASSERT_TRUE(presented.ok()) << presented.message();
  }
  ASSERT_TRUE(wait_all_flips(display));
  sequence[kFrames] = std::uint32_t(display.timing().last.sequence);
  while (crc_of_vblank.empty() || crc_of_vblank.rbegin()->first < sequence[kFrames]) {
    const auto entry = capture.next(kCrcTimeoutMs);
    ASSERT_TRUE(entry) << capture.error();
    crc_of_vblank[entry->frame] = entry->crc;
  }
  int matched = 0;
  for (int frame = 1; frame <= kFrames; ++frame) {
    const auto line = crc_of_vblank.find(sequence[frame]);
    ASSERT_NE(line, crc_of_vblank.end()) << "no CRC line for vblank " << sequence[frame] << " (frame " << frame << ")";
    EXPECT_EQ(line->second, expected[frame]) << "frame " << frame << " flipped at vblank " << sequence[frame];
    matched += line->second == expected[frame] ? 1 : 0;
  }
  const display::FlipTiming timing = display.timing();
  EXPECT_EQ(timing.presented, std::uint64_t(kFrames));
  EXPECT_EQ(timing.flips, std::uint64_t(kFrames));
  // Two buffer objects take turns (GBM's surface): a framebuffer each, made once.
  EXPECT_LE(display.output().framebuffers.added, 3u);
  EXPECT_EQ(display.output().buffers_released, std::uint64_t(kFrames - 1));
  std::printf("gbm: %d of %d frames matched vkms's CRC at their flip's vblank (%u..%u); %llu framebuffers made\n",
              matched, kFrames, sequence[1], sequence[kFrames],
              static_cast<unsigned long long>(display.output().framebuffers.added));
}

}  // namespace
}  // namespace facet::board

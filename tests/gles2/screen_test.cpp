// The GLES2 backend on a screen: frames drawn into the default framebuffer of a
// context whose surface is a screen (a pbuffer of the screen's size stands in
// for a display's window surface), read back with glReadPixels (rows bottom-up,
// the panel turned) and turned back into the logical image. They must agree
// with the software backend within the agreement test's bar (24 levels, 1 % of
// pixels, 35 dB), anti-aliasing and 565 dither included; and, where the frame
// goes through the GPU resolve pass, be the very bytes the offscreen path
// reads back, since both resolve and dither one framebuffer by one rule.
#include <GLES2/gl2.h>
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <ostream>
#include <string>
#include <tuple>

#include "apps/common/demo_scene.h"
#include "backends/display/png/png_io.h"
#include "backends/gles2/egl_context.h"
#include "backends/gles2/egl_target_context.h"
#include "backends/soft/soft_backend.h"
#include "bench/mesa_reference/image_diff.h"
#include "runtime/backend/image.h"
#include "runtime/backend/pixel_codec.h"
#include "tests/gles2/gles2_fixture.h"
#include "tests/golden/golden_cases.h"
#include "tests/support/test_paths.h"

namespace facet::gles2::test {
namespace {

using facet::test::SceneCase;

constexpr int threshold = 24;  // the agreement test's bar (agreement_test.cpp)
constexpr double max_off_percent = 1.0;
constexpr double min_psnr_db = 35.0;

// A backend on a pbuffer screen, and the context it draws with.
struct ScreenBackend {
  std::unique_ptr<EglContext> context;
  std::unique_ptr<Gles2Backend> backend;
};

// nullptr backend (the test skipped or failed) where there is no such screen.
ScreenBackend make_screen(std::int32_t width, std::int32_t height, Rotation rotation, bool rgb565) {
  EglContextDesc desc;
  desc.surface = EglSurfaceKind::pbuffer;
  desc.screen = ScreenSurface{width, height, rotation};
  desc.rgb565 = rgb565;
  ScreenBackend out;
  Result<std::unique_ptr<EglContext>> context = EglContext::create(desc);
  if (!context) {
    report_no_backend(context.error());
    return out;
  }
  out.context = std::move(*context);
  Gles2BackendDesc backend_desc;
  backend_desc.context = out.context.get();
  out.backend = create_backend_or_skip(backend_desc);
  return out;
}

// The logical pixel (x, y) of a width x height image shows at this pixel of
// the turned screen (rotation.h), y down.
void screen_pixel(Rotation r, std::int32_t width, std::int32_t height, std::int32_t x, std::int32_t y, std::int32_t& sx,
                  std::int32_t& sy) {
  switch (r) {
    case Rotation::none: sx = x, sy = y; return;
    case Rotation::cw90: sx = height - 1 - y, sy = x; return;
    case Rotation::cw180: sx = width - 1 - x, sy = height - 1 - y; return;
    case Rotation::cw270: sx = y, sy = width - 1 - x; return;
  }
}

// The default framebuffer read back and turned back into the logical image, in
// `format`: a 565 screen's bytes decoded as the codec decodes them.
Image read_screen(std::int32_t width, std::int32_t height, Rotation rotation, PixelFormat format) {
  const bool swapped = rotation == Rotation::cw90 || rotation == Rotation::cw270;
  const std::int32_t sw = swapped ? height : width, sh = swapped ? width : height;
  std::vector<std::uint8_t> rgba(std::size_t(sw) * sh * 4);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, sw, sh, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  Image image = *Image::create(width, height, format);
  for (std::int32_t y = 0; y < height; ++y)
    for (std::int32_t x = 0; x < width; ++x) {
      std::int32_t sx = 0, sy = 0;
      screen_pixel(rotation, width, height, x, y, sx, sy);
      const std::uint8_t* p = &rgba[(std::size_t(sh - 1 - sy) * sw + std::size_t(sx)) * 4];
      image.set_pixel(x, y, Rgba8{p[0], p[1], p[2], 0xFF});
    }
  return image;
}

mesa_reference::ImageDiff must_diff(const Image& a, const Image& b, int at = threshold) {
  Result<mesa_reference::ImageDiff> diff = mesa_reference::diff_images(a, b, at);
  EXPECT_TRUE(diff.ok()) << diff.error().message;
  return diff ? *diff : mesa_reference::ImageDiff{};
}

// Held to the agreement test's bar, with one line printed and recorded.
void expect_agreement(const std::string& name, const Image& actual, const Image& expected) {
  const mesa_reference::ImageDiff diff = must_diff(actual, expected);
  char line[256];
  std::snprintf(line, sizeof line, "screen agreement %s%s: off>%d %.2f %% max %d psnr %.2f dB",
                strict_run() ? "strict." : "", name.c_str(), threshold, diff.off_percent(), diff.max_diff,
                diff.psnr_db);
  std::printf("%s\n", line);
  ::testing::Test::RecordProperty("agreement", line);
  EXPECT_LE(diff.off_percent(), max_off_percent) << line;
  EXPECT_GE(diff.psnr_db, min_psnr_db) << line;
}

struct Variant {
  const char* name;
  PixelFormat format;
  bool dither;
  AntiAliasing aa;
  Rotation rotation;
};

void PrintTo(const Variant& v, std::ostream* out) { *out << v.name; }

constexpr Variant variants[] = {
    {"xrgb8888", PixelFormat::xrgb8888, false, AntiAliasing::none, Rotation::none},
    {"xrgb8888_cw90", PixelFormat::xrgb8888, false, AntiAliasing::none, Rotation::cw90},
    {"xrgb8888_cw270", PixelFormat::xrgb8888, false, AntiAliasing::none, Rotation::cw270},
    {"rgb565", PixelFormat::rgb565, false, AntiAliasing::none, Rotation::none},
    {"rgb565_dither", PixelFormat::rgb565, true, AntiAliasing::none, Rotation::none},
    {"rgb565_dither_cw180", PixelFormat::rgb565, true, AntiAliasing::none, Rotation::cw180},
    {"xrgb8888_aa2", PixelFormat::xrgb8888, false, AntiAliasing::grid2x2, Rotation::none},
    {"xrgb8888_aa4_cw90", PixelFormat::xrgb8888, false, AntiAliasing::grid4x4, Rotation::cw90},
    {"rgb565_dither_aa2", PixelFormat::rgb565, true, AntiAliasing::grid2x2, Rotation::none},
};

bool resolved(const Variant& v) { return v.aa != AntiAliasing::none || bytes_per_pixel(v.format) == 2; }

// One frame of the scene drawn into `target` by `backend`.
void render(const apps::DemoScene& scene, Backend& backend, const RenderTarget& target, const SceneCase& c,
            AntiAliasing aa) {
  Result<std::unique_ptr<apps::DemoInstance>> instance = scene.load(backend);
  ASSERT_TRUE(instance.ok()) << instance.error().message;
  (*instance)->anti_aliasing = aa;
  const Status rendered = (*instance)->render(target, c.frame);
  ASSERT_TRUE(rendered.ok()) << rendered.message();
}

// The same frame read back from an image target (the offscreen path, or the
// software backend).
Image render_image(const apps::DemoScene& scene, Backend& backend, const SceneCase& c, const Variant& v) {
  Image image = *Image::create(c.width, c.height, v.format);
  RenderTarget target;
  target.color = image.surface();
  target.dither = v.dither;
  render(scene, backend, target, c, v.aa);
  return image;
}

class ScreenAgreement : public ::testing::TestWithParam<std::tuple<SceneCase, Variant>> {};

TEST_P(ScreenAgreement, AgreesWithTheSoftwareBackendAndTheOffscreenPath) {
  const auto& [c, v] = GetParam();
  const apps::DemoScene* scene = apps::find_demo_scene(c.scene);
  ASSERT_NE(scene, nullptr);
  ScreenBackend screen = make_screen(c.width, c.height, v.rotation, false);
  if (!screen.backend) return;
  RenderTarget target;
  target.color = ColorSurface{nullptr, 0, c.width, c.height, v.format};
  target.dither = v.dither;
  render(*scene, *screen.backend, target, c, v.aa);
  ASSERT_TRUE(screen.context->make_current().ok());
  const Image on_screen = read_screen(c.width, c.height, v.rotation, v.format);
  const Gles2Info& info = screen.backend->info();
  EXPECT_EQ(info.screen_frames_resolved, resolved(v) ? 1u : 0u);
  EXPECT_EQ(info.screen_frames_direct, resolved(v) ? 0u : 1u);

  soft::SoftBackend soft;
  expect_agreement(std::string(c.scene) + "_" + v.name, on_screen, render_image(*scene, soft, c, v));

  // The offscreen path's picture of the frame: a resolved frame's exactly.
  std::unique_ptr<Gles2Backend> offscreen = create_backend_or_skip();
  if (!offscreen) return;
  const Image off = render_image(*scene, *offscreen, c, v);
  const mesa_reference::ImageDiff exact = must_diff(on_screen, off, 0);
  std::printf("screen vs offscreen %s_%s: %llu of %llu pixels differ, max %d\n", c.scene, v.name,
              static_cast<unsigned long long>(exact.pixels_off), static_cast<unsigned long long>(exact.pixels),
              exact.max_diff);
  if (resolved(v)) {
    EXPECT_EQ(exact.pixels_off, 0u) << "the GPU resolve pass reads the offscreen framebuffer";
  }
}

std::string case_name(const ::testing::TestParamInfo<ScreenAgreement::ParamType>& info) {
  const auto& [c, v] = info.param;
  return std::string(c.scene) + "_" + v.name;
}

INSTANTIATE_TEST_SUITE_P(Gles2Screen, ScreenAgreement,
                         ::testing::Combine(::testing::ValuesIn(facet::test::scene_cases),
                                            ::testing::ValuesIn(variants)),
                         case_name);

// A 565 screen (where the display has such a config): the resolve pass writes
// the 5-6-5 levels themselves, which read back as the codec decodes them.
TEST(Gles2Screen, A565ScreenHoldsTheDitheredLevelsOfTheOffscreenPath) {
  const SceneCase c = facet::test::scene_cases[1];
  const apps::DemoScene* scene = apps::find_demo_scene(c.scene);
  ASSERT_NE(scene, nullptr);
  EglContextDesc desc;
  desc.surface = EglSurfaceKind::pbuffer;
  desc.screen = ScreenSurface{c.width, c.height, Rotation::none};
  desc.rgb565 = true;
  Result<std::unique_ptr<EglContext>> context = EglContext::create(desc);
  if (!context) GTEST_SKIP() << context.error().message;
  Gles2BackendDesc backend_desc;
  backend_desc.context = context->get();
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip(backend_desc);
  if (!backend) return;
  const Variant v{"rgb565_dither", PixelFormat::rgb565, true, AntiAliasing::none, Rotation::none};
  RenderTarget target;
  target.color = ColorSurface{nullptr, 0, c.width, c.height, v.format};
  target.dither = true;
  render(*scene, *backend, target, c, v.aa);
  ASSERT_TRUE((*context)->make_current().ok());
  const Image on_screen = read_screen(c.width, c.height, v.rotation, v.format);
  std::unique_ptr<Gles2Backend> offscreen = create_backend_or_skip();
  if (!offscreen) return;
  EXPECT_EQ(must_diff(on_screen, render_image(*scene, *offscreen, c, v), 0).pixels_off, 0u);
}

// The shader's Bayer threshold is pixel_codec's: a flat colour between two 565
// levels, dithered on the screen, reads back as dither_565 gives it, pixel by
// pixel, at every position of the 4x4 matrix and under a turn.
TEST(Gles2Screen, TheDitherIsTheSoftwareBackendsPixelForPixel) {
  constexpr std::int32_t width = 9, height = 7;
  const Rgba8 flat{0x45, 0x83, 0xC6, 0xFF};
  for (const Rotation rotation : {Rotation::none, Rotation::cw90}) {
    ScreenBackend screen = make_screen(width, height, rotation, false);
    if (!screen.backend) return;
    RenderTarget target;
    target.color = ColorSurface{nullptr, 0, width, height, PixelFormat::rgb565};
    target.dither = true;
    FrameDesc frame;
    frame.clear.color_value = flat;
    frame.anti_aliasing = AntiAliasing::grid2x2;  // the clear colour too is dithered
    ASSERT_TRUE(screen.backend->begin_frame(target, frame).ok());
    ASSERT_TRUE(screen.backend->end_frame().ok());
    ASSERT_TRUE(screen.context->make_current().ok());
    const Image on_screen = read_screen(width, height, rotation, PixelFormat::xrgb8888);
    for (std::int32_t y = 0; y < height; ++y)
      for (std::int32_t x = 0; x < width; ++x) {
        std::uint8_t packed[2];
        const Rgba8 dithered = pixel_codec::dither_565(flat, x, y);
        encode_row(PixelFormat::rgb565, &dithered, 1, packed);
        Rgba8 expected;
        decode_row(PixelFormat::rgb565, packed, 1, &expected);
        const Rgba8 got = on_screen.pixel(x, y);
        EXPECT_TRUE(got.r == expected.r && got.g == expected.g && got.b == expected.b)
            << "pixel " << x << "," << y << " turned " << rotation_degrees(rotation);
      }
  }
}

// A display's EGL target (display.h: its display, surface and context) drawn
// through EglTargetContext, the pbuffer screen standing in for the display's
// window surface: the frames are those of the context that owns the surface.
TEST(Gles2Screen, ADisplaysEglTargetIsDrawnAsItsOwnContextDraws) {
  const SceneCase c = facet::test::scene_cases[2];
  const apps::DemoScene* scene = apps::find_demo_scene(c.scene);
  ASSERT_NE(scene, nullptr);
  ScreenBackend owner = make_screen(c.width, c.height, Rotation::cw90, false);
  if (!owner.backend) return;
  RenderTarget target;
  target.color = ColorSurface{nullptr, 0, c.width, c.height, PixelFormat::xrgb8888};
  render(*scene, *owner.backend, target, c, AntiAliasing::grid2x2);
  ASSERT_TRUE(owner.context->make_current().ok());
  const Image by_owner = read_screen(c.width, c.height, Rotation::cw90, PixelFormat::xrgb8888);

  EglTargetContext display_context(EglTargetContextDesc{owner.context->display(), owner.context->surface(),
                                                        owner.context->egl_context(),
                                                        ScreenSurface{c.width, c.height, Rotation::cw90}});
  EXPECT_STREQ(display_context.name(), "EGL window surface");
  Gles2BackendDesc desc;
  desc.context = &display_context;
  std::unique_ptr<Gles2Backend> backend = create_backend_or_skip(desc);
  if (!backend) return;
  render(*scene, *backend, target, c, AntiAliasing::grid2x2);
  EXPECT_EQ(backend->info().screen_frames_resolved, 1u);
  ASSERT_TRUE(display_context.make_current().ok());
  EXPECT_EQ(must_diff(read_screen(c.width, c.height, Rotation::cw90, PixelFormat::xrgb8888), by_owner, 0).pixels_off,
            0u);
  EXPECT_EQ(display_context.recreate().code(), ErrorCode::device_unavailable) << "the display owns the context";
}

TEST(Gles2Screen, AScreenTargetHasNoPixelsAndTheScreensSize) {
  ScreenBackend screen = make_screen(16, 8, Rotation::none, false);
  if (!screen.backend) return;
  std::uint32_t pixels[16 * 8] = {};
  RenderTarget with_pixels;
  with_pixels.color = ColorSurface{pixels, 0, 16, 8, PixelFormat::xrgb8888};
  const Status a = screen.backend->begin_frame(with_pixels, FrameDesc{});
  EXPECT_EQ(a.code(), ErrorCode::invalid_argument);
  EXPECT_NE(a.message().find("no pixels"), std::string::npos) << a.message();
  RenderTarget wrong_size;
  wrong_size.color = ColorSurface{nullptr, 0, 8, 16, PixelFormat::xrgb8888};
  const Status b = screen.backend->begin_frame(wrong_size, FrameDesc{});
  EXPECT_EQ(b.code(), ErrorCode::invalid_argument);
  EXPECT_NE(b.message().find("16x8 screen"), std::string::npos) << b.message();
}

}  // namespace
}  // namespace facet::gles2::test

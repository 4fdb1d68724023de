// Anti-aliasing (FrameDesc::anti_aliasing, book 4.3): ordered-grid
// supersampling equals, byte for byte, the frame rendered without it at k
// times the size and box-filtered here (the rounded mean of each k x k block,
// then encoded and dithered at the logical pixel); it is the same in every
// visibility mode and thread count; lines and points are a pixel wide; an
// edge takes the levels of its covered samples; off by default.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <set>
#include <vector>

#include "backends/soft/sample_resolve.h"
#include "backends/soft/soft_backend.h"
#include "runtime/backend/pixel_codec.h"
#include "tests/soft/every_path_scene.h"

namespace facet {
namespace {

using soft::SoftBackend;
using soft::SoftBackendDesc;
using soft::Visibility;

int samples(AntiAliasing aa) { return aa == AntiAliasing::grid2x2 ? 2 : 4; }

// Frame f of the scene, triangles only, into a new image of w x h pixels.
std::vector<std::uint8_t> render_full(std::int32_t w, std::int32_t h, PixelFormat format, bool dither, AntiAliasing aa,
                                      int f, bool lines_and_points) {
  SoftBackend backend;
  test::EveryPathScene scene(backend);
  if (!lines_and_points) scene.leave_out_lines_and_points();
  std::vector<std::uint8_t> pixels(std::size_t(w) * h * bytes_per_pixel(format));
  RenderTarget target;
  target.color = {pixels.data(), 0, w, h, format};
  target.dither = dither;
  FrameDesc frame = scene.frame();
  frame.anti_aliasing = aa;
  EXPECT_TRUE(backend.begin_frame(target, frame).ok());
  scene.draw(f, f % 2 == 1);
  EXPECT_TRUE(backend.end_frame().ok());
  return pixels;
}

// The test's own resolve of a k-times image in 8 bits a channel.
std::vector<std::uint8_t> box_filtered(const std::vector<std::uint8_t>& big, PixelFormat big_format, int k,
                                       std::int32_t w, std::int32_t h, PixelFormat format, bool dither) {
  std::vector<std::uint8_t> out(std::size_t(w) * h * bytes_per_pixel(format));
  std::vector<Rgba8> row(std::size_t(w) * k);
  for (std::int32_t y = 0; y < h; ++y)
    for (std::int32_t x = 0; x < w; ++x) {
      int sum[4] = {};
      for (int j = 0; j < k; ++j) {
        Rgba8 c[16];
        decode_row(big_format, &big[(std::size_t(y * k + j) * w * k + std::size_t(x) * k) * 4], k, c);
        for (int i = 0; i < k; ++i) sum[0] += c[i].r, sum[1] += c[i].g, sum[2] += c[i].b, sum[3] += c[i].a;
      }
      const int n = k * k;
      Rgba8 mean{std::uint8_t((sum[0] + n / 2) / n), std::uint8_t((sum[1] + n / 2) / n),
                 std::uint8_t((sum[2] + n / 2) / n), std::uint8_t((sum[3] + n / 2) / n)};
      if (dither) mean = pixel_codec::dither_565(mean, x, y);
      encode_row(format, &mean, 1, &out[(std::size_t(y) * w + x) * bytes_per_pixel(format)]);
    }
  return out;
}

struct ReferenceCase {
  AntiAliasing aa;
  PixelFormat format;
  bool dither;
};

class AntiAliasingReference : public ::testing::TestWithParam<ReferenceCase> {};

TEST_P(AntiAliasingReference, IsTheBoxFilteredSupersampledFrame) {
  const ReferenceCase& c = GetParam();
  constexpr std::int32_t w = 37, h = 29;
  const int k = samples(c.aa);
  const PixelFormat big_format = soft::sample_format(c.format);
  for (int f = 0; f < 2; ++f) {
    const std::vector<std::uint8_t> aa = render_full(w, h, c.format, c.dither, c.aa, f, false);
    const std::vector<std::uint8_t> big = render_full(w * k, h * k, big_format, false, AntiAliasing::none, f, false);
    EXPECT_EQ(aa, box_filtered(big, big_format, k, w, h, c.format, c.dither)) << "frame " << f;
    EXPECT_NE(aa, render_full(w, h, c.format, c.dither, AntiAliasing::none, f, false)) << "it changed the picture";
  }
}

constexpr ReferenceCase reference_cases[] = {
    {AntiAliasing::grid2x2, PixelFormat::xrgb8888, false}, {AntiAliasing::grid4x4, PixelFormat::xrgb8888, false},
    {AntiAliasing::grid2x2, PixelFormat::rgb565, true},    {AntiAliasing::grid4x4, PixelFormat::argb8888, false},
    {AntiAliasing::grid2x2, PixelFormat::bgr565, false},
};

INSTANTIATE_TEST_SUITE_P(Soft, AntiAliasingReference, ::testing::ValuesIn(reference_cases),
                         [](const ::testing::TestParamInfo<ReferenceCase>& info) {
                           const ReferenceCase& c = info.param;
                           return std::string(c.aa == AntiAliasing::grid2x2 ? "grid2x2_" : "grid4x4_") +
                                  pixel_format_name(c.format) + (c.dither ? "_dither" : "");
                         });

// The bands a banded backend flushes, copied into one image.
struct Sink {
  std::int32_t width;
  int bpp;
  std::vector<std::uint8_t> pixels;
  static void flush(const soft::Band& band, void* user) {
    Sink& s = *static_cast<Sink*>(user);
    for (std::int32_t y = 0; y < band.lines; ++y)
      std::memcpy(&s.pixels[(std::size_t(band.y + y) * s.width + band.x) * s.bpp],
                  band.pixels + std::int64_t(y) * band.stride_bytes, std::size_t(band.width) * s.bpp);
  }
};

// Lines and points included: every mode gives full mode's anti-aliased bytes.
TEST(AntiAliasing, IsTheSameInEveryVisibilityMode) {
  constexpr std::int32_t w = 53, h = 41;
  struct Mode {
    Visibility visibility;
    std::uint32_t lines, threads;
  };
  for (const AntiAliasing aa : {AntiAliasing::grid2x2, AntiAliasing::grid4x4})
    for (const PixelFormat format : {PixelFormat::xrgb8888, PixelFormat::rgb565})
      for (int f = 0; f < 2; ++f) {
        const std::vector<std::uint8_t> full = render_full(w, h, format, true, aa, f, true);
        for (const Mode m : {Mode{Visibility::band, 7, 1}, Mode{Visibility::band, 1, 3},
                             Mode{Visibility::scanline, 1, 2}, Mode{Visibility::scanline, 16, 1}}) {
          Sink sink{w, bytes_per_pixel(format), std::vector<std::uint8_t>(full.size())};
          SoftBackendDesc desc;
          desc.visibility = m.visibility;
          desc.band_lines = m.lines;
          desc.threads = m.threads;
          desc.flush = &Sink::flush;
          desc.flush_user = &sink;
          SoftBackend backend(desc);
          test::EveryPathScene scene(backend);
          RenderTarget target;
          target.color = {nullptr, 0, w, h, format};
          target.dither = true;
          FrameDesc frame = scene.frame();
          frame.anti_aliasing = aa;
          ASSERT_TRUE(backend.begin_frame(target, frame).ok());
          scene.draw(f, f % 2 == 1);
          ASSERT_TRUE(backend.end_frame().ok());
          EXPECT_EQ(sink.pixels, full) << "samples " << samples(aa) << ", mode " << int(m.visibility) << " lines "
                                       << m.lines << " threads " << m.threads << ", frame " << f;
        }
      }
}

// One frame of white unlit lines or points on black at w x h in XRGB8888.
std::vector<std::uint8_t> draw_white(PrimitiveTopology topology, const std::vector<float>& positions, AntiAliasing aa,
                                     std::int32_t w, std::int32_t h) {
  SoftBackend backend;
  MeshDesc md;
  md.positions = positions.data();
  md.vertex_count = std::uint32_t(positions.size() / 3);
  md.topology = topology;
  MaterialDesc material;
  material.unlit = true;
  DrawDesc draw;
  draw.mesh = *backend.create_mesh(md);
  draw.material = *backend.create_material(material);
  std::vector<std::uint8_t> pixels(std::size_t(w) * h * 4);
  RenderTarget target;
  target.color = {pixels.data(), 0, w, h, PixelFormat::xrgb8888};
  FrameDesc frame;
  frame.anti_aliasing = aa;
  EXPECT_TRUE(backend.begin_frame(target, frame).ok());
  backend.draw(draw);
  EXPECT_TRUE(backend.end_frame().ok());
  return pixels;
}

// A horizontal and a vertical line through pixel centres, and two points on
// pixel centres. Anti-aliased, each is a pixel wide, every sample of its
// pixels covered; a line's ends, on pixel centres, cover half of their
// pixels' samples (the samples before the end, as the end rule wants at
// sample level), where without it the first pixel is whole and the last left out.
TEST(AntiAliasing, LinesAndPointsStayAPixelWide) {
  constexpr std::int32_t w = 20, h = 20;
  // NDC of pixel centres: x = (2 px + 1) / 20 - 1, y = 1 - (2 py + 1) / 20.
  auto ndc_x = [](int px) { return (2.0f * float(px) + 1.0f) / 20.0f - 1.0f; };
  auto ndc_y = [](int py) { return 1.0f - (2.0f * float(py) + 1.0f) / 20.0f; };
  const std::vector<float> lines = {ndc_x(2), ndc_y(5), 0, ndc_x(17), ndc_y(5),  0,
                                    ndc_x(9), ndc_y(8), 0, ndc_x(9),  ndc_y(18), 0};
  const std::vector<float> points = {ndc_x(3), ndc_y(3), 0, ndc_x(15), ndc_y(12), 0};
  // What each pixel holds: blue channel, 0..255.
  auto expected_lines = [](int x, int y, bool aa) {
    if (y == 5 && x >= 2 && x <= 17) return aa && (x == 2 || x == 17) ? 128 : (!aa && x == 17 ? 0 : 255);
    if (x == 9 && y >= 8 && y <= 18) return aa && (y == 8 || y == 18) ? 128 : (!aa && y == 18 ? 0 : 255);
    return 0;
  };
  for (const AntiAliasing aa : {AntiAliasing::none, AntiAliasing::grid2x2, AntiAliasing::grid4x4}) {
    const std::vector<std::uint8_t> image = draw_white(PrimitiveTopology::lines, lines, aa, w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        ASSERT_EQ(image[std::size_t(y * w + x) * 4], expected_lines(x, y, aa != AntiAliasing::none))
            << "pixel " << x << "," << y << " anti-aliasing " << int(aa);
    EXPECT_EQ(draw_white(PrimitiveTopology::points, points, aa, w, h),
              draw_white(PrimitiveTopology::points, points, AntiAliasing::none, w, h))
        << "points: one whole pixel each";
  }
}

// A white triangle's slanted edge on black: every pixel is one of the k*k + 1
// levels a mean of covered samples can be, and the edge takes several.
TEST(AntiAliasing, EdgePixelsTakeTheLevelsOfTheirCoveredSamples) {
  const std::vector<float> triangle = {-0.9f, -0.8f, 0, 0.85f, -0.3f, 0, -0.2f, 0.9f, 0};
  for (const AntiAliasing aa : {AntiAliasing::grid2x2, AntiAliasing::grid4x4}) {
    const int n = samples(aa) * samples(aa);
    std::set<int> allowed;
    for (int covered = 0; covered <= n; ++covered) allowed.insert((covered * 255 + n / 2) / n);
    const std::vector<std::uint8_t> image = draw_white(PrimitiveTopology::triangles, triangle, aa, 31, 23);
    std::set<int> seen;
    for (std::size_t i = 0; i < image.size(); i += 4) {
      ASSERT_TRUE(allowed.count(image[i])) << "level " << int(image[i]);
      seen.insert(image[i]);
    }
    EXPECT_GE(seen.size(), std::size_t(n == 4 ? 5 : 10)) << "the edges are graded";
    EXPECT_TRUE(seen.count(0) && seen.count(255));
  }
}

TEST(AntiAliasing, ReportsItsSamplesAndRefusesTooLargeAViewport) {
  soft::SoftBackendDesc desc;
  desc.visibility = Visibility::band;
  desc.band_lines = 8;
  Sink sink{100, 2, std::vector<std::uint8_t>(100 * 60 * 2)};
  desc.flush = &Sink::flush;
  desc.flush_user = &sink;
  SoftBackend banded(desc);
  RenderTarget target;
  target.color = {nullptr, 0, 100, 60, PixelFormat::rgb565};
  target.depth.format = DepthFormat::d16;
  FrameDesc frame;
  frame.anti_aliasing = AntiAliasing::grid2x2;
  ASSERT_TRUE(banded.begin_frame(target, frame).ok());
  ASSERT_TRUE(banded.end_frame().ok());
  const soft::SoftMemory m = banded.memory();
  EXPECT_EQ(m.samples, 200u * 16 * 4) << "2x2 samples of a band, 8 bits a channel";
  EXPECT_EQ(m.depth, 200u * 16 * 2);
  EXPECT_EQ(m.color, 100u * 8 * 2) << "the band the samples resolve into";

  SoftBackend full;
  std::vector<std::uint32_t> pixels(3000 * 2);
  RenderTarget wide;
  wide.color = {pixels.data(), 0, 3000, 2, PixelFormat::xrgb8888};
  frame.anti_aliasing = AntiAliasing::grid4x4;
  const Status s = full.begin_frame(wide, frame);
  EXPECT_EQ(s.code(), ErrorCode::out_of_range);
  EXPECT_NE(s.message().find("anti-aliasing"), std::string::npos) << s.message();
  frame.anti_aliasing = AntiAliasing::grid2x2;  // 6000 samples wide is within the limit
  ASSERT_TRUE(full.begin_frame(wide, frame).ok());
  ASSERT_TRUE(full.end_frame().ok());
  EXPECT_EQ(FrameDesc{}.anti_aliasing, AntiAliasing::none) << "off by default";
}

}  // namespace
}  // namespace facet

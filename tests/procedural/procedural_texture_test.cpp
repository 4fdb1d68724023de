// Procedural textures (book chapter 11): descriptor checks, the texel layout,
// marble and wood against their formulas, listing 11.3's dots at known texels,
// tiling, and a committed hash of a marble texture. The hash is one constant for
// the float and the fixed-point build, since generation is integer only: run on
// every CPU the suite runs on (qemu for ARM), it checks that each makes the same
// bytes.
#include "runtime/assets/procedural/procedural_texture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

#include "runtime/math/noise.h"

namespace facet {
namespace {

constexpr double two_pi = 6.283185307179586;

std::uint64_t fnv1a(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (std::uint8_t b : bytes) {
    h ^= b;
    h *= 0x100000001b3ull;
  }
  return h;
}

const std::uint8_t* texel(const ProceduralImage& image, std::uint32_t x, std::uint32_t y) {
  return &image.rgba8[(std::size_t{y} * image.width + x) * 4];
}

ProceduralImage generate(const ProceduralTextureDesc& desc) {
  Result<ProceduralImage> image = generate_procedural_texture(desc);
  EXPECT_TRUE(image.ok()) << image.error().message;
  return image.ok() ? *image : ProceduralImage{};
}

double centre(std::uint32_t i, std::uint32_t n) { return (i + 0.5) / n; }

TEST(ProceduralTexture, RefusesSizesOutsideOneTo4096) {
  for (auto [w, h] : {std::pair{0u, 8u}, {8u, 0u}, {4097u, 8u}, {8u, 4097u}}) {
    ProceduralTextureDesc desc;
    desc.width = w;
    desc.height = h;
    Result<ProceduralImage> image = generate_procedural_texture(desc);
    ASSERT_FALSE(image.ok()) << w << "x" << h;
    EXPECT_EQ(image.code(), ErrorCode::invalid_argument);
    EXPECT_NE(image.error().message.find("width and height"), std::string::npos) << image.error().message;
  }
  ProceduralTextureDesc largest;
  largest.pattern = ProceduralPattern::dots;
  largest.width = 4096;
  largest.height = 1;
  EXPECT_TRUE(generate_procedural_texture(largest).ok());
}

TEST(ProceduralTexture, RefusesFieldsOutsideTheirRangesNamingThem) {
  const auto refused = [](ProceduralTextureDesc desc, const char* field) {
    Result<ProceduralImage> image = generate_procedural_texture(desc);
    ASSERT_EQ(image.code(), ErrorCode::invalid_argument) << field;
    EXPECT_NE(image.error().message.find(field), std::string::npos) << image.error().message;
  };
  ProceduralTextureDesc d;
  d.scale = 0;
  refused(d, "scale");
  d.scale = std::nanf("");
  refused(d, "scale");
  d = {};
  d.w = 2000;
  refused(d, "w must");
  d = {};
  d.distortion = -1;
  refused(d, "distortion");
  d = {};
  d.octaves = 0;
  refused(d, "octaves");
  d.octaves = 17;
  refused(d, "octaves");
  d = {};
  d.tileable = true;
  d.scale = 2.5f;
  refused(d, "integer scale");
  d.pattern = ProceduralPattern::wood;
  d.scale = 2;
  refused(d, "wood");
  d.pattern = ProceduralPattern::dots;
  d.scale = 4;  // 3.2 cells
  refused(d, "scale * 0.8");
  d.scale = 5;
  EXPECT_TRUE(generate_procedural_texture(d).ok());
}

TEST(ProceduralTexture, FillsRowsTopToBottomAsATextureDesc) {
  ProceduralTextureDesc desc;
  desc.width = 7;
  desc.height = 3;
  const ProceduralImage image = generate(desc);
  EXPECT_EQ(image.width, 7u);
  EXPECT_EQ(image.height, 3u);
  ASSERT_EQ(image.rgba8.size(), 7u * 3u * 4u);
  const TextureDesc t = image.desc("marble");
  EXPECT_EQ(t.pixels, image.rgba8.data());
  EXPECT_EQ(t.width, 7u);
  EXPECT_EQ(t.height, 3u);
  EXPECT_EQ(t.format, TextureFormat::rgba8);
  EXPECT_STREQ(t.label, "marble");
}

// The committed picture: the same 64x64 marble bytes in every build on every CPU.
TEST(ProceduralTexture, MarbleHasItsCommittedHash) {
  ProceduralTextureDesc desc;
  desc.pattern = ProceduralPattern::marble;
  desc.seed = 7;
  desc.color0 = {40, 30, 30, 255};
  desc.color1 = {235, 230, 220, 255};
  desc.scale = 4;
  desc.octaves = 4;
  const ProceduralImage image = generate(desc);
  EXPECT_EQ(fnv1a(image.rgba8), 0x774a6a9300f82b4dull);
}

// distortion 0 leaves marble's stripes: 0.5 (1 + sin(2 pi u scale)).
TEST(ProceduralTexture, UndistortedMarbleIsItsSineStripes) {
  ProceduralTextureDesc desc;
  desc.pattern = ProceduralPattern::marble;
  desc.width = 50;
  desc.height = 3;
  desc.scale = 3;
  desc.distortion = 0;
  const ProceduralImage image = generate(desc);
  for (std::uint32_t y = 0; y < 3; ++y)
    for (std::uint32_t x = 0; x < 50; ++x) {
      const double expected = 255 * 0.5 * (1 + std::sin(two_pi * 3 * centre(x, 50)));
      ASSERT_NEAR(texel(image, x, y)[0], expected, 1.0) << x;
      ASSERT_EQ(texel(image, x, y)[3], 255);
    }
}

// distortion 0 leaves wood's rings: a triangle wave of the distance from the centre.
TEST(ProceduralTexture, UndistortedWoodIsRingsAroundTheCentre) {
  ProceduralTextureDesc desc;
  desc.pattern = ProceduralPattern::wood;
  desc.width = 40;
  desc.height = 30;
  desc.scale = 6;
  desc.distortion = 0;
  const ProceduralImage image = generate(desc);
  for (std::uint32_t y = 0; y < 30; ++y)
    for (std::uint32_t x = 0; x < 40; ++x) {
      const double r = 6 * std::hypot(centre(x, 40) - 0.5, centre(y, 30) - 0.5);
      const double frac = r - std::floor(r);
      ASSERT_NEAR(texel(image, x, y)[1], 255 * (1 - std::abs(2 * frac - 1)), 1.0) << x << " " << y;
    }
}

TEST(ProceduralTexture, NoisePatternIsTheRemappedNoise) {
  ProceduralTextureDesc desc;
  desc.pattern = ProceduralPattern::noise;
  desc.width = 16;
  desc.height = 16;
  desc.seed = 3;
  desc.scale = 2;
  const ProceduralImage image = generate(desc);
  const PerlinNoise noise(3);
  for (std::uint32_t y = 0; y < 16; ++y)
    for (std::uint32_t x = 0; x < 16; ++x) {
      const double n =
          noise.noise({(2 * (2 * x + 1) * noise_one) / 32, (2 * (2 * y + 1) * noise_one) / 32, noise_one / 2}) /
          double(noise_one);
      ASSERT_NEAR(texel(image, x, y)[2], 255 * std::clamp(0.5 * (n + 1), 0.0, 1.0), 1.0);
    }
}

// Listing 11.3 at scale 5: 4 cells across 64 texels, so dot centres lie between
// texels 16k + 7 and 16k + 8. w = 0.5 cuts each sphere through its centre.
TEST(ProceduralTexture, DotsCoverTheirCentresAndLeaveTheCornersWithASoftEdge) {
  ProceduralTextureDesc desc;
  desc.pattern = ProceduralPattern::dots;
  desc.color0 = {10, 20, 30, 255};
  desc.color1 = {255, 0, 0, 255};
  desc.scale = 5;
  const ProceduralImage image = generate(desc);
  const auto expect_color = [&](std::uint32_t x, std::uint32_t y, const Rgba8Texel& c) {
    const std::uint8_t* t = texel(image, x, y);
    EXPECT_EQ((Rgba8Texel{t[0], t[1], t[2], t[3]}), c) << x << " " << y;
  };
  for (std::uint32_t k = 0; k < 4; ++k)
    for (std::uint32_t j = 0; j < 4; ++j) {
      for (std::uint32_t dx : {7u, 8u})
        for (std::uint32_t dy : {7u, 8u}) expect_color(16 * k + dx, 16 * j + dy, desc.color1);
      for (std::uint32_t cx : {0u, 15u})
        for (std::uint32_t cy : {0u, 15u}) expect_color(16 * k + cx, 16 * j + cy, desc.color0);
    }
  // Texel (12, 7): 0.28298 from the centre, 0.6596 of the way across the edge ramp.
  const double r = std::hypot(12.5 / 16 - 0.5, 7.5 / 16 - 0.5);
  const double spot = 1 - (r - 0.25) / 0.05;
  EXPECT_NEAR(texel(image, 12, 7)[0], 10 + (255 - 10) * spot, 1.0);
  EXPECT_NEAR(texel(image, 12, 7)[2], 30 - 30 * spot, 1.0);
  // Away from w = 0.5 the cut is smaller; at w = 0 (the cell's face) no dot is left.
  desc.w = 0;
  const ProceduralImage face = generate(desc);
  for (std::size_t i = 0; i < face.rgba8.size(); i += 4) ASSERT_EQ(face.rgba8[i], 10) << i / 4;
}

// Tileable: the seam between the last column and the first (and last row and
// first) changes no more than neighbouring texels do elsewhere.
TEST(ProceduralTexture, TileableTurbulenceHasNoSeam) {
  ProceduralTextureDesc desc;
  desc.pattern = ProceduralPattern::turbulence;
  desc.scale = 4;
  desc.tileable = true;
  const ProceduralImage image = generate(desc);
  const auto step = [&](std::uint32_t x0, std::uint32_t y0, std::uint32_t x1, std::uint32_t y1) {
    return std::abs(int(texel(image, x0, y0)[0]) - int(texel(image, x1, y1)[0]));
  };
  int seam = 0, inner = 0;
  for (std::uint32_t i = 0; i < 64; ++i) {
    seam = std::max({seam, step(63, i, 0, i), step(i, 63, i, 0)});
    for (std::uint32_t j = 0; j + 1 < 64; ++j) inner = std::max({inner, step(j, i, j + 1, i), step(i, j, i, j + 1)});
  }
  EXPECT_LE(seam, inner);
  EXPECT_GT(inner, 0);
}

TEST(ProceduralTexture, TheSeedChoosesTheNoise) {
  ProceduralTextureDesc desc;
  desc.seed = 11;
  const ProceduralImage a = generate(desc), b = generate(desc);
  desc.seed = 12;
  const ProceduralImage c = generate(desc);
  EXPECT_EQ(a.rgba8, b.rgba8);
  EXPECT_NE(a.rgba8, c.rgba8);
}

}  // namespace
}  // namespace facet

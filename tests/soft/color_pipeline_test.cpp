// The colour pipeline (color_pipeline.h, fragment.h): the tables against the
// sRGB transfer functions, the round trips that must be exact, and the edges
// (0, 1, mid-grey) through every texture format and into RGB565 and XRGB8888
// targets.
#include "backends/soft/color_pipeline.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "backends/soft/fragment.h"
#include "backends/soft/soft_texture.h"
#include "runtime/backend/pixel_codec.h"

namespace facet::soft {
namespace {

double linear_to_srgb(double l) { return l <= 0.0031308 ? 12.92 * l : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055; }
double srgb_to_linear(double s) { return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4); }

TEST(ColorPipeline, EncodeTableIsTheRoundedTransferFunction) {
  for (std::int32_t i = 0; i <= linear_one; ++i) {
    const double exact = linear_to_srgb(double(i) / linear_one) * 255.0;
    EXPECT_EQ(srgb_encode_table[i], std::uint8_t(std::floor(exact + 0.5))) << "linear " << i << "/4080";
  }
  EXPECT_EQ(encode_srgb(0), 0);
  EXPECT_EQ(encode_srgb(linear_one), 255);
  // Linear 0.5 is sRGB 0.7354 -> 187.5 -> 188; linear 0.2159 is sRGB mid-grey 128.
  EXPECT_EQ(encode_srgb(linear_one / 2), 188);
  EXPECT_EQ(encode_srgb(std::int32_t(std::lround(srgb_to_linear(128 / 255.0) * linear_one))), 128);
}

TEST(ColorPipeline, DecodeTablesAreTheRoundedTransferFunctions) {
  for (int s = 0; s < 256; ++s) {
    EXPECT_EQ(srgb_decode_table[s], std::uint32_t(std::floor(srgb_to_linear(s / 255.0) * 65536.0 + 0.5))) << s;
    EXPECT_EQ(linear_decode_table[s], std::uint32_t(std::floor(s * 65536.0 / 255.0 + 0.5))) << s;
  }
  EXPECT_EQ(srgb_decode_table[0], 0u);
  EXPECT_EQ(srgb_decode_table[255], std::uint32_t(decoded_one));
  EXPECT_EQ(srgb_decode_table[128], 14147u);  // 0.215861 x 65536 = 14146.6
}

// A white surface shows every texel exactly as stored: decode, multiply by one,
// encode is the identity on all 256 values.
TEST(ColorPipeline, WhiteTimesTexelIsTheTexel) {
  for (int s = 0; s < 256; ++s) EXPECT_EQ(encode_srgb(modulate_linear(linear_one, srgb_decode_table[s])), s) << s;
}

TEST(ColorPipeline, VaryingsBecomeLinearEightFour) {
  EXPECT_EQ(linear_from_varying(0), 0);
  EXPECT_EQ(linear_from_varying(std::int64_t(255) << 16), linear_one);
  EXPECT_EQ(linear_from_varying(std::int64_t(300) << 16), linear_one);  // clamped
  EXPECT_EQ(linear_from_varying(-(std::int64_t(1) << 16)), 0);
  EXPECT_EQ(linear_from_varying(std::int64_t(1) << 11), 1);  // 1/16 of a level rounds up
  EXPECT_EQ(linear_from_varying((std::int64_t(1) << 11) - 1), 0);
}

// A 1x1 texture of the given format and bytes, sampled nearest by a fragment of
// linear colour c, stored into a one-pixel target of the given format.
template <PixelFormat Target>
Rgba8 fragment_through(TextureFormat format, std::vector<std::uint8_t> texel, LinearColor c,
                       TextureColorSpace space = TextureColorSpace::srgb) {
  TextureDesc desc;
  desc.pixels = texel.data();
  desc.width = desc.height = 1;
  desc.format = format;
  desc.color_space = space;
  const SoftTexture texture = make_soft_texture(desc);
  RasterState state;
  state.texture = &texture;
  const Rgba8 shaded = textured_color(state, c, 0, 0);
  std::uint8_t stored[4] = {};
  using Codec = pixel_codec::PixelCodec<Target>;
  Codec::encode(shaded, stored);
  return Codec::decode(stored);
}

constexpr LinearColor white{linear_one, linear_one, linear_one, 255};
constexpr LinearColor black{0, 0, 0, 255};

TEST(ColorPipeline, EdgesThroughEveryTextureFormatIntoXrgb8888) {
  constexpr auto X = PixelFormat::xrgb8888;
  // 0 and 255 stay 0 and 255; mid-grey 128 stays 128 under white, black stays black.
  for (std::uint8_t s : {std::uint8_t(0), std::uint8_t(128), std::uint8_t(255)}) {
    const Rgba8 rgba = fragment_through<X>(TextureFormat::rgba8, {s, s, s, 255}, white);
    EXPECT_EQ(rgba.r, s);
    EXPECT_EQ(rgba.b, s);
    EXPECT_EQ(fragment_through<X>(TextureFormat::l8, {s}, white).g, s);
    EXPECT_EQ(fragment_through<X>(TextureFormat::la88, {s, 255}, white).r, s);
    EXPECT_EQ(fragment_through<X>(TextureFormat::rgba8, {s, s, s, 255}, black).r, 0);
  }
  // 565: full and zero fields are exact; 5-bit 16 widens to 132, shown as 132.
  const std::uint16_t mid565 = std::uint16_t(16 << 11 | 33 << 5 | 16);
  std::vector<std::uint8_t> bytes(2);
  std::memcpy(bytes.data(), &mid565, 2);
  const Rgba8 mid = fragment_through<X>(TextureFormat::rgb565, bytes, white);
  EXPECT_EQ(mid.r, pixel_codec::expand5(16));
  EXPECT_EQ(mid.g, pixel_codec::expand6(33));
  const std::uint16_t full = 0xFFFF;
  std::memcpy(bytes.data(), &full, 2);
  EXPECT_EQ(fragment_through<X>(TextureFormat::rgb565, bytes, white).b, 255);
}

// Half light on a mid-grey texel: linear 0.2159 x 0.5 = 0.1079 is sRGB 0.3622 = 92.4 -> 92.
TEST(ColorPipeline, ModulationHappensInLinearLight) {
  const LinearColor half{linear_one / 2, linear_one / 2, linear_one / 2, 255};
  const double expected = linear_to_srgb(srgb_to_linear(128 / 255.0) * 0.5) * 255.0;
  EXPECT_NEAR(fragment_through<PixelFormat::xrgb8888>(TextureFormat::rgba8, {128, 128, 128, 255}, half).r, expected,
              0.5 + 1e-9);
  EXPECT_EQ(fragment_through<PixelFormat::xrgb8888>(TextureFormat::rgba8, {128, 128, 128, 255}, half).r, 92);
  // A linear texture multiplies as stored: 128/255 x 0.5 = 0.251 linear -> sRGB 137.
  EXPECT_EQ(fragment_through<PixelFormat::xrgb8888>(TextureFormat::l8, {128}, half, TextureColorSpace::linear).r,
            std::uint8_t(std::floor(linear_to_srgb(128 / 255.0 * 0.5) * 255.0 + 0.5)));
}

TEST(ColorPipeline, AlphaIsNotEncoded) {
  const LinearColor half_alpha{linear_one, linear_one, linear_one, 128};
  const Rgba8 c = fragment_through<PixelFormat::argb8888>(TextureFormat::la88, {255, 128}, half_alpha);
  EXPECT_EQ(c.a, 64);  // 128 x 128 / 255, rounded
  EXPECT_EQ(c.r, 255);
}

TEST(ColorPipeline, EdgesIntoRgb565) {
  constexpr auto T = PixelFormat::rgb565;
  const Rgba8 w = fragment_through<T>(TextureFormat::rgba8, {255, 255, 255, 255}, white);
  EXPECT_EQ(w.r, 255);
  EXPECT_EQ(w.g, 255);
  const Rgba8 k = fragment_through<T>(TextureFormat::rgba8, {0, 0, 0, 255}, white);
  EXPECT_EQ(k.r, 0);
  // Mid-grey 128 is stored as 5-bit 16 / 6-bit 32: read back 132 and 130.
  const Rgba8 m = fragment_through<T>(TextureFormat::rgba8, {128, 128, 128, 255}, white);
  EXPECT_EQ(m.r, pixel_codec::expand5(128 >> 3));
  EXPECT_EQ(m.g, pixel_codec::expand6(128 >> 2));
}

TEST(ColorPipeline, UntexturedFragmentsAreEncoded) {
  RasterState state;
  std::int64_t varyings[max_varyings] = {};
  varyings[varying_r] = std::int64_t(255) << 16;
  varyings[varying_g] = std::int64_t(255) << 15;  // linear 0.5
  varyings[varying_b] = 0;
  varyings[varying_a] = std::int64_t(255) << 16;
  const Rgba8 c = fragment_color(state, varyings);
  EXPECT_EQ(c.r, 255);
  EXPECT_EQ(c.g, 188);
  EXPECT_EQ(c.b, 0);
  EXPECT_EQ(c.a, 255);
  // A flat colour is encoded once, when it is set.
  set_flat_color(state, LinearColor{linear_one / 2, 0, linear_one, 200});
  state.flat = true;
  EXPECT_EQ(fragment_color(state, varyings).r, 188);
  EXPECT_EQ(fragment_color(state, varyings).a, 200);
}

}  // namespace
}  // namespace facet::soft

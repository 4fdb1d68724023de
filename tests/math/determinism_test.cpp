// Exact bits of facet's float trig, a projection, a rotation and the fixed-point
// sine, recorded once on x86-64 (identical at -O0 and -O2). They must come out the
// same on every CPU and compiler facet supports: a difference means something
// (FMA contraction, x87 excess precision, a libm call) crept into setup math.
// Change them only with a deliberate change to the algorithms.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>

#include "runtime/math/fixed.h"
#include "runtime/math/transform.h"
#include "runtime/math/trig.h"

namespace facet::math {
namespace {

std::uint32_t bits(float v) { return std::bit_cast<std::uint32_t>(v); }

struct TrigBits {
  float x;
  std::uint32_t sin, cos, tan;
};

TEST(Determinism, FloatTrigBits) {
  const TrigBits expected[] = {
      {0.5f, 0x3EF57744u, 0x3F60A940u, 0x3F0BDA7Bu},       {1.0f, 0x3F576AA5u, 0x3F0A5140u, 0x3FC75924u},
      {2.0f, 0x3F68C7B7u, 0xBED51132u, 0xC00BD7B2u},       {-3.0f, 0xBE1081C3u, 0xBF7D7026u, 0x3E11F7B8u},
      {100.0f, 0xBF01A12Eu, 0x3F5CC0EEu, 0xBF1653A7u},     {65535.5f, 0x3F7412B7u, 0xBE9A753Eu, 0xC04A43B3u},
      {1234567.0f, 0x3EBA997Au, 0xBF6E6492u, 0xBEC8619Fu},
  };
  for (const TrigBits& e : expected) {
    EXPECT_EQ(bits(math::sin(e.x)), e.sin) << e.x;
    EXPECT_EQ(bits(math::cos(e.x)), e.cos) << e.x;
    EXPECT_EQ(bits(math::tan(e.x)), e.tan) << e.x;
  }
}

TEST(Determinism, TransformBits) {
  const glm::mat4 p = perspective(1.0f, 1.5f, 0.1f, 100.0f);
  EXPECT_EQ(bits(p[0][0]), 0x3F9C339Du);
  EXPECT_EQ(bits(p[1][1]), 0x3FEA4D6Cu);
  EXPECT_EQ(bits(p[2][2]), 0xBF80419Au);
  EXPECT_EQ(bits(p[3][2]), 0xBE4D0148u);
  const glm::mat4 r = rotate(0.7f, {1.0f, 2.0f, -2.0f});
  const std::uint32_t expected[3][3] = {{0x3F4A7D10u, 0xBEC12322u, 0xBEF6A612u},
                                        {0x3EF6A612u, 0x3F5E8E2Au, 0x3DE1BD74u},
                                        {0x3EC12322u, 0xBEA3753Du, 0x3F5E8E2Au}};
  for (int c = 0; c < 3; ++c)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(bits(r[c][k]), expected[c][k]) << c << "," << k;
}

TEST(Determinism, FixedSineRaws) {
  EXPECT_EQ(sin(Fixed16(0.5f)).raw(), 31419);
  EXPECT_EQ(cos(Fixed16(0.5f)).raw(), 57513);
  EXPECT_EQ(sin(Fixed16(-2.0f)).raw(), -59592);
  EXPECT_EQ(cos(Fixed16(-2.0f)).raw(), -27273);
  EXPECT_EQ(sin(Fixed16(30000.0f)).raw(), -52603);
  EXPECT_EQ(cos(Fixed16(30000.0f)).raw(), -39088);
}

}  // namespace
}  // namespace facet::math

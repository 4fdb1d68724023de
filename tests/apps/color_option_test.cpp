// --background's colour: six or eight hex digits, nothing else.
#include "apps/common/color_option.h"

#include <gtest/gtest.h>

namespace facet::apps {
namespace {

TEST(ParseHexColor, ReadsRgbAndRgbaInEitherCase) {
  EXPECT_EQ(parse_hex_color("ff000080"), (Rgba8{0xFF, 0x00, 0x00, 0x80}));
  EXPECT_EQ(parse_hex_color("12aB5c"), (Rgba8{0x12, 0xAB, 0x5C, 0xFF}));  // alpha defaults to opaque
  EXPECT_EQ(parse_hex_color("00000000"), (Rgba8{0, 0, 0, 0}));
}

TEST(ParseHexColor, RefusesEverythingElse) {
  for (const char* text : {"", "fff", "ff00", "ff0000f", "ff0000ff0", "#ff0000", "0xff0000", "gg0000", "ff 000",
                           "+f0000", "+f000000", "-1000000", "ff00 0ff", "ff0000 ", " ff0000"})
    EXPECT_FALSE(parse_hex_color(text).has_value()) << "'" << text << "'";
}

}  // namespace
}  // namespace facet::apps

#include "apps/common/color_option.h"

#include <charconv>
#include <cstdint>

namespace facet::apps {
namespace {

std::optional<std::uint8_t> parse_hex_byte(std::string_view two_digits) {
  std::uint8_t value = 0;
  const char* end = two_digits.data() + two_digits.size();
  const auto [stop, error] = std::from_chars(two_digits.data(), end, value, 16);
  if (error != std::errc{} || stop != end) return std::nullopt;
  return value;
}

}  // namespace

std::optional<Rgba8> parse_hex_color(std::string_view text) {
  if (text.size() != 6 && text.size() != 8) return std::nullopt;
  std::uint8_t channels[4] = {0, 0, 0, 0xFF};
  for (std::size_t i = 0; i < text.size() / 2; ++i) {
    const std::optional<std::uint8_t> byte = parse_hex_byte(text.substr(2 * i, 2));
    if (!byte) return std::nullopt;
    channels[i] = *byte;
  }
  return Rgba8{channels[0], channels[1], channels[2], channels[3]};
}

}  // namespace facet::apps

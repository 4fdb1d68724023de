// Fuzz target for the PNG reader (facet::decode_png): any bytes must give an image
// or an Error, never a crash, a hang or a read out of bounds. Built as a libFuzzer
// binary with -DFACET_FUZZ=ON (clang), and always as a replay test (replay_main.cpp).
#include <cstddef>
#include <cstdint>

#include "backends/display/png/png_io.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // A budget keeps a forged header from asking for gigabytes.
  facet::Result<facet::Image> image = facet::decode_png(data, size, "fuzz input", 2048 * 2048);
  if (image.ok()) {
    volatile std::uint32_t sum = 0;
    for (std::uint8_t byte : image->pixels) sum = sum + byte;  // every decoded byte is readable
  }
  return 0;
}

#include "runtime/assets/gltf/gltf_images.h"

#include <tiny_gltf.h>

#include <cstring>

#include "runtime/assets/gltf/gltf_import.h"
#include "runtime/core/checked_arithmetic.h"

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#define STBI_ONLY_JPEG
#define STBI_NO_STDIO
#define STBI_NO_LINEAR
#define STBI_NO_HDR
#include <stb_image.h>

namespace facet::gltf {
namespace {

// Larger images are refused from their header (stb_image's own limit is 2^24, so
// this check is the one that speaks).
constexpr std::uint32_t max_image_side = 16384;

struct Rgba8Image {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> texels;  // 4 bytes each
};

// One level down: each texel the rounded mean of a 2x2 block (the last row or
// column repeated when a side is odd).
Rgba8Image halve(const Rgba8Image& in) {
  Rgba8Image out;
  out.width = std::max(1u, in.width / 2);
  out.height = std::max(1u, in.height / 2);
  out.texels.resize(std::size_t(out.width) * out.height * 4);
  for (std::uint32_t y = 0; y < out.height; ++y) {
    const std::uint32_t y0 = std::min(2 * y, in.height - 1), y1 = std::min(2 * y + 1, in.height - 1);
    for (std::uint32_t x = 0; x < out.width; ++x) {
      const std::uint32_t x0 = std::min(2 * x, in.width - 1), x1 = std::min(2 * x + 1, in.width - 1);
      for (int c = 0; c < 4; ++c) {
        auto at = [&](std::uint32_t px, std::uint32_t py) { return in.texels[(std::size_t(py) * in.width + px) * 4 + c]; };
        const unsigned sum = at(x0, y0) + at(x1, y0) + at(x0, y1) + at(x1, y1);
        out.texels[(std::size_t(y) * out.width + x) * 4 + c] = std::uint8_t((sum + 2) / 4);
      }
    }
  }
  return out;
}

std::vector<std::uint8_t> to_rgb565(const std::vector<std::uint8_t>& rgba) {
  std::vector<std::uint8_t> out(rgba.size() / 2);
  for (std::size_t i = 0; i < rgba.size() / 4; ++i) {
    // Rounded to the nearest 5- and 6-bit levels.
    const unsigned r = (rgba[4 * i] * 31u + 127) / 255, g = (rgba[4 * i + 1] * 63u + 127) / 255,
                   b = (rgba[4 * i + 2] * 31u + 127) / 255;
    const std::uint16_t texel = std::uint16_t((r << 11) | (g << 5) | b);
    std::memcpy(&out[2 * i], &texel, 2);
  }
  return out;
}

SceneImage stored(Rgba8Image image, const TexturePolicy& policy, std::string name) {
  SceneImage out;
  out.name = std::move(name);
  out.source_width = image.width;
  out.source_height = image.height;
  while (image.width > policy.max_size || image.height > policy.max_size) image = halve(image);
  out.width = image.width;
  out.height = image.height;
  out.format = policy.storage;
  out.pixels = policy.storage == TextureFormat::rgb565 ? to_rgb565(image.texels) : std::move(image.texels);
  return out;
}

// Embedded images: the bytes tinygltf hands over come from a buffer view it has
// not checked, so check it here before reading them.
bool embedded_bytes_in_bounds(const ImageDecoder& d, const tinygltf::Image& image) {
  if (image.bufferView < 0) return true;
  const tinygltf::BufferView& view = d.model->bufferViews[std::size_t(image.bufferView)];
  const std::vector<unsigned char>& buffer = d.model->buffers[std::size_t(view.buffer)].data;
  return range_fits(view.byteOffset, view.byteLength, buffer.size());
}

// The size a PNG's IHDR gives, read directly: stb_image refuses a header of more
// than 2^30 bytes of texels without saying how large it was.
bool png_header_size(const unsigned char* bytes, int size, std::uint32_t& w, std::uint32_t& h) {
  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  if (size < 24 || std::memcmp(bytes, signature, 8) != 0 || std::memcmp(bytes + 12, "IHDR", 4) != 0) return false;
  auto be32 = [&](int at) {
    return std::uint32_t(bytes[at]) << 24 | std::uint32_t(bytes[at + 1]) << 16 | std::uint32_t(bytes[at + 2]) << 8 |
           std::uint32_t(bytes[at + 3]);
  };
  w = be32(16);
  h = be32(20);
  return true;
}

std::string too_large(std::uint32_t w, std::uint32_t h) {
  return std::to_string(w) + "x" + std::to_string(h) + " is larger than " + std::to_string(max_image_side) +
         " texels on a side";
}

}  // namespace

SceneImage placeholder_image(const std::string& name, TextureFormat storage) {
  Rgba8Image checker{2, 2, {255, 0, 255, 255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 0, 255, 255}};
  SceneImage out = stored(std::move(checker), {2048, storage}, name);
  out.source_width = out.source_height = 0;
  out.placeholder = true;
  return out;
}

bool decode_image(tinygltf::Image* image, int index, std::string*, std::string*, int, int,
                  const unsigned char* bytes, int size, void* user) {
  ImageDecoder& d = *static_cast<ImageDecoder*>(user);
  if (index < 0) return true;
  const std::size_t slot = std::size_t(index);
  if (d.images.size() <= slot) {
    d.images.resize(slot + 1);
    d.decoded.resize(slot + 1, false);
    d.reached.resize(slot + 1, false);
  }
  d.reached[slot] = true;
  const std::string at = d.file + ": /images/" + std::to_string(index);
  auto give_up = [&](const std::string& why) {
    d.warnings.push_back(at + ": " + why + "; a placeholder stands in for it");
    image->image.clear();
    return true;
  };
  if (!embedded_bytes_in_bounds(d, *image)) return give_up("its buffer view runs past the end of its buffer");
  int w = 0, h = 0, channels = 0;
  if (size <= 0 || !stbi_info_from_memory(bytes, size, &w, &h, &channels)) {
    std::uint32_t pw = 0, ph = 0;
    if (png_header_size(bytes, size, pw, ph) && (pw > max_image_side || ph > max_image_side))
      return give_up("a PNG of " + too_large(pw, ph));
    return give_up(std::string("not a PNG or JPEG image (") + (stbi_failure_reason() ? stbi_failure_reason() : "empty") + ")");
  }
  if (w <= 0 || h <= 0 || std::uint32_t(w) > max_image_side || std::uint32_t(h) > max_image_side)
    return give_up(too_large(std::uint32_t(w), std::uint32_t(h)));
  if (Status s = d.budget->charge(std::uint64_t(w) * std::uint64_t(h) * 4, at + " (" + std::to_string(w) + "x" +
                                                                               std::to_string(h) + " decoded)");
      !s) {
    d.over_budget = true;
    d.budget_error = s.error();
    return false;
  }
  int dw = 0, dh = 0, dc = 0;
  stbi_uc* texels = stbi_load_from_memory(bytes, size, &dw, &dh, &dc, 4);
  if (!texels) return give_up(std::string("cannot be decoded (") + stbi_failure_reason() + ")");
  Rgba8Image decoded{std::uint32_t(dw), std::uint32_t(dh),
                     std::vector<std::uint8_t>(texels, texels + std::size_t(dw) * std::size_t(dh) * 4)};
  stbi_image_free(texels);
  d.images[slot] = stored(std::move(decoded), d.policy, image->name);
  d.decoded[slot] = true;
  image->image.clear();  // facet keeps its own copy, in the device's storage
  image->width = dw;
  image->height = dh;
  return true;
}

std::vector<SceneImage> finish_images(ImageDecoder& d, std::size_t count) {
  std::vector<SceneImage> out;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    if (i < d.decoded.size() && d.decoded[i]) {
      out.push_back(std::move(d.images[i]));
      continue;
    }
    const std::string name = d.model && i < d.model->images.size() ? d.model->images[i].name : std::string();
    if (i >= d.reached.size() || !d.reached[i])
      d.warnings.push_back(d.file + ": /images/" + std::to_string(i) +
                           ": could not be read; a placeholder stands in for it");
    out.push_back(placeholder_image(name, d.policy.storage));
  }
  return out;
}

}  // namespace facet::gltf

#include "runtime/assets/gltf/gltf_images.h"

#include <tiny_gltf.h>

#include <algorithm>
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
// column repeated when a side is odd). `texels` is width x height RGBA8888.
Rgba8Image halve(const std::uint8_t* texels, std::uint32_t width, std::uint32_t height) {
  Rgba8Image out;
  out.width = std::max(1u, width / 2);
  out.height = std::max(1u, height / 2);
  out.texels.resize(std::size_t(out.width) * out.height * 4);
  for (std::uint32_t y = 0; y < out.height; ++y) {
    const std::uint32_t y0 = std::min(2 * y, height - 1), y1 = std::min(2 * y + 1, height - 1);
    for (std::uint32_t x = 0; x < out.width; ++x) {
      const std::uint32_t x0 = std::min(2 * x, width - 1), x1 = std::min(2 * x + 1, width - 1);
      for (int c = 0; c < 4; ++c) {
        auto at = [&](std::uint32_t px, std::uint32_t py) { return texels[(std::size_t(py) * width + px) * 4 + c]; };
        const unsigned sum = at(x0, y0) + at(x1, y0) + at(x0, y1) + at(x1, y1);
        out.texels[(std::size_t(y) * out.width + x) * 4 + c] = std::uint8_t((sum + 2) / 4);
      }
    }
  }
  return out;
}

std::vector<std::uint8_t> to_rgb565(const std::uint8_t* rgba, std::size_t texels) {
  std::vector<std::uint8_t> out(texels * 2);
  for (std::size_t i = 0; i < texels; ++i) {
    // Rounded to the nearest 5- and 6-bit levels.
    const unsigned r = (rgba[4 * i] * 31u + 127) / 255, g = (rgba[4 * i + 1] * 63u + 127) / 255,
                   b = (rgba[4 * i + 2] * 31u + 127) / 255;
    const std::uint16_t texel = std::uint16_t((r << 11) | (g << 5) | b);
    std::memcpy(&out[2 * i], &texel, 2);
  }
  return out;
}

bool fits(std::uint32_t width, std::uint32_t height, const TexturePolicy& policy) {
  return width <= policy.max_size && height <= policy.max_size;
}

// The decoder's width x height RGBA8888 texels fitted to the policy. The first
// step (a halving, the RGB565 conversion or the copy) reads them where they are,
// so that a full-size image is never copied: the decoder's buffer is the largest.
SceneImage stored(const std::uint8_t* texels, std::uint32_t width, std::uint32_t height, const TexturePolicy& policy,
                  std::string name) {
  SceneImage out;
  out.name = std::move(name);
  out.source_width = width;
  out.source_height = height;
  out.format = policy.storage;
  Rgba8Image image{width, height, {}};
  if (!fits(width, height, policy)) image = halve(texels, width, height);
  while (!fits(image.width, image.height, policy)) image = halve(image.texels.data(), image.width, image.height);
  const std::uint8_t* fitted = image.texels.empty() ? texels : image.texels.data();
  const std::size_t count = std::size_t(image.width) * image.height;
  out.width = image.width;
  out.height = image.height;
  if (policy.storage == TextureFormat::rgb565) out.pixels = to_rgb565(fitted, count);
  else if (image.texels.empty()) out.pixels.assign(texels, texels + count * 4);
  else out.pixels = std::move(image.texels);
  return out;
}

// The bytes of stored()'s first step.
std::uint64_t first_copy_bytes(std::uint32_t width, std::uint32_t height, const TexturePolicy& policy) {
  if (!fits(width, height, policy)) return std::uint64_t(std::max(1u, width / 2)) * std::max(1u, height / 2) * 4;
  return std::uint64_t(width) * height * texel_bytes(policy.storage);
}

// What decoding one image holds at its height, estimated from stb_image's
// buffers: its component planes (baseline JPEG) or inflated rows (PNG), about a
// byte a channel a texel, beside its RGBA8888 output; then that output beside
// stored()'s first step. A progressive JPEG also keeps its coefficients (2 bytes
// a channel a texel), which this leaves out.
std::uint64_t decode_scratch_bytes(std::uint32_t width, std::uint32_t height, int channels,
                                   const TexturePolicy& policy) {
  const std::uint64_t texels = std::uint64_t(width) * height;
  return std::max(texels * (std::uint64_t(channels) + 4), texels * 4 + first_copy_bytes(width, height, policy));
}

// An image nothing samples: its size, no texels (SceneImage::unsampled).
SceneImage unsampled_image(std::string name, std::uint32_t width, std::uint32_t height, TextureFormat storage) {
  SceneImage out;
  out.name = std::move(name);
  out.source_width = width;
  out.source_height = height;
  out.format = storage;
  out.unsampled = true;
  return out;
}

bool is_sampled(const ImageDecoder& d, std::size_t slot) { return slot >= d.sampled.size() || d.sampled[slot]; }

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
  static const std::uint8_t checker[16] = {255, 0, 255, 255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 0, 255, 255};
  SceneImage out = stored(checker, 2, 2, {2048, storage}, name);
  out.source_width = out.source_height = 0;
  out.placeholder = true;
  return out;
}

bool decode_image(tinygltf::Image* image, int index, std::string*, std::string*, int, int, const unsigned char* bytes,
                  int size, void* user) {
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
    return give_up(std::string("not a PNG or JPEG image (") +
                   (stbi_failure_reason() ? stbi_failure_reason() : "empty") + ")");
  }
  if (w <= 0 || h <= 0 || std::uint32_t(w) > max_image_side || std::uint32_t(h) > max_image_side)
    return give_up(too_large(std::uint32_t(w), std::uint32_t(h)));
  if (!is_sampled(d, slot)) {  // sized, not decoded: nothing would read its texels
    d.images[slot] = unsampled_image(image->name, std::uint32_t(w), std::uint32_t(h), d.policy.storage);
    d.decoded[slot] = true;
    image->image.clear();
    return true;
  }
  const std::uint64_t scratch = decode_scratch_bytes(std::uint32_t(w), std::uint32_t(h), channels, d.policy);
  if (Status s = d.budget->charge(scratch, at + " (" + std::to_string(w) + "x" + std::to_string(h) + " decoded)"); !s) {
    d.over_budget = true;
    d.budget_error = s.error();
    return false;
  }
  int dw = 0, dh = 0, dc = 0;
  stbi_uc* texels = stbi_load_from_memory(bytes, size, &dw, &dh, &dc, 4);
  if (!texels) {
    d.budget->release(scratch);
    return give_up(std::string("cannot be decoded (") + stbi_failure_reason() + ")");
  }
  d.images[slot] = stored(texels, std::uint32_t(dw), std::uint32_t(dh), d.policy, image->name);
  stbi_image_free(texels);
  d.budget->release(scratch - std::min<std::uint64_t>(scratch, d.images[slot].pixels.size()));  // the kept copy stays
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

// Internal to the glTF loader: images, decoded as tinygltf meets them (its image
// callback) with stb_image (PNG and JPEG), sized against the memory budget from
// their headers before any decoding, then fitted to the device's TexturePolicy:
// halved with a 2x2 box filter until both sides fit max_size, and stored as
// RGBA8888 or RGB565; images nothing samples are sized but not decoded. An image
// that cannot be used (unreadable, not PNG or JPEG, corrupt, too large) becomes a
// placeholder with a warning: the load goes on.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/core/error.h"
#include "runtime/scene/scene.h"

namespace tinygltf {
class Model;
struct Image;
}  // namespace tinygltf

namespace facet::gltf {

class MemoryBudget;

struct ImageDecoder {
  std::string file;  // the glTF file, for messages
  TexturePolicy policy;
  MemoryBudget* budget = nullptr;
  const tinygltf::Model* model = nullptr;  // the document being parsed: its buffer views bound embedded images
  // Per glTF image, whether anything samples it (gltf_sampled_images.h); the
  // others are sized from their headers but not decoded. Empty: decode every one.
  std::vector<bool> sampled;
  std::vector<SceneImage> images;  // by glTF image index; absent ones are made placeholders
  std::vector<bool> decoded;
  std::vector<bool> reached;  // the callback saw it (and warned if it gave up)
  std::vector<std::string> warnings;
  // A budget refusal is no broken image: the whole load fails with it.
  bool over_budget = false;
  Error budget_error;
};

// tinygltf's LoadImageDataFunction; `user` is an ImageDecoder. Always true (a bad
// image must not fail the load), except over the memory budget.
bool decode_image(tinygltf::Image* image, int index, std::string* err, std::string* warn, int, int,
                  const unsigned char* bytes, int size, void* user);

// The 2x2 magenta and black checker that stands in for an image facet could not use.
SceneImage placeholder_image(const std::string& name, TextureFormat storage);

// Moves the decoded images, placeholders for the missing, into `count` images.
std::vector<SceneImage> finish_images(ImageDecoder& decoder, std::size_t count);

}  // namespace facet::gltf

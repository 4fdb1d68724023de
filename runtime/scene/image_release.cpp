#include "runtime/scene/image_release.h"

#include <vector>

namespace facet {

std::uint64_t image_bytes(const Scene& scene) {
  std::uint64_t bytes = 0;
  for (const SceneImage& image : scene.images) bytes += image.pixels.size();
  return bytes;
}

std::uint64_t release_image_pixels(Scene& scene) {
  std::uint64_t freed = 0;
  for (SceneImage& image : scene.images) {
    if (image.unsampled) continue;  // nothing was decoded; it stays what it is
    freed += image.pixels.size();
    std::vector<std::uint8_t>().swap(image.pixels);  // clear() would keep the capacity
    image.released = true;
  }
  return freed;
}

}  // namespace facet

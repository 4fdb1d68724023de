// Fuzz target for the glTF loader (facet::load_gltf_from_memory): any bytes, as a
// .gltf text or a GLB, must give a scene or an Error, never a crash, a hang or a
// read out of bounds. No base directory, so no external file is ever opened; a
// small budget and texture size keep a forged size from asking for gigabytes.
// Built as a libFuzzer binary with -DFACET_FUZZ=ON (clang, scripts/fuzz-gltf.sh),
// and always as a replay test (replay_main.cpp).
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/assets/validate_scene.h"

namespace {

// What the loader promises of a scene it returns, checked so that a broken
// promise is a crash the fuzzer reports, not only a read out of bounds.
void check_promises(const facet::LoadedScene& loaded) {
  if (!facet::validate_scene(loaded.scene).ok()) std::abort();
  for (const facet::SceneMesh& mesh : loaded.scene.meshes)
    for (const facet::ScenePrimitive& primitive : mesh.primitives) {
      const facet::MeshData& d = primitive.data;
      const std::uint32_t vertices = d.vertex_count();
      for (std::uint16_t i : d.indices16)
        if (i >= vertices) std::abort();
      for (std::uint32_t i : d.indices32)
        if (i >= vertices) std::abort();
      if (!d.normals.empty() && d.normals.size() != d.positions.size()) std::abort();
      if (!d.colors.empty() && d.colors.size() != std::size_t(vertices) * 4) std::abort();
      if (!d.texcoords.empty() && d.texcoords.size() != std::size_t(vertices) * 2) std::abort();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  facet::GltfLoadOptions options;
  options.memory_budget_bytes = 64u << 20;
  options.textures.max_size = 256;
  facet::Result<facet::LoadedScene> loaded = facet::load_gltf_from_memory(data, size, "fuzz.gltf", "", options);
  if (loaded.ok()) {
    check_promises(*loaded);
    // Every array the loader filled is readable to its end.
    volatile float sum = 0;
    for (const facet::SceneMesh& mesh : loaded->scene.meshes)
      for (const facet::ScenePrimitive& primitive : mesh.primitives)
        for (float v : primitive.data.positions) sum = sum + v;
    volatile std::uint32_t bytes = 0;
    for (const facet::SceneImage& image : loaded->scene.images)
      for (std::uint8_t b : image.pixels) bytes = bytes + b;
  }
  return 0;
}

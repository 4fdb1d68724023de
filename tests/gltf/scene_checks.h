// What every scene the glTF loader returns must satisfy, whatever the file:
// checked on each corpus and validator file that loads. Failures are gtest
// failures naming the mesh and primitive. Also the loader tests' helpers on
// messages and in-memory files.
#pragma once

#include <string>
#include <vector>

#include "runtime/assets/gltf/gltf_loader.h"

namespace facet::test {

// validate_scene passes; every index is below its primitive's vertex count; a
// list's element count is a multiple of its topology's (3 triangles, 2 lines);
// attribute arrays have one entry per vertex; lit triangles have normals; the
// primitive's bounds hold all its positions; images hold width x height texels
// of their format; skinned vertices have 4 joints below joint_count and 4
// weights summing to 1, morph targets one displacement a vertex;
// memory.total() is the sum of the arrays' sizes.
void expect_scene_invariants(const LoadedScene& loaded);

// The loader tests' helpers on messages and in-memory files.
inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }
inline bool any_contains(const std::vector<std::string>& lines, const std::string& part) {
  for (const std::string& line : lines)
    if (contains(line, part)) return true;
  return false;
}
// Every line, each ending in a newline: a failed expectation's message.
inline std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += line + "\n";
  return out;
}
// `text` loaded as "test.gltf" from memory, external files refused.
inline Result<LoadedScene> load_text(const std::string& text, const GltfLoadOptions& options = {}) {
  return load_gltf_from_memory(reinterpret_cast<const std::uint8_t*>(text.data()), text.size(), "test.gltf", "",
                               options);
}

}  // namespace facet::test

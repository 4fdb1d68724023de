// Internal to the glTF loader: what every import step shares. The parsed
// tinygltf document is read, never trusted; each step checks what it reads and
// reports through ImportContext::fail, which names the file and the JSON pointer
// of the object at fault ("Box.gltf: /accessors/3: ...").
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <glm/mat3x3.hpp>
#include <string>
#include <vector>

#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/core/error.h"

namespace facet::gltf {

// The accessor component types (glTF 2.0, accessor.componentType) by tinygltf's
// values, in the short names the readers use.
inline constexpr int FLOAT = TINYGLTF_COMPONENT_TYPE_FLOAT, BYTE = TINYGLTF_COMPONENT_TYPE_BYTE,
                     UBYTE = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, SHORT = TINYGLTF_COMPONENT_TYPE_SHORT,
                     USHORT = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT;

// The deepest node hierarchy a file may have, in levels (a root is level 1).
// Every walk of the hierarchy is iterative; the limit bounds their work and
// leaves room for any skeleton or scene graph a device draws.
constexpr std::size_t max_node_depth = 1024;

// Bytes charged against GltfLoadOptions::memory_budget_bytes as the load goes.
class MemoryBudget {
 public:
  explicit MemoryBudget(std::uint64_t limit) : limit_(limit) {}
  // budget_exceeded naming `what` when `bytes` more would pass the limit.
  Status charge(std::uint64_t bytes, const std::string& what);
  // Gives back bytes charged for what the load has freed again (an image
  // decoder's scratch), so that the limit and the peak are of what is held at once.
  void release(std::uint64_t bytes) { used_ -= bytes < used_ ? bytes : used_; }
  std::uint64_t used() const { return used_; }
  std::uint64_t peak() const { return peak_; }  // the most used() has been
  std::uint64_t limit() const { return limit_; }

 private:
  std::uint64_t limit_;
  std::uint64_t used_ = 0;
  std::uint64_t peak_ = 0;
};

// How a material's base colour texture maps: TEXCOORD_<set>, then the
// KHR_texture_transform matrix (identity without one), baked into the texcoords of
// every primitive that uses the material (gltf_meshes.cpp).
struct UvMapping {
  int set = 0;
  glm::mat3 transform = glm::mat3(1.0f);
};

struct ImportContext {
  const tinygltf::Model& model;
  std::string file;  // as named in messages
  const GltfLoadOptions& options;
  MemoryBudget& budget;
  LoadedScene& out;
  std::vector<UvMapping> material_uv;  // per glTF material
  std::vector<bool> zero_filled;       // per buffer: no data in the file, read as zeros (gltf_document.h)
  // Per animation, the JSON index of each channel tinygltf kept (it drops those
  // without a target node: gltf_document.h), so that pointers name the file's.
  std::vector<std::vector<std::size_t>> channel_index;
  // The document's JSON text (a GLB's JSON chunk), for the steps that read an
  // extension themselves rather than through tinygltf's Value (gltf_particles.cpp).
  const std::uint8_t* json_text = nullptr;
  std::size_t json_size = 0;

  Error fail(const std::string& pointer, const std::string& why, ErrorCode code = ErrorCode::bad_format) const {
    return make_error(code, file + ": " + pointer + ": " + why);
  }
  // budget_exceeded naming the file, the JSON pointer, what `bytes` are for and
  // the budget, when they would pass it.
  Status charge(std::uint64_t bytes, const std::string& pointer, const std::string& what = "its data") const {
    return budget.charge(bytes, file + ": " + pointer + ": " + what);
  }
  void warn(const std::string& pointer, const std::string& why) {
    out.warnings.push_back(file + ": " + pointer + ": " + why);
  }
};

// Numbers of a JSON array member of `object` (an extension's), or `fallback` when
// the member is absent; nullopt when it is there but not `count` finite numbers.
bool read_numbers(const tinygltf::Value& object, const char* key, std::size_t count, double* out);

// Appended piece by piece: "/" + std::string(...) trips GCC 12's -Wrestrict
// false positive at -O3 (GCC bug 105651).
inline std::string ptr(const char* array, std::size_t index) {
  std::string out = "/";
  out += array;
  out += '/';
  out += std::to_string(index);
  return out;
}

// True when `index` names one of `count` objects (tinygltf uses -1 for "none").
inline bool names_one_of(int index, std::size_t count) { return index >= 0 && static_cast<std::size_t>(index) < count; }

// Each step of the import, in the order gltf_loader.cpp runs them.
Status check_buffer_views(const ImportContext& ctx);  // gltf_accessors.cpp
Status check_accessors(const ImportContext& ctx);     // gltf_accessors.cpp
Status import_samplers_textures(ImportContext& ctx);  // gltf_materials.cpp (images decoded already)
Status import_materials(ImportContext& ctx);          // gltf_materials.cpp
Status import_meshes(ImportContext& ctx);             // gltf_meshes.cpp
Status import_cameras_lights(ImportContext& ctx);     // gltf_nodes.cpp
Status import_nodes_scenes(ImportContext& ctx);       // gltf_nodes.cpp
Status import_skins(ImportContext& ctx);              // gltf_skins.cpp: skins, joints against them
Status import_animations(ImportContext& ctx);         // gltf_animations.cpp: clips
Status import_particle_emitters(ImportContext& ctx);  // gltf_particles.cpp: FACET_particle_emitter on nodes

}  // namespace facet::gltf

#include "runtime/assets/gltf/gltf_sampled_images.h"

#include <cstddef>
#include <initializer_list>

namespace facet::gltf {
namespace {

using json = nlohmann::json;

// doc[k0][k1]... where every step is an object member; nullptr when one is not.
const json* at_path(const json& doc, std::initializer_list<const char*> keys) {
  const json* v = &doc;
  for (const char* key : keys) {
    if (!v->is_object()) return nullptr;
    const auto it = v->find(key);
    if (it == v->end()) return nullptr;
    v = &*it;
  }
  return v;
}

const json* array_member(const json& doc, const char* key) {
  const json* v = at_path(doc, {key});
  return v && v->is_array() ? v : nullptr;
}

// A whole number in [0, count), else nothing. 2.0 counts: a reader that takes
// it as 2 must find the image decoded.
bool index_below(const json* v, std::size_t count, std::size_t& out) {
  if (!v || !v->is_number()) return false;
  const double d = v->get<double>();
  if (!(d >= 0 && d < double(count)) || d != double(std::size_t(d))) return false;
  out = std::size_t(d);
  return true;
}

// Marks the source image of the texture `index` names.
void mark_texture(const json* index, const json& textures, std::vector<bool>& sampled) {
  std::size_t t = 0, image = 0;
  if (!index_below(index, textures.size(), t)) return;
  if (index_below(at_path(textures[t], {"source"}), sampled.size(), image)) sampled[image] = true;
}

}  // namespace

std::vector<bool> sampled_images(const json& doc) {
  const json* images = array_member(doc, "images");
  const json* textures = array_member(doc, "textures");
  std::vector<bool> sampled(images ? images->size() : 0, false);
  if (!textures || sampled.empty()) return sampled;
  if (const json* materials = array_member(doc, "materials"))
    for (const json& m : *materials)
      mark_texture(at_path(m, {"pbrMetallicRoughness", "baseColorTexture", "index"}), *textures, sampled);
  if (const json* nodes = array_member(doc, "nodes"))
    for (const json& n : *nodes)
      mark_texture(at_path(n, {"extensions", "FACET_particle_emitter", "render", "texture"}), *textures, sampled);
  return sampled;
}

}  // namespace facet::gltf

#include "runtime/assets/gltf/gltf_json_types.h"

#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

namespace facet::gltf {
namespace {

using json = nlohmann::json;

enum class Kind { index, indices, whole, number, numbers, boolean, string, object };

// One property: where its objects are (a path of member names from the root,
// "*" for every element of an array, ending at an array of objects), its path
// inside each of them, its type, and whether the schema requires it where its
// parent object is (tinygltf's own message for a missing one names no object).
struct Rule {
  const char* objects;
  const char* property;
  Kind kind;
  bool required = false;
};

// The properties facet reads, by glTF 2.0's schema.
constexpr Rule kRules[] = {
    {"", "scene", Kind::index},
    {"scenes", "nodes", Kind::indices},
    {"nodes", "mesh", Kind::index},
    {"nodes", "camera", Kind::index},
    {"nodes", "skin", Kind::index},
    {"nodes", "children", Kind::indices},
    {"nodes", "translation", Kind::numbers},
    {"nodes", "rotation", Kind::numbers},
    {"nodes", "scale", Kind::numbers},
    {"nodes", "matrix", Kind::numbers},
    {"nodes", "weights", Kind::numbers},
    {"nodes", "extensions/KHR_lights_punctual/light", Kind::index},
    {"buffers", "uri", Kind::string},
    {"buffers", "byteLength", Kind::whole, true},
    {"bufferViews", "buffer", Kind::index, true},
    {"bufferViews", "byteOffset", Kind::whole},
    {"bufferViews", "byteLength", Kind::whole, true},
    {"bufferViews", "byteStride", Kind::whole},
    {"bufferViews", "target", Kind::whole},
    {"accessors", "bufferView", Kind::index},
    {"accessors", "byteOffset", Kind::whole},
    {"accessors", "componentType", Kind::whole, true},
    {"accessors", "normalized", Kind::boolean},
    {"accessors", "count", Kind::whole, true},
    {"accessors", "type", Kind::string, true},
    {"accessors", "min", Kind::numbers},
    {"accessors", "max", Kind::numbers},
    {"accessors", "sparse", Kind::object},
    {"accessors", "sparse/count", Kind::whole, true},
    {"accessors", "sparse/indices/bufferView", Kind::index, true},
    {"accessors", "sparse/indices/byteOffset", Kind::whole},
    {"accessors", "sparse/indices/componentType", Kind::whole, true},
    {"accessors", "sparse/values/bufferView", Kind::index, true},
    {"accessors", "sparse/values/byteOffset", Kind::whole},
    {"images", "uri", Kind::string},
    {"images", "mimeType", Kind::string},
    {"images", "bufferView", Kind::index},
    {"samplers", "magFilter", Kind::whole},
    {"samplers", "minFilter", Kind::whole},
    {"samplers", "wrapS", Kind::whole},
    {"samplers", "wrapT", Kind::whole},
    {"textures", "sampler", Kind::index},
    {"textures", "source", Kind::index},
    {"materials", "pbrMetallicRoughness", Kind::object},
    {"materials", "pbrMetallicRoughness/baseColorFactor", Kind::numbers},
    {"materials", "pbrMetallicRoughness/baseColorTexture/index", Kind::index},
    {"materials", "pbrMetallicRoughness/baseColorTexture/texCoord", Kind::whole},
    {"materials", "pbrMetallicRoughness/metallicFactor", Kind::number},
    {"materials", "pbrMetallicRoughness/roughnessFactor", Kind::number},
    {"materials", "pbrMetallicRoughness/metallicRoughnessTexture/index", Kind::index},
    {"materials", "normalTexture/index", Kind::index},
    {"materials", "occlusionTexture/index", Kind::index},
    {"materials", "emissiveTexture/index", Kind::index},
    {"materials", "emissiveFactor", Kind::numbers},
    {"materials", "alphaMode", Kind::string},
    {"materials", "alphaCutoff", Kind::number},
    {"materials", "doubleSided", Kind::boolean},
    {"meshes", "weights", Kind::numbers},
    {"meshes/*/primitives", "attributes", Kind::object, true},
    {"meshes/*/primitives", "indices", Kind::index},
    {"meshes/*/primitives", "material", Kind::index},
    {"meshes/*/primitives", "mode", Kind::whole},
    {"cameras", "type", Kind::string, true},
    {"cameras", "perspective/aspectRatio", Kind::number},
    {"cameras", "perspective/yfov", Kind::number, true},
    {"cameras", "perspective/znear", Kind::number, true},
    {"cameras", "perspective/zfar", Kind::number},
    {"cameras", "orthographic/xmag", Kind::number, true},
    {"cameras", "orthographic/ymag", Kind::number, true},
    {"cameras", "orthographic/znear", Kind::number, true},
    {"cameras", "orthographic/zfar", Kind::number, true},
    {"skins", "inverseBindMatrices", Kind::index},
    {"skins", "skeleton", Kind::index},
    {"skins", "joints", Kind::indices, true},
    {"animations/*/channels", "sampler", Kind::index, true},
    {"animations/*/channels", "target", Kind::object, true},
    {"animations/*/channels", "target/node", Kind::index},
    {"animations/*/channels", "target/path", Kind::string, true},
    {"animations/*/samplers", "input", Kind::index, true},
    {"animations/*/samplers", "output", Kind::index, true},
    {"animations/*/samplers", "interpolation", Kind::string},
    {"extensions/KHR_lights_punctual/lights", "type", Kind::string, true},
    {"extensions/KHR_lights_punctual/lights", "color", Kind::numbers},
    {"extensions/KHR_lights_punctual/lights", "intensity", Kind::number},
    {"extensions/KHR_lights_punctual/lights", "range", Kind::number},
    {"extensions/KHR_lights_punctual/lights", "spot/innerConeAngle", Kind::number},
    {"extensions/KHR_lights_punctual/lights", "spot/outerConeAngle", Kind::number},
};

using Located = std::pair<std::string, const json*>;  // JSON pointer, value

// The next '/'-separated segment of `path` from `at`, advancing `at` past it.
std::string_view next_segment(std::string_view path, std::size_t& at) {
  const std::size_t end = std::min(path.find('/', at), path.size());
  const std::string_view segment = path.substr(at, end - at);
  at = end + 1;
  return segment;
}

Status wrong(const std::string& file, const std::string& pointer, const char* what) {
  return make_error(ErrorCode::bad_format, file + ": " + pointer + ": " + what);
}

// The values `path` names from the root: a member name descends into objects, "*"
// into every element of arrays. What is absent, or of another type than the path
// needs, is passed over here: the rule that names that value itself reports it.
std::vector<Located> values_at(const json& doc, std::string_view path) {
  std::vector<Located> at{{"", &doc}};
  for (std::size_t i = 0; !path.empty() && i <= path.size();) {
    const std::string segment(next_segment(path, i));
    std::vector<Located> next;
    for (const auto& [pointer, value] : at) {
      if (segment == "*" && value->is_array()) {
        for (std::size_t k = 0; k < value->size(); ++k) next.emplace_back(pointer + "/" + std::to_string(k), &(*value)[k]);
      } else if (segment != "*" && value->is_object()) {
        if (const auto member = value->find(segment); member != value->end())
          next.emplace_back(pointer + "/" + segment, &*member);
      }
    }
    at.swap(next);
  }
  return at;
}

// The objects a rule applies to: the elements of the arrays its path names
// (the root itself for an empty path), each of which must be an object.
Result<std::vector<Located>> objects_of(const json& doc, std::string_view path, const std::string& file) {
  if (path.empty()) return std::vector<Located>{{"", &doc}};
  std::vector<Located> objects;
  for (const auto& [pointer, array] : values_at(doc, path)) {
    if (!array->is_array()) return wrong(file, pointer, "not an array").error();
    for (std::size_t k = 0; k < array->size(); ++k) {
      const std::string where = pointer + "/" + std::to_string(k);
      if (!(*array)[k].is_object()) return wrong(file, where, "not an object").error();
      objects.emplace_back(where, &(*array)[k]);
    }
  }
  return objects;
}

// Whether `array` is an array whose elements all pass `test`; the first that
// does not is `bad` (-1 when it is not an array at all).
template <typename Test>
bool all_of(const json& array, Test test, long& bad) {
  bad = -1;
  if (!array.is_array()) return false;
  for (std::size_t k = 0; k < array.size(); ++k)
    if (!test(array[k])) {
      bad = long(k);
      return false;
    }
  return true;
}

// tinygltf keeps an index as an int and a size or count as a size_t, 32 bits on
// a 32-bit CPU: a larger value would be cut short there (2^32 read as 0), so it
// is refused on every CPU alike.
constexpr std::uint64_t kIndexLimit = std::uint64_t{1} << 31;
constexpr std::uint64_t kWholeLimit = std::uint64_t{1} << 32;

bool is_below(const json& v, std::uint64_t limit) { return v.is_number_unsigned() && v.get<std::uint64_t>() < limit; }

// "<pointer>: <value> is not <what>", the value as JSON (cut short past 40
// characters; bytes that are not UTF-8 replaced, where dump() would throw).
Status wrong_value(const std::string& file, const std::string& pointer, const json& v, const char* what) {
  std::string value = v.dump(-1, ' ', false, json::error_handler_t::replace);
  if (value.size() > 40) value = value.substr(0, 37) + "...";
  return make_error(ErrorCode::bad_format, file + ": " + pointer + ": " + value + " is not " + what);
}

Status check_kind(const json& v, Kind kind, const std::string& file, const std::string& pointer) {
  static constexpr const char* an_index = "an index (a whole number from 0 to 2147483647)";
  static constexpr const char* a_whole = "a whole number from 0 to 4294967295";
  const auto is_index = [](const json& e) { return is_below(e, kIndexLimit); };
  const auto is_number = [](const json& e) { return e.is_number(); };
  long bad = -1;
  switch (kind) {
    case Kind::index: return is_index(v) ? Status{} : wrong_value(file, pointer, v, an_index);
    case Kind::whole: return is_below(v, kWholeLimit) ? Status{} : wrong_value(file, pointer, v, a_whole);
    case Kind::number: return v.is_number() ? Status{} : wrong(file, pointer, "not a number");
    case Kind::boolean: return v.is_boolean() ? Status{} : wrong(file, pointer, "not true or false");
    case Kind::string: return v.is_string() ? Status{} : wrong(file, pointer, "not a string");
    case Kind::object: return v.is_object() ? Status{} : wrong(file, pointer, "not an object");
    case Kind::indices:
      if (all_of(v, is_index, bad)) return {};
      return bad < 0 ? wrong(file, pointer, "not an array of indices")
                     : wrong_value(file, pointer + "/" + std::to_string(bad), v[std::size_t(bad)], an_index);
    case Kind::numbers:
      if (all_of(v, is_number, bad)) return {};
      return bad < 0 ? wrong(file, pointer, "not an array of numbers")
                     : wrong(file, pointer + "/" + std::to_string(bad), "not a number");
  }
  return {};
}

// The rule's property in one object: absent is fine unless required, of the
// wrong type is not.
Status check_property(const Located& object, const Rule& rule, const std::string& file) {
  const std::string_view property = rule.property;
  const json* v = object.second;
  std::string pointer = object.first;
  for (std::size_t i = 0; i <= property.size();) {
    const std::string segment(next_segment(property, i));
    if (!v->is_object()) return wrong(file, pointer, "not an object");
    const auto member = v->find(segment);
    if (member == v->end()) {
      // Required is the last segment only: "sparse/count" where there is a sparse.
      const bool last = i > property.size();
      return rule.required && last ? wrong(file, pointer + "/" + segment, "missing (required)") : Status{};
    }
    v = &*member;
    pointer += "/" + segment;
  }
  return check_kind(*v, rule.kind, file, pointer);
}

}  // namespace

Status check_json_types(const nlohmann::json& doc, const std::string& file) {
  // The rules of one kind of object stand together: its objects are found once.
  std::string_view found_for;
  std::vector<Located> objects;
  for (const Rule& rule : kRules) {
    if (objects.empty() || found_for != rule.objects) {
      Result<std::vector<Located>> found = objects_of(doc, rule.objects, file);
      if (!found) return found.error();
      objects = std::move(*found);
      found_for = rule.objects;
    }
    for (const Located& object : objects)
      if (Status s = check_property(object, rule, file); !s) return s;
  }
  return {};
}

}  // namespace facet::gltf

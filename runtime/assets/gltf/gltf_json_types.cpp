#include "runtime/assets/gltf/gltf_json_types.h"

#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

namespace facet::gltf {
namespace {

using json = nlohmann::json;

// What a property must be. Beyond the JSON type, some kinds hold the values
// tinygltf 2.7.0 refuses in words that name no object: a stride (a multiple of
// 4 from 4 to 252), a component type, a colour of 3 or 4 numbers, a camera type.
// An index map is an object whose members are indices (a primitive's attributes,
// a morph target); index maps, an array of them.
enum class Kind {
  index,
  indices,
  index_map,
  index_maps,
  whole,
  stride,
  component_type,
  number,
  numbers,
  numbers3,
  numbers4,
  boolean,
  string,
  camera_type,
  object
};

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
    {"bufferViews", "byteStride", Kind::stride},
    {"bufferViews", "target", Kind::whole},
    {"accessors", "bufferView", Kind::index},
    {"accessors", "byteOffset", Kind::whole},
    {"accessors", "componentType", Kind::component_type, true},
    {"accessors", "normalized", Kind::boolean},
    {"accessors", "count", Kind::whole, true},
    {"accessors", "type", Kind::string, true},
    {"accessors", "min", Kind::numbers},
    {"accessors", "max", Kind::numbers},
    {"accessors", "sparse", Kind::object},
    {"accessors", "sparse/count", Kind::whole, true},
    {"accessors", "sparse/indices", Kind::object, true},
    {"accessors", "sparse/values", Kind::object, true},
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
    {"materials", "pbrMetallicRoughness/baseColorFactor", Kind::numbers4},
    {"materials", "pbrMetallicRoughness/baseColorTexture/index", Kind::index, true},
    {"materials", "pbrMetallicRoughness/baseColorTexture/texCoord", Kind::whole},
    {"materials", "pbrMetallicRoughness/metallicFactor", Kind::number},
    {"materials", "pbrMetallicRoughness/roughnessFactor", Kind::number},
    {"materials", "pbrMetallicRoughness/metallicRoughnessTexture/index", Kind::index, true},
    {"materials", "normalTexture/index", Kind::index, true},
    {"materials", "occlusionTexture/index", Kind::index, true},
    {"materials", "emissiveTexture/index", Kind::index, true},
    {"materials", "emissiveFactor", Kind::numbers3},
    {"materials", "alphaMode", Kind::string},
    {"materials", "alphaCutoff", Kind::number},
    {"materials", "doubleSided", Kind::boolean},
    {"meshes", "weights", Kind::numbers},
    {"meshes/*/primitives", "attributes", Kind::index_map, true},
    {"meshes/*/primitives", "targets", Kind::index_maps},
    {"meshes/*/primitives", "indices", Kind::index},
    {"meshes/*/primitives", "material", Kind::index},
    {"meshes/*/primitives", "mode", Kind::whole},
    {"cameras", "type", Kind::camera_type, true},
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

// The document's arrays of objects: an element that is not an object is refused
// here, where tinygltf would say "`animations' does not contain an JSON object".
constexpr const char* kObjectArrays[] = {"accessors", "animations",
                                         "buffers",   "bufferViews",
                                         "cameras",   "images",
                                         "materials", "meshes",
                                         "nodes",     "samplers",
                                         "scenes",    "skins",
                                         "textures",  "extensions/KHR_lights_punctual/lights"};

// An index into another array that tinygltf itself follows while it parses
// ("accessor[1] invalid bufferView"): checked against the array's size first,
// a primitive's indices before the accessors they name.
struct Reference {
  const char* objects;
  const char* property;
  const char* target;
  const char* what;
};

constexpr Reference kReferences[] = {
    {"meshes/*/primitives", "indices", "accessors", "an accessor"},
    {"accessors", "bufferView", "bufferViews", "a buffer view"},
};

// An object that another property's value makes required: a camera's
// "perspective" or "orthographic" by its type, a spot light's "spot".
struct RequiredBy {
  const char* objects;
  const char* discriminator;
  const char* value;
  const char* member;
};

constexpr RequiredBy kRequiredBy[] = {
    {"cameras", "type", "perspective", "perspective"},
    {"cameras", "type", "orthographic", "orthographic"},
    {"extensions/KHR_lights_punctual/lights", "type", "spot", "spot"},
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
        for (std::size_t k = 0; k < value->size(); ++k)
          next.emplace_back(pointer + "/" + std::to_string(k), &(*value)[k]);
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

bool is_stride(const json& v) {
  if (!is_below(v, 253)) return false;
  const std::uint64_t stride = v.get<std::uint64_t>();
  return stride == 0 || (stride >= 4 && stride % 4 == 0);  // 0: tightly packed, as tinygltf reads it
}

bool is_component_type(const json& v) {
  const std::uint64_t type = v.get<std::uint64_t>();
  return (type >= 5120 && type <= 5123) || type == 5125 || type == 5126;
}

bool is_camera_type(const json& v) { return v == "perspective" || v == "orthographic"; }

Status check_numbers(const json& v, std::size_t count, const std::string& file, const std::string& pointer) {
  const auto is_number = [](const json& e) { return e.is_number(); };
  long bad = -1;
  if (all_of(v, is_number, bad)) {
    if (count == 0 || v.size() == count) return {};
    return wrong(file, pointer, count == 3 ? "not an array of 3 numbers" : "not an array of 4 numbers");
  }
  return bad < 0 ? wrong(file, pointer, "not an array of numbers")
                 : wrong(file, pointer + "/" + std::to_string(bad), "not a number");
}

Status check_index_map(const json& v, const std::string& file, const std::string& pointer) {
  if (!v.is_object()) return wrong(file, pointer, "not an object");
  for (const auto& [name, index] : v.items())
    if (!is_below(index, kIndexLimit))
      return wrong_value(file, pointer + "/" + name, index, "an index (a whole number from 0 to 2147483647)");
  return {};
}

Status check_kind(const json& v, Kind kind, const std::string& file, const std::string& pointer) {
  static constexpr const char* an_index = "an index (a whole number from 0 to 2147483647)";
  static constexpr const char* a_whole = "a whole number from 0 to 4294967295";
  const auto is_index = [](const json& e) { return is_below(e, kIndexLimit); };
  long bad = -1;
  switch (kind) {
    case Kind::index: return is_index(v) ? Status{} : wrong_value(file, pointer, v, an_index);
    case Kind::whole: return is_below(v, kWholeLimit) ? Status{} : wrong_value(file, pointer, v, a_whole);
    case Kind::stride: return is_stride(v) ? Status{} : wrong_value(file, pointer, v, "a multiple of 4 from 4 to 252");
    case Kind::component_type:
      if (!is_below(v, kWholeLimit)) return wrong_value(file, pointer, v, a_whole);
      return is_component_type(v) ? Status{}
                                  : wrong_value(file, pointer, v, "a component type (5120-5123, 5125 or 5126)");
    case Kind::camera_type:
      return is_camera_type(v) ? Status{}
                               : wrong_value(file, pointer, v, "a camera type (perspective or orthographic)");
    case Kind::number: return v.is_number() ? Status{} : wrong(file, pointer, "not a number");
    case Kind::boolean: return v.is_boolean() ? Status{} : wrong(file, pointer, "not true or false");
    case Kind::string: return v.is_string() ? Status{} : wrong(file, pointer, "not a string");
    case Kind::object: return v.is_object() ? Status{} : wrong(file, pointer, "not an object");
    case Kind::index_map: return check_index_map(v, file, pointer);
    case Kind::index_maps:
      if (!v.is_array()) return wrong(file, pointer, "not an array of objects");
      for (std::size_t k = 0; k < v.size(); ++k)
        if (Status s = check_index_map(v[k], file, pointer + "/" + std::to_string(k)); !s) return s;
      return {};
    case Kind::indices:
      if (all_of(v, is_index, bad)) return {};
      return bad < 0 ? wrong(file, pointer, "not an array of indices")
                     : wrong_value(file, pointer + "/" + std::to_string(bad), v[std::size_t(bad)], an_index);
    case Kind::numbers: return check_numbers(v, 0, file, pointer);
    case Kind::numbers3: return check_numbers(v, 3, file, pointer);
    case Kind::numbers4: return check_numbers(v, 4, file, pointer);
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

// The objects of `rule` whose discriminator has the rule's value must hold its member.
Status check_required_by(const json& doc, const RequiredBy& rule, const std::string& file) {
  Result<std::vector<Located>> objects = objects_of(doc, rule.objects, file);
  if (!objects) return objects.error();
  for (const auto& [pointer, object] : *objects) {
    const auto discriminator = object->find(rule.discriminator);
    if (discriminator == object->end() || *discriminator != rule.value || object->contains(rule.member)) continue;
    return wrong(file, pointer + "/" + rule.member, "missing (required)");
  }
  return {};
}

Status check_object_array(const json& doc, std::string_view path, const std::string& file) {
  Result<std::vector<Located>> objects = objects_of(doc, path, file);
  return objects ? Status{} : Status{objects.error()};
}

// Each reference of `rule` below the size of its target array (absent: 0).
Status check_reference(const json& doc, const Reference& rule, const std::string& file) {
  Result<std::vector<Located>> objects = objects_of(doc, rule.objects, file);
  if (!objects) return objects.error();
  const std::vector<Located> targets = values_at(doc, rule.target);
  const std::size_t count = targets.empty() || !targets[0].second->is_array() ? 0 : targets[0].second->size();
  for (const auto& [pointer, object] : *objects) {
    const auto index = object->find(rule.property);
    if (index == object->end() || !index->is_number_unsigned() || index->get<std::uint64_t>() < count) continue;
    return wrong_value(file, pointer + "/" + rule.property, *index,
                       (std::string(rule.what) + " (the file has " + std::to_string(count) + ")").c_str());
  }
  return {};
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
  for (const char* path : kObjectArrays)
    if (Status s = check_object_array(doc, path, file); !s) return s;
  for (const RequiredBy& rule : kRequiredBy)
    if (Status s = check_required_by(doc, rule, file); !s) return s;
  for (const Reference& rule : kReferences)
    if (Status s = check_reference(doc, rule, file); !s) return s;
  return {};
}

}  // namespace facet::gltf

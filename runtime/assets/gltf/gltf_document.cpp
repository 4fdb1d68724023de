#include "runtime/assets/gltf/gltf_document.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <charconv>
#include <nlohmann/json.hpp>

#include "runtime/assets/gltf/gltf_json_types.h"
#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/assets/gltf/gltf_sampled_images.h"
#include "runtime/assets/gltf/json_reader.h"

namespace facet::gltf {
namespace {

using json = nlohmann::json;

struct Version {
  int major = -1, minor = -1;
};

// One part of a version: plain decimal digits (no sign, no space) that fit in an
// int, else -1. std::from_chars, not std::stoi, which throws on "9999999999999".
int version_part(const char* first, const char* last) {
  int value = -1;
  const auto [end, error] = std::from_chars(first, last, value);
  if (first == last || *first < '0' || *first > '9' || error != std::errc() || end != last) return -1;
  return value;
}

// "<major>.<minor>", both plain decimal numbers (the schema's pattern); -1 for
// text that is not one.
Version parse_version(const std::string& text) {
  const std::size_t dot = text.find('.');
  if (dot == std::string::npos) return {};
  const char* begin = text.data();
  const Version v{version_part(begin, begin + dot), version_part(begin + dot + 1, begin + text.size())};
  return v.major < 0 || v.minor < 0 ? Version{} : v;
}

bool supported(const std::string& extension) {
  const std::vector<std::string>& known = supported_gltf_extensions();
  return std::find(known.begin(), known.end(), extension) != known.end();
}

// A version from the file as a message quotes it: a long one cut short.
std::string quoted(const std::string& text) {
  constexpr std::size_t shown = 24;
  return "'" + (text.size() <= shown ? text : text.substr(0, shown) + "...") + "'";
}

// asset.version or asset.minVersion, or the reason it is not one.
Result<Version> version_at(const json& asset, const char* key, const JsonReader& r) {
  const std::string at = std::string("/asset/") + key;
  const json* value = member(asset, key);
  if (!value) return r.fail(at, "missing");
  if (!value->is_string()) return r.fail(at, "not a string (a version like \"2.0\")");
  const std::string& text = value->get_ref<const std::string&>();
  const Version v = parse_version(text);
  if (v.major < 0) return r.fail(at, quoted(text) + " is not a version like 2.0 (two decimal numbers below 2^31)");
  return v;
}

Status check_asset(const json& doc, const JsonReader& r) {
  const json* asset = member(doc, "asset");
  if (!asset) return r.fail("/asset", "missing");
  if (!asset->is_object()) return r.fail("/asset", "not an object");
  const Result<Version> v = version_at(*asset, "version", r);
  if (!v) return v.error();
  const auto glTF = [](const Version& version) {
    return "glTF " + std::to_string(version.major) + "." + std::to_string(version.minor);
  };
  if (v->major != 2)
    return r.fail("/asset/version", glTF(*v) + " is not glTF 2 (facet reads 2.x)", ErrorCode::unsupported);
  if (!asset->contains("minVersion")) return {};
  const Result<Version> m = version_at(*asset, "minVersion", r);
  if (!m) return m.error();
  if (m->major != 2 || m->minor > 0)
    return r.fail("/asset/minVersion", "the file needs " + glTF(*m) + "; facet reads glTF 2.0", ErrorCode::unsupported);
  return {};
}

Status check_extensions(const json& doc, const JsonReader& r, std::vector<std::string>& warnings) {
  auto names = [&](const char* key) {
    std::vector<std::string> out;
    const auto it = doc.find(key);
    if (it != doc.end() && it->is_array())
      for (const json& e : *it) out.push_back(e.is_string() ? e.get<std::string>() : std::string("(not a string)"));
    return out;
  };
  const std::vector<std::string> required = names("extensionsRequired");
  for (std::size_t i = 0; i < required.size(); ++i)
    if (!supported(required[i]))
      return r.fail("/extensionsRequired/" + std::to_string(i),
                    "extension " + required[i] + " is required and facet does not support it", ErrorCode::unsupported);
  const std::vector<std::string> used = names("extensionsUsed");
  for (std::size_t i = 0; i < used.size(); ++i)
    if (!supported(used[i]))
      warnings.push_back(
          r.fail("/extensionsUsed/" + std::to_string(i), "extension " + used[i] + " is not supported; ignored")
              .message);
  return {};
}

// Buffers without a uri outside a GLB's first: given a one-byte data URI so that
// tinygltf parses them, and filled with zeros afterwards.
void fix_uriless_buffers(json& doc, bool glb, const std::string& file, DocumentFixups& fixups,
                         std::vector<std::string>& warnings, bool& changed) {
  auto buffers = doc.find("buffers");
  if (buffers == doc.end() || !buffers->is_array()) return;
  for (std::size_t i = glb ? 1 : 0; i < buffers->size(); ++i) {
    json& b = (*buffers)[i];
    if (!b.is_object() || b.contains("uri")) continue;
    const auto length = b.find("byteLength");
    if (length == b.end() || !length->is_number_unsigned() || length->get<std::uint64_t>() == 0) continue;
    fixups.zero_buffers.push_back({i, length->get<std::uint64_t>()});
    b["uri"] = "data:application/octet-stream;base64,AA==";
    b["byteLength"] = 1;
    warnings.push_back(file + ": /buffers/" + std::to_string(i) + ": no uri (and no GLB chunk); read as zeros");
    changed = true;
  }
}

// Indices accessors without a bufferView: taken off the primitive for tinygltf.
void fix_viewless_indices(json& doc, DocumentFixups& fixups, bool& changed) {
  const auto accessors = doc.find("accessors");
  auto meshes = doc.find("meshes");
  if (meshes == doc.end() || !meshes->is_array()) return;
  const std::size_t accessor_count = accessors != doc.end() && accessors->is_array() ? accessors->size() : 0;
  for (std::size_t m = 0; m < meshes->size(); ++m) {
    json& mesh = (*meshes)[m];
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
    json& primitives = mesh["primitives"];
    for (std::size_t p = 0; p < primitives.size(); ++p) {
      json& prim = primitives[p];
      if (!prim.is_object() || !prim.contains("indices") || !prim["indices"].is_number_unsigned()) continue;
      const std::uint64_t a = prim["indices"].get<std::uint64_t>();
      if (a >= accessor_count) continue;  // refused before (gltf_json_types.cpp)
      if (!(*accessors)[a].is_object() || (*accessors)[a].contains("bufferView")) continue;
      fixups.hidden_indices.push_back({m, p, int(a)});
      prim.erase("indices");
      changed = true;
    }
  }
  return;
}

void fix_unknown_types(json& doc, DocumentFixups& fixups, bool& changed) {
  static const char* const types[] = {"SCALAR", "VEC2", "VEC3", "VEC4", "MAT2", "MAT3", "MAT4"};
  auto accessors = doc.find("accessors");
  if (accessors == doc.end() || !accessors->is_array()) return;
  for (std::size_t i = 0; i < accessors->size(); ++i) {
    json& a = (*accessors)[i];
    if (!a.is_object() || !a.contains("type") || !a["type"].is_string()) continue;
    const std::string type = a["type"].get<std::string>();
    if (std::find(std::begin(types), std::end(types), type) != std::end(types)) continue;
    fixups.unknown_type_accessors.push_back(i);
    a["type"] = "SCALAR";
    changed = true;
  }
}

// tinygltf drops a channel whose target has no node (the spec allows one, for
// an extension's target): the file's channel numbers are kept, so that the
// messages about later channels still name the file's pointers.
void keep_channel_numbers(const json& doc, const std::string& file, DocumentFixups& fixups,
                          std::vector<std::string>& warnings) {
  const auto animations = doc.find("animations");
  if (animations == doc.end() || !animations->is_array()) return;
  for (std::size_t a = 0; a < animations->size(); ++a) {
    std::vector<std::size_t>& kept = fixups.kept_channels.emplace_back();
    const json& animation = (*animations)[a];
    if (!animation.is_object() || !animation.contains("channels") || !animation["channels"].is_array()) continue;
    const json& channels = animation["channels"];
    // check_json_types has made sure of each channel's sampler, target and path.
    for (std::size_t c = 0; c < channels.size(); ++c) {
      const std::string at = "/animations/" + std::to_string(a) + "/channels/" + std::to_string(c);
      if (!channels[c]["target"].contains("node")) {
        warnings.push_back(file + ": " + at +
                           "/target: no node (the target of an extension, such as "
                           "KHR_animation_pointer): skipped");
        continue;
      }
      kept.push_back(c);
    }
  }
}

}  // namespace

Result<DocumentFixups> check_document(const std::uint8_t* text, std::size_t size, const BinChunk& bin,
                                      const std::string& file, std::vector<std::string>& warnings) {
  const bool glb = bin.glb;
  json doc;
  try {
    doc = json::parse(text, text + size);
  } catch (const json::exception& e) {
    return make_error(ErrorCode::bad_format, file + ": not valid JSON (" + e.what() + ")");
  }
  if (!doc.is_object()) return make_error(ErrorCode::bad_format, file + ": the JSON is not an object");
  const JsonReader reader(file);
  if (Status s = check_asset(doc, reader); !s) return s.error();
  if (Status s = check_extensions(doc, reader, warnings); !s) return s.error();
  if (Status s = check_json_types(doc, file); !s) return s.error();
  if (Status s = check_buffer_sources(doc, bin, file); !s) return s.error();
  DocumentFixups fixups;
  bool changed = false;
  fix_uriless_buffers(doc, glb, file, fixups, warnings, changed);
  fix_viewless_indices(doc, fixups, changed);
  fix_unknown_types(doc, fixups, changed);
  keep_channel_numbers(doc, file, fixups, warnings);
  fixups.sampled_images = sampled_images(doc);
  if (changed) {
    if (glb)
      return make_error(ErrorCode::unsupported, file +
                                                    ": this GLB needs a work-around facet applies to .gltf files only "
                                                    "(a buffer without uri after the first, an indices accessor "
                                                    "without bufferView, or an accessor of an unknown type)");
    const std::string dumped = doc.dump();
    fixups.rewritten_json.assign(dumped.begin(), dumped.end());
  }
  return fixups;
}

void restore_fixups(const DocumentFixups& fixups, tinygltf::Model& model) {
  for (const auto& z : fixups.zero_buffers)
    if (z.buffer < model.buffers.size()) model.buffers[z.buffer].data.assign(std::size_t(z.byte_length), 0);
  for (std::size_t i : fixups.unknown_type_accessors)
    if (i < model.accessors.size()) model.accessors[i].type = -1;
  for (const auto& h : fixups.hidden_indices)
    if (h.mesh < model.meshes.size() && h.primitive < model.meshes[h.mesh].primitives.size())
      model.meshes[h.mesh].primitives[h.primitive].indices = h.accessor;
}

}  // namespace facet::gltf

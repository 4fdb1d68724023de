// Internal to the glTF loader: where each buffer's bytes come from, checked on
// the raw document before tinygltf reads them. tinygltf 2.7.0 refuses a data URI
// whose bytes do not match the buffer's byteLength as "Failed to decode 'uri'",
// quoting the whole URI (megabytes, for a large buffer) and no index, and a GLB
// buffer longer than its BIN chunk as "Invalid `byteLength'", naming no buffer.
// Here both are refused with the buffer's JSON pointer and the two sizes.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

#include "runtime/core/error.h"

namespace facet::gltf {

// The GLB container around the document, where there is one.
struct BinChunk {
  bool glb = false;
  std::uint64_t size = 0;  // the BIN chunk's length; 0 when the GLB has none
};

// ok, or bad_format naming `file`, the buffer's pointer and what does not match.
// Runs after check_json_types: byteLength is a whole number, uri a string.
Status check_buffer_sources(const nlohmann::json& doc, const BinChunk& bin, const std::string& file);

}  // namespace facet::gltf

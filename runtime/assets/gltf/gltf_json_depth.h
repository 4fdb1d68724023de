// Internal to the glTF loader: how deep the JSON nests, counted before anything
// parses it into a tree. nlohmann's own parser keeps its stack on the heap, but
// tinygltf turns every extras and extensions object into its Value tree by
// recursion, and printing or destroying a tree recurses too: a file of a few
// hundred kilobytes of "[[[[...", nested 100,000 deep in extras, overflowed the
// stack. No glTF document needs more than a dozen levels; the limit leaves room
// for applications' extras.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "runtime/core/error.h"

namespace facet::gltf {

// Arrays and objects inside one another, the document itself the first level.
constexpr std::size_t max_json_depth = 128;

// bad_format naming the file and the limit when the JSON text nests deeper than
// max_json_depth. JSON that does not parse passes: check_document says what is
// wrong with it in nlohmann's words.
Status check_json_depth(const std::uint8_t* json, std::size_t size, const std::string& file);

}  // namespace facet::gltf

// The JSON types of the glTF properties facet reads, checked on the raw document
// before tinygltf parses it. tinygltf drops a property of the wrong type without
// a word ("mesh": true, "translation": ["NaN", 0, 0], a light colour of strings)
// and the object loads as if it were absent; here such a file is refused, with
// the JSON pointer of the value, instead. The types are glTF 2.0's schema
// (and KHR_lights_punctual's): an index is a whole number >= 0, a factor a
// number, a vector an array of numbers. An index must be below 2^31 and a size
// or count below 2^32 on every CPU, since tinygltf would cut larger ones short
// on a 32-bit one. The values tinygltf refuses in words that name no object are
// refused here first, with their pointer: a byteStride that is not a multiple of
// 4 from 4 to 252, an unknown componentType or camera type, a colour factor of
// the wrong length, a camera without the object its type names, a spot light
// without "spot", a sparse accessor without indices or values. extras and
// unknown properties are not checked.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "runtime/core/error.h"

namespace facet::gltf {

// ok, or bad_format naming `file`, the value's JSON pointer and what it should be.
Status check_json_types(const nlohmann::json& doc, const std::string& file);

}  // namespace facet::gltf

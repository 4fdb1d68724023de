// A structure-aware mutation of a glTF file: the JSON is parsed and one value of
// it changed the way a hostile file would change it, then written out again, so
// that a mutation reaches the loader's checks instead of the JSON parser's.
// One mutation is one of:
//   - a number becomes an edge value (-1, 0, 2^31, 2^32-1, 2^53, 2^63, 2^64-1,
//     1e308, and NaN or infinity, which JSON can only carry as other types);
//   - a member or an element is dropped;
//   - a value changes type (a string, a boolean, null, an array, an object);
//   - an element or a member is duplicated;
//   - a value is nested one level deeper ([v] or {"v": v}).
// A GLB keeps its container: its JSON chunk is mutated and the chunk and file
// lengths written again (binary chunk untouched). Used by the libFuzzer target
// gltf_json_fuzz (LLVMFuzzerCustomMutator) and by its replay test.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace facet::fuzz {

// One mutation of `file` (glTF JSON or GLB) chosen by `seed`, or nullopt where
// the file holds no JSON that parses (the caller falls back to byte mutations).
std::optional<std::vector<std::uint8_t>> mutate_gltf(const std::vector<std::uint8_t>& file, std::uint32_t seed);

}  // namespace facet::fuzz

// Internal to the glTF loader: buffer views and accessors, checked once against
// their buffers (check_buffer_views, check_accessors in gltf_import.h) so that
// the readers below never leave a buffer, then read into plain arrays: floats
// with normalized integers converted as the spec's "Animations" and "Meshes"
// tables say, sparse substitutions applied (tinygltf parses them and leaves them
// alone), indices widened to 32 bits.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/assets/gltf/gltf_import.h"

namespace facet::gltf {

// Components of an accessor type (SCALAR 1 .. MAT4 16), 0 for none.
int components_of(int type);
// Bytes of a component type, 0 for none.
int component_bytes(int component_type);

// `accessor` (already checked by check_accessors) as floats, `components` a
// vertex (16: a MAT4, column-major). bad_format, naming `pointer`, when its type
// does not have that many components, its component type is not in `allowed`,
// or a value is not finite.
Result<std::vector<float>> read_floats(const ImportContext& ctx, int accessor, const std::string& pointer,
                                       int components, const std::vector<int>& allowed_component_types);

// Whether the file holds the values of `accessor` (an existing one): false for
// one without a buffer view or sparse values (zeros by the spec, but in practice
// data an extension was to supply) and for a buffer read as zeros
// (ImportContext::zero_filled).
bool carries_data(const ImportContext& ctx, int accessor);

// An index or joint accessor (unsigned byte, short or int scalars, or the
// vector type given) as 32-bit values.
Result<std::vector<std::uint32_t>> read_unsigned(const ImportContext& ctx, int accessor, const std::string& pointer,
                                                 int components = 1);

}  // namespace facet::gltf

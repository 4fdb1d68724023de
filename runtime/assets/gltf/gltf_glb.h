// Internal to the glTF loader: the GLB container (glTF 2.0 "Binary glTF Layout"),
// checked before tinygltf reads it, whose own checks are partial: the 12-byte
// header (magic, version 2, total length equal to the data's), then chunks of
// 4-byte-aligned lengths that stay inside the file: JSON first, at most one BIN.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "runtime/core/error.h"

namespace facet::gltf {

bool is_glb(const std::uint8_t* data, std::size_t size);

// bad_format naming the file and what is wrong with the container.
Status check_glb_container(const std::uint8_t* data, std::size_t size, const std::string& file);

// The length of the BIN chunk of a GLB that check_glb_container passed; 0 when
// it has none.
std::uint64_t glb_bin_chunk_size(const std::uint8_t* data, std::size_t size);

}  // namespace facet::gltf

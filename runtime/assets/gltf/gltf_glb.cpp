#include "runtime/assets/gltf/gltf_glb.h"

#include <cstring>

#include "runtime/core/checked_arithmetic.h"

namespace facet::gltf {
namespace {

constexpr std::uint32_t chunk_json = 0x4E4F534A;  // "JSON"
constexpr std::uint32_t chunk_bin = 0x004E4942;   // "BIN\0"

std::uint32_t u32(const std::uint8_t* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
}

}  // namespace

bool is_glb(const std::uint8_t* data, std::size_t size) { return size >= 4 && std::memcmp(data, "glTF", 4) == 0; }

Status check_glb_container(const std::uint8_t* data, std::size_t size, const std::string& file) {
  auto bad = [&](const std::string& why) { return make_error(ErrorCode::bad_format, file + ": GLB " + why); };
  if (size < 12) return bad("header: the file is shorter than the 12-byte header");
  if (u32(data + 4) != 2) return bad("header: version " + std::to_string(u32(data + 4)) + " is not 2");
  if (u32(data + 8) != size)
    return bad("header: length " + std::to_string(u32(data + 8)) + " differs from the file's " + std::to_string(size) +
               " bytes");
  std::size_t offset = 12;
  int chunks = 0;
  bool has_bin = false;
  while (offset < size) {
    const std::string at = "chunk " + std::to_string(chunks) + " at byte " + std::to_string(offset);
    if (size - offset < 8) return bad(at + ": shorter than a chunk header");
    const std::uint32_t length = u32(data + offset), type = u32(data + offset + 4);
    if (length % 4 != 0) return bad(at + ": length " + std::to_string(length) + " is not a multiple of 4");
    if (!range_fits(offset + 8, length, size))
      return bad(at + ": length " + std::to_string(length) + " runs past the end of the file");
    if (chunks == 0 && (type != chunk_json || length == 0))
      return bad(at + ": the first chunk must be a non-empty JSON chunk");
    if (chunks > 0 && type == chunk_json) return bad(at + ": a second JSON chunk");
    if (type == chunk_bin) {
      if (has_bin) return bad(at + ": a second BIN chunk");
      if (chunks != 1) return bad(at + ": the BIN chunk must follow the JSON chunk");
      has_bin = true;
    }
    offset += 8 + std::size_t(length);
    ++chunks;
  }
  if (chunks == 0) return bad("has no JSON chunk");
  return {};
}

std::uint64_t glb_bin_chunk_size(const std::uint8_t* data, std::size_t size) {
  const std::size_t second = 12 + 8 + std::size_t(u32(data + 12));  // after the JSON chunk
  if (second > size || size - second < 8 || u32(data + second + 4) != chunk_bin) return 0;
  return u32(data + second);
}

}  // namespace facet::gltf

// Typed 32-bit handles for backend resources. The all-zero handle is invalid, so a
// zero-initialised descriptor never refers to a resource by accident.
#pragma once

#include <cstdint>

namespace facet {

struct MeshHandle {
  std::uint32_t id = 0;
  explicit operator bool() const { return id != 0; }
  friend bool operator==(MeshHandle, MeshHandle) = default;
};
struct TextureHandle {
  std::uint32_t id = 0;
  explicit operator bool() const { return id != 0; }
  friend bool operator==(TextureHandle, TextureHandle) = default;
};
struct MaterialHandle {
  std::uint32_t id = 0;
  explicit operator bool() const { return id != 0; }
  friend bool operator==(MaterialHandle, MaterialHandle) = default;
};

}  // namespace facet

// What the current GL context offers the backend: the optional extensions it
// uses (Gles2Extension bits) and the limits its shaders are held to, after the
// caller's mask and strict mode (ES 2.0's minimums) are applied. Queried once
// per context.
#pragma once

#include <cstdint>
#include <string>

#include "backends/gles2/gl_context.h"
#include "backends/gles2/gles2_backend.h"

namespace facet::gles2 {

struct GlCaps {
  std::uint32_t extensions = 0;  // Gles2Extension bits in use
  Gles2Limits limits;
  float max_anisotropy = 1.0f;  // the driver's, where extension_texture_filter_anisotropic is in use
  std::string renderer, version;
  bool has(Gles2Extension e) const { return (extensions & e) != 0; }
};

// Whether the space-separated extension list names `extension` exactly (not as
// a prefix of a longer name). False for a null list.
bool names_extension(const char* list, const char* extension);

// ES 2.0's guaranteed minimums (OpenGL ES 2.0.25, table 6.20), but for texture
// and renderbuffer sizes, which stay the driver's (the minimums, 64 and 1, would
// shrink every texture and frame of a real application).
Gles2Limits es2_minimum_limits(const Gles2Limits& driver);

// Queries the current context. `disabled` are masked; strict masks every
// extension and takes es2_minimum_limits.
GlCaps query_caps(GlApi api, std::uint32_t disabled, bool strict);

}  // namespace facet::gles2

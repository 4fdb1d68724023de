// The decoded images of a scene once a backend holds its own copies. The
// software backend builds its mip chain from them and the GLES2 backend uploads
// them (keeping a copy of its own where it must), so after the upload the
// scene's pixels are a second copy that nothing reads: a program short of
// memory frees them. The images keep their sizes; the scene still draws through
// the front end that uploaded it, but cannot be uploaded again (the front end
// refuses a texture whose image was released).
#pragma once

#include <cstdint>

#include "runtime/scene/scene.h"

namespace facet {

// Bytes of decoded pixels the scene's images hold.
std::uint64_t image_bytes(const Scene& scene);

// Frees every image's pixels (their storage too, not just their size) and marks
// it released; returns the bytes freed. Call it after RenderFrontEnd::upload.
std::uint64_t release_image_pixels(Scene& scene);

}  // namespace facet

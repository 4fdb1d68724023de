// 16-bit indices where they fit: half the index memory, and the only index type
// GLES2 draws without an extension. A loader narrows every primitive it reads.
#pragma once

#include "runtime/scene/mesh_data.h"

namespace facet {

// Moves 32-bit indices into indices16 when every one is at most 0xFFFF, and returns
// true; returns false, leaving the data unchanged, when one is larger or there are
// no 32-bit indices.
bool narrow_indices(MeshData& data);

}  // namespace facet

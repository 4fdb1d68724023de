// What every scene the glTF loader returns must satisfy, whatever the file:
// checked on each corpus and validator file that loads. Failures are gtest
// failures naming the mesh and primitive.
#pragma once

#include "runtime/assets/gltf/gltf_loader.h"

namespace facet::test {

// validate_scene passes; every index is below its primitive's vertex count; a
// list's element count is a multiple of its topology's (3 triangles, 2 lines);
// attribute arrays have one entry per vertex; lit triangles have normals; the
// primitive's bounds hold all its positions; images hold width x height texels
// of their format; skinned vertices have 4 joints below joint_count and 4
// weights summing to 1, morph targets one displacement a vertex;
// memory.total() is the sum of the arrays' sizes.
void expect_scene_invariants(const LoadedScene& loaded);

}  // namespace facet::test

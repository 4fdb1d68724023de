// The CPU's share of deformation (backend.h, MeshDesc): morphing where the
// driver has too few vertex attributes for a mesh's targets (MorphMode::cpu),
// and the whole deformation, morph then skin, for flat faces, whose normals
// come from the deformed positions (the vertex shader sees one vertex at a
// time). In float, as the vertex shader computes, into memory the caller
// sized once: nothing here allocates.
#pragma once

#include <array>
#include <glm/mat4x4.hpp>

#include "backends/gles2/gles2_mesh.h"
#include "runtime/backend/backend.h"

namespace facet::gles2 {

// A draw's morph weights, every target's (missing ones 0).
using MorphWeights = std::array<float, max_morph_targets>;
MorphWeights morph_weights_of(const DrawDesc& draw);

// p' and n' of every vertex of `gpu`'s buffer (its copy of a mesh vertex, or
// that vertex): morphed_floats(data) a vertex into `out`, position then normal.
void morph_vertices(const InterleavedMesh& data, const GpuMesh& gpu, const MorphWeights& weights, float* out);

// p'' and n'' of every mesh vertex: morphed, then skinned by `joints` (the
// draw's joint matrices; null: not skinned). 6 floats a vertex into `out`,
// position then normal (0 where the mesh has no normals).
void deform_vertices(const InterleavedMesh& data, const MorphWeights& weights, const glm::mat4* joints, float* out);

}  // namespace facet::gles2

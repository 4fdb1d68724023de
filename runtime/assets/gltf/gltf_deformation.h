// Internal to the glTF loader: what deforms a primitive, read with the rest of
// it by gltf_meshes.cpp. Skinning attributes (JOINTS_n/WEIGHTS_n,
// gltf_skin_attributes.cpp) and morph targets (gltf_morph_targets.cpp), each
// checked against the spec's accessor tables and converted to MeshData's layout.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/assets/gltf/gltf_import.h"

namespace facet::gltf {

// JOINTS_n/WEIGHTS_n into mesh.joints, weights and joint_count, by the rules of
// gltf_loader.h (sets in pairs from 0, the 4 largest influences of several sets,
// weights renormalized, all-zero weights bound to the first joint). No sets:
// nothing. `vertices` is POSITION's count; the accessors' counts are checked.
Status read_skin_attributes(ImportContext& ctx, const tinygltf::Primitive& p, const std::string& at,
                            std::uint32_t vertices, MeshData& mesh);

// primitive.targets into mesh.morph_targets: POSITION and NORMAL displacements
// (NORMAL only where the primitive has normals to displace; TANGENT is not
// read). mesh.positions and mesh.normals must be read already.
Status read_morph_targets(ImportContext& ctx, const tinygltf::Primitive& p, const std::string& at, MeshData& mesh);

// A mesh's morph target count (the same in every primitive, at most
// max_morph_targets) and its default weights: mesh.weights, or zeros.
Result<std::vector<float>> read_mesh_weights(const ImportContext& ctx, const tinygltf::Mesh& mesh, std::size_t index);

}  // namespace facet::gltf

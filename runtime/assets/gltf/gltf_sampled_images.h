// Internal to the glTF loader: which images something draws with. facet samples
// a material's base colour texture and a particle emitter's texture
// (FACET_particle_emitter's render.texture), nothing else: normal, occlusion,
// emissive and metallic-roughness maps are not sampled by either backend
// (docs/MATERIALS.md). tinygltf decodes images while it parses, before facet
// has read the materials, so this is read from the JSON first (gltf_document),
// and the image decoder (gltf_images) skips the images no one samples.
//
// It only has to be generous: an index that is not an integer or names no
// object marks nothing, and the import steps refuse the file for it later.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

namespace facet::gltf {

// One flag per entry of the document's "images": true when a material's base
// colour texture or a node's particle emitter texture has it as its source.
std::vector<bool> sampled_images(const nlohmann::json& doc);

}  // namespace facet::gltf

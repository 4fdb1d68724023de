// glTF 2.0 import: a .gltf (external or data-URI buffers) or .glb file into a
// facet::Scene. tinygltf (Debian's libtinygltf-dev, compiled into this library)
// parses the JSON and the GLB container; everything it lets through unchecked is
// checked here before a byte of the buffers is read: every index into an array,
// every accessor range against its buffer view and buffer, index values against
// vertex counts, node cycles and nodes with two parents, sizes against the memory
// budget before they are allocated (strip and fan expansion, particle capacity
// included), every offset and length sum without wrapping, JSON nesting at most
// 128 deep and node hierarchies at most 1024 (docs/GLTF.md,
// "Limits against hostile files"). Files are untrusted: external URIs resolve only to regular files under
// the glTF file's own directory, and nothing is read or decoded before its size
// has been checked. Errors name the file and, for every check facet makes, the
// JSON pointer of the object at fault ("Box.gltf: /accessors/3: ..."); the few
// errors of JSON shape tinygltf reports itself (a required property missing, a
// value of the wrong JSON type) are in its words.
//
// What comes out is ready for the render front end: triangle, line and point
// lists (strips, loops and fans expanded), float attributes (normalized integers
// converted, sparse accessors applied), flat normals where a triangle mesh has
// none, 16-bit indices where they fit, bounds, a linked and validated hierarchy
// with world transforms computed, images decoded to the device's texture policy,
// skins (joints, inverse bind matrices), morph targets with their default
// weights, and every animation as an AnimationClip (runtime/scene/animation_clip.h,
// key times in ticks).
//
// Skinning attributes: JOINTS_n/WEIGHTS_n sets come in pairs from set 0; with
// more than one set each vertex keeps its 4 largest influences (warned, once a
// primitive). Weights are renormalized to sum 1; a vertex whose weights are all 0
// gets weight 1 on its first joint (JOINTS_0's first), so that it follows that
// joint rather than collapsing to the origin (warned). MeshData::joint_count is
// the largest joint index + 1, and every skin a node binds to the mesh has at
// least that many joints.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/core/error.h"
#include "runtime/scene/scene.h"

namespace facet {

// How textures are stored on the device. Images larger than max_size on a side
// are halved (2x2 box filter) until they fit; rgb565 halves their memory again.
struct TexturePolicy {
  std::uint32_t max_size = 2048;  // 1..8192
  TextureFormat storage = TextureFormat::rgba8;
};

struct GltfLoadOptions {
  // Refuses a file whose loaded scene would need more: the file itself, its
  // buffers, the decoded images at their source size, and the scene's arrays.
  std::uint64_t memory_budget_bytes = 256u << 20;
  TexturePolicy textures;
  // facet samples base colour and particle textures only (docs/MATERIALS.md):
  // other images (normal, occlusion, emissive, metallic-roughness maps, images no
  // texture names) are left undecoded, SceneImage::unsampled, unless this asks
  // for every image (a program that reads those maps itself).
  bool decode_unsampled_images = false;
};

// Bytes the loaded scene holds, by kind.
struct SceneMemory {
  std::uint64_t vertex_bytes = 0;  // positions, normals, colours, texcoords, joints, weights, morph targets
  std::uint64_t index_bytes = 0;
  std::uint64_t texture_bytes = 0;    // decoded images, as stored
  std::uint64_t animation_bytes = 0;  // key times and values of the clips, inverse bind matrices of the skins
  std::uint64_t total() const { return vertex_bytes + index_bytes + texture_bytes + animation_bytes; }
};

struct LoadedScene {
  Scene scene;
  std::vector<std::string> warnings;  // each names the file and the JSON pointer
  SceneMemory memory;
  // The most the load held at once, estimated: the file, its JSON document and
  // buffers, the scene's arrays, the images kept and the one being decoded
  // (stb_image's buffers, then facet's first copy).
  std::uint64_t peak_load_bytes = 0;
};

// Loads `path` (.gltf or .glb, told apart by the GLB magic, not the name).
// file_not_found / file_unreadable for the file or an external resource (also one
// that is not a regular file under the glTF's directory), bad_format for a
// malformed or unsafe file, unsupported for a required extension facet lacks or an
// asset.minVersion above 2.0, budget_exceeded for the memory budget.
Result<LoadedScene> load_gltf(const std::string& path, const GltfLoadOptions& options = {});

// The same from bytes in memory; `name` is used in messages. External URIs resolve
// under `base_dir`, or are refused when it is empty (fuzzing, embedded assets).
Result<LoadedScene> load_gltf_from_memory(const std::uint8_t* data, std::size_t size, const std::string& name,
                                          const std::string& base_dir, const GltfLoadOptions& options = {});

// The extensions facet reads. Others in extensionsRequired refuse the file; others
// in extensionsUsed are ignored with a warning.
const std::vector<std::string>& supported_gltf_extensions();

}  // namespace facet

// Internal to the glTF loader: a first look at the JSON, before tinygltf. It
// refuses what facet cannot read with the reason that matters (asset.version,
// asset.minVersion, extensionsRequired: tinygltf 2.7.0 checks none of them and
// may fail later on something less telling, as on a Draco mesh), warns of the
// optional extensions it ignores, and works around three places where tinygltf
// 2.7.0 refuses valid glTF:
// - a buffer without a uri outside a GLB (its bytes come from elsewhere, e.g. an
//   extension): tinygltf demands a file; facet reads the buffer as zeros;
// - an indices accessor without a bufferView (all zeros by the spec): tinygltf
//   demands a buffer view; facet hides it from tinygltf and restores it after;
// - an accessor of a type glTF does not define, unused: tinygltf refuses the
//   file; facet marks the accessor unreadable (type -1) and refuses a use of it.
// It also names the JSON pointer where tinygltf would not: the JSON types and
// values (gltf_json_types.h), each buffer's bytes against its byteLength
// (gltf_buffer_sources.h), an animation channel without a sampler or a target path
// (tinygltf drops such channels, and those without a target node, silently,
// which would shift the index of every later channel).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/assets/gltf/gltf_buffer_sources.h"
#include "runtime/core/error.h"

namespace tinygltf {
class Model;
}

namespace facet::gltf {

struct DocumentFixups {
  std::vector<std::uint8_t> rewritten_json;  // empty: the document is given to tinygltf as it is
  struct ZeroBuffer {
    std::size_t buffer;
    std::uint64_t byte_length;
  };
  std::vector<ZeroBuffer> zero_buffers;
  struct HiddenIndices {
    std::size_t mesh, primitive;
    int accessor;
  };
  std::vector<HiddenIndices> hidden_indices;
  std::vector<std::size_t> unknown_type_accessors;
  // Per animation, the JSON index of each channel tinygltf keeps: channels
  // without a target node (allowed for extensions' targets) are skipped, warned.
  std::vector<std::vector<std::size_t>> kept_channels;
  // Not a fix-up but what the same first look learns: per image, whether a
  // material or particle emitter samples it (gltf_sampled_images.h).
  std::vector<bool> sampled_images;
};

// `json` is the .gltf text or a GLB's JSON chunk. bad_format for JSON that does not
// parse, unsupported for a version or required extension facet lacks. Warnings
// are appended, each naming the file and a JSON pointer.
Result<DocumentFixups> check_document(const std::uint8_t* json, std::size_t size, const BinChunk& bin,
                                      const std::string& file, std::vector<std::string>& warnings);

// Undoes the fix-ups on tinygltf's model: buffers of zeros, indices restored,
// unknown types marked.
void restore_fixups(const DocumentFixups& fixups, tinygltf::Model& model);

}  // namespace facet::gltf

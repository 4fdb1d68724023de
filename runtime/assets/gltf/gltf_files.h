// Internal to the glTF loader: reading files that an untrusted glTF names. An
// external URI resolves only to a regular file under the glTF file's own
// directory: no absolute paths, no ".." segments, no symbolic link that leads
// out, no device or FIFO (opening one could block the reader for ever). Sizes are
// checked against the memory budget before a byte is read. tinygltf is built
// with TINYGLTF_NO_FS and reaches the file system only through these callbacks.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "runtime/assets/gltf/gltf_import.h"

namespace facet::gltf {

struct FileAccess {
  std::string base_dir;  // as passed to tinygltf; empty: every external URI is refused
  std::string file;      // the glTF file, as named in messages
  MemoryBudget* budget = nullptr;
  // Why the last external file was refused or could not be read, for the message
  // tinygltf does not give ("File not found").
  Error refusal;
  bool refused = false;
  std::vector<std::string> refusals;  // every one, as warnings when the load goes on
};

tinygltf::FsCallbacks file_callbacks(FileAccess& access);

// The whole of a regular file, charged to `budget`. file_not_found,
// file_unreadable (also for a directory, device or FIFO) or budget_exceeded.
Result<std::vector<std::uint8_t>> read_regular_file(const std::string& path, MemoryBudget& budget);

}  // namespace facet::gltf

// The glTF test corpus (FACET_GLTF_CORPUS, ../shared/gltf in a full checkout):
// finding its files for parameterized tests, one test case per file, named after
// its path. Where the corpus is missing the lists hold one entry, kCorpusMissing,
// whose test skips with a message instead of silently testing nothing.
#pragma once

#include <string>
#include <vector>

namespace facet::test {

inline constexpr const char* kCorpusMissing = "(glTF corpus missing)";

const std::string& corpus_dir();
bool corpus_available();

// Paths relative to corpus_dir() of every file under `subdirs` whose name ends in
// one of `extensions`, sorted; {kCorpusMissing} without a corpus.
std::vector<std::string> corpus_files(const std::vector<std::string>& subdirs,
                                      const std::vector<std::string>& extensions);

// A gtest name for a relative path: letters, digits and '_' ("Box/glTF/Box.gltf"
// -> "Box_glTF_Box_gltf").
std::string test_name_for(const std::string& relative_path);

}  // namespace facet::test

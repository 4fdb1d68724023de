// Where a test finds the files it reads: the source tree (reference images, test
// data, samples) and the glTF corpus beside it. The paths are looked up at run
// time, never compiled in: an absolute path on the compile line differs for every
// clone, so ccache could not share the compiled tests between a developer's tree
// and CI's fresh clone (docs/BUILDING.md, "Compiler cache").
//
// ctest sets FACET_SOURCE_DIR and FACET_GLTF_CORPUS for every test
// (tests/CMakeLists.txt). A test binary run by hand falls back to the source tree
// that holds the binary (build/<preset>/... lies inside it) and the corpus at
// ../shared/gltf beside that tree.
#pragma once

#include <string>

namespace facet::test {

// The repository root, without a trailing '/'.
const std::string& source_dir();

// The glTF corpus root (sample-assets/, validator/, ...); it may not exist.
const std::string& gltf_corpus_dir();

// The build tree the running test binary belongs to (the nearest directory above
// it that holds CMakeCache.txt), for tests that run the tools built beside them.
const std::string& build_dir();

}  // namespace facet::test

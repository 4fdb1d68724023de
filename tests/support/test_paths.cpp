#include "tests/support/test_paths.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace facet::test {
namespace {

namespace fs = std::filesystem;

// A directory is the source tree when it holds this file.
constexpr const char* kSourceMarker = "tests/support/test_paths.h";

std::string from_environment(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr ? std::string(value) : std::string();
}

// The nearest directory above the running binary that holds `marker`.
std::string dir_above_binary(const char* marker) {
  std::error_code error;
  fs::path dir = fs::read_symlink("/proc/self/exe", error).parent_path();
  for (; !error && !dir.empty(); dir = dir.parent_path()) {
    if (fs::exists(dir / marker, error)) return dir.string();
    if (dir == dir.root_path()) break;
  }
  return {};
}

std::string find_source_dir() {
  std::string dir = from_environment("FACET_SOURCE_DIR");
  if (dir.empty()) dir = dir_above_binary(kSourceMarker);
  if (dir.empty()) {
    // Every test that reads a file would fail with a less clear message.
    std::fprintf(stderr, "test_paths: no source tree: set FACET_SOURCE_DIR (ctest sets it)\n");
    std::exit(2);
  }
  return dir;
}

}  // namespace

const std::string& source_dir() {
  static const std::string dir = find_source_dir();
  return dir;
}

const std::string& gltf_corpus_dir() {
  static const std::string dir = [] {
    std::string from_env = from_environment("FACET_GLTF_CORPUS");
    return from_env.empty() ? source_dir() + "/../shared/gltf" : from_env;
  }();
  return dir;
}

const std::string& build_dir() {
  static const std::string dir = [] {
    std::string found = dir_above_binary("CMakeCache.txt");
    if (found.empty()) {
      std::fprintf(stderr, "test_paths: the test binary is not inside a build tree (no CMakeCache.txt above it)\n");
      std::exit(2);
    }
    return found;
  }();
  return dir;
}

}  // namespace facet::test

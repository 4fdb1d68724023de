#include "tests/gltf/corpus_files.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "tests/support/test_paths.h"

namespace facet::test {

const std::string& corpus_dir() { return gltf_corpus_dir(); }

bool corpus_available() { return std::filesystem::is_directory(corpus_dir() + "/sample-assets"); }

std::vector<std::string> corpus_files(const std::vector<std::string>& subdirs,
                                      const std::vector<std::string>& extensions) {
  namespace fs = std::filesystem;
  if (!corpus_available()) return {kCorpusMissing};
  std::vector<std::string> out;
  for (const std::string& sub : subdirs) {
    const fs::path root = fs::path(corpus_dir()) / sub;
    if (!fs::is_directory(root)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root)) {
      if (!entry.is_regular_file()) continue;
      const std::string name = entry.path().filename().string();
      for (const std::string& ext : extensions)
        if (name.size() > ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0)
          out.push_back(fs::relative(entry.path(), corpus_dir()).string());
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string test_name_for(const std::string& relative_path) {
  std::string name;
  for (const char c : relative_path) name += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

}  // namespace facet::test

#include "tests/gltf/gltf_builder.h"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace facet::test {
namespace {

namespace fs = std::filesystem;

// $FACET_DUMP_GLTF_DIR/<valid|invalid>/<suite>.<test>, or "" when not dumping.
std::string dump_dir(Validity validity) {
  const char* root = std::getenv("FACET_DUMP_GLTF_DIR");
  if (!root || !*root) return {};
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = test ? std::string(test->test_suite_name()) + "." + test->name() : "no_test";
  for (char& c : name)
    if (c == '/') c = '_';  // parameterized tests
  const std::string dir = std::string(root) + (validity == Validity::valid ? "/valid/" : "/invalid/") + name;
  fs::create_directories(dir);
  return dir;
}

}  // namespace

GltfBuilder::GltfBuilder() { doc_["asset"] = {{"version", "2.0"}, {"generator", "facet tests/gltf/gltf_builder"}}; }

std::size_t GltfBuilder::components(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4" || type == "MAT2") return 4;
  if (type == "MAT3") return 9;
  if (type == "MAT4") return 16;
  ADD_FAILURE() << "unknown accessor type " << type;
  return 1;
}

int GltfBuilder::add_view(const void* bytes, std::size_t size, int target, int stride) {
  while (buffer_.size() % 4 != 0) buffer_.push_back(0);
  const std::size_t offset = buffer_.size();
  const auto* p = static_cast<const std::uint8_t*>(bytes);
  buffer_.insert(buffer_.end(), p, p + size);
  nlohmann::json view = {{"buffer", 0}, {"byteOffset", offset}, {"byteLength", size}};
  if (target != 0) view["target"] = target;
  if (stride != 0) view["byteStride"] = stride;
  doc_["bufferViews"].push_back(view);
  return static_cast<int>(doc_["bufferViews"].size() - 1);
}

int GltfBuilder::add_accessor(const Accessor& a) {
  nlohmann::json j = {{"componentType", a.component_type}, {"count", a.count}, {"type", a.type}};
  if (a.view >= 0) j["bufferView"] = a.view;
  if (a.byte_offset != 0) j["byteOffset"] = a.byte_offset;
  if (a.normalized) j["normalized"] = true;
  if (!a.min.is_null()) j["min"] = a.min;
  if (!a.max.is_null()) j["max"] = a.max;
  if (!a.sparse.is_null()) j["sparse"] = a.sparse;
  doc_["accessors"].push_back(j);
  return static_cast<int>(doc_["accessors"].size() - 1);
}

int GltfBuilder::add_indices(const std::vector<std::uint32_t>& indices, int component_type) {
  if (component_type == gl_unsigned_byte) {
    const std::vector<std::uint8_t> narrow(indices.begin(), indices.end());
    return add_values(narrow, component_type, "SCALAR", false, gl_element_array_buffer);
  }
  if (component_type == gl_unsigned_short) {
    const std::vector<std::uint16_t> narrow(indices.begin(), indices.end());
    return add_values(narrow, component_type, "SCALAR", false, gl_element_array_buffer);
  }
  return add_values(indices, component_type, "SCALAR", false, gl_element_array_buffer);
}

int GltfBuilder::add_mesh(const nlohmann::json& primitive) {
  doc_["meshes"].push_back({{"primitives", nlohmann::json::array({primitive})}});
  return static_cast<int>(doc_["meshes"].size() - 1);
}

int GltfBuilder::add_node(const nlohmann::json& node) {
  doc_["nodes"].push_back(node);
  const int index = static_cast<int>(doc_["nodes"].size() - 1);
  if (!doc_.contains("scenes")) {
    doc_["scenes"] = nlohmann::json::array({{{"nodes", {index}}}});
    doc_["scene"] = 0;
  }
  return index;
}

void GltfBuilder::use_extension(const std::string& name, bool required) {
  doc_["extensionsUsed"].push_back(name);
  if (required) doc_["extensionsRequired"].push_back(name);
}

void GltfBuilder::add_side_file(const std::string& name, std::vector<std::uint8_t> bytes) {
  side_files_[name] = std::move(bytes);
}

std::string GltfBuilder::text() const {
  if (buffer_.empty()) return doc_.dump(1);
  nlohmann::json doc = doc_;
  doc["buffers"] = nlohmann::json::array(
      {{{"byteLength", buffer_.size()},
        {"uri", "data:application/octet-stream;base64," + base64(buffer_.data(), buffer_.size())}}});
  return doc.dump(1);
}

std::string GltfBuilder::text_external(const std::string& buffer_uri) const {
  nlohmann::json doc = doc_;
  doc["buffers"] = nlohmann::json::array({{{"byteLength", buffer_.size()}, {"uri", buffer_uri}}});
  return doc.dump(1);
}

std::string GltfBuilder::write(const std::string& dir, const std::string& name, Validity validity) const {
  const std::string t = text();
  write_file(dir + "/" + name, t);
  for (const auto& [file, bytes] : side_files_) write_file(dir + "/" + file, bytes.data(), bytes.size());
  dump(name, t, validity);
  return dir + "/" + name;
}

std::string GltfBuilder::write_external(const std::string& dir, const std::string& name, const std::string& bin_name,
                                        Validity validity) const {
  const std::string t = text_external(bin_name);
  write_file(dir + "/" + name, t);
  write_file(dir + "/" + bin_name, buffer_.data(), buffer_.size());
  for (const auto& [file, bytes] : side_files_) write_file(dir + "/" + file, bytes.data(), bytes.size());
  dump(name, t, validity);
  if (const std::string to = dump_dir(validity); !to.empty())
    write_file(to + "/" + bin_name, buffer_.data(), buffer_.size());
  return dir + "/" + name;
}

void GltfBuilder::dump(const std::string& name, const std::string& text, Validity validity) const {
  const std::string to = dump_dir(validity);
  if (to.empty()) return;
  write_file(to + "/" + name, text);
  for (const auto& [file, bytes] : side_files_) write_file(to + "/" + file, bytes.data(), bytes.size());
}

void write_file(const std::string& path, const void* bytes, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(static_cast<const char*>(bytes), static_cast<std::streamsize>(size));
  out.close();
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

void write_file(const std::string& path, const std::string& text) { write_file(path, text.data(), text.size()); }

std::vector<std::uint8_t> read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string base64(const std::uint8_t* bytes, std::size_t size) {
  static const char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const std::uint32_t n = std::uint32_t(bytes[i]) << 16 | (i + 1 < size ? std::uint32_t(bytes[i + 1]) << 8 : 0) |
                            (i + 2 < size ? std::uint32_t(bytes[i + 2]) : 0);
    out += digits[n >> 18 & 63];
    out += digits[n >> 12 & 63];
    out += i + 1 < size ? digits[n >> 6 & 63] : '=';
    out += i + 2 < size ? digits[n & 63] : '=';
  }
  return out;
}

TempDir::TempDir() {
  std::string pattern = (fs::temp_directory_path() / "facet-gltf-test.XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) ADD_FAILURE() << "mkdtemp failed for " << pattern;
  path_ = pattern;
}

TempDir::~TempDir() {
  std::error_code ignored;
  fs::remove_all(path_, ignored);
}

}  // namespace facet::test

// Small glTF 2.0 files for the loader tests, built in code: a JSON document
// (nlohmann::json, open for any edit a test needs) and one binary buffer that
// goes into the file as a base64 data URI or beside it as a .bin. Accessors made
// from typed values get their min and max from the values, as the spec requires
// of POSITION, so the files a test means to be valid are valid: with
// FACET_DUMP_GLTF_DIR set, every file written is also copied to
// $FACET_DUMP_GLTF_DIR/{valid,invalid}/<suite>.<test>/, where
// scripts/validate-test-gltf.sh runs the Khronos validator on them.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace facet::test {

// glTF's accessor component types and buffer view targets (the GL enums).
inline constexpr int gl_byte = 5120, gl_unsigned_byte = 5121, gl_short = 5122, gl_unsigned_short = 5123,
                     gl_unsigned_int = 5125, gl_float = 5126;
inline constexpr int gl_array_buffer = 34962, gl_element_array_buffer = 34963;

// Whether a test means its file to be valid glTF 2.0 (the validator script checks
// these) or breaks the spec on purpose.
enum class Validity { valid, invalid };

class GltfBuilder {
 public:
  GltfBuilder();

  nlohmann::json& doc() { return doc_; }
  const std::vector<std::uint8_t>& buffer() const { return buffer_; }

  // Appends `size` bytes at a 4-byte boundary of the buffer; the new buffer view's
  // index. target 0 and stride 0 leave those properties out.
  int add_view(const void* bytes, std::size_t size, int target = 0, int stride = 0);
  template <class T>
  int add_view(const std::vector<T>& values, int target = 0, int stride = 0) {
    return add_view(values.data(), values.size() * sizeof(T), target, stride);
  }

  struct Accessor {
    int view = -1;  // -1: no bufferView (zeros, or sparse values only)
    std::size_t byte_offset = 0;
    int component_type = gl_float;
    std::size_t count = 0;
    std::string type = "SCALAR";
    bool normalized = false;
    nlohmann::json min, max;  // null: left out
    nlohmann::json sparse;    // null: left out
  };
  int add_accessor(const Accessor& accessor);

  // An accessor over `values` (components of `type`, tightly packed) in a view of
  // its own, with min and max from the values.
  template <class T>
  int add_values(const std::vector<T>& values, int component_type, const std::string& type, bool normalized = false,
                 int target = 0) {
    return add_accessor(over(add_view(values, target), values, component_type, type, normalized));
  }
  // A vertex attribute: like add_values, but each element padded to 4 bytes with
  // a byteStride where its size is not a multiple of 4 (the spec's alignment rule
  // for vertex attributes, e.g. BYTE VEC3 in a stride of 4).
  template <class T>
  int add_attribute(const std::vector<T>& values, int component_type, const std::string& type,
                    bool normalized = false) {
    const std::size_t n = components(type), element = n * sizeof(T);
    if (element % 4 == 0) return add_values(values, component_type, type, normalized, gl_array_buffer);
    const std::size_t stride = (element + 3) / 4 * 4;
    std::vector<std::uint8_t> bytes(values.size() / n * stride, 0);
    for (std::size_t i = 0; i < values.size() / n; ++i) std::memcpy(&bytes[i * stride], &values[i * n], element);
    const int view = add_view(bytes.data(), bytes.size(), gl_array_buffer, static_cast<int>(stride));
    return add_accessor(over(view, values, component_type, type, normalized));
  }
  // The accessor reading `values` from `view`, min and max per component.
  template <class T>
  static Accessor over(int view, const std::vector<T>& values, int component_type, const std::string& type,
                       bool normalized) {
    const std::size_t n = components(type);
    Accessor a;
    a.view = view;
    a.component_type = component_type;
    a.count = values.size() / n;
    a.type = type;
    a.normalized = normalized;
    a.min = nlohmann::json::array();
    a.max = nlohmann::json::array();
    for (std::size_t c = 0; c < n; ++c) {
      T lo = values[c], hi = values[c];
      for (std::size_t i = c; i < values.size(); i += n) {
        lo = std::min(lo, values[i]);
        hi = std::max(hi, values[i]);
      }
      a.min.push_back(lo);
      a.max.push_back(hi);
    }
    return a;
  }
  // Float positions (VEC3) with min and max.
  int add_positions(const std::vector<float>& xyz) { return add_values(xyz, gl_float, "VEC3", false, gl_array_buffer); }
  // Scalar indices of the given unsigned type.
  int add_indices(const std::vector<std::uint32_t>& indices, int component_type);

  // A mesh of one primitive; its index.
  int add_mesh(const nlohmann::json& primitive);
  // A node; its index. The first call also makes scene 0 (the default) with it as root.
  int add_node(const nlohmann::json& node);
  // Adds `name` to extensionsUsed, and to extensionsRequired when `required`.
  void use_extension(const std::string& name, bool required);
  // A file that travels with the glTF (an image it names by URI).
  void add_side_file(const std::string& name, std::vector<std::uint8_t> bytes);

  // The JSON text: the buffer as a data URI, or named by `buffer_uri` as given
  // (the test decides where, or whether, its bytes are).
  std::string text() const;
  std::string text_external(const std::string& buffer_uri) const;

  // Writes dir/name (buffer as a data URI) and the side files; the path written.
  std::string write(const std::string& dir, const std::string& name, Validity validity) const;
  // Writes dir/name naming dir/bin_name, and the .bin and the side files.
  std::string write_external(const std::string& dir, const std::string& name, const std::string& bin_name,
                             Validity validity) const;
  // Only the copy for the validator (for text a test loads from memory).
  void dump(const std::string& name, const std::string& text, Validity validity) const;

  static std::size_t components(const std::string& type);

 private:
  nlohmann::json doc_;
  std::vector<std::uint8_t> buffer_;
  std::map<std::string, std::vector<std::uint8_t>> side_files_;
};

// Writes `bytes` to `path` (a failed test assertion otherwise).
void write_file(const std::string& path, const void* bytes, std::size_t size);
void write_file(const std::string& path, const std::string& text);
std::vector<std::uint8_t> read_file(const std::string& path);

std::string base64(const std::uint8_t* bytes, std::size_t size);

// A fresh empty directory under the system's temporary directory, removed by the
// destructor.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string operator/(const std::string& name) const { return path_ + "/" + name; }

 private:
  std::string path_;
};

}  // namespace facet::test

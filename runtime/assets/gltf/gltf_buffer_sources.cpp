#include "runtime/assets/gltf/gltf_buffer_sources.h"

#include <array>
#include <string_view>

namespace facet::gltf {
namespace {

using json = nlohmann::json;

// The data URI headers tinygltf decodes (IsDataURI); any other "data:" URI it
// reads as a file name, which the file checks refuse.
constexpr std::array<std::string_view, 7> kDataHeaders = {"data:application/octet-stream;base64,",
                                                          "data:application/gltf-buffer;base64,",
                                                          "data:image/jpeg;base64,",
                                                          "data:image/png;base64,",
                                                          "data:image/bmp;base64,",
                                                          "data:image/gif;base64,",
                                                          "data:text/plain;base64,"};

bool is_base64_char(char c) {
  return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '+' || c == '/';
}

Status wrong(const std::string& file, const std::string& pointer, const std::string& what) {
  return make_error(ErrorCode::bad_format, file + ": " + pointer + ": " + what);
}

// The base64 text of a data URI: its length in bytes once decoded, or a
// refusal naming the first character that is neither base64 nor final padding.
Status check_base64(std::string_view text, std::uint64_t byte_length, const std::string& file,
                    const std::string& pointer) {
  std::size_t chars = 0;
  while (chars < text.size() && is_base64_char(text[chars])) ++chars;
  std::size_t end = chars;
  while (end < text.size() && end < chars + 2 && text[end] == '=') ++end;
  if (end != text.size())
    return wrong(file, pointer, "not base64 at character " + std::to_string(end) + " of the data");
  // Four characters carry three bytes; a last group of k > 1 characters, k - 1.
  const std::uint64_t bytes = std::uint64_t(chars / 4) * 3 + (chars % 4 > 1 ? chars % 4 - 1 : 0);
  if (bytes == byte_length) return {};
  return wrong(
      file, pointer,
      "the data URI holds " + std::to_string(bytes) + " bytes, byteLength says " + std::to_string(byte_length));
}

Status check_data_uri(const std::string& uri, std::uint64_t byte_length, const std::string& file,
                      const std::string& pointer) {
  for (std::string_view header : kDataHeaders)
    if (std::string_view(uri).substr(0, header.size()) == header)
      return check_base64(std::string_view(uri).substr(header.size()), byte_length, file, pointer);
  return {};  // not a data URI tinygltf decodes: a file name
}

Status check_buffer(const json& buffer, std::size_t index, const BinChunk& bin, const std::string& file) {
  const std::string pointer = "/buffers/" + std::to_string(index);
  const auto length = buffer.find("byteLength");
  if (length == buffer.end() || !length->is_number_unsigned()) return {};  // check_json_types reports it
  const std::uint64_t byte_length = length->get<std::uint64_t>();
  const auto uri = buffer.find("uri");
  if (uri != buffer.end() && uri->is_string())
    return check_data_uri(uri->get<std::string>(), byte_length, file, pointer + "/uri");
  if (bin.glb && index == 0 && bin.size == 0 && byte_length > 0)
    return wrong(file, pointer,
                 "no uri, and the GLB has no BIN chunk for its " + std::to_string(byte_length) + " bytes");
  if (bin.glb && index == 0 && byte_length > bin.size)
    return wrong(file, pointer + "/byteLength",
                 std::to_string(byte_length) + " is more than the " + std::to_string(bin.size) +
                     " bytes of the GLB's BIN chunk");
  return {};
}

}  // namespace

Status check_buffer_sources(const json& doc, const BinChunk& bin, const std::string& file) {
  const auto buffers = doc.find("buffers");
  if (buffers == doc.end() || !buffers->is_array()) return {};
  for (std::size_t i = 0; i < buffers->size(); ++i)
    if ((*buffers)[i].is_object())
      if (Status s = check_buffer((*buffers)[i], i, bin, file); !s) return s;
  return {};
}

}  // namespace facet::gltf

#include "runtime/assets/gltf/gltf_json_depth.h"

#include <nlohmann/json.hpp>

namespace facet::gltf {
namespace {

using json = nlohmann::json;

// A SAX consumer that builds nothing and stops at the first array or object
// deeper than the limit: the count costs no memory whatever the file holds.
struct DepthCounter {
  std::size_t depth = 0;
  bool too_deep = false;

  bool open() {
    if (++depth <= max_json_depth) return true;
    too_deep = true;
    return false;  // ends the parse
  }
  bool close() {
    --depth;
    return true;
  }
  bool start_object(std::size_t) { return open(); }
  bool start_array(std::size_t) { return open(); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }
  bool null() { return true; }
  bool boolean(bool) { return true; }
  bool number_integer(json::number_integer_t) { return true; }
  bool number_unsigned(json::number_unsigned_t) { return true; }
  bool number_float(json::number_float_t, const json::string_t&) { return true; }
  bool string(json::string_t&) { return true; }
  bool binary(json::binary_t&) { return true; }
  bool key(json::string_t&) { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) { return false; }
};

}  // namespace

Status check_json_depth(const std::uint8_t* text, std::size_t size, const std::string& file) {
  DepthCounter counter;
  try {
    json::sax_parse(text, text + size, &counter);
  } catch (const std::exception&) {
    return {};  // not JSON: check_document reports it
  }
  if (counter.too_deep)
    return make_error(ErrorCode::bad_format, file + ": the JSON nests arrays and objects deeper than " +
                                                 std::to_string(max_json_depth) + " levels, facet's limit");
  return {};
}

}  // namespace facet::gltf

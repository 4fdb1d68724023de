// Internal to the glTF loader: checked reads of JSON values that name where they
// are. Each read takes a value and its JSON pointer and returns a Status whose
// message names the file, the pointer and what is wrong ("test.gltf:
// /nodes/0/extensions/FACET_particle_emitter/rate: is a string; it must be a
// number"). The document step (gltf_document.cpp, gltf_json_types.cpp) and the
// FACET_particle_emitter extension (gltf_particles.cpp) read the raw JSON
// through it; tinygltf's Value tree casts and drops what these must report.
#pragma once

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cfloat>
#include <cstdint>
#include <glm/vec3.hpp>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>

#include "runtime/core/error.h"

namespace facet::gltf {

// [lo, hi], or (lo, hi] when open_lo; hi = FLT_MAX: no upper bound.
struct NumberRange {
  double lo, hi;
  bool open_lo = false;
};
inline constexpr NumberRange any_float{-double(FLT_MAX), double(FLT_MAX)};
inline constexpr NumberRange at_least_0{0.0, double(FLT_MAX)};
inline constexpr NumberRange above_0{0.0, double(FLT_MAX), true};
inline constexpr NumberRange unit_interval{0.0, 1.0};

// A key as a JSON pointer token (RFC 6901: "~" is "~0", "/" is "~1").
std::string pointer_token(std::string_view key);
// A number or string as a message quotes it (a long string cut short); other
// values by their type ("an object").
std::string shown(const nlohmann::json& v);
// A double as messages print it (9 significant digits).
std::string format_number(double value);
// "a, b, c".
std::string join_words(std::span<const std::string_view> words);
// The member `key` of object `o`, or null.
const nlohmann::json* member(const nlohmann::json& o, const char* key);

class JsonReader {
 public:
  explicit JsonReader(std::string file) : file_(std::move(file)) {}
  const std::string& file() const { return file_; }

  // "<file>: <at>: <why>".
  Error fail(const std::string& at, const std::string& why, ErrorCode code = ErrorCode::bad_format) const;
  // "<at>: is <v's type>; it must be <wanted>".
  Error wrong_type(const nlohmann::json& v, const std::string& at, const char* wanted) const;

  // An object whose every key is one of `keys` (`what` names it in messages).
  Status object(const nlohmann::json& v, const std::string& at, const char* what,
                std::span<const std::string_view> keys) const;
  Status object(const nlohmann::json& v, const std::string& at, const char* what,
                std::initializer_list<std::string_view> keys) const {
    return object(v, at, what, std::span<const std::string_view>(keys.begin(), keys.size()));
  }
  // A finite number in `r`, as a float (the bounds checked as floats too).
  Status number(const nlohmann::json& v, const std::string& at, const NumberRange& r, float& out) const;
  // A whole number in [lo, hi] (a float with no fraction counts, as in JSON Schema).
  Status integer(const nlohmann::json& v, const std::string& at, std::uint64_t lo, std::uint64_t hi,
                 std::uint64_t& out) const;
  Status integer32(const nlohmann::json& v, const std::string& at, std::uint64_t lo, std::uint64_t hi,
                   std::uint32_t& out) const;
  Status boolean(const nlohmann::json& v, const std::string& at, bool& out) const;
  // An array of exactly `count` elements.
  Status array(const nlohmann::json& v, const std::string& at, std::size_t count, const char* wanted) const;
  Status vec3(const nlohmann::json& v, const std::string& at, const NumberRange& r, glm::vec3& out) const;

  // One of `names` (their order is the enum's): the enum value.
  template <class Enum>
  Status choice(const nlohmann::json& v, const std::string& at, std::span<const std::string_view> names,
                Enum& out) const {
    if (!v.is_string()) return wrong_type(v, at, "a string");
    const std::string s = v.get<std::string>();
    const auto it = std::find(names.begin(), names.end(), std::string_view(s));
    if (it == names.end()) return fail(at, shown(v) + " is not one of " + join_words(names));
    out = static_cast<Enum>(it - names.begin());
    return {};
  }
  template <class Enum>
  Status choice(const nlohmann::json& v, const std::string& at, std::initializer_list<std::string_view> names,
                Enum& out) const {
    return choice(v, at, std::span<const std::string_view>(names.begin(), names.size()), out);
  }

 private:
  std::string file_;
};

}  // namespace facet::gltf

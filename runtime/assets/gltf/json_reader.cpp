#include "runtime/assets/gltf/json_reader.h"

#include <cmath>
#include <cstdio>

namespace facet::gltf {
namespace {

using json = nlohmann::json;

constexpr std::uint64_t uint32_max = 0xFFFFFFFFu;

const char* type_phrase(const json& v) {
  switch (v.type()) {
    case json::value_t::null: return "null";
    case json::value_t::object: return "an object";
    case json::value_t::array: return "an array";
    case json::value_t::string: return "a string";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return "a number";
    default: return "not a JSON value";
  }
}

std::string rule(const NumberRange& r) {
  if (r.lo == any_float.lo && r.hi == any_float.hi) return "a finite number within a 32-bit float's range";
  if (r.hi == any_float.hi) return (r.open_lo ? "> " : ">= ") + format_number(r.lo);
  return std::string("within ") + (r.open_lo ? "(" : "[") + format_number(r.lo) + ", " + format_number(r.hi) + "]";
}

bool in(const NumberRange& r, double v) { return v >= r.lo && v <= r.hi && !(r.open_lo && v == r.lo); }

}  // namespace

std::string pointer_token(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

std::string format_number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value);
  return text;
}

std::string shown(const json& v) {
  if (v.is_number_float()) return format_number(v.get<double>());
  if (v.is_number()) return v.dump();
  if (v.is_string()) {
    const std::string& s = v.get_ref<const std::string&>();
    std::string quoted = "'";
    for (std::size_t i = 0; i < s.size() && i < 40; ++i) quoted += static_cast<unsigned char>(s[i]) < 0x20 ? ' ' : s[i];
    return quoted += s.size() > 40 ? "...'" : "'";
  }
  return type_phrase(v);
}

std::string join_words(std::span<const std::string_view> words) {
  std::string out;
  for (std::string_view w : words) {
    if (!out.empty()) out += ", ";
    out += w;
  }
  return out;
}

const json* member(const json& o, const char* key) {
  const auto it = o.find(key);
  return it == o.end() ? nullptr : &*it;
}

Error JsonReader::fail(const std::string& at, const std::string& why, ErrorCode code) const {
  return make_error(code, file_ + ": " + at + ": " + why);
}

Error JsonReader::wrong_type(const json& v, const std::string& at, const char* wanted) const {
  return fail(at, std::string("is ") + type_phrase(v) + "; it must be " + wanted);
}

Status JsonReader::object(const json& v, const std::string& at, const char* what,
                          std::span<const std::string_view> keys) const {
  if (!v.is_object()) return wrong_type(v, at, "an object");
  for (const auto& [key, value] : v.items())
    if (std::find(keys.begin(), keys.end(), std::string_view(key)) == keys.end())
      return fail(at + "/" + pointer_token(key), std::string("unknown key; ") + what + " takes " + join_words(keys));
  return {};
}

Status JsonReader::number(const json& v, const std::string& at, const NumberRange& r, float& out) const {
  if (!v.is_number()) return wrong_type(v, at, "a number");
  const double d = v.get<double>();
  if (!std::isfinite(d) || !in(r, d)) return fail(at, "is " + shown(v) + "; it must be " + rule(r));
  // Once a float, against the bounds as floats: pi stays within [0, pi], and
  // 1e-50 becomes 0, which (0, ...] refuses.
  const float x = float(d);
  if (!in(NumberRange{double(float(r.lo)), double(float(r.hi)), r.open_lo}, double(x)))
    return fail(at, "is " + shown(v) + "; it must be " + rule(r));
  out = x;
  return {};
}

Status JsonReader::integer(const json& v, const std::string& at, std::uint64_t lo, std::uint64_t hi,
                           std::uint64_t& out) const {
  if (!v.is_number()) return wrong_type(v, at, "an integer");
  const std::string range = "; it must be within [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  std::uint64_t x = 0;
  if (v.is_number_unsigned()) {
    x = v.get<std::uint64_t>();
  } else if (v.is_number_integer()) {
    if (v.get<std::int64_t>() < 0) return fail(at, "is " + shown(v) + range);
    x = std::uint64_t(v.get<std::int64_t>());
  } else {
    const double d = v.get<double>();
    if (!std::isfinite(d) || std::floor(d) != d) return fail(at, "is " + shown(v) + "; it must be an integer");
    if (d < 0.0 || d >= 18446744073709551616.0) return fail(at, "is " + shown(v) + range);
    x = std::uint64_t(d);
  }
  if (x < lo || x > hi) return fail(at, "is " + shown(v) + range);
  out = x;
  return {};
}

Status JsonReader::integer32(const json& v, const std::string& at, std::uint64_t lo, std::uint64_t hi,
                             std::uint32_t& out) const {
  std::uint64_t x = 0;
  if (Status s = integer(v, at, lo, std::min(hi, uint32_max), x); !s) return s;
  out = std::uint32_t(x);
  return {};
}

Status JsonReader::boolean(const json& v, const std::string& at, bool& out) const {
  if (!v.is_boolean()) return wrong_type(v, at, "true or false");
  out = v.get<bool>();
  return {};
}

Status JsonReader::array(const json& v, const std::string& at, std::size_t count, const char* wanted) const {
  if (!v.is_array()) return wrong_type(v, at, wanted);
  if (v.size() != count) return fail(at, "has " + std::to_string(v.size()) + " elements; it must be " + wanted);
  return {};
}

Status JsonReader::vec3(const json& v, const std::string& at, const NumberRange& r, glm::vec3& out) const {
  if (Status s = array(v, at, 3, "an array of 3 numbers"); !s) return s;
  glm::vec3 read;
  for (int i = 0; i < 3; ++i)
    if (Status s = number(v[std::size_t(i)], at + "/" + std::to_string(i), r, read[i]); !s) return s;
  out = read;
  return {};
}

}  // namespace facet::gltf

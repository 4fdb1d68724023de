// gpio.lines: each entry an object whose keys depend on its role (a key or a
// LED has one "line", an encoder two "lines", A then B), checked key by key.
#include <algorithm>
#include <array>

#include "runtime/config/config_enum_names.h"
#include "runtime/config/config_values.h"
#include "runtime/config/key_suggestion.h"
#include "runtime/config/spec_fields.h"

namespace facet::config {
namespace {

constexpr std::array<std::string_view, 10> line_keys = {"role", "chip",       "line", "lines",       "action",
                                                        "name", "active_low", "bias", "debounce_ms", "step"};
constexpr std::size_t max_name_length = 4095;
constexpr std::int32_t max_offset = 65535;
constexpr std::int32_t max_debounce_ms = 1000;

ValueCheck problem_at(std::string at, std::string what) {
  return ValueProblem{ErrorCode::invalid_argument, std::move(at), std::move(what)};
}

ValueCheck read_line_ref(const Json& value, GpioLineRef& out) {
  if (value.is_string()) return read_text(value, out.name, 1, max_name_length);
  if (!value.is_number_integer()) return expected("a line name or offset", value);
  out.name.clear();
  return read_integer(value, out.offset, 0, max_offset);
}

ValueCheck read_line_refs(const Json& value, std::vector<GpioLineRef>& out) {
  if (!value.is_array() || value.size() != 2) return expected("two lines (A, B), names or offsets", value);
  out.assign(2, {});
  for (std::size_t i = 0; i < 2; ++i)
    if (ValueCheck bad = read_line_ref(value[i], out[i])) return below("/" + std::to_string(i), bad);
  return {};
}

ValueCheck read_member(std::string_view name, const Json& value, GpioLine& line) {
  if (name == "role") return read_enum(value, line.role);
  if (name == "chip") return read_text(value, line.chip, 1, max_name_length);
  if (name == "line") return read_line_ref(value, line.lines.emplace_back());
  if (name == "lines") return read_line_refs(value, line.lines);
  if (name == "action") return read_text(value, line.action, 0, max_name_length);
  if (name == "name") return read_text(value, line.name, 0, max_name_length);
  if (name == "active_low") {
    if (!value.is_boolean()) return expected("true or false", value);
    line.active_low = value.get<bool>();
    return {};
  }
  if (name == "bias") return read_enum(value, line.bias);
  if (name == "step") return read_enum(value, line.step);
  return read_integer(value, line.debounce_ms, 0, max_debounce_ms);
}

// A key or a LED names one line, an encoder two: "line" or "lines", not both.
ValueCheck check_role(const Json& entry, const GpioLine& line) {
  const bool encoder = line.role == GpioRole::encoder;
  const char* wanted = encoder ? "lines" : "line";
  const char* unwanted = encoder ? "line" : "lines";
  const std::string role = encoder ? "an encoder" : line.role == GpioRole::led ? "a LED" : "a key";
  if (entry.contains(unwanted))
    return problem_at("/" + std::string(unwanted), role + " takes \"" + wanted + "\", not \"" + unwanted + "\"");
  if (!entry.contains(wanted)) return problem_at({}, role + " needs \"" + wanted + "\"");
  return {};
}

ValueCheck read_line(const Json& entry, GpioLine& line) {
  if (!entry.is_object()) return expected("an object", entry);
  for (const auto& [name, value] : entry.items()) {
    if (std::find(line_keys.begin(), line_keys.end(), name) == line_keys.end())
      return problem_at("/" + name, "unknown key " + quote_text(name) + did_you_mean(name, line_keys));
  }
  // The role first: which of "line" and "lines" it takes.
  if (entry.contains("role"))
    if (ValueCheck bad = read_enum(entry["role"], line.role)) return below("/role", bad);
  for (const auto& [name, value] : entry.items())
    if (name != "role")
      if (ValueCheck bad = read_member(name, value, line)) return below("/" + name, bad);
  return check_role(entry, line);
}

Json write_line_ref(const GpioLineRef& ref) { return ref.name.empty() ? Json(ref.offset) : Json(ref.name); }

Json write_line(const GpioLine& line) {
  Json entry = {{"role", name_of(line.role)}, {"chip", line.chip}};
  if (line.role == GpioRole::encoder) {
    entry["lines"] = Json::array();
    for (const GpioLineRef& ref : line.lines) entry["lines"].push_back(write_line_ref(ref));
  } else if (!line.lines.empty()) {
    entry["line"] = write_line_ref(line.lines.front());
  }
  if (!line.action.empty()) entry["action"] = line.action;
  if (!line.name.empty()) entry["name"] = line.name;
  entry["active_low"] = line.active_low;
  entry["bias"] = name_of(line.bias);
  entry["debounce_ms"] = line.debounce_ms;
  if (line.role == GpioRole::encoder) entry["step"] = name_of(line.step);
  return entry;
}

// "lines=17+18": an encoder's two lines, each an offset or a name.
Json line_refs_of_text(std::string_view text) {
  Json refs = Json::array();
  for (std::size_t start = 0;;) {
    const std::size_t plus = text.find('+', start);
    refs.push_back(integer_or_text(text.substr(start, plus - start)));
    if (plus == std::string_view::npos) return refs;
    start = plus + 1;
  }
}

Json member_of_text(std::string_view name, std::string_view text) {
  if (name == "active_low") return boolean_or_text(text);
  if (name == "line" || name == "debounce_ms") return integer_or_text(text);
  if (name == "lines") return line_refs_of_text(text);
  return std::string(text);
}

// "key:chip=gpiochip0:line=17:action=select": the role, then key=value fields.
Result<Json> line_of_text(std::string_view text) {
  Result<std::vector<SpecField>> fields = split_spec(text);
  if (!fields) return fields.error();
  Json entry = Json::object();
  for (std::size_t i = 0; i < fields->size(); ++i) {
    const SpecField& field = (*fields)[i];
    if (!field.has_name && i == 0) entry["role"] = field.value;
    else if (!field.has_name)
      return make_error(ErrorCode::invalid_argument, "expected key=value, got " + quote_text(field.value));
    else entry[field.name] = member_of_text(field.name, field.value);
  }
  return entry;
}

}  // namespace

ValueCheck read_gpio_lines(const Json& value, std::vector<GpioLine>& out, const ConfigKey& key) {
  if (!value.is_array()) return expected("an array of GPIO lines", value);
  if (value.size() > std::size_t(key.max))
    return ValueProblem{ErrorCode::out_of_range, {}, "more than " + std::to_string(key.max) + " lines"};
  std::vector<GpioLine> lines(value.size());
  for (std::size_t i = 0; i < value.size(); ++i)
    if (ValueCheck bad = read_line(value[i], lines[i])) return below("/" + std::to_string(i), bad);
  out = std::move(lines);
  return {};
}

Json write_gpio_lines(const std::vector<GpioLine>& lines) {
  Json array = Json::array();
  for (const GpioLine& line : lines) array.push_back(write_line(line));
  return array;
}

Result<Json> gpio_lines_text_to_json(std::string_view text) {
  Result<std::vector<std::string>> entries = split_list(text, ',');
  if (!entries) return entries.error();
  Json array = Json::array();
  for (const std::string& entry : *entries) {
    Result<Json> line = line_of_text(entry);
    if (!line) return line.error();
    array.push_back(std::move(*line));
  }
  return array;
}

}  // namespace facet::config

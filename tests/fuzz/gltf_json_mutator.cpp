#include "tests/fuzz/gltf_json_mutator.h"

#include <nlohmann/json.hpp>

#include <cstring>
#include <iterator>
#include <limits>

#include "runtime/core/random.h"

namespace facet::fuzz {
namespace {

using Json = nlohmann::json;

// nlohmann's parser recurses once a level: a seed nested deeper than this (the
// hostile corpus has them) is left to the byte mutations, which do not parse.
constexpr int kMaxParseDepth = 64;
// Values visited when choosing what to mutate: the first ones, breadth first.
constexpr std::size_t kMaxValues = 4096;
// An array grows by duplication only below this many elements.
constexpr std::size_t kMaxDuplicatedArray = 1024;

constexpr std::uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kGlbJsonChunk = 0x4E4F534A;  // "JSON"

enum class Mutation { edge_number, drop, retype, duplicate, nest, count };

// Whether the text nests arrays and objects deeper than `limit` (strings skipped).
bool nests_deeper_than(const std::string& text, int limit) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) return true;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return false;
}

// The numbers past which a count, offset, index, stride or size check must hold.
Json edge_number(Random& rng) {
  switch (rng.next_below(12)) {
    case 0: return -1;
    case 1: return 0;
    case 2: return 1;
    case 3: return std::int64_t{1} << 31;
    case 4: return std::int64_t{-1} << 31;
    case 5: return std::uint32_t{0xFFFFFFFFu};
    case 6: return std::int64_t{1} << 53;
    case 7: return std::uint64_t{1} << 63;
    case 8: return std::numeric_limits<std::uint64_t>::max();
    case 9: return 1e308;
    case 10: return -1e308;
    default: return 4.9e-324;  // the smallest subnormal double
  }
}

// A value of another type than `v`; "NaN" and null are how NaN and infinity
// reach a JSON reader at all.
Json other_type(const Json& v, Random& rng) {
  switch (rng.next_below(6)) {
    case 0: return "NaN";
    case 1: return v.is_boolean() ? Json(0) : Json(true);
    case 2: return nullptr;
    case 3: return v.is_array() ? Json::object() : Json::array();
    case 4: return v.is_object() ? Json("") : Json::object();
    default: return v.is_string() ? edge_number(rng) : Json("");
  }
}

// The document's values, breadth first, at most kMaxValues.
std::vector<Json*> values_of(Json& root) {
  std::vector<Json*> values{&root};
  for (std::size_t i = 0; i < values.size() && values.size() < kMaxValues; ++i) {
    if (!values[i]->is_structured()) continue;
    for (Json& child : *values[i]) {
      if (values.size() >= kMaxValues) break;
      values.push_back(&child);
    }
  }
  return values;
}

bool applies(Mutation m, const Json& v) {
  switch (m) {
    case Mutation::edge_number: return v.is_number();
    case Mutation::drop: return v.is_structured() && !v.empty();
    case Mutation::duplicate: return v.is_structured() && !v.empty() && v.size() < kMaxDuplicatedArray;
    default: return true;
  }
}

// The index-th member or element of a non-empty array or object.
Json& child_at(Json& v, std::size_t index) { return *std::next(v.begin(), std::ptrdiff_t(index)); }

void drop_child(Json& v, Random& rng) {
  const std::size_t index = rng.next_below(std::uint32_t(v.size()));
  if (v.is_array()) v.erase(index);
  else v.erase(std::next(v.begin(), std::ptrdiff_t(index)));
}

// An array gets a copy of one of its elements; an object's member takes the
// value of another member (an "indices" that names the positions' accessor).
void duplicate_child(Json& v, Random& rng) {
  Json copy = child_at(v, rng.next_below(std::uint32_t(v.size())));
  if (v.is_array()) v.push_back(std::move(copy));
  else child_at(v, rng.next_below(std::uint32_t(v.size()))) = std::move(copy);
}

void apply(Mutation m, Json& v, Random& rng) {
  switch (m) {
    case Mutation::edge_number: v = edge_number(rng); break;
    case Mutation::drop: drop_child(v, rng); break;
    case Mutation::retype: v = other_type(v, rng); break;
    case Mutation::duplicate: duplicate_child(v, rng); break;
    default: v = rng.next_below(2) ? Json::array({std::move(v)}) : Json::object({{"v", std::move(v)}}); break;
  }
}

// One mutation of a JSON text, or nullopt where it does not parse.
std::optional<std::string> mutate_json(const std::string& text, Random& rng) {
  if (nests_deeper_than(text, kMaxParseDepth)) return std::nullopt;
  Json doc = Json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return std::nullopt;
  const auto m = Mutation(rng.next_below(std::uint32_t(Mutation::count)));
  std::vector<Json*> candidates;
  for (Json* v : values_of(doc))
    if (applies(m, *v)) candidates.push_back(v);
  if (candidates.empty()) return std::nullopt;
  apply(m, *candidates[rng.next_below(std::uint32_t(candidates.size()))], rng);
  return doc.dump(-1, ' ', false, Json::error_handler_t::replace);
}

std::uint32_t read_u32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return std::uint32_t(b[at]) | std::uint32_t(b[at + 1]) << 8 | std::uint32_t(b[at + 2]) << 16 |
         std::uint32_t(b[at + 3]) << 24;
}

void append_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int shift = 0; shift < 32; shift += 8) out.push_back(std::uint8_t(v >> shift));
}

// A GLB with its JSON chunk mutated and its lengths written again, or nullopt
// where the container is not whole enough to find the JSON chunk.
std::optional<std::vector<std::uint8_t>> mutate_glb(const std::vector<std::uint8_t>& file, Random& rng) {
  if (file.size() < 20 || read_u32(file, 16) != kGlbJsonChunk) return std::nullopt;
  const std::uint64_t json_end = 20 + std::uint64_t(read_u32(file, 12));
  if (json_end > file.size()) return std::nullopt;
  std::optional<std::string> json =
      mutate_json(std::string(file.begin() + 20, file.begin() + std::ptrdiff_t(json_end)), rng);
  if (!json) return std::nullopt;
  while (json->size() % 4 != 0) json->push_back(' ');
  std::vector<std::uint8_t> out;
  append_u32(out, kGlbMagic);
  append_u32(out, read_u32(file, 4));  // the version, as it was
  append_u32(out, std::uint32_t(20 + json->size() + (file.size() - json_end)));
  append_u32(out, std::uint32_t(json->size()));
  append_u32(out, kGlbJsonChunk);
  out.insert(out.end(), json->begin(), json->end());
  out.insert(out.end(), file.begin() + std::ptrdiff_t(json_end), file.end());
  return out;
}

}  // namespace

std::optional<std::vector<std::uint8_t>> mutate_gltf(const std::vector<std::uint8_t>& file, std::uint32_t seed) {
  Random rng(seed);
  if (file.size() >= 4 && read_u32(file, 0) == kGlbMagic) return mutate_glb(file, rng);
  std::optional<std::string> json = mutate_json(std::string(file.begin(), file.end()), rng);
  if (!json) return std::nullopt;
  return std::vector<std::uint8_t>(json->begin(), json->end());
}

}  // namespace facet::fuzz

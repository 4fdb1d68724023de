#include "runtime/assets/gltf/gltf_accessors.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "runtime/core/checked_arithmetic.h"

namespace facet::gltf {
namespace {

constexpr std::uint64_t max_accessor_count = 1u << 28;  // beyond any device's memory; keeps sizes in 64 bits

std::uint64_t element_bytes(const tinygltf::Accessor& a) {
  const std::uint64_t size = std::uint64_t(components_of(a.type)) * std::uint64_t(component_bytes(a.componentType));
  // Matrices of 1- and 2-byte components pad each column to 4 bytes (spec "Data Alignment").
  if (a.type == TINYGLTF_TYPE_MAT2 && component_bytes(a.componentType) == 1) return 8;
  if (a.type == TINYGLTF_TYPE_MAT3 && component_bytes(a.componentType) == 1) return 12;
  if (a.type == TINYGLTF_TYPE_MAT3 && component_bytes(a.componentType) == 2) return 24;
  return size;
}

// What the last element needs: a padded matrix's last column has no padding after it.
std::uint64_t last_element_bytes(const tinygltf::Accessor& a) {
  const std::uint64_t bytes = element_bytes(a);
  const std::uint64_t columns = a.type == TINYGLTF_TYPE_MAT2 ? 2 : a.type == TINYGLTF_TYPE_MAT3 ? 3 : 0;
  if (columns == 0 || bytes == std::uint64_t(components_of(a.type)) * std::uint64_t(component_bytes(a.componentType)))
    return bytes;
  const std::uint64_t column = columns * std::uint64_t(component_bytes(a.componentType));
  return bytes - (bytes / columns - column);
}

std::uint64_t stride_of(const tinygltf::Model& m, const tinygltf::Accessor& a) {
  if (a.bufferView < 0) return element_bytes(a);
  const std::uint64_t stride = m.bufferViews[std::size_t(a.bufferView)].byteStride;
  return stride != 0 ? stride : element_bytes(a);
}

// The view's bytes; check_buffer_views has made sure they lie in the buffer.
const std::uint8_t* view_bytes(const tinygltf::Model& m, int view) {
  const tinygltf::BufferView& v = m.bufferViews[std::size_t(view)];
  return m.buffers[std::size_t(v.buffer)].data.data() + v.byteOffset;
}

bool is_matrix(int type) {
  return type == TINYGLTF_TYPE_MAT2 || type == TINYGLTF_TYPE_MAT3 || type == TINYGLTF_TYPE_MAT4;
}

bool is_integer_component(int type) {
  return type == TINYGLTF_COMPONENT_TYPE_BYTE || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
         type == TINYGLTF_COMPONENT_TYPE_SHORT || type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
}

double read_component(const std::uint8_t* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return normalized ? *p / 255.0 : *p;
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return normalized ? v / 4294967295.0 : v;
    }
    default: {  // FLOAT
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

std::uint32_t read_index(const std::uint8_t* p, int type) {
  if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE) return *p;
  if (type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT) {
    std::uint16_t v;
    std::memcpy(&v, p, 2);
    return v;
  }
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

Status check_sparse(const ImportContext& ctx, const tinygltf::Accessor& a, const std::string& at) {
  const tinygltf::Model& m = ctx.model;
  const auto& s = a.sparse;
  if (s.count < 1 || std::uint64_t(s.count) > a.count)
    return ctx.fail(at + "/sparse/count",
                    "sparse count " + std::to_string(s.count) + " is not in 1.." + std::to_string(a.count));
  const int index_type = s.indices.componentType;
  if (index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      index_type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    return ctx.fail(at + "/sparse/indices/componentType", "not an unsigned byte, short or int");
  struct Part {
    int view, offset;
    std::uint64_t bytes, last;
    const char* name;
  };
  const std::uint64_t index_bytes = std::uint64_t(component_bytes(index_type));
  const Part parts[] = {{s.indices.bufferView, s.indices.byteOffset, index_bytes, index_bytes, "indices"},
                        {s.values.bufferView, s.values.byteOffset, element_bytes(a), last_element_bytes(a), "values"}};
  for (const Part& part : parts) {
    const std::string where = at + "/sparse/" + part.name;
    if (!names_one_of(part.view, m.bufferViews.size()))
      return ctx.fail(where + "/bufferView", "buffer view " + std::to_string(part.view) + " does not exist");
    if (part.offset < 0) return ctx.fail(where + "/byteOffset", "negative");
    const tinygltf::BufferView& view = m.bufferViews[std::size_t(part.view)];
    if (view.byteStride != 0)
      return ctx.fail(where + "/bufferView", "buffer view " + std::to_string(part.view) + " of sparse " + part.name +
                                                 " must not have a byteStride");
    if (!elements_fit(std::uint64_t(part.offset), part.bytes, std::uint64_t(s.count), part.last, view.byteLength))
      return ctx.fail(
          where, std::to_string(s.count) + " elements run past the end of buffer view " + std::to_string(part.view));
  }
  // Indices strictly increasing and inside the accessor: the substitution never
  // writes outside the array it fills. Zeros stand in for a buffer the file does
  // not carry; they are in range, and their order means nothing.
  if (ctx.zero_filled[std::size_t(m.bufferViews[std::size_t(s.indices.bufferView)].buffer)]) return {};
  const std::uint8_t* p = view_bytes(m, s.indices.bufferView) + s.indices.byteOffset;
  std::int64_t previous = -1;
  for (int i = 0; i < s.count; ++i) {
    const std::uint32_t index = read_index(p + std::uint64_t(i) * parts[0].bytes, index_type);
    if (index >= a.count)
      return ctx.fail(at + "/sparse/indices",
                      "index " + std::to_string(index) + " is not below count " + std::to_string(a.count));
    if (std::int64_t(index) <= previous) return ctx.fail(at + "/sparse/indices", "indices are not strictly increasing");
    previous = index;
  }
  return {};
}

template <typename Put>
void for_each_component(const tinygltf::Model& m, const tinygltf::Accessor& a, Put&& put);

// Every float is finite, used or not: NaN and infinity have no place in geometry,
// and whatever reads the accessor later (animation, skinning) can rely on it.
Status check_finite(const ImportContext& ctx, const tinygltf::Accessor& a, const std::string& at) {
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) return {};
  bool finite = true;
  for_each_component(ctx.model, a, [&](std::uint64_t, int, const std::uint8_t* p) {
    float v;
    std::memcpy(&v, p, 4);
    finite = finite && std::isfinite(v);
  });
  if (!finite) return ctx.fail(at, "holds a float that is not finite (NaN or infinity)");
  return {};
}

Status check_accessor(const ImportContext& ctx, std::size_t i) {
  const tinygltf::Model& m = ctx.model;
  const tinygltf::Accessor& a = m.accessors[i];
  const std::string at = ptr("accessors", i);
  if (a.type == -1) return {};  // an unknown type (gltf_document.h): unreadable, refused where it is used
  if (component_bytes(a.componentType) == 0)
    return ctx.fail(at + "/componentType", "unknown component type " + std::to_string(a.componentType));
  if (a.count < 1 || a.count > max_accessor_count)
    return ctx.fail(at + "/count",
                    "count " + std::to_string(a.count) + " is not in 1.." + std::to_string(max_accessor_count));
  if (a.normalized && !is_integer_component(a.componentType))
    return ctx.fail(at + "/normalized", "only integer components can be normalized");
  if (a.bufferView >= 0) {
    if (!names_one_of(a.bufferView, m.bufferViews.size()))
      return ctx.fail(at + "/bufferView", "buffer view " + std::to_string(a.bufferView) + " does not exist");
    const tinygltf::BufferView& view = m.bufferViews[std::size_t(a.bufferView)];
    const std::uint64_t bytes = element_bytes(a);
    const std::uint64_t stride = stride_of(m, a);
    if (a.byteOffset % std::uint64_t(component_bytes(a.componentType)) != 0)
      return ctx.fail(at + "/byteOffset", "not a multiple of the component size");
    if (stride < bytes)
      return ctx.fail(at, "buffer view " + std::to_string(a.bufferView) + "'s byteStride " + std::to_string(stride) +
                              " is smaller than an element (" + std::to_string(bytes) + " bytes)");
    if (!elements_fit(a.byteOffset, stride, a.count, last_element_bytes(a), view.byteLength))
      return ctx.fail(at, "byteOffset " + std::to_string(a.byteOffset) + " + " + std::to_string(a.count) +
                              " elements run past the end of buffer view " + std::to_string(a.bufferView) + " (" +
                              std::to_string(view.byteLength) + " bytes)");
  } else if (a.byteOffset != 0) {
    return ctx.fail(at + "/byteOffset", "set without a bufferView");
  }
  if (a.sparse.isSparse)
    if (Status s = check_sparse(ctx, a, at); !s) return s;
  return check_finite(ctx, a, at);
}

// Calls put(element, component, pointer to the component) for every component,
// base data first and then the sparse substitutions, so later values win.
template <typename Put>
void for_each_component(const tinygltf::Model& m, const tinygltf::Accessor& a, Put&& put) {
  const int n = components_of(a.type);
  const int cb = component_bytes(a.componentType);
  if (a.bufferView >= 0) {
    const std::uint8_t* base = view_bytes(m, a.bufferView) + a.byteOffset;
    const std::uint64_t stride = stride_of(m, a);
    for (std::uint64_t e = 0; e < a.count; ++e)
      for (int c = 0; c < n; ++c) put(e, c, base + e * stride + std::uint64_t(c) * std::uint64_t(cb));
  }
  if (!a.sparse.isSparse) return;
  const auto& s = a.sparse;
  const int ib = component_bytes(s.indices.componentType);
  const std::uint8_t* indices = view_bytes(m, s.indices.bufferView) + s.indices.byteOffset;
  const std::uint8_t* values = view_bytes(m, s.values.bufferView) + s.values.byteOffset;
  const std::uint64_t value_bytes = element_bytes(a);
  for (int i = 0; i < s.count; ++i) {
    const std::uint32_t e = read_index(indices + std::uint64_t(i) * std::uint64_t(ib), s.indices.componentType);
    for (int c = 0; c < n; ++c)
      put(e, c, values + std::uint64_t(i) * value_bytes + std::uint64_t(c) * std::uint64_t(cb));
  }
}

std::string type_name(int components) {
  switch (components) {
    case 1: return "SCALAR";
    case 2: return "VEC2";
    case 3: return "VEC3";
    case 4: return "VEC4";
    case 16: return "MAT4";
    default: return std::to_string(components) + " components";
  }
}

}  // namespace

int components_of(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

int component_bytes(int component_type) {
  switch (component_type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

Status check_buffer_views(const ImportContext& ctx) {
  const tinygltf::Model& m = ctx.model;
  for (std::size_t i = 0; i < m.bufferViews.size(); ++i) {
    const tinygltf::BufferView& v = m.bufferViews[i];
    const std::string at = ptr("bufferViews", i);
    if (!names_one_of(v.buffer, m.buffers.size()))
      return ctx.fail(at + "/buffer", "buffer " + std::to_string(v.buffer) + " does not exist");
    if (v.byteLength < 1) return ctx.fail(at + "/byteLength", "must be at least 1");
    const std::uint64_t size = m.buffers[std::size_t(v.buffer)].data.size();
    if (!range_fits(v.byteOffset, v.byteLength, size))
      return ctx.fail(at + "/byteLength", "byteOffset " + std::to_string(v.byteOffset) + " + byteLength " +
                                              std::to_string(v.byteLength) + " is past the end of buffer " +
                                              std::to_string(v.buffer) + " (" + std::to_string(size) + " bytes)");
    if (v.byteStride != 0 && v.target == TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER)
      return ctx.fail(at + "/byteStride", "indices must be tightly packed: no byteStride on an index buffer view");
    if (v.byteStride != 0 && (v.byteStride < 4 || v.byteStride > 252 || v.byteStride % 4 != 0))
      return ctx.fail(at + "/byteStride",
                      "byteStride " + std::to_string(v.byteStride) + " is not a multiple of 4 in 4..252");
  }
  return {};
}

Status check_accessors(const ImportContext& ctx) {
  for (std::size_t i = 0; i < ctx.model.accessors.size(); ++i)
    if (Status s = check_accessor(ctx, i); !s) return s;
  return {};
}

Result<std::vector<float>> read_floats(const ImportContext& ctx, int accessor, const std::string& pointer,
                                       int components, const std::vector<int>& allowed_component_types) {
  if (!names_one_of(accessor, ctx.model.accessors.size()))
    return ctx.fail(pointer, "accessor " + std::to_string(accessor) + " does not exist");
  const tinygltf::Accessor& a = ctx.model.accessors[std::size_t(accessor)];
  // MAT4 is never padded (spec "Data Alignment"), so it reads as 16 components.
  if (components_of(a.type) != components || (is_matrix(a.type) && a.type != TINYGLTF_TYPE_MAT4))
    return ctx.fail(pointer, "accessor " + std::to_string(accessor) + " is not " + type_name(components));
  bool allowed = false;
  for (int type : allowed_component_types) allowed = allowed || type == a.componentType;
  if (!allowed)
    return ctx.fail(pointer, "accessor " + std::to_string(accessor) + " has a component type not allowed here");
  if (Status s = ctx.charge(a.count * std::uint64_t(components) * sizeof(float), pointer); !s) return s.error();
  std::vector<float> out(a.count * std::size_t(components), 0.0f);
  bool finite = true;
  for_each_component(ctx.model, a, [&](std::uint64_t e, int c, const std::uint8_t* p) {
    const float v = static_cast<float>(read_component(p, a.componentType, a.normalized));
    finite = finite && std::isfinite(v);
    out[std::size_t(e) * std::size_t(components) + std::size_t(c)] = v;
  });
  if (!finite) return ctx.fail(pointer, "accessor " + std::to_string(accessor) + " holds a value that is not finite");
  return out;
}

bool carries_data(const ImportContext& ctx, int accessor) {
  const tinygltf::Accessor& a = ctx.model.accessors[std::size_t(accessor)];
  if (a.sparse.isSparse) return true;
  return a.bufferView >= 0 && !ctx.zero_filled[std::size_t(ctx.model.bufferViews[std::size_t(a.bufferView)].buffer)];
}

Result<std::vector<std::uint32_t>> read_unsigned(const ImportContext& ctx, int accessor, const std::string& pointer,
                                                 int components) {
  if (!names_one_of(accessor, ctx.model.accessors.size()))
    return ctx.fail(pointer, "accessor " + std::to_string(accessor) + " does not exist");
  const tinygltf::Accessor& a = ctx.model.accessors[std::size_t(accessor)];
  if (components_of(a.type) != components || is_matrix(a.type))
    return ctx.fail(pointer, "accessor " + std::to_string(accessor) + " is not " + type_name(components));
  if (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    return ctx.fail(pointer, "accessor " + std::to_string(accessor) + " is not unsigned byte, short or int");
  if (a.normalized) return ctx.fail(pointer, "accessor " + std::to_string(accessor) + " is normalized");
  if (Status s = ctx.charge(a.count * std::uint64_t(components) * 4, pointer); !s) return s.error();
  std::vector<std::uint32_t> out(a.count * std::size_t(components), 0);
  for_each_component(ctx.model, a, [&](std::uint64_t e, int c, const std::uint8_t* p) {
    out[std::size_t(e) * std::size_t(components) + std::size_t(c)] = read_index(p, a.componentType);
  });
  return out;
}

}  // namespace facet::gltf

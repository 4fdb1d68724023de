// Meshes and their primitives (glTF 2.0 "Meshes"): attributes read through the
// checked accessors, index values checked against the vertex count, strips, fans
// and loops expanded into the three list topologies the backends draw, flat
// normals where a lit triangle mesh has none (the spec's MUST), the material's
// texture transform baked into the texcoords, 16-bit indices where they fit;
// skinning attributes and morph targets through gltf_deformation.h.
#include <glm/geometric.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "runtime/assets/gltf/gltf_accessors.h"
#include "runtime/assets/gltf/gltf_deformation.h"
#include "runtime/assets/gltf/gltf_import.h"
#include "runtime/core/checked_arithmetic.h"
#include "runtime/scene/index_narrowing.h"

namespace facet::gltf {
namespace {

// Every attribute and morph target names an accessor with the vertex count.
Status check_attributes(const ImportContext& ctx, const tinygltf::Primitive& p, const std::string& at,
                        std::uint64_t vertices) {
  auto check = [&](const std::map<std::string, int>& attributes, const std::string& where) -> Status {
    for (const auto& [name, index] : attributes) {
      if (!names_one_of(index, ctx.model.accessors.size()))
        return ctx.fail(where + "/" + name, "accessor " + std::to_string(index) + " does not exist");
      const std::uint64_t count = ctx.model.accessors[std::size_t(index)].count;
      if (count != vertices)
        return ctx.fail(where + "/" + name, "accessor " + std::to_string(index) + " has " + std::to_string(count) +
                                                " elements, POSITION has " + std::to_string(vertices));
    }
    return {};
  };
  if (Status s = check(p.attributes, at + "/attributes"); !s) return s;
  for (std::size_t t = 0; t < p.targets.size(); ++t)
    if (Status s = check(p.targets[t], at + "/targets/" + std::to_string(t)); !s) return s;
  return {};
}

// How many indices as_list makes of `n` in `mode`, worked out before anything
// is allocated (n is at most 2^28, so nothing here wraps).
std::uint64_t list_size(int mode, std::uint64_t n) {
  switch (mode) {
    case TINYGLTF_MODE_POINTS: return n;
    case TINYGLTF_MODE_LINE: return n - n % 2;
    case TINYGLTF_MODE_LINE_STRIP: return n < 2 ? 0 : 2 * (n - 1);
    case TINYGLTF_MODE_LINE_LOOP: return n < 2 ? 0 : 2 * (n - 1) + (n > 2 ? 2 : 0);
    case TINYGLTF_MODE_TRIANGLE_STRIP:
    case TINYGLTF_MODE_TRIANGLE_FAN: return n < 3 ? 0 : 3 * (n - 2);
    default: return n - n % 3;
  }
}

const char* expansion_name(int mode) {
  switch (mode) {
    case TINYGLTF_MODE_LINE_STRIP: return "a line strip";
    case TINYGLTF_MODE_LINE_LOOP: return "a line loop";
    case TINYGLTF_MODE_TRIANGLE_STRIP: return "a triangle strip";
    case TINYGLTF_MODE_TRIANGLE_FAN: return "a triangle fan";
    default: return "the list";
  }
}

// Bytes one vertex of `mesh` takes once make_flat has given it its own copy of
// every attribute and a face normal.
std::uint64_t flat_vertex_bytes(const MeshData& mesh, std::uint64_t vertices) {
  std::uint64_t floats = mesh.positions.size() + mesh.colors.size() + mesh.texcoords.size() + mesh.weights.size();
  for (const MorphTargetData& t : mesh.morph_targets) floats += t.positions.size() + t.normals.size();
  const std::uint64_t bytes = floats * sizeof(float) + mesh.joints.size() * sizeof(std::uint16_t);
  return (bytes + vertices - 1) / vertices + 3 * sizeof(float);
}

// What the primitive's final arrays take beyond what is read already, charged
// before they are built: a strip or fan of a few hundred bytes of indices can
// expand to a list, and flat shading to vertices, many times its size.
Status charge_expansion(const ImportContext& ctx, const MeshData& mesh, int mode, std::uint64_t given,
                        std::uint64_t vertices, bool flat, const std::string& at) {
  const std::uint64_t listed = list_size(mode, given);
  ByteTally bytes;
  bytes.add(listed, sizeof(std::uint32_t));  // as_list's output
  std::string what = std::to_string(listed) + " indices after expanding " + expansion_name(mode);
  if (flat) {
    bytes.add(listed, flat_vertex_bytes(mesh, vertices));
    what += ", as many flat-shaded vertices";
  } else {
    bytes.add(listed, sizeof(std::uint32_t) + sizeof(std::uint16_t));  // indices32, then narrowed to 16 bits
  }
  return ctx.charge(bytes.total(), at, what);
}

// The index list the mode describes, as a triangle, line or point list (spec
// "Meshes": strips alternate their winding so that every triangle keeps the
// first one's; a loop closes back to its first vertex).
std::vector<std::uint32_t> as_list(int mode, const std::vector<std::uint32_t>& v, PrimitiveTopology& topology) {
  std::vector<std::uint32_t> out;
  const std::size_t n = v.size();
  switch (mode) {
    case TINYGLTF_MODE_POINTS: topology = PrimitiveTopology::points; return v;
    case TINYGLTF_MODE_LINE:
      topology = PrimitiveTopology::lines;
      out.assign(v.begin(), v.begin() + std::ptrdiff_t(n - n % 2));
      return out;
    case TINYGLTF_MODE_LINE_STRIP:
    case TINYGLTF_MODE_LINE_LOOP:
      topology = PrimitiveTopology::lines;
      for (std::size_t i = 0; i + 1 < n; ++i) out.insert(out.end(), {v[i], v[i + 1]});
      if (mode == TINYGLTF_MODE_LINE_LOOP && n > 2) out.insert(out.end(), {v[n - 1], v[0]});
      return out;
    case TINYGLTF_MODE_TRIANGLE_STRIP:
      topology = PrimitiveTopology::triangles;
      for (std::size_t i = 0; i + 2 < n; ++i) out.insert(out.end(), {v[i], v[i + 1 + i % 2], v[i + 2 - i % 2]});
      return out;
    case TINYGLTF_MODE_TRIANGLE_FAN:
      topology = PrimitiveTopology::triangles;
      for (std::size_t i = 1; i + 1 < n; ++i) out.insert(out.end(), {v[i], v[i + 1], v[0]});
      return out;
    default:
      topology = PrimitiveTopology::triangles;
      out.assign(v.begin(), v.begin() + std::ptrdiff_t(n - n % 3));
      return out;
  }
}

// Each triangle gets three vertices of its own, with the face normal: the only
// way to shade flat with per-vertex normals when vertices are shared. Every
// per-vertex array goes along, skinning and morph displacements included.
void make_flat(MeshData& mesh, const std::vector<std::uint32_t>& list) {
  MeshData flat;
  flat.topology = mesh.topology;
  auto copy = [&](const auto& from, auto& to, std::size_t n) {
    if (from.empty()) return;
    to.reserve(list.size() * n);
    for (std::uint32_t i : list)
      to.insert(to.end(), from.begin() + std::ptrdiff_t(i * n), from.begin() + std::ptrdiff_t(i * n + n));
  };
  copy(mesh.positions, flat.positions, 3);
  copy(mesh.colors, flat.colors, 4);
  copy(mesh.texcoords, flat.texcoords, 2);
  copy(mesh.joints, flat.joints, 4);
  copy(mesh.weights, flat.weights, 4);
  flat.joint_count = mesh.joint_count;
  for (const MorphTargetData& target : mesh.morph_targets) {
    MorphTargetData& to = flat.morph_targets.emplace_back();
    copy(target.positions, to.positions, 3);
    copy(target.normals, to.normals, 3);
  }
  flat.normals.reserve(flat.positions.size());
  for (std::size_t t = 0; t + 2 < list.size(); t += 3) {
    const float* p = &flat.positions[3 * t];
    const glm::vec3 a(p[0], p[1], p[2]), b(p[3], p[4], p[5]), c(p[6], p[7], p[8]);
    glm::vec3 n = glm::cross(b - a, c - a);
    const float length = glm::length(n);
    n = length > 0.0f ? n / length : glm::vec3(0, 0, 1);  // a degenerate triangle covers no pixel anyway
    for (int k = 0; k < 3; ++k) flat.normals.insert(flat.normals.end(), {n.x, n.y, n.z});
  }
  mesh = std::move(flat);
}

bool is_sequence(const std::vector<std::uint32_t>& list, std::uint32_t vertices) {
  if (list.size() != vertices) return false;
  for (std::uint32_t i = 0; i < vertices; ++i)
    if (list[i] != i) return false;
  return true;
}

void apply_uv(std::vector<float>& uv, const glm::mat3& m) {
  if (m == glm::mat3(1.0f)) return;
  for (std::size_t i = 0; i + 1 < uv.size(); i += 2) {
    const glm::vec3 t = m * glm::vec3(uv[i], uv[i + 1], 1.0f);
    uv[i] = t.x;
    uv[i + 1] = t.y;
  }
}

Status read_vertex_attributes(const ImportContext& ctx, const tinygltf::Primitive& p, const std::string& at,
                              const UvMapping& uv, MeshData& mesh) {
  auto attribute = [&](const char* name) {
    const auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
  };
  const std::string attrs = at + "/attributes/";
  Result<std::vector<float>> positions =
      read_floats(ctx, attribute("POSITION"), attrs + "POSITION", 3, {FLOAT, BYTE, UBYTE, SHORT, USHORT});
  if (!positions) return positions.error();
  mesh.positions = std::move(*positions);
  if (const int normal = attribute("NORMAL"); normal >= 0) {
    Result<std::vector<float>> normals = read_floats(ctx, normal, attrs + "NORMAL", 3, {FLOAT, BYTE, SHORT});
    if (!normals) return normals.error();
    mesh.normals = std::move(*normals);
  }
  if (const int color = attribute("COLOR_0"); color >= 0) {
    const int n = components_of(ctx.model.accessors[std::size_t(color)].type) == 3 ? 3 : 4;
    Result<std::vector<float>> colors = read_floats(ctx, color, attrs + "COLOR_0", n, {FLOAT, UBYTE, USHORT});
    if (!colors) return colors.error();
    if (n == 4) {
      mesh.colors = std::move(*colors);
    } else {
      mesh.colors.reserve(colors->size() / 3 * 4);
      for (std::size_t i = 0; i + 2 < colors->size(); i += 3)
        mesh.colors.insert(mesh.colors.end(), {(*colors)[i], (*colors)[i + 1], (*colors)[i + 2], 1.0f});
    }
  }
  const std::string texcoord = "TEXCOORD_" + std::to_string(uv.set);
  if (const int t = attribute(texcoord.c_str()); t >= 0) {
    Result<std::vector<float>> texcoords =
        read_floats(ctx, t, attrs + texcoord, 2, {FLOAT, BYTE, UBYTE, SHORT, USHORT});
    if (!texcoords) return texcoords.error();
    mesh.texcoords = std::move(*texcoords);
    apply_uv(mesh.texcoords, uv.transform);
  }
  return {};
}

Result<std::vector<std::uint32_t>> read_index_list(const ImportContext& ctx, const tinygltf::Primitive& p,
                                                   const std::string& at, std::uint32_t vertices) {
  if (p.indices == -1) {
    if (Status s = ctx.charge(std::uint64_t(vertices) * sizeof(std::uint32_t), at, "the implied indices"); !s)
      return s.error();
    std::vector<std::uint32_t> list(vertices);
    for (std::uint32_t i = 0; i < vertices; ++i) list[i] = i;
    return list;
  }
  Result<std::vector<std::uint32_t>> list = read_unsigned(ctx, p.indices, at + "/indices");
  if (!list) return list;
  const int type = ctx.model.accessors[std::size_t(p.indices)].componentType;
  const std::uint32_t restart = type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE    ? 0xFFu
                                : type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ? 0xFFFFu
                                                                                 : 0xFFFFFFFFu;
  for (std::size_t i = 0; i < list->size(); ++i) {
    if ((*list)[i] >= vertices)
      return ctx.fail(at + "/indices", "index " + std::to_string((*list)[i]) + " at " + std::to_string(i) +
                                           " is not below the vertex count " + std::to_string(vertices));
    // glTF forbids the primitive restart value, which GLES would treat as a break.
    if ((*list)[i] == restart)
      return ctx.fail(at + "/indices", "index " + std::to_string(restart) + " at " + std::to_string(i) +
                                           " is the primitive restart value, which glTF forbids");
  }
  return list;
}

// false in `drawn` when the primitive has nothing to draw (warned).
Result<ScenePrimitive> primitive(ImportContext& ctx, const tinygltf::Primitive& p, const std::string& at, bool& drawn) {
  drawn = false;
  ScenePrimitive out;
  const int mode = p.mode == -1 ? TINYGLTF_MODE_TRIANGLES : p.mode;
  if (mode < TINYGLTF_MODE_POINTS || mode > TINYGLTF_MODE_TRIANGLE_FAN)
    return ctx.fail(at + "/mode", "unknown mode " + std::to_string(mode));
  if (p.material != -1 && !names_one_of(p.material, ctx.model.materials.size()))
    return ctx.fail(at + "/material", "material " + std::to_string(p.material) + " does not exist");
  out.material = p.material >= 0 ? std::uint32_t(p.material) : scene_no_index;
  const auto position = p.attributes.find("POSITION");
  if (position == p.attributes.end()) {
    for (const auto& [name, index] : p.attributes)
      if (!names_one_of(index, ctx.model.accessors.size()))
        return ctx.fail(at + "/attributes/" + name, "accessor " + std::to_string(index) + " does not exist");
    ctx.warn(at, "no POSITION: not drawn");
    return out;
  }
  if (!names_one_of(position->second, ctx.model.accessors.size()))
    return ctx.fail(at + "/attributes/POSITION", "accessor " + std::to_string(position->second) + " does not exist");
  const std::uint64_t vertices = ctx.model.accessors[std::size_t(position->second)].count;
  if (Status s = check_attributes(ctx, p, at, vertices); !s) return s.error();
  if (p.indices != -1 && !names_one_of(p.indices, ctx.model.accessors.size()))
    return ctx.fail(at + "/indices", "accessor " + std::to_string(p.indices) + " does not exist");

  const UvMapping uv = out.material != scene_no_index ? ctx.material_uv[out.material] : UvMapping{};
  MeshData& mesh = out.data;
  if (Status s = read_vertex_attributes(ctx, p, at, uv, mesh); !s) return s.error();
  if (Status s = read_skin_attributes(ctx, p, at, std::uint32_t(vertices), mesh); !s) return s.error();
  if (Status s = read_morph_targets(ctx, p, at, mesh); !s) return s.error();
  const bool textured =
      out.material != scene_no_index && ctx.out.scene.materials[out.material].base_color_texture != scene_no_index;
  if (textured && mesh.texcoords.empty()) {
    ctx.warn(at, "its material's base colour texture reads TEXCOORD_" + std::to_string(uv.set) +
                     ", which the primitive lacks: drawn untextured");
  }
  Result<std::vector<std::uint32_t>> given = read_index_list(ctx, p, at, std::uint32_t(vertices));
  if (!given) return given.error();
  const bool lit = out.material == scene_no_index || !ctx.out.scene.materials[out.material].unlit;
  const bool triangles = mode >= TINYGLTF_MODE_TRIANGLES;
  const bool flat = triangles && mesh.normals.empty() && lit;
  if (Status s = charge_expansion(ctx, mesh, mode, given->size(), vertices, flat, at); !s) return s.error();
  const std::vector<std::uint32_t> list = as_list(mode, *given, mesh.topology);
  if (list.empty()) {
    ctx.warn(at, "too few indices to make one " +
                     std::string(mesh.topology == PrimitiveTopology::lines ? "line" : "triangle") + ": not drawn");
    return out;
  }
  if (flat) {
    make_flat(mesh, list);
  } else if (!is_sequence(list, std::uint32_t(vertices))) {
    mesh.indices32 = list;
    narrow_indices(mesh);
  }
  out.bounds = aabb_of_points(mesh.positions.data(), mesh.vertex_count());
  drawn = true;
  return out;
}

}  // namespace

Status import_meshes(ImportContext& ctx) {
  for (std::size_t m = 0; m < ctx.model.meshes.size(); ++m) {
    const tinygltf::Mesh& mesh = ctx.model.meshes[m];
    SceneMesh out;
    out.name = mesh.name;
    Result<std::vector<float>> weights = read_mesh_weights(ctx, mesh, m);
    if (!weights) return weights.error();
    out.weights = std::move(*weights);
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      bool drawn = false;
      Result<ScenePrimitive> prim =
          primitive(ctx, mesh.primitives[p], ptr("meshes", m) + "/primitives/" + std::to_string(p), drawn);
      if (!prim) return prim.error();
      if (drawn) out.primitives.push_back(std::move(*prim));
    }
    ctx.out.scene.meshes.push_back(std::move(out));
  }
  return {};
}

}  // namespace facet::gltf

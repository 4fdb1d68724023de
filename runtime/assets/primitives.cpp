#include "runtime/assets/primitives.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <glm/geometric.hpp>
#include <map>
#include <utility>

#include "runtime/core/check.h"
#include "runtime/core/random.h"
#include "runtime/math/trig.h"

namespace facet {
namespace {

constexpr float pi = 3.14159265358979323846f;
constexpr std::uint32_t max_u16_vertices = 65536;

void push(std::vector<float>& v, glm::vec3 p) { v.insert(v.end(), {p.x, p.y, p.z}); }

// Fills indices16 when every vertex is reachable with 16 bits, else indices32.
void set_indices(MeshData& mesh, const std::vector<std::uint32_t>& indices) {
  if (mesh.vertex_count() <= max_u16_vertices) mesh.indices16.assign(indices.begin(), indices.end());
  else mesh.indices32 = indices;
}

// Vertices of sphere meshes: normal = position / radius.
void add_sphere_vertex(MeshData& mesh, glm::vec3 unit, float radius) {
  push(mesh.positions, unit * radius);
  push(mesh.normals, unit);
}

}  // namespace

MeshData cube(float half_extent) {
  // Each face: outward normal n and two in-plane axes u, v with u x v = n, so the
  // corners (-u-v, +u-v, +u+v, -u+v) run counter-clockwise seen from outside.
  struct Face {
    glm::vec3 n, u, v;
  };
  constexpr std::array<Face, 6> faces = {{
      {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
      {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
      {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
      {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
      {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
      {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
  }};
  constexpr std::array<std::array<float, 2>, 4> corners = {{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}};

  MeshData mesh;
  for (const Face& face : faces) {
    const auto base = static_cast<std::uint16_t>(mesh.vertex_count());
    for (const auto& [cu, cv] : corners) {
      push(mesh.positions, (face.n + cu * face.u + cv * face.v) * half_extent);
      push(mesh.normals, face.n);
      // uv (0,0) is the first texel row: the face's top-left corner.
      mesh.texcoords.insert(mesh.texcoords.end(), {(cu + 1) * 0.5f, (1 - cv) * 0.5f});
    }
    const std::uint16_t quad[6] = {base, std::uint16_t(base + 1), std::uint16_t(base + 2),
                                   base, std::uint16_t(base + 2), std::uint16_t(base + 3)};
    mesh.indices16.insert(mesh.indices16.end(), std::begin(quad), std::end(quad));
  }
  return mesh;
}

MeshData icosphere(std::uint32_t level, float radius) {
  FACET_CHECK(level <= 7, "icosphere: level above 7");
  // The icosahedron: the 12 corners of three golden rectangles in the planes
  // x = 0, y = 0, z = 0, and its 20 faces, counter-clockwise seen from outside.
  const float g = (1.0f + std::sqrt(5.0f)) * 0.5f;
  const glm::vec3 corners[12] = {{-1, g, 0},  {1, g, 0},  {-1, -g, 0}, {1, -g, 0}, {0, -1, g},  {0, 1, g},
                                 {0, -1, -g}, {0, 1, -g}, {g, 0, -1},  {g, 0, 1},  {-g, 0, -1}, {-g, 0, 1}};
  std::vector<std::uint32_t> triangles = {
      0, 11, 5, 0, 5,  1,  0,  1,  7,  0,  7, 10, 0, 10, 11,  // around corner 0
      1, 5,  9, 5, 11, 4,  11, 10, 2,  10, 7, 6,  7, 1,  8,   // the band below them
      3, 9,  4, 3, 4,  2,  3,  2,  6,  3,  6, 8,  3, 8,  9,   // around corner 3
      4, 9,  5, 2, 4,  11, 6,  2,  10, 8,  6, 7,  9, 8,  1,   // the band above them
  };
  std::vector<glm::vec3> units;
  for (const glm::vec3& c : corners) units.push_back(glm::normalize(c));

  for (std::uint32_t l = 0; l < level; ++l) {
    // One vertex per edge, shared by the two triangles on either side of it.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto next = static_cast<std::uint32_t>(units.size());
      auto [it, inserted] = midpoints.try_emplace({std::min(a, b), std::max(a, b)}, next);
      if (inserted) units.push_back(glm::normalize(units[a] + units[b]));
      return it->second;
    };
    std::vector<std::uint32_t> finer;
    finer.reserve(triangles.size() * 4);
    for (std::size_t t = 0; t < triangles.size(); t += 3) {
      const std::uint32_t a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      finer.insert(finer.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
    }
    triangles = std::move(finer);
  }

  MeshData mesh;
  for (const glm::vec3& u : units) add_sphere_vertex(mesh, u, radius);
  set_indices(mesh, triangles);
  return mesh;
}

MeshData uv_sphere(std::uint32_t bands, std::uint32_t slices, float radius) {
  FACET_CHECK(bands >= 2 && slices >= 3, "uv_sphere: fewer than 2 bands or 3 slices");
  MeshData mesh;
  for (std::uint32_t i = 0; i <= bands; ++i) {
    const float theta = pi * static_cast<float>(i) / static_cast<float>(bands);
    const float sin_theta = math::sin(theta), cos_theta = math::cos(theta);
    for (std::uint32_t j = 0; j <= slices; ++j) {
      const float phi = 2.0f * pi * static_cast<float>(j) / static_cast<float>(slices);
      add_sphere_vertex(mesh, {sin_theta * math::cos(phi), cos_theta, -sin_theta * math::sin(phi)}, radius);
      mesh.texcoords.insert(mesh.texcoords.end(), {static_cast<float>(j) / static_cast<float>(slices),
                                                   static_cast<float>(i) / static_cast<float>(bands)});
    }
  }
  // Quad (i, j) has corners a = (i, j), a + 1 = (i, j + 1) and, one band down,
  // b = (i + 1, j), b + 1. Its triangle (a, b, b + 1) collapses at the south pole
  // and (a, b + 1, a + 1) at the north pole, so those are not emitted.
  std::vector<std::uint32_t> indices;
  indices.reserve(6 * std::size_t{slices} * (bands - 1));
  for (std::uint32_t i = 0; i < bands; ++i) {
    for (std::uint32_t j = 0; j < slices; ++j) {
      const std::uint32_t a = i * (slices + 1) + j, b = a + slices + 1;
      if (i != bands - 1) indices.insert(indices.end(), {a, b, b + 1});
      if (i != 0) indices.insert(indices.end(), {a, b + 1, a + 1});
    }
  }
  set_indices(mesh, indices);
  return mesh;
}

MeshData random_triangles(std::uint32_t count, std::uint64_t seed, const RandomTrianglesDesc& desc) {
  Random random(seed);
  auto uniform = [&random](float lo, float hi) { return lo + (hi - lo) * random.next_float01(); };
  MeshData mesh;
  mesh.positions.reserve(9 * std::size_t{count});
  mesh.normals.reserve(9 * std::size_t{count});
  mesh.colors.reserve(12 * std::size_t{count});
  for (std::uint32_t t = 0; t < count; ++t) {
    const glm::vec3 center = {uniform(desc.center_min.x, desc.center_max.x),
                              uniform(desc.center_min.y, desc.center_max.y),
                              uniform(desc.center_min.z, desc.center_max.z)};
    glm::vec3 v[3];
    for (glm::vec3& p : v) {
      const float r = desc.max_offset;
      p = center + glm::vec3{uniform(-r, r), uniform(-r, r), uniform(-r, r)};  // braces: drawn in order
    }
    if (glm::cross(v[1] - v[0], v[2] - v[0]).z < 0) std::swap(v[1], v[2]);  // counter-clockwise seen from +Z
    const glm::vec3 cross = glm::cross(v[1] - v[0], v[2] - v[0]);
    const float length = glm::length(cross);
    const glm::vec3 normal = length > 0 ? cross / length : glm::vec3(0, 0, 1);
    for (const glm::vec3& p : v) {
      push(mesh.positions, p);
      push(mesh.normals, normal);
      mesh.colors.insert(mesh.colors.end(), {random.next_float01(), random.next_float01(), random.next_float01(), 1});
    }
  }
  return mesh;
}

}  // namespace facet

// Procedural meshes: counts, index ranges, outward counter-clockwise winding,
// closed surfaces, the SPHERE10K layout against the benchmark's glTF, and seeded
// determinism of random triangles.
#include "runtime/assets/primitives.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <utility>

#include "runtime/backend/validate.h"

namespace facet {
namespace {

glm::vec3 vec3_at(const std::vector<float>& v, std::uint32_t i) { return {v[3 * i], v[3 * i + 1], v[3 * i + 2]}; }

struct Triangle {
  glm::vec3 a, b, c;
  glm::vec3 cross() const { return glm::cross(b - a, c - a); }
  glm::vec3 centroid() const { return (a + b + c) / 3.0f; }
};

Triangle triangle(const MeshData& mesh, std::uint32_t t) {
  return {vec3_at(mesh.positions, mesh.index(3 * t)), vec3_at(mesh.positions, mesh.index(3 * t + 1)),
          vec3_at(mesh.positions, mesh.index(3 * t + 2))};
}

// Every triangle of a mesh around the origin faces away from it: counter-clockwise
// seen from outside, and its face normal agrees with its vertex normals.
void expect_outward_ccw(const MeshData& mesh) {
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) {
    const Triangle tri = triangle(mesh, t);
    const glm::vec3 face = tri.cross();
    EXPECT_GT(glm::dot(face, tri.centroid()), 0.0f) << "triangle " << t;
    for (std::uint32_t k = 0; k < 3; ++k)
      EXPECT_GT(glm::dot(face, vec3_at(mesh.normals, mesh.index(3 * t + k))), 0.0f) << "triangle " << t;
  }
}

// Each undirected edge is used by exactly two triangles, once in each direction:
// the surface is closed and consistently wound.
void expect_closed(const MeshData& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t)
    for (std::uint32_t k = 0; k < 3; ++k) ++directed[{mesh.index(3 * t + k), mesh.index(3 * t + (k + 1) % 3)}];
  for (const auto& [edge, uses] : directed) {
    EXPECT_EQ(uses, 1) << "edge " << edge.first << "-" << edge.second;
    EXPECT_EQ(directed.count({edge.second, edge.first}), 1u) << "edge " << edge.first << "-" << edge.second;
  }
}

void expect_valid_desc(const MeshData& mesh) {
  const MeshDesc desc = mesh.desc("test");
  EXPECT_TRUE(validate_mesh_desc(desc).ok()) << validate_mesh_desc(desc).message();
  EXPECT_EQ(desc.vertex_count, mesh.vertex_count());
}

TEST(Cube, Has24VerticesAnd12Triangles) {
  const MeshData mesh = cube(0.5f);
  EXPECT_EQ(mesh.vertex_count(), 24u);
  EXPECT_EQ(mesh.indices16.size(), 36u);
  EXPECT_TRUE(mesh.indices32.empty());
  EXPECT_EQ(mesh.normals.size(), 72u);
  EXPECT_EQ(mesh.texcoords.size(), 48u);
  EXPECT_TRUE(mesh.colors.empty());
  expect_valid_desc(mesh);
}

TEST(Cube, FacesAreOutwardCounterClockwise) {
  const MeshData mesh = cube(2.0f);
  expect_outward_ccw(mesh);
  // Every triangle is half of a 4 x 4 face.
  for (std::uint32_t t = 0; t < 12; ++t) EXPECT_FLOAT_EQ(glm::length(triangle(mesh, t).cross()), 16.0f);
}

TEST(Cube, FaceOrderNormalsAndCorners) {
  const MeshData mesh = cube(0.5f);
  const glm::vec3 expected[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (std::uint32_t face = 0; face < 6; ++face) {
    for (std::uint32_t v = 4 * face; v < 4 * face + 4; ++v) {
      EXPECT_EQ(vec3_at(mesh.normals, v), expected[face]);
      const glm::vec3 p = vec3_at(mesh.positions, v);
      EXPECT_EQ(glm::dot(p, expected[face]), 0.5f);                    // on its face plane
      EXPECT_EQ(std::abs(p.x) + std::abs(p.y) + std::abs(p.z), 1.5f);  // a corner
    }
    for (std::uint32_t k = 6 * face; k < 6 * face + 6; ++k) EXPECT_EQ(mesh.index(k) / 4, face);
  }
}

TEST(Cube, EachFaceMapsTheWholeUvSquare) {
  const MeshData mesh = cube();
  for (std::uint32_t face = 0; face < 6; ++face) {
    float sum_u = 0, sum_v = 0;
    for (std::uint32_t v = 4 * face; v < 4 * face + 4; ++v) {
      const float u = mesh.texcoords[2 * v], w = mesh.texcoords[2 * v + 1];
      EXPECT_TRUE(u == 0 || u == 1);
      EXPECT_TRUE(w == 0 || w == 1);
      sum_u += u, sum_v += w;
    }
    EXPECT_EQ(sum_u, 2.0f);
    EXPECT_EQ(sum_v, 2.0f);
  }
}

TEST(Icosphere, CountsPerLevel) {
  const std::uint32_t vertices[] = {12, 42, 162, 642};
  const std::uint32_t triangles[] = {20, 80, 320, 1280};
  for (std::uint32_t level = 0; level < 4; ++level) {
    const MeshData mesh = icosphere(level);
    EXPECT_EQ(mesh.vertex_count(), vertices[level]) << "level " << level;
    EXPECT_EQ(mesh.triangle_count(), triangles[level]) << "level " << level;
    EXPECT_EQ(mesh.indices16.size(), 3 * triangles[level]);
    expect_valid_desc(mesh);
  }
}

TEST(Icosphere, Level2IsOutwardClosedAndOnTheSphere) {
  const MeshData mesh = icosphere(2, 3.0f);
  expect_outward_ccw(mesh);
  expect_closed(mesh);
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    EXPECT_NEAR(glm::length(vec3_at(mesh.positions, v)), 3.0f, 1e-5f);
    EXPECT_NEAR(glm::length(vec3_at(mesh.normals, v)), 1.0f, 1e-6f);
    EXPECT_EQ(vec3_at(mesh.normals, v) * 3.0f, vec3_at(mesh.positions, v));
  }
}

TEST(Icosphere, Level7Uses32BitIndices) {
  const MeshData mesh = icosphere(7);
  EXPECT_EQ(mesh.vertex_count(), 163842u);
  EXPECT_TRUE(mesh.indices16.empty());
  EXPECT_EQ(mesh.indices32.size(), 3u * 327680u);
  expect_valid_desc(mesh);
}

TEST(UvSphere, Sphere10kCounts) {
  const MeshData mesh = uv_sphere(51, 100);
  EXPECT_EQ(mesh.vertex_count(), 5252u);
  EXPECT_EQ(mesh.triangle_count(), 10000u);
  EXPECT_EQ(mesh.indices16.size(), 30000u);
  EXPECT_EQ(mesh.texcoords.size(), 2u * 5252u);
  expect_valid_desc(mesh);
}

// Values read from ../shared/bench/sphere10k-gouraud.gltf, the peers' mesh.
TEST(UvSphere, Sphere10kMatchesTheBenchmarkGltf) {
  const MeshData mesh = uv_sphere(51, 100);
  struct Sample {
    std::uint32_t vertex;
    glm::vec3 position;
  };
  const Sample samples[] = {{101, {0.0615609065f, 0.998103321f, 0.0f}},
                            {1337, {0.0450780615f, 0.696133971f, -0.716495275f}},
                            {2651, {0.0f, -0.0307950582f, -0.999525726f}},
                            {5150, {0.0615609065f, -0.998103321f, 0.0f}}};
  for (const Sample& s : samples) {
    const glm::vec3 p = vec3_at(mesh.positions, s.vertex);
    for (int axis = 0; axis < 3; ++axis) EXPECT_NEAR(p[axis], s.position[axis], 1e-6f) << "vertex " << s.vertex;
    EXPECT_EQ(vec3_at(mesh.normals, s.vertex), p);
  }
  const std::uint16_t first[] = {0, 101, 102, 1, 102, 103};
  const std::uint16_t band6_j50[] = {151, 252, 253, 151, 253, 152};
  const std::uint16_t last[] = {5148, 5250, 5149, 5149, 5251, 5150};
  for (int k = 0; k < 6; ++k) {
    EXPECT_EQ(mesh.indices16[k], first[k]);
    EXPECT_EQ(mesh.indices16[600 + k], band6_j50[k]);
    EXPECT_EQ(mesh.indices16[29994 + k], last[k]);
  }
}

TEST(UvSphere, VerticesFollowTheParametrisation) {
  const MeshData mesh = uv_sphere(51, 100, 2.0f);
  const double pi = 3.14159265358979323846;
  for (std::uint32_t i = 0; i <= 51; ++i) {
    for (std::uint32_t j = 0; j <= 100; ++j) {
      const std::uint32_t v = i * 101 + j;
      const double theta = pi * i / 51, phi = 2 * pi * j / 100;
      const glm::vec3 p = vec3_at(mesh.positions, v);
      EXPECT_NEAR(p.x, 2 * std::sin(theta) * std::cos(phi), 2e-6) << i << "," << j;
      EXPECT_NEAR(p.y, 2 * std::cos(theta), 2e-6) << i << "," << j;
      EXPECT_NEAR(p.z, -2 * std::sin(theta) * std::sin(phi), 2e-6) << i << "," << j;
      EXPECT_FLOAT_EQ(mesh.texcoords[2 * v], j / 100.0f);
      EXPECT_FLOAT_EQ(mesh.texcoords[2 * v + 1], i / 51.0f);
    }
  }
}

TEST(UvSphere, OutwardCounterClockwiseWithoutPoleTriangles) {
  const MeshData mesh = uv_sphere(51, 100);
  expect_outward_ccw(mesh);
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t)
    EXPECT_GT(glm::length(triangle(mesh, t).cross()), 0.0f) << "degenerate triangle " << t;
}

TEST(UvSphere, SmallSphereCounts) {
  const MeshData mesh = uv_sphere(2, 3);
  EXPECT_EQ(mesh.vertex_count(), 12u);
  EXPECT_EQ(mesh.triangle_count(), 6u);
  expect_outward_ccw(mesh);
}

TEST(RandomTriangles, CountsAndAttributes) {
  const MeshData mesh = random_triangles(500, 7);
  EXPECT_EQ(mesh.vertex_count(), 1500u);
  EXPECT_EQ(mesh.triangle_count(), 500u);
  EXPECT_TRUE(mesh.indices16.empty());
  EXPECT_TRUE(mesh.indices32.empty());
  ASSERT_EQ(mesh.colors.size(), 4u * 1500u);
  for (std::uint32_t v = 0; v < 1500; ++v) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_GE(mesh.colors[4 * v + c], 0.0f);
      EXPECT_LT(mesh.colors[4 * v + c], 1.0f);
    }
    EXPECT_EQ(mesh.colors[4 * v + 3], 1.0f);
  }
  const MeshDesc desc = mesh.desc();
  EXPECT_EQ(desc.index_count, 0u);
  EXPECT_NE(desc.colors, nullptr);
  expect_valid_desc(mesh);
}

TEST(RandomTriangles, CounterClockwiseSeenFromPlusZWithMatchingNormals) {
  const MeshData mesh = random_triangles(1000, 99);
  for (std::uint32_t t = 0; t < mesh.triangle_count(); ++t) {
    const glm::vec3 face = triangle(mesh, t).cross();
    EXPECT_GE(face.z, 0.0f) << "triangle " << t;
    if (glm::length(face) > 1e-6f) {
      EXPECT_NEAR(glm::dot(glm::normalize(face), vec3_at(mesh.normals, 3 * t)), 1.0f, 1e-5f);
    }
  }
}

TEST(RandomTriangles, StayNearTheirBox) {
  RandomTrianglesDesc desc;
  desc.center_min = {2, 3, -5};
  desc.center_max = {4, 4, -4};
  desc.max_offset = 0.5f;
  const MeshData mesh = random_triangles(300, 1, desc);
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    const glm::vec3 p = vec3_at(mesh.positions, v);
    for (int axis = 0; axis < 3; ++axis) {
      EXPECT_GE(p[axis], desc.center_min[axis] - 0.5f);
      EXPECT_LE(p[axis], desc.center_max[axis] + 0.5f);
    }
  }
}

TEST(RandomTriangles, SameSeedSameMeshOtherSeedOtherMesh) {
  const MeshData a = random_triangles(200, 1234), b = random_triangles(200, 1234), c = random_triangles(200, 1235);
  ASSERT_EQ(a.positions.size(), b.positions.size());
  EXPECT_EQ(0, std::memcmp(a.positions.data(), b.positions.data(), a.positions.size() * sizeof(float)));
  EXPECT_EQ(0, std::memcmp(a.colors.data(), b.colors.data(), a.colors.size() * sizeof(float)));
  EXPECT_NE(a.positions, c.positions);
  EXPECT_NE(a.colors, c.colors);
}

}  // namespace
}  // namespace facet

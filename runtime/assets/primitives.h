// Procedural meshes: the cube, spheres and random triangles that demo scenes,
// tests and benchmarks draw without loading a file. Each generator returns
// MeshData (runtime/scene/mesh_data.h), plain arrays in the layout MeshDesc
// takes, built once at load time.
// Front faces are counter-clockwise seen from outside, as the backend contract
// requires. Only + - * / sqrt and facet::math::sin/cos feed the vertices, so a
// mesh is bit-identical on every CPU.
#pragma once

#include <cstdint>
#include <glm/vec3.hpp>
#include <vector>

#include "runtime/scene/mesh_data.h"

namespace facet {

// Axis-aligned cube centred on the origin: 24 vertices (4 per face, so each face
// has its own normal and uv square) and 12 triangles. Faces in the order +X, -X,
// +Y, -Y, +Z, -Z; face k owns vertices 4k..4k+3 and triangles 2k, 2k+1. No colours.
MeshData cube(float half_extent = 1.0f);

// Sphere by repeated subdivision of an icosahedron (book 10.3, L8925): each level
// splits every triangle into four at its edge midpoints, pushed out to the sphere.
// 20 * 4^level triangles, 10 * 4^level + 2 shared vertices; level 2 is the
// 320-triangle test sphere of book fig. 4.15 (L2559). Normal = position / radius.
// level <= 7 (FACET_CHECK); 16-bit indices up to level 6.
MeshData icosphere(std::uint32_t level, float radius = 1.0f);

// Latitude-longitude sphere, vertex (i, j) for band edge i in [0, bands] and slice
// edge j in [0, slices] at index i * (slices + 1) + j: theta = pi * i / bands from
// +Y, phi = 2 pi * j / slices, position = radius * (sin theta cos phi, cos theta,
// -sin theta sin phi), normal = position / radius, uv = (j / slices, i / bands).
// Seam and pole vertices are duplicated; the degenerate triangles at the poles are
// left out, so there are 2 * slices * (bands - 1) triangles. uv_sphere(51, 100) is
// the SPHERE10K benchmark mesh (5252 vertices, 10000 triangles, same index order).
// bands >= 2, slices >= 3 (FACET_CHECK).
MeshData uv_sphere(std::uint32_t bands, std::uint32_t slices, float radius = 1.0f);

struct RandomTrianglesDesc {
  glm::vec3 center_min = {-1, -1, -1};  // box the triangle centres are drawn from
  glm::vec3 center_max = {1, 1, 1};
  float max_offset = 0.25f;  // each vertex lies within this of its centre on every axis
};

// `count` unindexed triangles from facet::Random(seed): uniform centres in the box,
// vertices offset from them, a random opaque colour per vertex, face normals. Each
// triangle is wound counter-clockwise seen from +Z (looking down -Z), so culling
// back faces keeps them all. The same seed gives the same mesh everywhere.
MeshData random_triangles(std::uint32_t count, std::uint64_t seed, const RandomTrianglesDesc& desc = {});

}  // namespace facet

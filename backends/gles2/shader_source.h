// The GLSL ES 1.00 shaders of the material model (docs/MATERIALS.md), one pair
// of sources with a #define per feature, so that every material feature set is
// its own small program (book 7-8's shader structure, in valid GLSL ES 1.00: no
// client arrays, constant loop bounds, precision qualifiers). The attribute
// locations are fixed here: the five of every draw, then skinning's two, then
// the morph targets' displacements.
#pragma once

#include <cstdint>
#include <string>

namespace facet::gles2 {

// Fixed attribute locations (glBindAttribLocation), at most ES 2.0's 8.
enum Attribute : std::uint32_t {
  attribute_position = 0,
  attribute_normal = 1,
  attribute_color = 2,
  attribute_texcoord = 3,
  // Flat faces: the face's first vertex's position, where it is lit (soft's
  // provoking vertex); the normal is then the face normal.
  attribute_light_position = 4,
  // Skinning: 4 palette indices (floats holding integers) and their 4 weights.
  attribute_joints = 5,
  attribute_weights = 6,
  // GPU morphing: one vec3 displacement an attribute from here on, as
  // morph_slot numbers them; as many as the driver's attributes leave.
  attribute_morph_first = 7,
};

// The morph attribute (from attribute_morph_first) of target t's position
// displacement, or its normal's: per target its position, then its normal, of
// those the mesh has (`positions`, `normals`). The vertex layout and the
// shader's attribute names both count this way.
constexpr std::uint32_t morph_slot(std::uint32_t target, bool normal, bool positions, bool normals) {
  return target * (std::uint32_t(positions) + std::uint32_t(normals)) + (normal && positions ? 1u : 0u);
}

enum class Lighting : std::uint8_t {
  none = 0,  // unlit: base colour x vertex colour
  vertex,    // Gouraud: lit per vertex
  pixel,     // Phong: lit per pixel from the interpolated normal and position
  face,      // flat: lit per vertex at attribute_light_position with the face
             // normal, the same inputs at a face's three vertices
};

// One program's features: the cache's key.
struct ShaderFeatures {
  Lighting lighting = Lighting::none;
  bool textured = false;
  bool alpha_test = false;
  bool two_sided = false;   // lit: back faces lit with the normal reversed
  bool specular = false;    // lit: a Blinn-Phong highlight
  bool point_size = false;  // points: gl_PointSize from u_point_size
  bool lines = false;       // lines: ties at pixel corners broken as the software backend breaks them
  bool mediump = false;     // fragment shader in mediump (no highp, or strict)
  bool area_lod = false;    // textured: the software backend's level of detail (OES_standard_derivatives)
  bool slant_lod = false;   // textured, without area_lod: that level of detail estimated from the normal
  std::uint8_t directional_lights = 0, point_lights = 0, spot_lights = 0;  // lit only
  // Deformation (backend.h, MeshDesc), in the vertex shader: morphing by
  // morph_targets targets whose displacements are attributes (positions and/or
  // normals, as the mesh has them; 0: none, or morphed on the CPU), then
  // skinning by a palette of `joints` affine matrices (u_joints).
  bool skinned = false;
  std::uint16_t joints = 0;  // skinned: the palette's size
  std::uint8_t morph_targets = 0;
  bool morph_positions = false, morph_normals = false;

  std::uint64_t key() const;
  friend bool operator==(const ShaderFeatures&, const ShaderFeatures&) = default;
};

// "phong textured two_sided 2 directional 1 spot", for messages.
std::string describe(const ShaderFeatures& f);

// Uniform vectors each stage uses (GLSL ES 1.00 appendix A counts a mat4 as 4,
// a mat3 as 3, a vecN or scalar as 1): checked against Gles2Limits before a
// feature set is built.
std::uint32_t vertex_uniform_vectors(const ShaderFeatures& f);
std::uint32_t fragment_uniform_vectors(const ShaderFeatures& f);
std::uint32_t varying_vectors(const ShaderFeatures& f);

// Most joints a palette may hold within `limit` vertex uniform vectors (3 a
// joint): what the most demanding vertex shader of every other feature leaves
// (8 spot lights with highlights, GPU morph weights), at most max_mesh_joints.
// ES 2.0's minimum of 128 leaves 28.
std::uint32_t palette_joints(std::uint32_t limit);

std::string vertex_shader_source(const ShaderFeatures& f);
std::string fragment_shader_source(const ShaderFeatures& f);

}  // namespace facet::gles2

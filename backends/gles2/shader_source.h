// The GLSL ES 1.00 shaders of the material model (docs/MATERIALS.md), one pair
// of sources with a #define per feature, so that every material feature set is
// its own small program (book 7-8's shader structure, in valid GLSL ES 1.00: no
// client arrays, constant loop bounds, precision qualifiers). The attribute
// locations are fixed here; the animation work adds skinning and morph
// attributes after these, the particle work its own feature bits.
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
  attribute_count = 5,
};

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

  std::uint32_t key() const;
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

std::string vertex_shader_source(const ShaderFeatures& f);
std::string fragment_shader_source(const ShaderFeatures& f);

}  // namespace facet::gles2

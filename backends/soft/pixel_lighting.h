// Per-pixel (Phong) lighting (book 4.4.2: interpolate the normal, renormalise it
// per pixel, light it), integer only, so that the fixed-point build gives the same
// bytes on every CPU. It evaluates the vertex stage's model (vertex_stage.h:
// ambient, Lambert directional, point and spot with KHR_lights_punctual falloff,
// Blinn-Phong specular, emissive) at each pixel from the interpolated view-space
// normal and position; the lit colour then goes through the same texture
// modulation and encoding as a Gouraud colour. Lines and points are never lit
// here: their colour stays per vertex.
//
// Numbers: unit vectors and light colours are 16.16, positions 16.16 view units
// (so within +-32767, as in the fixed-point vertex stage), colours out 16.16 in
// 0..255 like every colour varying. A vector is renormalised by scaling its
// largest component to 24 bits, then 1/sqrt of its squared length from a
// 192-entry table and one Newton step (relative error under 2e-5). A point or
// spot light at distance d gives (colour / d) / d times the Lambert, window and
// cone factors, 1/d kept in 8.24 and d clamped to [1/16, 32767] (beyond 32767
// per axis a light reaches nothing); the highlight's power comes from
// specular_power.h. Against the vertex stage evaluated at the same normal and
// position the result agrees within 1/255 per channel (tests/soft/
// pixel_lighting_test.cpp): the differences are rounding in the last 16.16 bits.
#pragma once

#include <cstdint>

#include "backends/soft/raster_types.h"
#include "backends/soft/vertex_stage.h"

namespace facet::soft {

// A facet::real as 16.16 (saturated to +-32767 in float builds) and back.
std::int32_t to_q16(real v);
real from_q16(std::int32_t v);

// An integer vector; unit vectors are 16.16.
struct IVec3 {
  std::int64_t x = 0, y = 0, z = 0;
};

// v scaled to unit length, 16.16; zero stays zero.
IVec3 unit_vector(IVec3 v);

struct PixelDirectional {
  IVec3 direction;  // unit, towards the light
  IVec3 color;      // 16.16
};

struct PixelLocal {
  IVec3 position;  // view space, 16.16
  IVec3 color;     // 16.16
  bool windowed = false;
  std::int64_t range = 0;           // 16.16
  std::uint64_t inverse_range = 0;  // 2^48 / range
  bool spot = false;
  IVec3 toward;                 // unit, from the lit point back to the light
  std::int64_t cone_outer = 0;  // 16.16 cosine
  std::int64_t cone_scale = 0;  // 16.16, 1 / max(inner - outer, min_cone_width)
};

// A frame's lights and a draw's material, prepared per draw.
struct PixelLighting {
  IVec3 ambient;
  PixelDirectional directional[max_lights];
  std::uint32_t directional_count = 0;
  PixelLocal local[max_lights];
  std::uint32_t local_count = 0;
  IVec3 emissive;                 // 16.16 in 0..255
  IVec3 specular;                 // 16.16 in 0..255
  std::uint32_t shininess = 256;  // 8.8
  bool has_specular = false;
  bool two_sided = false;  // back faces are lit with the normal reversed
  bool mirrored = false;   // the draw's front faces wind clockwise (DrawDesc::mirrored)
};

PixelLighting prepare_pixel_lighting(const FrameLights& lights, const DrawTransform& t, bool two_sided, bool mirrored);

// Whether a triangle that is counter-clockwise on screen (front_facing) shows
// its back: then two-sided lighting reverses the normal.
inline bool shows_back(const PixelLighting& l, bool front_facing) { return l.two_sided && front_facing == l.mirrored; }

// Lights one pixel: varyings in raster_types.h's order and 16.16 (the colour,
// 0..255, is the unlit one); writes the lit colour over varyings r, g, b.
void light_pixel(const PixelLighting& l, bool back, std::int64_t varyings[max_varyings]);

}  // namespace facet::soft

// The per-vertex stage (book 4.1 steps 2-4, 4.4 lighting), in facet::real:
// object -> clip space through one model-view-projection matrix, and vertex
// lighting in view space: ambient, Lambert-lit directional lights, and point and
// spot lights with glTF KHR_lights_punctual's falloff, summed and clamped to
// [0, 1] (book 4.4 on several lights), then the material's Blinn-Phong specular
// and emissive added: c x clamp(diffuse) + specular x sum(light x (n.h)^s) +
// emissive, clamped. The highlight is part of the one vertex colour (GL's
// single-colour model), so a texture modulates it too. h is the half vector of
// the light and the viewer, who sits at the view-space origin; a light with
// n.l <= 0 gives no highlight. The power comes from specular_power.h's integer
// tables in both builds, the same function the per-pixel stage uses.
//
// Point and spot lights in facet::real (Q16.16 in fixed-point builds: range
// +-32767, step 1.5e-5). The falloff colour / d^2 is computed per channel as
// (colour / d) / d, then scaled by the Lambert, window and cone factors (each in
// [0, 1]), so no factor ever is 1 / d^2 on its own, which vanishes in Q16.16 past
// d = 256 and loses most of its bits long before. Limits, the same in both builds:
// - d is at least min_light_distance (1/16 view unit): nearer surfaces light as
//   if at 1/16, at most colour x 256;
// - a spot's cone is at least 0.001 wide in cosine (glTF's own guard), so its
//   factor is (cos - outer) / max(inner - outer, 0.001), clamped to [0, 1], squared;
// - view space is taken as rigid (the view matrix has no scale): d and range are
//   both in view units.
// Fixed-point only: colour / d^2 saturates at 32767 before the factors scale it
// (only a light already 32767 times brighter than full strength there), and the
// vector from light to vertex must stay within +-32767 per axis. For d in
// [0.1, 100] the two builds agree within 1e-3 on each [0, 1] channel, most of it
// the light colour's own Q16.16 step divided by d^2 at d = 0.1; a cone adds its
// factor's error, about 3e-5 / (inner - outer) (tests/soft/lighting_test.cpp).
#pragma once

#include <cstdint>

#include "backends/soft/raster_types.h"
#include "backends/soft/soft_mesh.h"
#include "backends/soft/specular_power.h"
#include "runtime/backend/backend.h"

namespace facet::soft {

// The falloff's nearest distance, in view units (see above): 1/16 is exact in Q16.16.
inline constexpr float min_light_distance = 0.0625f;
// glTF KHR_lights_punctual's smallest cone width, in cosine.
inline constexpr float min_cone_width = 0.001f;

// A point or spot light prepared for the frame, in view space.
struct LocalLight {
  rvec3 position = rvec3(real(0));
  rvec3 color = rvec3(real(0));
  real range = real(0);
  bool windowed = false;  // range > 0; otherwise the range is infinite
  bool spot = false;
  rvec3 toward = rvec3(real(0));  // spot: unit axis from the lit point back to the light
  real cone_outer = real(0);      // spot: cosine of the outer angle
  real cone_scale = real(0);      // spot: 1 / max(inner - outer, min_cone_width)
};

// Lights prepared once per frame: directions towards the light, in view space.
struct FrameLights {
  rvec3 ambient = rvec3(real(0));
  rvec3 direction[max_lights];
  rvec3 color[max_lights];
  std::uint32_t directional_count = 0;
  LocalLight local[max_lights];  // point and spot lights
  std::uint32_t local_count = 0;
};

FrameLights prepare_lights(const LightSet& lights, const glm::mat4& view);

// Matrices and material colours prepared once per draw (float setup, then real).
struct DrawTransform {
  rmat4 model_view_projection;
  rmat4 model_view;      // object -> view, for point and spot lights
  rmat3 normal_to_view;  // inverse transpose of the model-view's upper 3x3
  rvec4 base_color;
  rvec3 emissive;                 // added after lighting; unlit materials have none
  rvec3 specular;                 // Blinn-Phong highlight colour; unlit materials have none
  std::uint32_t shininess = 256;  // 8.8 (specular_power.h)
  bool has_specular = false;      // specular is not zero: the highlight is computed
  bool lit = true;
};

DrawTransform prepare_draw(const CameraDesc& camera, const glm::mat4& model, const MaterialDesc& material);

// Base colour times c, clamped to [0, 1].
rvec4 unlit_color(const DrawTransform& t, const rvec4& color);
// The colour of one point or spot light reaching a surface at view-space point p
// with unit view-space normal n, before clamping (see the header comment).
rvec3 local_light_color(const LocalLight& light, const rvec3& p, const rvec3& n);
// Lit colour of a surface at `position` with normal `normal` (both object space)
// and colour c, plus emissive; unlit_color when the material is unlit.
rvec4 light_color(const DrawTransform& t, const FrameLights& lights, const rvec3& position, const rvec3& normal,
                  const rvec4& color);
// The colours of both sides of such a surface, from its unlit colour c (unlit_color
// of its own): front as light_color, back as light_color with the normal reversed
// (two-sided lighting), bit for bit.
struct TwoSidedColor {
  rvec4 front;
  rvec4 back;
};
TwoSidedColor light_two_sided(const DrawTransform& t, const FrameLights& lights, const rvec3& position,
                              const rvec3& normal, const rvec4& c);

// (n.h)^shininess for unit n, l (towards the light) and v (towards the viewer);
// 0 where l + v is zero.
real specular_factor(const DrawTransform& t, const rvec3& n, const rvec3& l, const rvec3& v);

// Where a vertex's colour is lit.
enum class VertexLighting : std::uint8_t {
  per_vertex,  // Gouraud: the lit colour (and, for two-sided lighting, the back colour)
  per_face,    // flat: the unlit colour; the face is lit later
  per_pixel,   // Phong: the unlit colour, the unit view-space normal and the view-space position
};

// Transforms and lights every vertex of the mesh into out (vertex_count entries).
// A lit Gouraud or Phong draw needs normals: the backend draws meshes without
// them flat. back_colors (per_vertex only, may be null): the colour each vertex
// has on the back of a face, lit with the normal reversed (two-sided lighting).
void transform_vertices(const MeshView& mesh, const DrawTransform& t, const FrameLights& lights,
                        VertexLighting lighting, ClipVertex* out, rvec4* back_colors = nullptr);

// transform_vertices in two steps, for a band of the image that needs the
// colours of only the vertices of its triangles: every vertex's clip-space
// position, then the rest for the vertices with needed[v] != 0. Together they
// give those vertices transform_vertices' values, bit for bit.
void transform_positions(const MeshView& mesh, const DrawTransform& t, ClipVertex* out);
void shade_vertices(const MeshView& mesh, const DrawTransform& t, const FrameLights& lights, VertexLighting lighting,
                    const std::uint8_t* needed, ClipVertex* out, rvec4* back_colors = nullptr);

}  // namespace facet::soft

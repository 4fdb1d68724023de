#include "backends/soft/vertex_stage.h"

#include <algorithm>
#include <cmath>

#include <glm/matrix.hpp>

#include "backends/soft/pixel_lighting.h"

namespace facet::soft {
namespace {

real clamp01(real v) { return std::clamp(v, real(0), real(1)); }

rvec3 unit_or_zero(const glm::vec3& v) {
  const float len2 = glm::dot(v, v);
  return to_real(len2 > 0.0f ? v / std::sqrt(len2) : glm::vec3(0.0f));
}

LocalLight local_light(const LightDesc& l, const glm::mat4& view) {
  LocalLight out;
  out.position = to_real(glm::vec3(view * glm::vec4(l.position, 1.0f)));
  out.color = to_real(l.color);
  // A NaN or negative range is infinite, as an absent one; a tiny one cuts off
  // everything (d / range saturates in Q16.16 and is infinite in float).
  out.windowed = l.range > 0.0f;
  out.range = to_real(l.range);
  if (l.type != LightType::spot) return out;
  out.spot = true;
  out.toward = unit_or_zero(glm::mat3(view) * -l.direction);
  out.cone_outer = to_real(l.outer_cone_cos);
  const float width = l.inner_cone_cos - l.outer_cone_cos;
  out.cone_scale = to_real(1.0f / (width > min_cone_width ? width : min_cone_width));  // NaN: the narrowest
  return out;
}

rvec3 unit_or_zero_real(const rvec3& v) {
  const real len = length(v);
  return len > real(0) ? v / len : rvec3(real(0));
}

// The light a surface receives: diffuse (times its colour) and the highlight.
struct Received {
  rvec3 diffuse;
  rvec3 specular = rvec3(real(0));
};

// Ambient plus every directional light on a unit view-space normal n, seen from
// unit direction v (used only with a highlight).
Received directional_light(const DrawTransform& t, const FrameLights& lights, const rvec3& n, const rvec3& v) {
  Received r{lights.ambient};
  for (std::uint32_t i = 0; i < lights.directional_count; ++i) {
    const real lambert = std::max(dot(n, lights.direction[i]), real(0));
    r.diffuse = r.diffuse + lights.color[i] * lambert;
    if (t.has_specular && lambert > real(0))
      r.specular = r.specular + lights.color[i] * specular_factor(t, n, lights.direction[i], v);
  }
  return r;
}

// The colour of a point or spot light reaching a point at distance d (at least
// min_light_distance) in direction l from it, times factor (Lambert or highlight):
// the range window and the cone scale the factor in that order, and colour / d / d
// comes last (vertex_stage.h).
rvec3 reaching(const LocalLight& light, real d, const rvec3& l, real factor) {
  const rvec3 none(real(0));
  if (light.windowed) {
    const real r = d / light.range;
    if (r >= real(1)) return none;
    const real r2 = r * r;
    factor = factor * (real(1) - r2 * r2);
  }
  if (light.spot) {
    const real cone = clamp01((dot(light.toward, l) - light.cone_outer) * light.cone_scale);
    factor = factor * (cone * cone);
  }
  if (!(factor > real(0))) return none;
  return light.color / d / d * factor;
}

// The highlight of one point or spot light: its colour reaching p (falloff, window
// and cone, as local_light_color), times the power; none where n.l <= 0.
rvec3 local_highlight(const DrawTransform& t, const LocalLight& light, const rvec3& p, const rvec3& n, const rvec3& v) {
  const rvec3 none(real(0));
  const rvec3 to_light = light.position - p;
  const real distance = length(to_light);
  if (!(distance > real(0))) return none;
  const rvec3 l = to_light / distance;
  if (!(dot(n, l) > real(0))) return none;
  const real d = std::max(distance, real(min_light_distance));
  return reaching(light, d, l, specular_factor(t, n, l, v));
}

// The lit colour: c times the clamped light, the highlight and emissive on top
// (glTF adds emission to the lit result), clamped again. With no highlight and
// emissive zero this is c x light exactly.
rvec4 finish(const DrawTransform& t, const rvec4& c, const Received& r) {
  const rvec3 i = r.diffuse;
  rvec3 lit(c.x * clamp01(i.x) + t.emissive.x, c.y * clamp01(i.y) + t.emissive.y, c.z * clamp01(i.z) + t.emissive.z);
  if (t.has_specular) lit = lit + t.specular * r.specular;
  return rvec4(clamp01(lit.x), clamp01(lit.y), clamp01(lit.z), c.w);
}

}  // namespace

FrameLights prepare_lights(const LightSet& set, const glm::mat4& view) {
  FrameLights out;
  glm::vec3 ambient(0.0f);
  const glm::mat3 view3(view);
  for (std::uint32_t i = 0; i < set.count && i < max_lights; ++i) {
    const LightDesc& l = set.lights[i];
    if (l.type == LightType::ambient) {
      ambient += l.color;
    } else if (l.type == LightType::point || l.type == LightType::spot) {
      out.local[out.local_count++] = local_light(l, view);
    } else {
      out.direction[out.directional_count] = unit_or_zero(view3 * -l.direction);
      out.color[out.directional_count] = to_real(l.color);
      ++out.directional_count;
    }
  }
  out.ambient = to_real(ambient);
  return out;
}

DrawTransform prepare_draw(const CameraDesc& camera, const glm::mat4& model, const MaterialDesc& material) {
  const glm::mat4 model_view = camera.view * model;
  DrawTransform t;
  t.model_view_projection = to_real(camera.projection * model_view);
  t.model_view = to_real(model_view);
  t.normal_to_view = to_real(glm::transpose(glm::inverse(glm::mat3(model_view))));
  t.base_color = to_real(material.base_color);
  t.lit = !material.unlit;
  t.emissive = t.lit ? to_real(material.emissive) : rvec3(real(0));
  t.specular = t.lit ? to_real(glm::clamp(material.specular, glm::vec3(0.0f), glm::vec3(1.0f))) : rvec3(real(0));
  t.shininess = shininess_8_8(material.shininess);
  t.has_specular = t.specular.x > real(0) || t.specular.y > real(0) || t.specular.z > real(0);
  return t;
}

rvec4 unlit_color(const DrawTransform& t, const rvec4& color) {
  return rvec4(clamp01(t.base_color.x * color.x), clamp01(t.base_color.y * color.y), clamp01(t.base_color.z * color.z),
               clamp01(t.base_color.w * color.w));
}

// Each factor (Lambert, window, cone) is in [0, 1] and scales colour / d / d last,
// so that no step needs the small number 1 / d^2 (vertex_stage.h).
rvec3 local_light_color(const LocalLight& light, const rvec3& p, const rvec3& n) {
  const rvec3 none(real(0));
  const rvec3 to_light = light.position - p;
  const real distance = length(to_light);
  if (!(distance > real(0))) return none;  // at the light: no direction to light from
  const rvec3 l = to_light / distance;
  const real d = std::max(distance, real(min_light_distance));
  return reaching(light, d, l, std::max(dot(n, l), real(0)));
}

real specular_factor(const DrawTransform& t, const rvec3& n, const rvec3& l, const rvec3& v) {
  const rvec3 h = unit_or_zero_real(l + v);
  return from_q16(specular_power(to_q16(dot(n, h)), t.shininess));
}

namespace {

// A vertex in view space, as its lighting sees it: the unit normal n, the
// position p (only where a point or spot light or a highlight needs it) and the
// unit direction v towards the viewer (only with a highlight).
struct Surface {
  rvec3 n;
  rvec3 p;
  rvec3 v;
};

Surface view_surface(const DrawTransform& t, const FrameLights& lights, const rvec3& position, const rvec3& to_view) {
  Surface s;
  s.n = normalize(to_view);
  const bool needs_position = lights.local_count > 0 || t.has_specular;
  s.p = needs_position ? rvec3(t.model_view * rvec4(position.x, position.y, position.z, real(1))) : rvec3(real(0));
  s.v = t.has_specular ? unit_or_zero_real(-s.p) : rvec3(real(0));
  return s;
}

// Every light's diffuse and highlight on surface s.
Received received(const DrawTransform& t, const FrameLights& lights, const Surface& s) {
  Received r = directional_light(t, lights, s.n, s.v);
  for (std::uint32_t i = 0; i < lights.local_count; ++i) {
    r.diffuse = r.diffuse + local_light_color(lights.local[i], s.p, s.n);
    if (t.has_specular) r.specular = r.specular + local_highlight(t, lights.local[i], s.p, s.n, s.v);
  }
  return r;
}

// Whether normalize(normal_to_view * -normal) is exactly -n, for to_view =
// normal_to_view * normal and n = normalize(to_view). Float rounding is symmetric
// in sign, so always (but for the sign of a zero or a NaN, which no later step
// can tell apart). Q16.16 rounds ties away from zero, symmetric too, but
// saturates asymmetrically (-min_value() is max_value()): exact as long as
// neither normal nor to_view has a component at either end of the range, so that
// nothing saturated (a sum of products saturates only to an end).
#if FACET_FIXED_POINT
bool negates_exactly(const rvec3& normal, const rvec3& to_view) {
  const auto inside = [](real x) { return x > real::min_value() && x < real::max_value(); };
  return inside(normal.x) && inside(normal.y) && inside(normal.z) && inside(to_view.x) && inside(to_view.y) &&
         inside(to_view.z);
}
#else
bool negates_exactly(const rvec3&, const rvec3&) { return true; }
#endif

// light_color of a lit material's surface whose unlit colour c is known. It and
// light_two_sided are flattened: the helpers they share are inlined into each.
[[gnu::flatten]] rvec4 lit_color(const DrawTransform& t, const FrameLights& lights, const rvec3& position,
                                 const rvec3& normal, const rvec4& c) {
  return finish(t, c, received(t, lights, view_surface(t, lights, position, t.normal_to_view * normal)));
}

}  // namespace

rvec4 light_color(const DrawTransform& t, const FrameLights& lights, const rvec3& position, const rvec3& normal,
                  const rvec4& color) {
  const rvec4 c = unlit_color(t, color);
  if (!t.lit) return c;
  return lit_color(t, lights, position, normal, c);
}

// One surface, lit on both sides: the normal's transform, the position and the
// view direction are shared, and the back's normal is the front's negated where
// that gives the same bits as transforming the reversed normal.
[[gnu::flatten]] TwoSidedColor light_two_sided(const DrawTransform& t, const FrameLights& lights, const rvec3& position,
                                               const rvec3& normal, const rvec4& c) {
  if (!t.lit) return {c, c};
  const rvec3 to_view = t.normal_to_view * normal;
  Surface s = view_surface(t, lights, position, to_view);
  TwoSidedColor out;
  out.front = finish(t, c, received(t, lights, s));
  s.n = negates_exactly(normal, to_view) ? -s.n : normalize(t.normal_to_view * -normal);
  out.back = finish(t, c, received(t, lights, s));
  return out;
}

namespace {

// Phong's varyings: the unit view-space normal and the view-space position.
void store_surface(const DrawTransform& t, const rvec3& p, const rvec3& normal, ClipVertex& o) {
  const rvec3 n = unit_or_zero_real(t.normal_to_view * normal);
  const rvec4 q = t.model_view * rvec4(p.x, p.y, p.z, real(1));
  o.varyings[varying_nx] = n.x;
  o.varyings[varying_ny] = n.y;
  o.varyings[varying_nz] = n.z;
  o.varyings[varying_px] = q.x;
  o.varyings[varying_py] = q.y;
  o.varyings[varying_pz] = q.z;
}

// Vertex v's Gouraud colour from its unlit colour, and its back colour into
// back_colors[v] where given.
rvec4 gouraud_color(const MeshView& mesh, std::uint32_t v, const DrawTransform& t, const FrameLights& lights,
                    const rvec4& unlit, rvec4* back_colors) {
  if (!t.lit || !mesh.normals) {
    if (back_colors) back_colors[v] = unlit;
    return unlit;
  }
  if (!back_colors) return lit_color(t, lights, mesh.positions[v], mesh.normals[v], unlit);
  const TwoSidedColor both = light_two_sided(t, lights, mesh.positions[v], mesh.normals[v], unlit);
  back_colors[v] = both.back;
  return both.front;
}

}  // namespace

namespace {

// Vertex v's varyings, its position already in o: the colour as `lighting`
// says (and its back colour), the texcoords, and Phong's surface.
[[gnu::always_inline]] inline void shade_vertex(const MeshView& mesh, std::uint32_t v, const DrawTransform& t,
                                                const FrameLights& lights, VertexLighting lighting,
                                                const rvec4& unlit_white, ClipVertex& o, rvec4* back_colors) {
  const rvec4 white(real(1), real(1), real(1), real(1));
  const rvec3& p = mesh.positions[v];
  const rvec4 base = !mesh.colors ? white : mesh.colors[v];
  const auto unlit = [&] { return !mesh.colors ? unlit_white : unlit_color(t, base); };
  // Flat shading lights each face later, from its face normal; Phong each pixel.
  rvec4 c = base;
  if (lighting == VertexLighting::per_pixel) {
    c = unlit();
    store_surface(t, p, mesh.normals[v], o);
  } else if (lighting == VertexLighting::per_vertex) {
    c = gouraud_color(mesh, v, t, lights, unlit(), back_colors);
  }
  o.varyings[varying_r] = c.x;
  o.varyings[varying_g] = c.y;
  o.varyings[varying_b] = c.z;
  o.varyings[varying_a] = c.w;
  const rvec2 uv = !mesh.texcoords ? rvec2(real(0), real(0)) : mesh.texcoords[v];
  o.varyings[varying_u] = uv.x;
  o.varyings[varying_v] = uv.y;
}

rvec4 unlit_white_of(const DrawTransform& t) {
  const rvec4 white(real(1), real(1), real(1), real(1));
  return unlit_color(t, white);  // every vertex's, in a mesh without colours
}

}  // namespace

void transform_vertices(const MeshView& mesh, const DrawTransform& t, const FrameLights& lights,
                        VertexLighting lighting, ClipVertex* out, rvec4* back_colors) {
  const rvec4 unlit_white = unlit_white_of(t);
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    const rvec3& p = mesh.positions[v];
    out[v].position = t.model_view_projection * rvec4(p.x, p.y, p.z, real(1));
    shade_vertex(mesh, v, t, lights, lighting, unlit_white, out[v], back_colors);
  }
}

void transform_positions(const MeshView& mesh, const DrawTransform& t, ClipVertex* out) {
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    const rvec3& p = mesh.positions[v];
    out[v].position = t.model_view_projection * rvec4(p.x, p.y, p.z, real(1));
  }
}

void shade_vertices(const MeshView& mesh, const DrawTransform& t, const FrameLights& lights, VertexLighting lighting,
                    const std::uint8_t* needed, ClipVertex* out, rvec4* back_colors) {
  const rvec4 unlit_white = unlit_white_of(t);
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v)
    if (needed[v]) shade_vertex(mesh, v, t, lights, lighting, unlit_white, out[v], back_colors);
}

}  // namespace facet::soft

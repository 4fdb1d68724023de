#include "backends/soft/vertex_stage.h"

#include <algorithm>

#include <glm/matrix.hpp>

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

// Ambient plus every directional light on a unit view-space normal n.
rvec3 directional_intensity(const FrameLights& lights, const rvec3& n) {
  rvec3 intensity = lights.ambient;
  for (std::uint32_t i = 0; i < lights.directional_count; ++i) {
    const real lambert = std::max(dot(n, lights.direction[i]), real(0));
    intensity = intensity + lights.color[i] * lambert;
  }
  return intensity;
}

// The lit colour: c times the clamped light, then emissive on top (glTF adds it
// to the lit result), clamped again. With emissive zero this is c x light exactly.
rvec4 finish(const DrawTransform& t, const rvec4& c, const rvec3& intensity) {
  return rvec4(clamp01(c.x * clamp01(intensity.x) + t.emissive.x), clamp01(c.y * clamp01(intensity.y) + t.emissive.y),
               clamp01(c.z * clamp01(intensity.z) + t.emissive.z), c.w);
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
  return t;
}

rvec4 unlit_color(const DrawTransform& t, const rvec4& color) {
  return rvec4(clamp01(t.base_color.x * color.x), clamp01(t.base_color.y * color.y),
               clamp01(t.base_color.z * color.z), clamp01(t.base_color.w * color.w));
}

// Each factor (Lambert, window, cone) is in [0, 1] and scales colour / d / d last,
// so that no step needs the small number 1 / d^2 (vertex_stage.h).
rvec3 local_light_color(const LocalLight& light, const rvec3& p, const rvec3& n) {
  const rvec3 none(real(0));
  const rvec3 to_light = light.position - p;
  const real distance = length(to_light);
  if (!(distance > real(0))) return none;  // at the light: no direction to light from
  const rvec3 l = to_light / distance;
  real factor = std::max(dot(n, l), real(0));
  const real d = std::max(distance, real(min_light_distance));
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

rvec4 light_color(const DrawTransform& t, const FrameLights& lights, const rvec3& position, const rvec3& normal,
                  const rvec4& color) {
  const rvec4 c = unlit_color(t, color);
  if (!t.lit) return c;
  const rvec3 n = normalize(t.normal_to_view * normal);
  rvec3 intensity = directional_intensity(lights, n);
  if (lights.local_count > 0) {
    const rvec3 p(t.model_view * rvec4(position.x, position.y, position.z, real(1)));
    for (std::uint32_t i = 0; i < lights.local_count; ++i) intensity = intensity + local_light_color(lights.local[i], p, n);
  }
  return finish(t, c, intensity);
}

void transform_vertices(const SoftMesh& mesh, const DrawTransform& t, const FrameLights& lights, bool flat,
                        ClipVertex* out) {
  const rvec4 white(real(1), real(1), real(1), real(1));
  const bool has_normals = !mesh.normals.empty();
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    ClipVertex& o = out[v];
    const rvec3& p = mesh.positions[v];
    o.position = t.model_view_projection * rvec4(p.x, p.y, p.z, real(1));
    const rvec4 base = mesh.colors.empty() ? white : mesh.colors[v];
    // Flat shading lights each face later, from its face normal.
    rvec4 c = base;
    if (!flat) c = (t.lit && has_normals) ? light_color(t, lights, p, mesh.normals[v], base) : unlit_color(t, base);
    o.varyings[varying_r] = c.x;
    o.varyings[varying_g] = c.y;
    o.varyings[varying_b] = c.z;
    o.varyings[varying_a] = c.w;
    const rvec2 uv = mesh.texcoords.empty() ? rvec2(real(0), real(0)) : mesh.texcoords[v];
    o.varyings[varying_u] = uv.x;
    o.varyings[varying_v] = uv.y;
  }
}

}  // namespace facet::soft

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

}  // namespace

FrameLights prepare_lights(const LightSet& set, const glm::mat4& view) {
  FrameLights out;
  glm::vec3 ambient(0.0f);
  const glm::mat3 view3(view);
  for (std::uint32_t i = 0; i < set.count && i < max_lights; ++i) {
    const LightDesc& l = set.lights[i];
    if (l.type == LightType::ambient) {
      ambient += l.color;
      continue;
    }
    out.direction[out.directional_count] = unit_or_zero(view3 * -l.direction);
    out.color[out.directional_count] = to_real(l.color);
    ++out.directional_count;
  }
  out.ambient = to_real(ambient);
  return out;
}

DrawTransform prepare_draw(const CameraDesc& camera, const glm::mat4& model, const MaterialDesc& material) {
  const glm::mat4 model_view = camera.view * model;
  DrawTransform t;
  t.model_view_projection = to_real(camera.projection * model_view);
  t.normal_to_view = to_real(glm::transpose(glm::inverse(glm::mat3(model_view))));
  t.base_color = to_real(material.base_color);
  t.lit = !material.unlit;
  return t;
}

rvec4 unlit_color(const DrawTransform& t, const rvec4& color) {
  return rvec4(clamp01(t.base_color.x * color.x), clamp01(t.base_color.y * color.y),
               clamp01(t.base_color.z * color.z), clamp01(t.base_color.w * color.w));
}

rvec4 light_color(const DrawTransform& t, const FrameLights& lights, const rvec3& normal, const rvec4& color) {
  const rvec4 c = unlit_color(t, color);
  if (!t.lit) return c;
  const rvec3 n = normalize(t.normal_to_view * normal);
  rvec3 intensity = lights.ambient;
  for (std::uint32_t i = 0; i < lights.directional_count; ++i) {
    const real lambert = std::max(dot(n, lights.direction[i]), real(0));
    intensity = intensity + lights.color[i] * lambert;
  }
  return rvec4(c.x * clamp01(intensity.x), c.y * clamp01(intensity.y), c.z * clamp01(intensity.z), c.w);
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
    if (!flat) c = (t.lit && has_normals) ? light_color(t, lights, mesh.normals[v], base) : unlit_color(t, base);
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

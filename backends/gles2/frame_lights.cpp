#include "backends/gles2/frame_lights.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

namespace facet::gles2 {
namespace {

glm::vec3 unit_or_zero(const glm::vec3& v) {
  const float length = std::sqrt(glm::dot(v, v));
  return length > 0.0f ? v / length : glm::vec3(0.0f);
}

}  // namespace

FrameLights prepare_lights(const LightSet& set, const glm::mat4& view) {
  FrameLights out;
  const glm::mat3 view3(view);
  for (std::uint32_t i = 0; i < set.count && i < max_lights; ++i) {
    const LightDesc& l = set.lights[i];
    switch (l.type) {
      case LightType::ambient: out.ambient += l.color; break;
      case LightType::directional: {
        const int k = out.directional_count++;
        out.directional[2 * k] = glm::vec4(unit_or_zero(view3 * -l.direction), 0.0f);
        out.directional[2 * k + 1] = glm::vec4(l.color, 0.0f);
        break;
      }
      case LightType::point: {
        const int k = out.point_count++;
        out.point[2 * k] = glm::vec4(glm::vec3(view * glm::vec4(l.position, 1.0f)), l.range);
        out.point[2 * k + 1] = glm::vec4(l.color, 0.0f);
        break;
      }
      case LightType::spot: {
        const int k = out.spot_count++;
        const float scale = 1.0f / std::max(l.inner_cone_cos - l.outer_cone_cos, 0.001f);
        out.spot[3 * k] = glm::vec4(glm::vec3(view * glm::vec4(l.position, 1.0f)), l.range);
        out.spot[3 * k + 1] = glm::vec4(l.color, scale);
        out.spot[3 * k + 2] = glm::vec4(unit_or_zero(view3 * -l.direction), l.outer_cone_cos);
        break;
      }
    }
  }
  return out;
}

}  // namespace facet::gles2

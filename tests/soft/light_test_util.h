// Light descriptors for the lighting tests, written the way the tests read.
#pragma once

#include <initializer_list>

#include "runtime/backend/backend.h"

namespace facet::test {

inline LightSet set_of(std::initializer_list<LightDesc> lights) {
  LightSet set;
  for (const LightDesc& l : lights) set.lights[set.count++] = l;
  return set;
}

// A directional light shining towards -toward (toward: from the surface to the light).
inline LightDesc directional(glm::vec3 toward, glm::vec3 color) { return {LightType::directional, color, -toward}; }

inline LightDesc point_light(glm::vec3 position, glm::vec3 color, float range = 0.0f) {
  LightDesc l;
  l.type = LightType::point;
  l.position = position;
  l.color = color;
  l.range = range;
  return l;
}

inline LightDesc spot_light(glm::vec3 position, glm::vec3 direction, glm::vec3 color, float inner_cos,
                            float outer_cos) {
  LightDesc l = point_light(position, color);
  l.type = LightType::spot;
  l.direction = direction;
  l.inner_cone_cos = inner_cos;
  l.outer_cone_cos = outer_cos;
  return l;
}

}  // namespace facet::test

// A frame's lights as the shaders take them (shader_source.cpp): moved into
// view space once per frame and packed into vec4s by kind, so that every
// program gets them with one glUniform4fv per kind.
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "runtime/backend/backend.h"

namespace facet::gles2 {

// The frame's lights in view space, packed as the shaders take them
// (shader_source.cpp): vec4s per light, by kind.
struct FrameLights {
  glm::vec4 directional[2 * max_lights];
  glm::vec4 point[2 * max_lights];
  glm::vec4 spot[3 * max_lights];
  glm::vec3 ambient{0.0f};
  std::uint8_t directional_count = 0, point_count = 0, spot_count = 0;
};

// The set's lights, at most max_lights, in the view space of `view`.
FrameLights prepare_lights(const LightSet& set, const glm::mat4& view);

}  // namespace facet::gles2

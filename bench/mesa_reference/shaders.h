// The GLSL ES 1.00 program of the Mesa reference: facet's material contract
// (runtime/render/backend.h, backends/soft/vertex_stage.cpp) written as shaders so
// that Mesa draws what the software backend should.
//
// Vertex: per-vertex (Gouraud) lighting in view space. I = ambient + each
// directional light's colour * max(n.l, 0) + each point/spot light's colour / d^2
// * max(n.l, 0) * window * cone (KHR_lights_punctual; d at least 1/16, the window
// clamp(1 - (d/range)^4, 0, 1), the cone clamp((cos - outer) / (inner - outer))^2);
// c = clamp(clamp(base * vertex colour) * clamp(I, 0, 1) + emissive, 0, 1), alpha
// clamp(base.a * vertex alpha); unlit, or no normals: base * vertex colour.
// Fragment: the colour interpolated perspective-correct; the base colour texel as
// sampled (filtered on its stored values), its rgb decoded sRGB -> linear with the
// exact formula, times the colour, alpha times texel alpha; MASK's alpha test; the
// result encoded linear -> sRGB with the exact formula. u_linear skips both
// transfer functions (facet's output before the sRGB pipeline, and the peers' setup).
#pragma once

#include <GLES2/gl2.h>

#include "runtime/core/error.h"
#include "runtime/render/backend.h"

namespace facet::mesa_reference {

// Attribute locations, bound before linking.
enum Attribute : GLuint { attribute_position = 0, attribute_normal, attribute_color, attribute_texcoord };

// The most lights of each kind the shader takes: facet's max_lights.
inline constexpr int shader_max_lights = static_cast<int>(max_lights);

struct ShaderProgram {
  GLuint program = 0;
  // Per draw.
  GLint model_view_projection = -1, model_view = -1, normal_to_view = -1;
  GLint base_color = -1, emissive = -1, lit = -1, textured = -1, alpha_cutoff = -1;
  // Per frame.
  GLint linear = -1, ambient = -1, directional_count = -1, directional_direction = -1, directional_color = -1;
  GLint local_count = -1, local_position = -1, local_color = -1, local_range = -1, local_toward = -1,
        local_cone = -1;
};

// device_unavailable with the compiler's or linker's log when the driver refuses
// the program.
Result<ShaderProgram> build_shader_program();

}  // namespace facet::mesa_reference

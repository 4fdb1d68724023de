#include "bench/mesa_reference/shaders.h"

#include <string>

namespace facet::mesa_reference {
namespace {

static_assert(shader_max_lights == 8, "the vertex shader's MAX_LIGHTS is 8");

// Loops run to a constant bound and break at the count: GLSL ES 1.00 (appendix A)
// allows only constant loop bounds.
constexpr const char* vertex_source = R"(
#define MAX_LIGHTS 8
attribute vec3 a_position;
attribute vec3 a_normal;
attribute vec4 a_color;
attribute vec2 a_texcoord;
uniform mat4 u_model_view_projection;
uniform mat4 u_model_view;
uniform mat3 u_normal_to_view;
uniform vec4 u_base_color;
uniform vec3 u_emissive;
uniform bool u_lit;  // a lit material and a mesh with normals
uniform vec3 u_ambient;
uniform int u_directional_count;
uniform vec3 u_directional_direction[MAX_LIGHTS];  // view space, towards the light
uniform vec3 u_directional_color[MAX_LIGHTS];
uniform int u_local_count;
uniform vec3 u_local_position[MAX_LIGHTS];  // view space
uniform vec3 u_local_color[MAX_LIGHTS];
uniform float u_local_range[MAX_LIGHTS];    // 0: no window
uniform vec3 u_local_toward[MAX_LIGHTS];    // spot: view space, towards the light; point: 0
uniform vec2 u_local_cone[MAX_LIGHTS];      // spot: (outer cosine, 1 / (inner - outer))
varying vec4 v_color;
varying vec2 v_texcoord;

vec3 local_light(int i, vec3 p, vec3 n) {
  vec3 to_light = u_local_position[i] - p;
  float distance = length(to_light);
  if (!(distance > 0.0)) return vec3(0.0);
  vec3 l = to_light / distance;
  float factor = max(dot(n, l), 0.0);
  float d = max(distance, 0.0625);
  if (u_local_range[i] > 0.0) {
    float r = d / u_local_range[i];
    if (r >= 1.0) return vec3(0.0);
    factor *= 1.0 - r * r * r * r;
  }
  if (dot(u_local_toward[i], u_local_toward[i]) > 0.0) {
    float cone = clamp((dot(u_local_toward[i], l) - u_local_cone[i].x) * u_local_cone[i].y, 0.0, 1.0);
    factor *= cone * cone;
  }
  return u_local_color[i] / d / d * factor;
}

vec3 intensity(vec3 p, vec3 n) {
  vec3 light = u_ambient;
  for (int i = 0; i < MAX_LIGHTS; ++i) {
    if (i >= u_directional_count) break;
    light += u_directional_color[i] * max(dot(n, u_directional_direction[i]), 0.0);
  }
  for (int i = 0; i < MAX_LIGHTS; ++i) {
    if (i >= u_local_count) break;
    light += local_light(i, p, n);
  }
  return light;
}

void main() {
  gl_Position = u_model_view_projection * vec4(a_position, 1.0);
  gl_PointSize = 1.0;
  vec4 c = clamp(u_base_color * a_color, 0.0, 1.0);
  if (u_lit) {
    vec3 n = normalize(u_normal_to_view * a_normal);
    vec3 p = (u_model_view * vec4(a_position, 1.0)).xyz;
    c.rgb = clamp(c.rgb * clamp(intensity(p, n), 0.0, 1.0) + u_emissive, 0.0, 1.0);
  }
  v_color = c;
  v_texcoord = a_texcoord;
}
)";

constexpr const char* fragment_source = R"(
precision highp float;
uniform sampler2D u_texture;
uniform bool u_textured;
uniform bool u_linear;
uniform float u_alpha_cutoff;  // 0: no alpha test
varying vec4 v_color;
varying vec2 v_texcoord;

// IEC 61966-2-1, exactly.
vec3 srgb_to_linear(vec3 s) {
  vec3 low = s / 12.92;
  vec3 high = pow((s + 0.055) / 1.055, vec3(2.4));
  return vec3(s.r <= 0.04045 ? low.r : high.r, s.g <= 0.04045 ? low.g : high.g, s.b <= 0.04045 ? low.b : high.b);
}

vec3 linear_to_srgb(vec3 l) {
  l = clamp(l, 0.0, 1.0);
  vec3 low = 12.92 * l;
  vec3 high = 1.055 * pow(l, vec3(1.0 / 2.4)) - 0.055;
  return vec3(l.r <= 0.0031308 ? low.r : high.r, l.g <= 0.0031308 ? low.g : high.g,
              l.b <= 0.0031308 ? low.b : high.b);
}

void main() {
  vec4 c = v_color;
  if (u_textured) {
    vec4 texel = texture2D(u_texture, v_texcoord);
    vec3 rgb = u_linear ? texel.rgb : srgb_to_linear(texel.rgb);
    c = vec4(c.rgb * rgb, c.a * texel.a);
  }
  if (c.a < u_alpha_cutoff) discard;
  gl_FragColor = u_linear ? c : vec4(linear_to_srgb(c.rgb), c.a);
}
)";

Result<GLuint> compile(GLenum type, const char* source, const char* what) {
  const GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint compiled = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
  if (compiled) return shader;
  char log[2048] = {};
  glGetShaderInfoLog(shader, sizeof log, nullptr, log);
  glDeleteShader(shader);
  return make_error(ErrorCode::device_unavailable, std::string("glCompileShader(") + what + "): " + log);
}

Status link(GLuint program) {
  glBindAttribLocation(program, attribute_position, "a_position");
  glBindAttribLocation(program, attribute_normal, "a_normal");
  glBindAttribLocation(program, attribute_color, "a_color");
  glBindAttribLocation(program, attribute_texcoord, "a_texcoord");
  glLinkProgram(program);
  GLint linked = GL_FALSE;
  glGetProgramiv(program, GL_LINK_STATUS, &linked);
  if (linked) return {};
  char log[2048] = {};
  glGetProgramInfoLog(program, sizeof log, nullptr, log);
  return make_error(ErrorCode::device_unavailable, std::string("glLinkProgram: ") + log);
}

void find_uniforms(ShaderProgram& p) {
  const GLuint g = p.program;
  p.model_view_projection = glGetUniformLocation(g, "u_model_view_projection");
  p.model_view = glGetUniformLocation(g, "u_model_view");
  p.normal_to_view = glGetUniformLocation(g, "u_normal_to_view");
  p.base_color = glGetUniformLocation(g, "u_base_color");
  p.emissive = glGetUniformLocation(g, "u_emissive");
  p.lit = glGetUniformLocation(g, "u_lit");
  p.textured = glGetUniformLocation(g, "u_textured");
  p.alpha_cutoff = glGetUniformLocation(g, "u_alpha_cutoff");
  p.linear = glGetUniformLocation(g, "u_linear");
  p.ambient = glGetUniformLocation(g, "u_ambient");
  p.directional_count = glGetUniformLocation(g, "u_directional_count");
  p.directional_direction = glGetUniformLocation(g, "u_directional_direction");
  p.directional_color = glGetUniformLocation(g, "u_directional_color");
  p.local_count = glGetUniformLocation(g, "u_local_count");
  p.local_position = glGetUniformLocation(g, "u_local_position");
  p.local_color = glGetUniformLocation(g, "u_local_color");
  p.local_range = glGetUniformLocation(g, "u_local_range");
  p.local_toward = glGetUniformLocation(g, "u_local_toward");
  p.local_cone = glGetUniformLocation(g, "u_local_cone");
}

}  // namespace

Result<ShaderProgram> build_shader_program() {
  const Result<GLuint> vertex = compile(GL_VERTEX_SHADER, vertex_source, "vertex");
  if (!vertex) return vertex.error();
  const Result<GLuint> fragment = compile(GL_FRAGMENT_SHADER, fragment_source, "fragment");
  if (!fragment) {
    glDeleteShader(*vertex);
    return fragment.error();
  }
  ShaderProgram p;
  p.program = glCreateProgram();
  glAttachShader(p.program, *vertex);
  glAttachShader(p.program, *fragment);
  const Status linked = link(p.program);
  glDeleteShader(*vertex);  // the program keeps them while it lives
  glDeleteShader(*fragment);
  if (!linked) {
    glDeleteProgram(p.program);
    return linked.error();
  }
  find_uniforms(p);
  return p;
}

}  // namespace facet::mesa_reference

#include "backends/gles2/shader_cache.h"

#include <algorithm>
#include <cstdio>

#include "runtime/backend/backend.h"

namespace facet::gles2 {
namespace {

// One past the last location a morph attribute may take: a position and a
// normal for each of the most targets a mesh has.
constexpr GLint morph_locations_end = GLint(attribute_morph_first + 2 * max_morph_targets);

std::string info_log(GLuint object, bool program) {
  GLint length = 0;
  if (program) glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
  else glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
  std::string log(static_cast<std::size_t>(length > 1 ? length : 1), '\0');
  if (program) glGetProgramInfoLog(object, length, nullptr, log.data());
  else glGetShaderInfoLog(object, length, nullptr, log.data());
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log.empty() ? "(no log)" : log;
}

Result<GLuint> compile(GLenum stage, const std::string& source, const std::string& what) {
  const GLuint shader = glCreateShader(stage);
  const char* text = source.c_str();
  glShaderSource(shader, 1, &text, nullptr);
  glCompileShader(shader);
  GLint compiled = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &compiled);
  if (compiled) return shader;
  const std::string log = info_log(shader, false);
  glDeleteShader(shader);
  return make_error(ErrorCode::unsupported, std::string("gles2: the ") +
                                                (stage == GL_VERTEX_SHADER ? "vertex" : "fragment") + " shader of [" +
                                                what + "] does not compile: " + log);
}

void bind_attributes(GLuint program) {
  glBindAttribLocation(program, attribute_position, "a_position");
  glBindAttribLocation(program, attribute_normal, "a_normal");
  glBindAttribLocation(program, attribute_color, "a_color");
  glBindAttribLocation(program, attribute_texcoord, "a_texcoord");
  glBindAttribLocation(program, attribute_light_position, "a_light_position");
  glBindAttribLocation(program, attribute_joints, "a_joints");
  glBindAttribLocation(program, attribute_weights, "a_weights");
  // Only locations the driver has: a location past them is an error even for
  // a name the program lacks.
  GLint most = 0;
  glGetIntegerv(GL_MAX_VERTEX_ATTRIBS, &most);
  for (GLint location = attribute_morph_first; location < std::min(most, morph_locations_end); ++location) {
    char name[16];
    std::snprintf(name, sizeof name, "a_morph%d", int(location - attribute_morph_first));
    glBindAttribLocation(program, GLuint(location), name);
  }
}

void find_uniforms(ShaderProgram& p) {
  const GLuint g = p.program;
  p.model_view_projection = glGetUniformLocation(g, "u_model_view_projection");
  p.viewport = glGetUniformLocation(g, "u_viewport");
  p.model_view = glGetUniformLocation(g, "u_model_view");
  p.normal_to_view = glGetUniformLocation(g, "u_normal_to_view");
  p.base_color = glGetUniformLocation(g, "u_base_color");
  p.point_size = glGetUniformLocation(g, "u_point_size");
  p.perspective = glGetUniformLocation(g, "u_perspective");
  p.ambient = glGetUniformLocation(g, "u_ambient");
  p.emissive = glGetUniformLocation(g, "u_emissive");
  p.specular = glGetUniformLocation(g, "u_specular");
  p.directional = glGetUniformLocation(g, "u_directional");
  p.point = glGetUniformLocation(g, "u_point");
  p.spot = glGetUniformLocation(g, "u_spot");
  p.texture = glGetUniformLocation(g, "u_texture");
  p.texture_srgb = glGetUniformLocation(g, "u_texture_srgb");
  p.texture_size = glGetUniformLocation(g, "u_texture_size");
  p.alpha_cutoff = glGetUniformLocation(g, "u_alpha_cutoff");
  p.joints = glGetUniformLocation(g, "u_joints");
  p.morph_weights = glGetUniformLocation(g, "u_morph_weights");
}

}  // namespace

Result<ShaderProgram> build_program(const std::string& vertex_source, const std::string& fragment_source,
                                    const std::string& what) {
  const Result<GLuint> vertex = compile(GL_VERTEX_SHADER, vertex_source, what);
  if (!vertex) return vertex.error();
  const Result<GLuint> fragment = compile(GL_FRAGMENT_SHADER, fragment_source, what);
  if (!fragment) {
    glDeleteShader(*vertex);
    return fragment.error();
  }
  ShaderProgram p;
  p.program = glCreateProgram();
  glAttachShader(p.program, *vertex);
  glAttachShader(p.program, *fragment);
  bind_attributes(p.program);
  glLinkProgram(p.program);
  glDeleteShader(*vertex);  // the program keeps them while it lives
  glDeleteShader(*fragment);
  GLint linked = GL_FALSE;
  glGetProgramiv(p.program, GL_LINK_STATUS, &linked);
  if (!linked) {
    const std::string log = info_log(p.program, true);
    glDeleteProgram(p.program);
    return make_error(ErrorCode::unsupported, "gles2: the program of [" + what + "] does not link: " + log);
  }
  find_uniforms(p);
  // The sampler reads texture unit 0, once for the program's life.
  if (p.texture >= 0) {
    glUseProgram(p.program);
    glUniform1i(p.texture, 0);
  }
  return p;
}

Result<ShaderProgram*> ShaderCache::get(const ShaderFeatures& features) {
  for (ShaderProgram& p : programs_)
    if (p.features == features) return &p;
  Result<ShaderProgram> built =
      build_program(vertex_shader_source(features), fragment_shader_source(features), describe(features));
  if (!built) return built.error();
  built->features = features;
  programs_.push_back(*built);
  ++built_;
  return &programs_.back();
}

void ShaderCache::clear(bool context_alive) {
  if (context_alive)
    for (const ShaderProgram& p : programs_) glDeleteProgram(p.program);
  programs_.clear();
}

}  // namespace facet::gles2

#include "backends/gles2/gl_caps.h"

#include <GLES2/gl2.h>
#include <GLES2/gl2ext.h>

#include <algorithm>
#include <cstring>

namespace facet::gles2 {
namespace {

std::uint32_t get_uint(GLenum name) {
  GLint value = 0;
  glGetIntegerv(name, &value);
  return static_cast<std::uint32_t>(std::max(value, 0));
}

std::string get_string(GLenum name) {
  const GLubyte* text = glGetString(name);
  return text ? reinterpret_cast<const char*>(text) : "unknown";
}

// highp in fragment shaders is optional in ES 2.0; a precision of 0 bits says
// the driver has none (OpenGL ES 2.0.25, 6.1.8).
bool fragment_highp() {
  GLint range[2] = {0, 0};
  GLint precision = 0;
  glGetShaderPrecisionFormat(GL_FRAGMENT_SHADER, GL_HIGH_FLOAT, range, &precision);
  return precision > 0;
}

std::uint32_t driver_extensions(GlApi api) {
  const char* list = reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS));
  std::uint32_t found = 0;
  // Desktop GL 2.1+ has 32-bit indices, any texture size and 24-bit depth in core.
  const bool desktop = api == GlApi::desktop_gl;
  if (desktop || names_extension(list, "GL_OES_element_index_uint")) found |= extension_element_index_uint;
  if (desktop || names_extension(list, "GL_OES_texture_npot")) found |= extension_texture_npot;
  if (desktop || names_extension(list, "GL_OES_depth24")) found |= extension_depth24;
  if (names_extension(list, "GL_EXT_texture_filter_anisotropic")) found |= extension_texture_filter_anisotropic;
  if (fragment_highp()) found |= extension_fragment_highp;
  // Desktop GL has derivatives in core; Mesa takes the ES directive there too.
  if (desktop || names_extension(list, "GL_OES_standard_derivatives")) found |= extension_standard_derivatives;
  return found;
}

Gles2Limits driver_limits() {
  Gles2Limits l;
  l.vertex_attributes = get_uint(GL_MAX_VERTEX_ATTRIBS);
  l.vertex_uniform_vectors = get_uint(GL_MAX_VERTEX_UNIFORM_VECTORS);
  l.fragment_uniform_vectors = get_uint(GL_MAX_FRAGMENT_UNIFORM_VECTORS);
  l.varying_vectors = get_uint(GL_MAX_VARYING_VECTORS);
  l.texture_size = get_uint(GL_MAX_TEXTURE_SIZE);
  l.renderbuffer_size = get_uint(GL_MAX_RENDERBUFFER_SIZE);
  return l;
}

}  // namespace

bool names_extension(const char* list, const char* extension) {
  if (!list) return false;
  const std::size_t length = std::strlen(extension);
  for (const char* p = std::strstr(list, extension); p; p = std::strstr(p + 1, extension))
    if ((p == list || p[-1] == ' ') && (p[length] == ' ' || p[length] == '\0')) return true;
  return false;
}

std::string extension_names(std::uint32_t extensions) {
  static constexpr struct {
    Gles2Extension bit;
    const char* name;
  } names[] = {
      {extension_element_index_uint, "OES_element_index_uint"},
      {extension_texture_npot, "OES_texture_npot"},
      {extension_depth24, "OES_depth24"},
      {extension_texture_filter_anisotropic, "EXT_texture_filter_anisotropic"},
      {extension_fragment_highp, "fragment_highp"},
      {extension_standard_derivatives, "OES_standard_derivatives"},
  };
  std::string text;
  for (const auto& n : names) {
    if (!(extensions & n.bit)) continue;
    if (!text.empty()) text += ' ';
    text += n.name;
  }
  return text;
}

Gles2Limits es2_minimum_limits(const Gles2Limits& driver) {
  Gles2Limits l;
  l.vertex_attributes = 8;
  l.vertex_uniform_vectors = 128;
  l.fragment_uniform_vectors = 16;
  l.varying_vectors = 8;
  l.texture_size = driver.texture_size;
  l.renderbuffer_size = driver.renderbuffer_size;
  return l;
}

GlCaps query_caps(GlApi api, std::uint32_t disabled, bool strict) {
  GlCaps caps;
  caps.renderer = get_string(GL_RENDERER);
  caps.version = get_string(GL_VERSION);
  const Gles2Limits driver = driver_limits();
  caps.limits = strict ? es2_minimum_limits(driver) : driver;
  caps.extensions = strict ? 0u : driver_extensions(api) & ~disabled;
  if (caps.has(extension_texture_filter_anisotropic)) {
    GLfloat most = 1.0f;
    glGetFloatv(GL_MAX_TEXTURE_MAX_ANISOTROPY_EXT, &most);
    caps.max_anisotropy = most;
  }
  return caps;
}

}  // namespace facet::gles2

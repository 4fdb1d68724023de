#include "backends/gles2/gl_enums.h"

namespace facet::gles2 {

GLenum gl_compare(CompareFunc f) {
  switch (f) {
    case CompareFunc::less: return GL_LESS;
    case CompareFunc::lequal: return GL_LEQUAL;
    case CompareFunc::equal: return GL_EQUAL;
    case CompareFunc::gequal: return GL_GEQUAL;
    case CompareFunc::greater: return GL_GREATER;
    case CompareFunc::notequal: return GL_NOTEQUAL;
    case CompareFunc::always: return GL_ALWAYS;
    case CompareFunc::never: return GL_NEVER;
  }
  return GL_LESS;
}

GLenum gl_mode(PrimitiveTopology t) {
  switch (t) {
    case PrimitiveTopology::triangles: return GL_TRIANGLES;
    case PrimitiveTopology::lines: return GL_LINES;
    case PrimitiveTopology::points: return GL_POINTS;
  }
  return GL_TRIANGLES;
}

}  // namespace facet::gles2

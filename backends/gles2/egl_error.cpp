#include "backends/gles2/egl_error.h"

#include <cstdio>
#include <string>

namespace facet::gles2 {

Error egl_error(const char* call, EGLint code) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%04X", static_cast<unsigned>(code));
  return make_error(ErrorCode::device_unavailable, std::string("EGL: ") + call + " failed (EGL error " + text + ")");
}

Error egl_error(const char* call) { return egl_error(call, eglGetError()); }

}  // namespace facet::gles2

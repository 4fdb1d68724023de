#include "backends/gles2/egl_target_context.h"

#include "backends/gles2/egl_error.h"

namespace facet::gles2 {

Status EglTargetContext::make_current() {
  if (eglMakeCurrent(desc_.display, desc_.surface, desc_.surface, desc_.context)) return {};
  const EGLint code = eglGetError();
  if (code == EGL_CONTEXT_LOST) lost_ = true;
  return egl_error("eglMakeCurrent of the display's window surface", code);
}

Status EglTargetContext::recreate() {
  return make_error(ErrorCode::device_unavailable,
                    "EGL: the display's context was lost; it is the display's to make again (open the display again)");
}

}  // namespace facet::gles2

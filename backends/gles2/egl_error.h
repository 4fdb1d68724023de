// An EGL call's failure as facet's error: device_unavailable, the call named
// with its EGL error code in hex (EGL 1.5 3.1: eglGetError).
#pragma once

#include <EGL/egl.h>

#include "runtime/core/error.h"

namespace facet::gles2 {

Error egl_error(const char* call, EGLint code);
// With eglGetError()'s code, read now.
Error egl_error(const char* call);

}  // namespace facet::gles2

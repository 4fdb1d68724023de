// The GL context a Gles2Backend renders with: made current before every frame,
// recreated after it is lost. Two kinds exist: EglContext (egl_context.h: a
// headless EGL display, later GBM/DRM and X11 window surfaces) and OsMesaContext
// (osmesa_context.h: Mesa's off-screen desktop-GL context, in its own library so
// its GL symbols never meet libGLESv2's). A headless context needs no surface
// of any size: the backend draws into a framebuffer object of its own. A
// context whose default framebuffer is a screen (a display's EGL window
// surface, or a pbuffer standing in for one in tests) says so with screen():
// the backend then draws its frames there (gles2_backend.h).
#pragma once

#include <cstdint>
#include <memory>

#include "runtime/backend/rotation.h"
#include "runtime/core/error.h"

namespace facet::gles2 {

enum class GlApi : std::uint8_t {
  gles2 = 0,   // OpenGL ES 2.0: shaders are GLSL ES 1.00 as written
  desktop_gl,  // desktop GL 2.1+ with ARB_ES2_compatibility (OSMesa): the same
               // GLSL ES 1.00 shaders; point sizes need GL_VERTEX_PROGRAM_POINT_SIZE
};

// A default framebuffer that is a screen: the logical image's size, and the
// panel's turn (the framebuffer is width x height, swapped for 90 and 270).
struct ScreenSurface {
  std::int32_t width = 0, height = 0;
  Rotation rotation = Rotation::none;
};

class GlContext {
 public:
  virtual ~GlContext() = default;
  // "EGL surfaceless", "EGL pbuffer", "OSMesa", ...: named in messages and --stats.
  virtual const char* name() const = 0;
  virtual GlApi api() const = 0;
  // Makes the context current on the calling thread. ErrorCode::device_unavailable
  // with the call's name when it fails; lost() then says whether it was lost.
  virtual Status make_current() = 0;
  // Whether the context was lost (EGL_CONTEXT_LOST, a GPU reset): every GL object
  // made in it is gone.
  virtual bool lost() const = 0;
  // Destroys the context and makes a new one, current: what a lost context needs,
  // and what tests call to lose one on purpose. Every GL name made before is invalid.
  virtual Status recreate() = 0;
  // Counts creations: 1 after the first, +1 for each recreate(). A backend whose
  // resources were made under another generation uploads them again.
  virtual std::uint32_t generation() const = 0;
  // The screen its default framebuffer is; nullptr for a headless context.
  virtual const ScreenSurface* screen() const { return nullptr; }
};

// The library's headless context, made current: EglContext in facet::gles2,
// OsMesaContext in facet::gles2_osmesa. device_unavailable, naming the call,
// where none can be had.
Result<std::unique_ptr<GlContext>> create_headless_context();

}  // namespace facet::gles2

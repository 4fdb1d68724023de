#include "bench/mesa_reference/egl_context.h"

#include <EGL/eglext.h>
#include <GLES2/gl2ext.h>
#include <cstdio>
#include <cstring>

#include "runtime/core/check.h"

namespace facet::mesa_reference {
namespace {

Error egl_error(const char* call) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04X", static_cast<unsigned>(eglGetError()));
  return make_error(ErrorCode::device_unavailable, std::string(call) + " failed (EGL error " + code + ")");
}

bool names_extension(const char* list, const char* extension) {
  if (!list) return false;
  const std::size_t length = std::strlen(extension);
  for (const char* p = std::strstr(list, extension); p; p = std::strstr(p + 1, extension))
    if ((p == list || p[-1] == ' ') && (p[length] == ' ' || p[length] == '\0')) return true;
  return false;
}

// The surfaceless platform needs no window system, X server or GPU; older Mesa
// or other vendors' EGL only offer the default display.
EGLDisplay open_display() {
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (names_extension(client_extensions, "EGL_MESA_platform_surfaceless")) {
    const auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display) {
      const EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (display != EGL_NO_DISPLAY) return display;
    }
  }
  return eglGetDisplay(EGL_DEFAULT_DISPLAY);
}

}  // namespace

Result<std::unique_ptr<EglContext>> EglContext::create(std::int32_t width, std::int32_t height) {
  std::unique_ptr<EglContext> context(new EglContext());
  if (Status s = context->init_display(); !s) return s.error();
  if (Status s = context->init_context(); !s) return s.error();
  if (Status s = context->init_framebuffer(width, height); !s) return s.error();
  return context;
}

Status EglContext::init_display() {
  display_ = open_display();
  if (display_ == EGL_NO_DISPLAY) return egl_error("eglGetPlatformDisplayEXT/eglGetDisplay");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display_, &major, &minor)) {
    display_ = EGL_NO_DISPLAY;  // nothing to terminate
    return egl_error("eglInitialize");
  }
  if (!eglBindAPI(EGL_OPENGL_ES_API)) return egl_error("eglBindAPI(EGL_OPENGL_ES_API)");
  return {};
}

Status EglContext::init_context() {
  if (!names_extension(eglQueryString(display_, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context"))
    return make_error(ErrorCode::device_unavailable, "eglQueryString: the display lacks EGL_KHR_surfaceless_context");
  // Surface type 0: any config, since nothing is ever drawn to an EGL surface.
  const EGLint config_attributes[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES2_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!eglChooseConfig(display_, config_attributes, &config, 1, &configs)) return egl_error("eglChooseConfig");
  if (configs == 0) return make_error(ErrorCode::device_unavailable, "eglChooseConfig: no OpenGL ES 2.0 config");
  const EGLint context_attributes[] = {EGL_CONTEXT_CLIENT_VERSION, 2, EGL_NONE};
  context_ = eglCreateContext(display_, config, EGL_NO_CONTEXT, context_attributes);
  if (context_ == EGL_NO_CONTEXT) return egl_error("eglCreateContext(OpenGL ES 2.0)");
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_)) return egl_error("eglMakeCurrent");
  return {};
}

Status EglContext::init_framebuffer(std::int32_t width, std::int32_t height) {
  width_ = width;
  height_ = height;
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glGenRenderbuffers(1, &color_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8_OES, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_);
  glGenRenderbuffers(1, &depth_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_);
  const GLenum depth_format = has_extension("GL_OES_depth24") ? GL_DEPTH_COMPONENT24_OES : GL_DEPTH_COMPONENT16;
  glRenderbufferStorage(GL_RENDERBUFFER, depth_format, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return make_error(ErrorCode::device_unavailable, "glCheckFramebufferStatus: the " + std::to_string(width) + "x" +
                                                         std::to_string(height) + " RGBA8 framebuffer is incomplete");
  glViewport(0, 0, width, height);
  return {};
}

EglContext::~EglContext() {
  if (display_ == EGL_NO_DISPLAY) return;
  if (context_ != EGL_NO_CONTEXT) {
    glDeleteRenderbuffers(1, &depth_);
    glDeleteRenderbuffers(1, &color_);
    glDeleteFramebuffers(1, &framebuffer_);
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    eglDestroyContext(display_, context_);
  }
  eglTerminate(display_);
}

std::string EglContext::renderer() const {
  const GLubyte* name = glGetString(GL_RENDERER);
  return name ? reinterpret_cast<const char*>(name) : "unknown";
}

bool EglContext::has_extension(const char* extension) const {
  return names_extension(reinterpret_cast<const char*>(glGetString(GL_EXTENSIONS)), extension);
}

Image EglContext::read_pixels() const {
  Result<Image> image = Image::create(width_, height_, PixelFormat::abgr8888);
  FACET_CHECK(image.ok(), "read_pixels: no memory for the image");
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  // GL's rows go bottom to top; facet's images top to bottom.
  for (std::int32_t y = 0; y < height_; ++y)
    glReadPixels(0, height_ - 1 - y, width_, 1, GL_RGBA, GL_UNSIGNED_BYTE, image->row(y));
  return std::move(*image);
}

}  // namespace facet::mesa_reference

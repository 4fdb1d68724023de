#include "backends/gles2/osmesa_context.h"

#include <GL/osmesa.h>

#include <cstring>
#include <string>

#include "backends/gles2/gl_caps.h"

namespace facet::gles2 {
namespace {

Error osmesa_error(const std::string& what) {
  return make_error(ErrorCode::device_unavailable, "OSMesa (libOSMesa): " + what);
}

const char* gl_string(GLenum name) {
  const GLubyte* value = glGetString(name);
  return value ? reinterpret_cast<const char*>(value) : "";
}

// The backend's ES 2.0 calls that desktop GL 2.1 lacks (glClearDepthf,
// glDepthRangef, glGetShaderPrecisionFormat, the ES limits) come with this
// extension; Mesa exposes it in every compatibility context it makes.
Status check_es2_compatibility() {
  if (names_extension(gl_string(GL_EXTENSIONS), "GL_ARB_ES2_compatibility")) return {};
  return osmesa_error(std::string("the context (GL_VERSION \"") + gl_string(GL_VERSION) + "\", GL_RENDERER \"" +
                      gl_string(GL_RENDERER) + "\") lacks GL_ARB_ES2_compatibility, which the GLES2 backend needs");
}

}  // namespace

Result<std::unique_ptr<OsMesaContext>> OsMesaContext::create() {
  std::unique_ptr<OsMesaContext> context(new OsMesaContext());
  if (Status s = context->open(); !s) return s.error();
  return context;
}

OsMesaContext::~OsMesaContext() { close(); }

Status OsMesaContext::open() {
  // No depth, stencil or accumulation buffer: the backend's framebuffer object
  // has the depth it needs. The compatibility profile keeps GL_EXTENSIONS and
  // client-side state working as ES 2.0 code expects; Mesa gives its highest
  // compatibility version (4.5 on llvmpipe) for a request of 2.1.
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            0,
                            OSMESA_STENCIL_BITS,
                            0,
                            OSMESA_ACCUM_BITS,
                            0,
                            OSMESA_PROFILE,
                            OSMESA_COMPAT_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            2,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            1,
                            0};
  context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context_)
    return osmesa_error("OSMesaCreateContextAttribs(RGBA, compatibility profile, GL 2.1) failed: no context");
  if (Status s = make_current(); !s) {
    close();
    return s;
  }
  if (Status s = check_es2_compatibility(); !s) {
    close();
    return s;
  }
  ++generation_;
  return {};
}

void OsMesaContext::close() {
  if (!context_) return;
  // Unbind first, so that no thread is left with a destroyed context current.
  if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
  OSMesaDestroyContext(context_);
  context_ = nullptr;
}

Status OsMesaContext::make_current() {
  if (!context_) return osmesa_error("no context to make current (the last OSMesaCreateContextAttribs failed)");
  if (!OSMesaMakeCurrent(context_, &pixel_, GL_UNSIGNED_BYTE, 1, 1))
    return osmesa_error("OSMesaMakeCurrent(1x1 RGBA buffer) failed");
  return {};
}

Status OsMesaContext::recreate() {
  close();
  return open();
}

Result<std::unique_ptr<GlContext>> create_headless_context() {
  Result<std::unique_ptr<OsMesaContext>> context = OsMesaContext::create();
  if (!context) return context.error();
  return std::unique_ptr<GlContext>(std::move(*context));
}

}  // namespace facet::gles2

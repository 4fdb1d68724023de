#include <GLES2/gl2.h>

#include <algorithm>
#include <string>

#include "backends/gles2/backend_state.h"
#include "backends/gles2/screen_turn.h"
#include "runtime/backend/pixel_format.h"

namespace facet::gles2 {
namespace {

int samples_per_axis(AntiAliasing aa) {
  switch (aa) {
    case AntiAliasing::none: return 1;
    case AntiAliasing::grid2x2: return 2;
    case AntiAliasing::grid4x4: return 4;
  }
  return 0;
}

Rect scaled(const Rect& r, std::int32_t k) { return {r.x * k, r.y * k, r.width * k, r.height * k}; }

}  // namespace

Status Gles2Backend::do_begin_frame(const RenderTarget& target, const FrameDesc& frame) {
  State& st = *state_;
  const int k = samples_per_axis(frame.anti_aliasing);  // known: validate_frame_desc
  const std::int32_t width = target.color.width * k, height = target.color.height * k;
  if (Status s = st.check_size(width, height); !s) return s;
  if (Status s = st.make_current(); !s) return s;
  Status restored;
  if (st.generation != st.context->generation()) restored = st.restore();
  st.k = k;
  st.path = st.path_of(target);
  if (st.path == FramePath::screen_direct) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    st.place_on_screen(target);
  } else {
    if (Status s = st.prepare_framebuffer(target, width, height); !s) return s;
    st.place_viewport(target);
  }
  st.clear(target, frame);
  st.set_line_width();

  st.target = target;
  st.frame = frame;
  const ScreenSurface* screen = st.context->screen();
  st.projection = clip_turn(st.path == FramePath::screen_direct, screen ? screen->rotation : Rotation::none) *
                  frame.camera.projection;
  st.lights = prepare_lights(frame.lights, frame.camera.view);
  ++st.frame_id;
  st.stats = {};
  st.frame_failure = {};
  st.frame_failure.keep(std::move(restored));
  return {};
}

Status Gles2Backend::State::check_size(std::int32_t width, std::int32_t height) const {
  if (std::uint32_t(std::max(width, height)) <= caps.limits.renderbuffer_size) return {};
  return make_error(ErrorCode::out_of_range, "gles2: a " + std::to_string(width) + "x" + std::to_string(height) +
                                                 " framebuffer is larger than the driver's limit of " +
                                                 std::to_string(caps.limits.renderbuffer_size));
}

Status Gles2Backend::State::prepare_framebuffer(const RenderTarget& target, std::int32_t width, std::int32_t height) {
  const bool depth24 = target.depth.format == DepthFormat::d32 && caps.has(extension_depth24);
  const std::size_t framebuffer_bytes = offscreen.gpu_bytes();
  if (Status s = offscreen.prepare(width, height, depth24); !s) return s;
  if (offscreen.gpu_bytes() != framebuffer_bytes) update_memory();
  return {};
}

// The viewport and scissor in samples, and the region the frame may write.
void Gles2Backend::State::place_viewport(const RenderTarget& target) {
  const Rect surface{target.origin_x, target.origin_y, target.color.width, target.color.height};
  const Rect logical_viewport = target.viewport.empty() ? surface : target.viewport;
  const Rect logical_region = target.scissor.empty() ? surface : intersect(surface, target.scissor);
  const auto to_surface = [&](const Rect& r) {
    return Rect{r.x - target.origin_x, r.y - target.origin_y, r.width, r.height};
  };
  region = to_surface(logical_region);
  // GL's rows are the image's, top first (shader_source.cpp, on_pixel_grid), in
  // samples.
  const Rect vp = scaled(to_surface(logical_viewport), k), sc = scaled(region, k);
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(sc.x, sc.y, sc.width, sc.height);
  viewport = glm::vec4(0.5f * float(vp.width), -0.5f * float(vp.height), float(vp.x) + 0.5f * float(vp.width),
                       float(vp.y) + 0.5f * float(vp.height));
}

// A screen frame goes through the offscreen framebuffer where the GPU resolve
// pass has work to do (anti-aliasing; a 565 target, truncated as the software
// backend encodes it, where GL would round), else straight to the screen.
FramePath Gles2Backend::State::path_of(const RenderTarget& target) const {
  if (!context->screen()) return FramePath::offscreen;
  const bool format565 = bytes_per_pixel(target.color.format) == 2;
  return k > 1 || format565 ? FramePath::screen_resolve : FramePath::screen_direct;
}

// The viewport and scissor of a frame drawn on the screen: the logical
// rectangles' turned places, and u_viewport in the screen's pixels (y down),
// where the shaders snap vertices (shader_source.cpp, on_pixel_grid): the
// turned clip position, whose y the shader negates, is the screen's with y
// down (screen_turn.cpp).
void Gles2Backend::State::place_on_screen(const RenderTarget& target) {
  const ScreenSurface& screen = *context->screen();
  const Rect surface{0, 0, target.color.width, target.color.height};
  const Rect logical_viewport = target.viewport.empty() ? surface : target.viewport;
  region = target.scissor.empty() ? surface : intersect(surface, target.scissor);
  const auto window = [&](const Rect& r) { return window_rect(screen.rotation, screen.width, screen.height, r); };
  const Rect vp = window(logical_viewport), sc = window(region);
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(sc.x, sc.y, sc.width, sc.height);
  const Rect down = turned_rect(screen.rotation, screen.width, screen.height, logical_viewport);
  viewport = glm::vec4(0.5f * float(down.width), 0.5f * float(down.height), float(down.x) + 0.5f * float(down.width),
                       float(down.y) + 0.5f * float(down.height));
}

void Gles2Backend::State::clear(const RenderTarget& target, const FrameDesc& frame) {
  // An anti-aliased frame has no earlier picture to draw over (as the software backend).
  const bool clear_color = frame.clear.color || k > 1, clear_depth = frame.clear.depth || k > 1;
  // On a screen, a frame without a colour clear draws over the framebuffer's
  // picture: the offscreen one's keeps the previous frame's.
  if (!clear_color && path == FramePath::offscreen) offscreen.upload(target, region);
  const Rgba8 c = frame.clear.color_value;
  glClearColor(float(c.r) / 255.0f, float(c.g) / 255.0f, float(c.b) / 255.0f, float(c.a) / 255.0f);
  glDepthMask(GL_TRUE);
  glClear((clear_color ? GL_COLOR_BUFFER_BIT : 0u) | (clear_depth ? GL_DEPTH_BUFFER_BIT : 0u));
  gl.reset();  // the clear set the depth mask, upload bound a texture
}

void Gles2Backend::State::set_line_width() const {
  if (k == 1) {
    glLineWidth(1.0f);
    return;
  }
  // Lines and points stay a pixel wide: k samples (clamped to the driver's range).
  GLfloat range[2] = {1.0f, 1.0f};
  glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
  glLineWidth(std::min(float(k), range[1]));
}

Status Gles2Backend::do_end_frame() {
  State& st = *state_;
  const bool cleared = st.frame.clear.color || st.k > 1;
  if (st.path == FramePath::offscreen)
    st.offscreen.read_back(st.target, st.region, st.k, cleared ? &st.frame.clear.color_value : nullptr);
  else if (st.path == FramePath::screen_resolve) st.frame_failure.keep(st.resolve_to_screen());
  if (st.path == FramePath::screen_direct) ++st.info.screen_frames_direct;
  if (st.path == FramePath::screen_resolve) ++st.info.screen_frames_resolved;
  st.info.state_changes_made = st.gl.made();
  st.info.state_changes_skipped = st.gl.skipped();
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    st.frame_failure.keep(
        make_error(ErrorCode::device_unavailable, "gles2: GL error " + std::to_string(error) + " in the frame"));
  return st.frame_failure.take();
}

// The offscreen picture into the screen. As read_back: a frame without
// anti-aliasing leaves its clear colour undithered; one that drew over the
// previous picture dithers all, which gives the pixels it did not touch the
// screen's bytes of the frame before (the offscreen picture is undithered).
Status Gles2Backend::State::resolve_to_screen() {
  const ScreenSurface& screen = *context->screen();
  ScreenResolveDesc d;
  d.image = offscreen.color_texture();
  d.image_width = offscreen.width();
  d.image_height = offscreen.height();
  d.k = k;
  d.width = screen.width;
  d.height = screen.height;
  d.rotation = screen.rotation;
  d.region = region;
  d.format565 = bytes_per_pixel(target.color.format) == 2;
  d.dither565 = target.dither;
  d.screen565 = screen565;
  d.background = k == 1 && frame.clear.color ? &frame.clear.color_value : nullptr;
  d.highp = caps.has(extension_fragment_highp);
  return screen_resolve.draw(d, gl);
}

}  // namespace facet::gles2

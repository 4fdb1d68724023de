#include "backends/gles2/gles2_backend.h"

#include <GLES2/gl2.h>

#include <cstdlib>
#include <cstring>
#include <string>

#include "backends/gles2/backend_state.h"
#include "runtime/backend/pixel_format.h"

namespace facet::gles2 {
namespace {

bool env_says_strict() {
  const char* value = std::getenv("FACET_GLES2_STRICT");
  return value && std::strcmp(value, "1") == 0;
}

}  // namespace

Gles2Backend::Gles2Backend(std::unique_ptr<State> state) : state_(std::move(state)) {}

Result<std::unique_ptr<Gles2Backend>> Gles2Backend::create(const Gles2BackendDesc& desc) {
  auto state = std::make_unique<State>(desc);
  state->desc.strict = desc.strict || env_says_strict();
  state->context = desc.context;
  if (!state->context) {
    Result<std::unique_ptr<GlContext>> made = create_headless_context();
    if (!made) return made.error();
    state->owned_context = std::move(*made);
    state->context = state->owned_context.get();
  }
  if (Status s = state->make_current(); !s) return s.error();
  state->query();
  state->generation = state->context->generation();
  return std::unique_ptr<Gles2Backend>(new Gles2Backend(std::move(state)));
}

Gles2Backend::~Gles2Backend() {
  if (state_->context->make_current()) state_->release_all();
}

void Gles2Backend::State::release_all() {
  const bool alive = !context->lost();
  if (alive) {
    meshes.for_each([](Gles2Mesh& m) {
      release(m.gpu);
      release(m.flat);
    });
    textures.for_each([](Gles2Texture& t) { release(t.gpu); });
  }
  shaders.clear(alive);
  offscreen.release(alive);
  screen_resolve.release(alive);
}

Status Gles2Backend::State::make_current() {
  Status current = context->make_current();
  if (!current && context->lost()) current = context->recreate();
  return current;
}

void Gles2Backend::State::query() {
  caps = query_caps(context->api(), desc.disabled_extensions, desc.strict);
  info.context = context->name();
  info.renderer = caps.renderer;
  info.version = caps.version;
  info.extensions = caps.extensions;
  info.strict = desc.strict;
  info.limits = caps.limits;
  info.palette_joints = palette_joints(caps.limits.vertex_uniform_vectors);
  morph_attributes = caps.limits.vertex_attributes > attribute_morph_first
                         ? caps.limits.vertex_attributes - attribute_morph_first
                         : 0u;
  joint_rows.assign(3 * std::size_t(info.palette_joints), glm::vec4(0.0f));
  // We dither 565 targets ourselves at read back or in the screen resolve,
  // keyed to logical pixels.
  glDisable(GL_DITHER);
  if (context->screen()) {
    GLint red_bits = 0;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glGetIntegerv(GL_RED_BITS, &red_bits);
    screen565 = red_bits == 5;
  }
  if (context->api() == GlApi::desktop_gl) glEnable(0x8642);  // GL_VERTEX_PROGRAM_POINT_SIZE: gl_PointSize counts
}

const MeshFacts* Gles2Backend::find_mesh(MeshHandle mesh) const {
  const Gles2Mesh* found = state_->meshes.get(mesh.id);
  return found ? &found->facts : nullptr;
}

bool Gles2Backend::has_texture(TextureHandle texture) const { return state_->textures.get(texture.id) != nullptr; }

const TextureFacts* Gles2Backend::find_texture_facts(TextureHandle texture) const {
  const Gles2Texture* found = state_->textures.get(texture.id);
  return found ? &found->facts : nullptr;
}

const MaterialDesc* Gles2Backend::find_material(MaterialHandle material) const {
  return state_->materials.get(material.id);
}

// A screen context's frames go to its default framebuffer: the target names
// the logical image (its size, and its format for the 565 dither) and has no
// pixels.
Status Gles2Backend::check_target(const RenderTarget& target) const {
  const ScreenSurface* screen = state_->context->screen();
  if (!screen) return validate_render_target(target);
  const ColorSurface& c = target.color;
  if (c.pixels)
    return make_error(ErrorCode::invalid_argument,
                      "render target: the GLES2 backend draws on its context's screen; the target must have no pixels");
  if (c.width != screen->width || c.height != screen->height || target.origin_x != 0 || target.origin_y != 0)
    return make_error(ErrorCode::invalid_argument,
                      "render target: " + std::to_string(c.width) + "x" + std::to_string(c.height) + " at (" +
                          std::to_string(target.origin_x) + ", " + std::to_string(target.origin_y) + ") is not the " +
                          std::to_string(screen->width) + "x" + std::to_string(screen->height) + " screen");
  if (bytes_per_pixel(c.format) == 0) return make_error(ErrorCode::unsupported, "render target: unknown pixel format");
  return {};
}

BackendStats Gles2Backend::stats() const { return state_->stats; }
const Gles2Info& Gles2Backend::info() const { return state_->info; }
GlContext& Gles2Backend::context() { return *state_->context; }

}  // namespace facet::gles2

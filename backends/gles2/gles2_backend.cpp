#include "backends/gles2/gles2_backend.h"

#include <GLES2/gl2.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <string>
#include <vector>

#include "backends/gles2/cpu_deform.h"
#include "backends/gles2/gl_caps.h"
#include "backends/gles2/gl_state.h"
#include "backends/gles2/gles2_mesh.h"
#include "backends/gles2/gles2_texture.h"
#include "backends/gles2/offscreen_target.h"
#include "backends/gles2/shader_cache.h"
#include "runtime/backend/validate.h"
#include "runtime/core/check.h"
#include "runtime/core/handle_pool.h"

namespace facet::gles2 {
namespace {

struct Gles2Texture {
  TextureFacts facts;  // what the contract's checks read (validate.h)
  TextureData data;    // pixels emptied after upload without keep_copies
  bool has_copy = true;
  GpuTexture gpu;
};

// The frame's lights in view space, packed as the shaders take them
// (shader_source.cpp): vec4s per light, by kind.
struct FrameLights {
  glm::vec4 directional[2 * max_lights];
  glm::vec4 point[2 * max_lights];
  glm::vec4 spot[3 * max_lights];
  glm::vec3 ambient{0.0f};
  std::uint8_t directional_count = 0, point_count = 0, spot_count = 0;
};

glm::vec3 unit_or_zero(const glm::vec3& v) {
  const float length = std::sqrt(glm::dot(v, v));
  return length > 0.0f ? v / length : glm::vec3(0.0f);
}

FrameLights prepare_lights(const LightSet& set, const glm::mat4& view) {
  FrameLights out;
  const glm::mat3 view3(view);
  for (std::uint32_t i = 0; i < set.count && i < max_lights; ++i) {
    const LightDesc& l = set.lights[i];
    switch (l.type) {
      case LightType::ambient: out.ambient += l.color; break;
      case LightType::directional: {
        const int k = out.directional_count++;
        out.directional[2 * k] = glm::vec4(unit_or_zero(view3 * -l.direction), 0.0f);
        out.directional[2 * k + 1] = glm::vec4(l.color, 0.0f);
        break;
      }
      case LightType::point: {
        const int k = out.point_count++;
        out.point[2 * k] = glm::vec4(glm::vec3(view * glm::vec4(l.position, 1.0f)), l.range);
        out.point[2 * k + 1] = glm::vec4(l.color, 0.0f);
        break;
      }
      case LightType::spot: {
        const int k = out.spot_count++;
        const float scale = 1.0f / std::max(l.inner_cone_cos - l.outer_cone_cos, 0.001f);
        out.spot[3 * k] = glm::vec4(glm::vec3(view * glm::vec4(l.position, 1.0f)), l.range);
        out.spot[3 * k + 1] = glm::vec4(l.color, scale);
        out.spot[3 * k + 2] = glm::vec4(unit_or_zero(view3 * -l.direction), l.outer_cone_cos);
        break;
      }
    }
  }
  return out;
}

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

// Blending on stored values (MATERIALS.md): alpha and additive take the
// target's alpha to a + dst_a (1 - a).
PipelineState pipeline_of(const MaterialDesc& m, bool mirrored) {
  PipelineState p;
  p.blend = m.blend != BlendMode::opaque;
  if (p.blend) {
    p.blend_src_rgb = GL_SRC_ALPHA;
    p.blend_dst_rgb = m.blend == BlendMode::additive ? GL_ONE : GL_ONE_MINUS_SRC_ALPHA;
    p.blend_src_alpha = GL_ONE;
    p.blend_dst_alpha = GL_ONE_MINUS_SRC_ALPHA;
  }
  // GL writes no depth with its test off: a test that always passes writes it.
  p.depth_test = m.depth_test || m.depth_write;
  p.depth_func = m.depth_test ? gl_compare(m.depth_compare) : GL_ALWAYS;
  p.depth_write = m.depth_write;
  p.cull = m.cull != CullMode::none;
  p.cull_face = m.cull == CullMode::front ? GL_FRONT : GL_BACK;
  // Counter-clockwise is the front in y-up NDC; GL draws the image y-down
  // (shader_source.cpp, on_pixel_grid), which turns it clockwise, and a
  // mirrored draw turns it back.
  p.front_face = mirrored ? GL_CCW : GL_CW;
  return p;
}

// The least 8-bit alpha a8 with a8 / 255 >= cutoff (MATERIALS.md, the alpha test).
float alpha_cutoff_8(float cutoff) {
  int a = 0;
  while (a <= 255 && float(a) / 255.0f < cutoff) ++a;
  return float(a);
}

int samples_per_axis(AntiAliasing aa) {
  switch (aa) {
    case AntiAliasing::none: return 1;
    case AntiAliasing::grid2x2: return 2;
    case AntiAliasing::grid4x4: return 4;
  }
  return 0;
}

bool env_says_strict() {
  const char* value = std::getenv("FACET_GLES2_STRICT");
  return value && std::strcmp(value, "1") == 0;
}

Rect scaled(const Rect& r, std::int32_t k) { return {r.x * k, r.y * k, r.width * k, r.height * k}; }

}  // namespace

struct Gles2Backend::State {
  Gles2BackendDesc desc;
  std::unique_ptr<GlContext> owned_context;
  GlContext* context = nullptr;
  GlCaps caps;
  Gles2Info info;
  HandlePool<Gles2Mesh> meshes;
  HandlePool<Gles2Texture> textures;
  HandlePool<MaterialDesc> materials;
  ShaderCache shaders;
  GlState gl;
  OffscreenTarget offscreen;
  std::uint32_t generation = 0;        // the context generation the GL objects belong to
  std::uint32_t morph_attributes = 0;  // attributes from attribute_morph_first on, for GPU morphing
  std::vector<glm::vec4> joint_rows;   // a palette's upload: 3 rows a joint, palette_joints joints

  // The frame.
  RenderTarget target;
  FrameDesc frame;
  Rect region;               // the target's pixels the frame may write, in surface coordinates
  glm::vec4 viewport{0.0f};  // the shaders' u_viewport
  std::int32_t k = 1;
  FrameLights lights;
  std::uint64_t frame_id = 0;
  // The frame's first failure: a restore at begin_frame, then its draws,
  // which return nothing (backend.h) and report at end_frame.
  FirstFailure frame_failure;
  BackendStats stats;

  explicit State(const Gles2BackendDesc& d)
      : desc(d),
        meshes(d.max_meshes ? d.max_meshes : 256),
        textures(d.max_textures ? d.max_textures : 256),
        materials(d.max_materials ? d.max_materials : 256) {}

  Status make_current();
  void query();
  Status restore();
  Status upload(Gles2Mesh& mesh);
  Status upload(Gles2Texture& texture);
  Status upload_flat(Gles2Mesh& mesh);
  void upload_update(Gles2Mesh& mesh, std::uint32_t vertices, const FlatRange& flat);
  Status draw(Gles2Mesh& mesh, const MaterialDesc& material, const Gles2Texture* texture, const DrawDesc& d);
  ShaderFeatures features_of(const Gles2Mesh& mesh, const MaterialDesc& material, bool& use_flat);
  void add_deformation(ShaderFeatures& f, const Gles2Mesh& mesh);
  void morph_on_cpu(Gles2Mesh& mesh, const DrawDesc& d);
  void deform_flat(Gles2Mesh& mesh, const DrawDesc& d);
  void set_uniforms(ShaderProgram& p, const DrawDesc& d, const MaterialDesc& m, const Gles2Texture* texture);
  void upload_palette(const ShaderProgram& p, const std::uint16_t* joints, std::uint32_t count,
                      const glm::mat4* matrices);
  void set_attributes(const VertexLayout& layout, const GpuMesh& gpu, std::uint32_t morphed_floats,
                      std::uint32_t vertex_base);
  void draw_batches(const Gles2Mesh& mesh, const GpuMesh& gpu, bool flat, std::uint32_t first, std::uint32_t count,
                    const ShaderProgram& p, const glm::mat4* joints);
  void update_memory();
  void release_all();
};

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
  // We dither 565 targets ourselves at read back, keyed to logical pixels.
  glDisable(GL_DITHER);
  if (context->api() == GlApi::desktop_gl) glEnable(0x8642);  // GL_VERTEX_PROGRAM_POINT_SIZE: gl_PointSize counts
}

Status Gles2Backend::State::upload(Gles2Mesh& mesh) {
  UploadOptions options;
  options.uint_indices = caps.has(extension_element_index_uint);
  options.palette_joints = info.palette_joints;
  options.dynamic = mesh.data.dynamic;
  Result<GpuMesh> gpu = upload_mesh(mesh.data, options);
  if (!gpu) return gpu.error();
  mesh.gpu = std::move(*gpu);
  const auto batches = static_cast<std::uint32_t>(mesh.gpu.batches.size());
  if (mesh.gpu.joint_split) info.joint_batches_split += batches;
  else if (batches > 1) info.index_batches_split += batches;
  // The CPU's morphing writes here, sized now so that draws allocate nothing.
  if (mesh.data.morph.mode == MorphMode::cpu)
    mesh.morphed.resize(std::size_t(mesh.gpu.vertex_count) * morphed_floats(mesh.data));
  mesh.morphed_current = false;
  return {};
}

Status Gles2Backend::State::upload_flat(Gles2Mesh& mesh) {
  if (!mesh.has_copy)
    return make_error(
        ErrorCode::unsupported,
        "gles2: mesh '" + mesh.data.label + "' is drawn flat, which needs its copy (Gles2BackendDesc::keep_copies)");
  InterleavedMesh flat = flat_variant(mesh.data);
  UploadOptions options;
  options.uint_indices = true;  // not indexed
  options.dynamic = mesh.deformed_mesh() || mesh.data.dynamic;
  Result<GpuMesh> gpu = upload_mesh(flat, options);
  if (!gpu) return gpu.error();
  mesh.flat = std::move(*gpu);
  mesh.flat_ready = true;
  // A deformed mesh's flat faces are placed again by each draw (deform_flat),
  // a dynamic mesh's by each update (refresh_flat).
  if (options.dynamic) mesh.flat_vertices = std::move(flat.vertices);
  if (mesh.deformed_mesh()) mesh.deformed.resize(std::size_t(mesh.data.vertex_count) * 6);
  return {};
}

Status Gles2Backend::State::upload(Gles2Texture& texture) {
  Result<GpuTexture> gpu = upload_texture(texture.data, caps, desc.max_anisotropy);
  if (!gpu) return gpu.error();
  texture.gpu = *gpu;
  if (texture.gpu.resized) ++info.textures_resized;
  return {};
}

// A lost context took every GL object: upload again what has a copy; what has
// none stays lost (its draws fail, naming it).
Status Gles2Backend::State::restore() {
  shaders.clear(false);
  offscreen.release(false);
  gl.reset();
  query();
  FirstFailure first;
  meshes.for_each([&](Gles2Mesh& m) {
    m.gpu = GpuMesh{};
    m.flat = GpuMesh{};
    m.flat_ready = false;
    if (m.has_copy) first.keep(upload(m));
  });
  textures.for_each([&](Gles2Texture& t) {
    t.gpu = GpuTexture{};
    if (t.has_copy) first.keep(upload(t));
  });
  generation = context->generation();
  ++info.contexts_restored;
  return first.take();
}

void Gles2Backend::State::update_memory() {
  std::size_t copies = 0, gpu = offscreen.gpu_bytes(), scratch = 0;
  meshes.for_each([&](const Gles2Mesh& m) {
    copies += m.data.vertices.capacity() * sizeof(float) + m.data.indices.capacity() * sizeof(std::uint32_t) +
              m.data.morph.deltas.capacity() * sizeof(float);
    scratch += (m.morphed.capacity() + m.deformed.capacity() + m.flat_vertices.capacity()) * sizeof(float);
    gpu += m.gpu.bytes + m.flat.bytes;
  });
  info.deformation_scratch_bytes = scratch;
  textures.for_each([&](const Gles2Texture& t) {
    copies += t.data.pixels.capacity();
    gpu += t.gpu.bytes;
  });
  info.resource_copy_bytes = copies;
  info.gpu_bytes = gpu;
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

Result<MeshHandle> Gles2Backend::do_create_mesh(const MeshDesc& desc) {
  State& st = *state_;
  Result<InterleavedMesh> data = copy_mesh(desc, st.morph_attributes);
  if (!data) return data.error();
  if (Status s = st.make_current(); !s) return s.error();
  Gles2Mesh mesh;
  mesh.data = std::move(*data);
  mesh.facts = mesh_facts_of(desc);
  mesh.has_normals = desc.normals != nullptr;
  if (Status s = st.upload(mesh); !s) return s.error();
  // Without normals a lit face is always flat: its variant is needed anyway.
  if (!mesh.has_normals && mesh.data.topology == PrimitiveTopology::triangles)
    if (Status s = st.upload_flat(mesh); !s) return s.error();
  // A deformed mesh's CPU paths read its copy; a dynamic mesh's updates write it.
  if (!st.desc.keep_copies && !mesh.deformed_mesh() && !mesh.data.dynamic) {
    std::vector<float>().swap(mesh.data.vertices);  // = {} would keep the capacity
    std::vector<std::uint32_t>().swap(mesh.data.indices);
    mesh.has_copy = false;
  }
  st.gl.reset();  // uploads bound buffers behind the cache
  Result<std::uint32_t> id = st.meshes.insert(std::move(mesh));
  if (!id) return id.error();
  st.update_memory();
  return MeshHandle{*id};
}

void Gles2Backend::do_destroy_mesh(MeshHandle handle) {
  State& st = *state_;
  Gles2Mesh* mesh = st.meshes.get(handle.id);
  if (st.make_current() && st.generation == st.context->generation()) {
    release(mesh->gpu);
    release(mesh->flat);
    st.gl.reset();
  }
  st.meshes.erase(handle.id);
  st.update_memory();
}

// The copy first, then GL: a context lost meanwhile (make_current recreates
// it) has no buffers to send to, and begin_frame uploads the copy again.
Status Gles2Backend::do_update_mesh(MeshHandle handle, const MeshUpdateDesc& update) {
  State& st = *state_;
  Gles2Mesh* mesh = st.meshes.get(handle.id);
  const std::uint32_t n = update.vertex_count;
  if (n == 0 || !(update.positions || update.colors || update.texcoords)) return {};
  if (Status s = st.make_current(); !s) return s;
  write_update(mesh->data, update);
  const FlatRange flat = mesh->flat_ready ? refresh_flat(mesh->data, n, mesh->flat_vertices.data()) : FlatRange{};
  if (st.generation == st.context->generation()) st.upload_update(*mesh, n, flat);
  return {};
}

void Gles2Backend::State::upload_update(Gles2Mesh& mesh, std::uint32_t vertices, const FlatRange& flat) {
  if (!mesh.gpu.vertices) return;  // a restore that failed: its draws say so
  gl.bind_array_buffer(mesh.gpu.vertices);
  info.dynamic_bytes_uploaded += upload_vertices(mesh.data, mesh.gpu, vertices);
  if (flat.end == flat.first) return;
  const std::size_t stride = std::size_t(flat_vertex_layout.stride);
  gl.bind_array_buffer(mesh.flat.vertices);
  const std::size_t bytes = std::size_t(flat.end - flat.first) * stride * sizeof(float);
  glBufferSubData(GL_ARRAY_BUFFER, GLintptr(std::size_t(flat.first) * stride * sizeof(float)), GLsizeiptr(bytes),
                  mesh.flat_vertices.data() + std::size_t(flat.first) * stride);
  info.dynamic_bytes_uploaded += bytes;
}

Result<TextureHandle> Gles2Backend::do_create_texture(const TextureDesc& desc) {
  State& st = *state_;
  Result<TextureData> data = copy_texture(desc);
  if (!data) return data.error();
  if (Status s = st.make_current(); !s) return s.error();
  Gles2Texture texture;
  texture.facts = texture_facts_of(desc);
  texture.data = std::move(*data);
  if (Status s = st.upload(texture); !s) return s.error();
  if (!st.desc.keep_copies) {
    std::vector<std::uint8_t>().swap(texture.data.pixels);
    texture.has_copy = false;
  }
  st.gl.reset();
  Result<std::uint32_t> id = st.textures.insert(std::move(texture));
  if (!id) return id.error();
  st.update_memory();
  return TextureHandle{*id};
}

void Gles2Backend::do_destroy_texture(TextureHandle handle) {
  State& st = *state_;
  Gles2Texture* texture = st.textures.get(handle.id);
  if (st.make_current() && st.generation == st.context->generation()) {
    release(texture->gpu);
    st.gl.reset();
  }
  st.textures.erase(handle.id);
  st.update_memory();
}

Status Gles2Backend::do_update_texture(TextureHandle handle, const TextureUpdateDesc& update) {
  State& st = *state_;
  if (Status s = st.make_current(); !s) return s;
  Gles2Texture& texture = *st.textures.get(handle.id);
  const bool live = st.generation == st.context->generation();
  Status s = update_texels(texture.data, live ? texture.gpu : GpuTexture{}, update);
  st.gl.reset();
  return s;
}

Result<MaterialHandle> Gles2Backend::do_create_material(const MaterialDesc& desc) {
  Result<std::uint32_t> id = state_->materials.insert(desc);
  if (!id) return id.error();
  return MaterialHandle{*id};
}

void Gles2Backend::do_destroy_material(MaterialHandle material) { state_->materials.erase(material.id); }

Status Gles2Backend::do_begin_frame(const RenderTarget& target, const FrameDesc& frame) {
  State& st = *state_;
  const int k = samples_per_axis(frame.anti_aliasing);  // known: validate_frame_desc
  const std::int32_t width = target.color.width * k, height = target.color.height * k;
  if (std::uint32_t(std::max(width, height)) > st.caps.limits.renderbuffer_size)
    return make_error(ErrorCode::out_of_range, "gles2: a " + std::to_string(width) + "x" + std::to_string(height) +
                                                   " framebuffer is larger than the driver's limit of " +
                                                   std::to_string(st.caps.limits.renderbuffer_size));
  if (Status s = st.make_current(); !s) return s;
  Status restored;
  if (st.generation != st.context->generation()) restored = st.restore();
  const bool depth24 = target.depth.format == DepthFormat::d32 && st.caps.has(extension_depth24);
  const std::size_t framebuffer_bytes = st.offscreen.gpu_bytes();
  if (Status s = st.offscreen.prepare(width, height, depth24); !s) return s;
  if (st.offscreen.gpu_bytes() != framebuffer_bytes) st.update_memory();

  const Rect surface{target.origin_x, target.origin_y, target.color.width, target.color.height};
  const Rect logical_viewport = target.viewport.empty() ? surface : target.viewport;
  const Rect logical_region = target.scissor.empty() ? surface : intersect(surface, target.scissor);
  const auto to_surface = [&](const Rect& r) {
    return Rect{r.x - target.origin_x, r.y - target.origin_y, r.width, r.height};
  };
  st.region = to_surface(logical_region);
  // GL's rows are the image's, top first (shader_source.cpp, on_pixel_grid), in
  // samples.
  const Rect vp = scaled(to_surface(logical_viewport), k), sc = scaled(st.region, k);
  glViewport(vp.x, vp.y, vp.width, vp.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(sc.x, sc.y, sc.width, sc.height);
  st.viewport = glm::vec4(0.5f * float(vp.width), -0.5f * float(vp.height), float(vp.x) + 0.5f * float(vp.width),
                          float(vp.y) + 0.5f * float(vp.height));

  // An anti-aliased frame has no earlier picture to draw over (as the software backend).
  const bool clear_color = frame.clear.color || k > 1, clear_depth = frame.clear.depth || k > 1;
  if (!clear_color) st.offscreen.upload(target, st.region);
  const Rgba8 c = frame.clear.color_value;
  glClearColor(float(c.r) / 255.0f, float(c.g) / 255.0f, float(c.b) / 255.0f, float(c.a) / 255.0f);
  glDepthMask(GL_TRUE);
  glClear((clear_color ? GL_COLOR_BUFFER_BIT : 0u) | (clear_depth ? GL_DEPTH_BUFFER_BIT : 0u));
  st.gl.reset();  // the clear set the depth mask, upload bound a texture
  if (k > 1) {
    // Lines and points stay a pixel wide: k samples (clamped to the driver's range).
    GLfloat range[2] = {1.0f, 1.0f};
    glGetFloatv(GL_ALIASED_LINE_WIDTH_RANGE, range);
    glLineWidth(std::min(float(k), range[1]));
  } else {
    glLineWidth(1.0f);
  }

  st.target = target;
  st.frame = frame;
  st.k = k;
  st.lights = prepare_lights(frame.lights, frame.camera.view);
  ++st.frame_id;
  st.stats = {};
  st.frame_failure = {};
  st.frame_failure.keep(std::move(restored));
  return {};
}

ShaderFeatures Gles2Backend::State::features_of(const Gles2Mesh& mesh, const MaterialDesc& m, bool& use_flat) {
  const bool triangles = mesh.data.topology == PrimitiveTopology::triangles;
  const bool lines = mesh.data.topology == PrimitiveTopology::lines;
  const bool lit = !m.unlit;
  Shading shading = m.shading;
  if (shading != Shading::flat && frame.shading_override != ShadingOverride::none)
    shading = frame.shading_override == ShadingOverride::phong ? Shading::phong : Shading::gouraud;
  // Flat faces, and lit faces without normals, are one colour each; flat lines
  // take their first vertex's colour (the software backend's provoking vertex).
  use_flat =
      (triangles && (shading == Shading::flat || (lit && !mesh.has_normals))) || (lines && shading == Shading::flat);
  ShaderFeatures f;
  if (lit) {
    if (use_flat) f.lighting = triangles || mesh.has_normals ? Lighting::face : Lighting::none;
    else if (!mesh.has_normals) f.lighting = Lighting::none;
    else f.lighting = triangles && shading == Shading::phong ? Lighting::pixel : Lighting::vertex;
  }
  f.textured = m.base_color_texture ? true : false;
  f.alpha_test = m.alpha_cutoff > 0.0f;
  if (f.lighting != Lighting::none) {
    f.two_sided = triangles && m.two_sided_lighting;
    f.specular = m.specular.r > 0.0f || m.specular.g > 0.0f || m.specular.b > 0.0f;
    f.directional_lights = lights.directional_count;
    f.point_lights = lights.point_count;
    f.spot_lights = lights.spot_count;
  }
  f.point_size = mesh.data.topology == PrimitiveTopology::points;
  f.lines = lines;
  f.mediump = !caps.has(extension_fragment_highp);
  f.area_lod = f.textured && caps.has(extension_standard_derivatives);
  f.slant_lod = f.textured && !f.area_lod && triangles && (mesh.has_normals || use_flat);
  // Per-pixel lighting over the fragment stage's limits is done per vertex.
  if (f.lighting == Lighting::pixel && (fragment_uniform_vectors(f) > caps.limits.fragment_uniform_vectors ||
                                        varying_vectors(f) > caps.limits.varying_vectors)) {
    f.lighting = Lighting::vertex;
    ++info.phong_fallbacks;
  }
  return f;
}

void Gles2Backend::State::set_uniforms(ShaderProgram& p, const DrawDesc& d, const MaterialDesc& m,
                                       const Gles2Texture* texture) {
  const glm::mat4 model_view = frame.camera.view * d.model;
  const glm::mat4 mvp = frame.camera.projection * model_view;
  glUniformMatrix4fv(p.model_view_projection, 1, GL_FALSE, glm::value_ptr(mvp));
  glUniform4fv(p.viewport, 1, glm::value_ptr(viewport));
  glUniform4fv(p.base_color, 1, glm::value_ptr(m.base_color));
  if (p.model_view >= 0) glUniformMatrix4fv(p.model_view, 1, GL_FALSE, glm::value_ptr(model_view));
  if (p.normal_to_view >= 0) {
    const glm::mat3 normal_to_view = glm::transpose(glm::inverse(glm::mat3(model_view)));
    glUniformMatrix3fv(p.normal_to_view, 1, GL_FALSE, glm::value_ptr(normal_to_view));
  }
  if (p.point_size >= 0) glUniform1f(p.point_size, float(k));
  // A perspective projection puts -z into w (its [2][3] is -1); an orthographic one 0.
  if (p.perspective >= 0) glUniform1f(p.perspective, frame.camera.projection[2][3] != 0.0f ? 1.0f : 0.0f);
  if (p.emissive >= 0) glUniform3fv(p.emissive, 1, glm::value_ptr(m.emissive));
  if (p.specular >= 0) {
    const glm::vec3 s = glm::clamp(m.specular, glm::vec3(0.0f), glm::vec3(1.0f));
    glUniform4f(p.specular, s.r, s.g, s.b, std::clamp(m.shininess, 1.0f, 2048.0f));
  }
  if (p.lights_frame != frame_id) {  // the lights are the frame's: once per program and frame
    p.lights_frame = frame_id;
    if (p.ambient >= 0) glUniform3fv(p.ambient, 1, glm::value_ptr(lights.ambient));
    if (p.directional >= 0) glUniform4fv(p.directional, 2 * lights.directional_count, &lights.directional[0].x);
    if (p.point >= 0) glUniform4fv(p.point, 2 * lights.point_count, &lights.point[0].x);
    if (p.spot >= 0) glUniform4fv(p.spot, 3 * lights.spot_count, &lights.spot[0].x);
  }
  if (p.alpha_cutoff >= 0) glUniform1f(p.alpha_cutoff, alpha_cutoff_8(m.alpha_cutoff));
  if (p.morph_weights >= 0) {
    const MorphWeights weights = morph_weights_of(d);
    glUniform4fv(p.morph_weights, GLsizei((p.features.morph_targets + 3) / 4), weights.data());
  }
  if (texture) {
    glUniform1i(p.texture_srgb, texture->data.desc.color_space == TextureColorSpace::srgb ? 1 : 0);
    if (p.texture_size >= 0) glUniform2f(p.texture_size, float(texture->gpu.width), float(texture->gpu.height));
    gl.bind_texture(texture->gpu.texture);
  }
}

// The vertex shader's deformation of a mesh drawn as it is (not flat): its
// palette, and its targets where they are attributes.
void Gles2Backend::State::add_deformation(ShaderFeatures& f, const Gles2Mesh& mesh) {
  f.skinned = mesh.data.joint_count > 0;
  f.joints = static_cast<std::uint16_t>(mesh.gpu.palette_size);
  const MorphData& morph = mesh.data.morph;
  if (morph.mode != MorphMode::gpu) return;
  f.morph_targets = static_cast<std::uint8_t>(morph.targets);
  f.morph_positions = morph.positions;
  f.morph_normals = morph.normals;
}

// Morphs into the mesh's morphed buffer, unless it holds these weights already.
void Gles2Backend::State::morph_on_cpu(Gles2Mesh& mesh, const DrawDesc& d) {
  ++info.cpu_morphed_draws;
  const MorphWeights weights = morph_weights_of(d);
  if (mesh.morphed_current && weights == mesh.morphed_weights) return;
  morph_vertices(mesh.data, mesh.gpu, weights, mesh.morphed.data());
  gl.bind_array_buffer(mesh.gpu.morphed);
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(mesh.morphed.size() * sizeof(float)), mesh.morphed.data());
  mesh.morphed_weights = weights;
  mesh.morphed_current = true;
}

// A deformed mesh drawn flat: every vertex deformed on the CPU, then the flat
// faces placed from the deformed positions (face normals) and normals (lines).
void Gles2Backend::State::deform_flat(Gles2Mesh& mesh, const DrawDesc& d) {
  ++info.cpu_deformed_flat_draws;
  const glm::mat4* joints = mesh.data.joint_count > 0 ? d.joint_matrices : nullptr;
  deform_vertices(mesh.data, morph_weights_of(d), joints, mesh.deformed.data());
  const float* normals = mesh.data.layout.normal >= 0 ? mesh.deformed.data() + 3 : nullptr;
  place_flat(mesh.data, mesh.deformed.data(), normals, 6, mesh.flat_vertices.data());
  gl.bind_array_buffer(mesh.flat.vertices);
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(mesh.flat_vertices.size() * sizeof(float)), mesh.flat_vertices.data());
}

// The palette's joints' matrices as the shader takes them: the top three rows
// of each (the bottom one is 0 0 0 1, backend.h).
void Gles2Backend::State::upload_palette(const ShaderProgram& p, const std::uint16_t* joints, std::uint32_t count,
                                         const glm::mat4* matrices) {
  for (std::uint32_t i = 0; i < count; ++i) {
    const glm::mat4& m = matrices[joints[i]];
    glm::vec4* rows = &joint_rows[3 * std::size_t(i)];
    for (int r = 0; r < 3; ++r) rows[r] = glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]);
  }
  glUniform4fv(p.joints, GLsizei(3 * count), &joint_rows[0].x);
  ++info.skinned_batches_drawn;
}

// Attribute arrays of the layout, from vertex `vertex_base` on; an attribute the
// mesh lacks reads a constant (white, no normal, texcoord 0), and the
// deformation's, unused, are off. morphed_floats > 0: the positions (and
// normals) come from the CPU's morphed buffer, that many floats a vertex.
void Gles2Backend::State::set_attributes(const VertexLayout& l, const GpuMesh& gpu, std::uint32_t morphed_floats,
                                         std::uint32_t vertex_base) {
  const auto array = [&](std::uint32_t index, std::int32_t offset, std::int32_t stride, GLint size,
                         const float* constant) {
    gl.enable_attribute_array(index, offset >= 0);
    if (offset >= 0) {
      const std::size_t bytes = (std::size_t(vertex_base) * std::size_t(stride) + std::size_t(offset)) * sizeof(float);
      glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, GLsizei(stride * std::int32_t(sizeof(float))),
                            reinterpret_cast<const void*>(bytes));
    } else if (constant) {
      glVertexAttrib4fv(index, constant);
    }
  };
  static constexpr float white[4] = {1, 1, 1, 1}, zero[4] = {0, 0, 0, 1};
  const auto morphed_stride = std::int32_t(morphed_floats);
  if (morphed_floats > 0) {
    gl.bind_array_buffer(gpu.morphed);
    array(attribute_position, 0, morphed_stride, 3, zero);
    array(attribute_normal, morphed_floats == 6 ? 3 : -1, morphed_stride, 3, zero);
  }
  gl.bind_array_buffer(gpu.vertices);
  if (morphed_floats == 0) {
    array(attribute_position, l.position, l.stride, 3, zero);
    array(attribute_normal, l.normal, l.stride, 3, zero);
  }
  array(attribute_color, l.color, l.stride, 4, white);
  array(attribute_texcoord, l.texcoord, l.stride, 2, zero);
  array(attribute_light_position, l.light_position, l.stride, 3, zero);
  array(attribute_joints, l.joints, l.stride, 4, nullptr);
  array(attribute_weights, l.weights, l.stride, 4, nullptr);
  for (std::uint32_t slot = 0;
       slot < 2 * max_morph_targets && attribute_morph_first + slot < caps.limits.vertex_attributes; ++slot)
    array(attribute_morph_first + slot, std::int32_t(slot) < l.morph_slots ? l.morph + 3 * std::int32_t(slot) : -1,
          l.stride, 3, nullptr);
}

// Draws mesh indices [first, first + count): glDrawArrays for meshes without
// indices and flat variants, else each batch's share of the range, each batch
// with its palette where `joints` (the draw's joint matrices) are given.
void Gles2Backend::State::draw_batches(const Gles2Mesh& mesh, const GpuMesh& gpu, bool flat, std::uint32_t first,
                                       std::uint32_t count, const ShaderProgram& p, const glm::mat4* joints) {
  const GLenum mode = gl_mode(mesh.data.topology);
  const VertexLayout layout = flat ? flat_vertex_layout : mesh.data.layout;
  const std::uint32_t morphed = !flat && mesh.data.morph.mode == MorphMode::cpu ? morphed_floats(mesh.data) : 0u;
  if (gpu.batches.empty()) {
    set_attributes(layout, gpu, morphed, 0);
    if (joints) upload_palette(p, gpu.palette.data(), static_cast<std::uint32_t>(gpu.palette.size()), joints);
    glDrawArrays(mode, GLint(first), GLsizei(count));
    return;
  }
  gl.bind_element_buffer(gpu.indices);
  const std::uint32_t index_size = gpu.index_type == GL_UNSIGNED_INT ? 4 : 2;
  const std::uint32_t end = first + count;
  for (const IndexBatch& b : gpu.batches) {
    const std::uint32_t from = std::max(first, b.first), to = std::min(end, b.first + b.count);
    if (from >= to) continue;
    set_attributes(layout, gpu, morphed, b.vertex_base);
    if (joints) upload_palette(p, gpu.palette.data() + b.palette_first, b.palette_count, joints);
    const std::size_t offset = b.index_offset_bytes + std::size_t(from - b.first) * index_size;
    glDrawElements(mode, GLsizei(to - from), gpu.index_type, reinterpret_cast<const void*>(offset));
  }
}

void Gles2Backend::do_draw(const DrawDesc& d) {
  State& st = *state_;
  Gles2Mesh& mesh = *st.meshes.get(d.mesh.id);
  const MaterialDesc& material = *st.materials.get(d.material.id);
  const Gles2Texture* texture = material.base_color_texture ? st.textures.get(material.base_color_texture.id) : nullptr;
  st.frame_failure.keep(st.draw(mesh, material, texture, d));
}

Status Gles2Backend::State::draw(Gles2Mesh& mesh, const MaterialDesc& material, const Gles2Texture* texture,
                                 const DrawDesc& d) {
  const std::uint32_t count = resolved_index_count(d, mesh.facts.index_count);
  ++stats.draws;
  if (mesh.data.topology == PrimitiveTopology::triangles) stats.triangles_submitted += count / 3;
  if (count == 0) return {};

  bool use_flat = false;
  ShaderFeatures features = features_of(mesh, material, use_flat);
  // Flat faces of a deformed mesh come deformed from the CPU (deform_flat).
  const bool deform_on_cpu = use_flat && mesh.deformed_mesh();
  if (!use_flat) add_deformation(features, mesh);
  if (!mesh.gpu.vertices || (texture && !texture->gpu.texture))
    return make_error(ErrorCode::device_unavailable,
                      "gles2: the context was lost with " +
                          (mesh.gpu.vertices ? "texture '" + texture->data.label : "mesh '" + mesh.data.label) +
                          "', which has no copy to upload again (Gles2BackendDesc::keep_copies)");
  if (use_flat && !mesh.flat_ready) {
    if (Status s = upload_flat(mesh); !s) return s;
    gl.reset();
    update_memory();
  }
  if (deform_on_cpu) deform_flat(mesh, d);
  else if (mesh.data.morph.mode == MorphMode::cpu) morph_on_cpu(mesh, d);
  else if (features.morph_targets > 0) ++info.gpu_morphed_draws;
  const std::uint32_t built = shaders.built();
  Result<ShaderProgram*> program = shaders.get(features);
  if (!program) return program.error();
  if (shaders.built() != built) {
    gl.reset();  // linking left the new program current
    info.programs_built = shaders.built();
  }
  gl.use_program((*program)->program);
  gl.set_pipeline(pipeline_of(material, d.mirrored));
  set_uniforms(**program, d, material, texture);
  const glm::mat4* joints = features.skinned ? d.joint_matrices : nullptr;
  draw_batches(mesh, use_flat ? mesh.flat : mesh.gpu, use_flat, d.first_index, count, **program, joints);
  return {};
}

Status Gles2Backend::do_end_frame() {
  State& st = *state_;
  const bool cleared = st.frame.clear.color || st.k > 1;
  st.offscreen.read_back(st.target, st.region, st.k, cleared ? &st.frame.clear.color_value : nullptr);
  st.info.state_changes_made = st.gl.made();
  st.info.state_changes_skipped = st.gl.skipped();
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    st.frame_failure.keep(
        make_error(ErrorCode::device_unavailable, "gles2: GL error " + std::to_string(error) + " in the frame"));
  return st.frame_failure.take();
}

BackendStats Gles2Backend::stats() const { return state_->stats; }
const Gles2Info& Gles2Backend::info() const { return state_->info; }
GlContext& Gles2Backend::context() { return *state_->context; }

}  // namespace facet::gles2

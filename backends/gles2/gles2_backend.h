// facet::gles2: the OpenGL ES 2.0 renderer behind the backend contract, drawing
// the material model of docs/MATERIALS.md with GLSL ES 1.00 shaders built per
// material feature set (shader_source.h) and cached (shader_cache.h).
//
// A frame is drawn into a framebuffer object of the target's size (RGBA8
// colour, 16- or 24-bit depth), then read back, rows flipped to image order and
// encoded into the target's pixel format (565 dithered as the software backend
// dithers) inside its scissor. With ClearDesc::color false the target's pixels
// are uploaded first, so a frame draws over them; with ClearDesc::depth false the
// framebuffer keeps its depth from the frame before (the target's depth surface
// is not used: GL ES 2.0 cannot read depth back). Anti-aliased frames
// (FrameDesc::anti_aliasing) render k x k times the size and resolve on the CPU
// as the software backend does (rounded mean of stored values).
//
// Strictly OpenGL ES 2.0: the optional extensions below are used where the driver
// has them, each with a fallback, and Gles2BackendDesc::strict (or the
// environment's FACET_GLES2_STRICT=1) masks them all and holds the shaders to
// ES 2.0's minimum limits, so the fallbacks are tested on drivers that have
// everything (llvmpipe).
//
// Resources are uploaded once and kept while they live; a copy of each stays on
// the CPU (Gles2BackendDesc::keep_copies), from which they are uploaded again
// when the context was lost. Draws go to GL in the order they come; state the
// GL already has is not set again (gl_state.h).
//
// Deformation (backend.h, MeshDesc): skinning in the vertex shader, the
// joints' matrices uniforms (a palette of 3 vectors a joint); a mesh with more
// joints than the vertex uniforms hold (palette_joints, 28 under ES 2.0's
// minimums) is split at creation into batches of whole primitives that each
// reference at most that many, drawn in order, each with its own palette.
// Morph targets are vertex attributes where the driver has enough of them, and
// are morphed on the CPU into a vertex buffer made at creation where it has not
// (strict: 8 attributes leave 1). Flat faces of a deformed mesh are deformed on
// the CPU, their normals from the deformed positions. A skinned or morphed mesh
// keeps its copy whatever keep_copies says: those CPU paths read it per draw.
//
// Dynamic meshes (MeshDesc::dynamic, particle billboards): GL_DYNAMIC_DRAW
// buffers, and update_mesh sends only the updated vertices (glBufferSubData),
// with the flat faces that use them. A dynamic mesh keeps its copy whatever
// keep_copies says: the updates write it first, so a lost context gets the
// current contents uploaded again.
//
// On a screen (a context whose default framebuffer is one: GlContext::screen,
// a display's EGL window surface), frames go to the default framebuffer,
// whose rows run bottom-up, turned by the panel's rotation; the target then
// has no pixels, only the logical size and format. The turn is made by the
// projection (screen_turn.h), vertices still snapped to the logical pixel
// grid. A frame with anti-aliasing or a 565 format is drawn into the
// framebuffer object as above and taken to the screen by a GPU pass
// (screen_resolve.h: the same rounded mean, truncation and dither); any other is
// drawn on the screen directly. A frame without a colour clear draws over the
// picture the framebuffer holds (the default framebuffer's after a swap is the
// EGL surface's to define). The offscreen path is what headless use and the
// agreement tests take.
//
// Stats: draws and triangles_submitted as counted; GL reports neither what it
// culled nor the pixels it wrote, so triangles_rasterized and pixels_written
// stay 0.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include "backends/gles2/gl_context.h"
#include "runtime/backend/backend.h"

namespace facet::gles2 {

// Optional extensions, as bits: Gles2BackendDesc::disabled_extensions masks them,
// Gles2Info::extensions says which are in use.
enum Gles2Extension : std::uint32_t {
  // OES_element_index_uint: 32-bit indices. Without: a mesh's 32-bit indices are
  // narrowed, or split into batches of at most 65536 vertices each.
  extension_element_index_uint = 1u << 0,
  // OES_texture_npot: repeat and mipmaps on any size. Without: a non-power-of-two
  // texture that repeats or mipmaps is resized to the next powers of two.
  extension_texture_npot = 1u << 1,
  // OES_depth24: 24-bit depth for d32 targets. Without: 16-bit.
  extension_depth24 = 1u << 2,
  // EXT_texture_filter_anisotropic: used only when max_anisotropy > 1. Without: none.
  extension_texture_filter_anisotropic = 1u << 3,
  // OES_fragment_precision_high (GL_FRAGMENT_PRECISION_HIGH): highp fragment
  // shaders. Without: mediump.
  extension_fragment_highp = 1u << 4,
  // OES_standard_derivatives: the level of detail of the software backend
  // (log2 of texel area over pixel area, COLOR-PIPELINE.md), per pixel, as a bias
  // on GL's own (log2 of the longer footprint axis). Without: a bias estimated
  // from the surface's slant for triangles with normals or flat faces
  // (shader_source.cpp's SLANT_LOD), else GL's own, which picks blurrier levels
  // on surfaces seen at a grazing angle.
  extension_standard_derivatives = 1u << 5,
  extensions_all = (1u << 6) - 1,
};

// Names of the extension bits in `extensions`, space-separated ("" for none).
std::string extension_names(std::uint32_t extensions);

// The limits the shaders are held to: the driver's, or ES 2.0's minimums
// (strict). A feature set over them is drawn with fewer features (Phong lighting
// falls back to Gouraud), counted in Gles2Info::phong_fallbacks.
struct Gles2Limits {
  std::uint32_t vertex_attributes = 8;
  std::uint32_t vertex_uniform_vectors = 128;
  std::uint32_t fragment_uniform_vectors = 16;
  std::uint32_t varying_vectors = 8;
  std::uint32_t texture_size = 64;
  std::uint32_t renderbuffer_size = 64;
};

struct Gles2BackendDesc {
  std::uint32_t max_meshes = 256;     // 0: 256
  std::uint32_t max_textures = 256;   // 0: 256
  std::uint32_t max_materials = 256;  // 0: 256
  // The context to render with, owned by the caller and outliving the backend;
  // nullptr: the backend opens a headless EGL one of its own (egl_context.h).
  GlContext* context = nullptr;
  // Gles2Extension bits treated as absent.
  std::uint32_t disabled_extensions = 0;
  // Every optional extension masked and ES 2.0's minimum limits (8 vertex
  // attributes, 128 vertex and 16 fragment uniform vectors, 8 varyings, mediump
  // fragment shaders). Also on when the environment has FACET_GLES2_STRICT=1.
  bool strict = false;
  // Anisotropic filtering of mipmapped textures, 1 (off, as the software
  // backend) to 16, where the driver has EXT_texture_filter_anisotropic.
  float max_anisotropy = 1.0f;
  // Keep each resource's data on the CPU to upload it again after a context
  // loss. false saves that memory; a lost context's resources then fail to draw
  // (end_frame says so) until the application creates them again.
  bool keep_copies = true;
};

// What the backend found and did: for --stats, logs and tests.
struct Gles2Info {
  std::string context;           // GlContext::name()
  std::string renderer;          // GL_RENDERER
  std::string version;           // GL_VERSION
  std::uint32_t extensions = 0;  // Gles2Extension bits in use
  bool strict = false;
  Gles2Limits limits;
  std::uint32_t programs_built = 0;         // shader programs compiled and linked
  std::uint32_t phong_fallbacks = 0;        // draws lit per vertex because per-pixel lighting was over the limits
  std::uint32_t index_batches_split = 0;    // 16-bit batches made from 32-bit indices (no element_index_uint)
  std::uint32_t textures_resized = 0;       // non-power-of-two textures resized (no texture_npot)
  std::uint32_t contexts_restored = 0;      // times resources were uploaded again after a context loss
  std::uint64_t state_changes_skipped = 0;  // GL calls not made because the state was already set
  std::uint64_t state_changes_made = 0;
  std::size_t resource_copy_bytes = 0;  // CPU copies kept for a context loss
  std::size_t gpu_bytes = 0;            // buffers, textures and the framebuffer, as uploaded
  // Deformation.
  std::uint32_t palette_joints = 0;           // most joints a skinned batch references (the vertex uniforms')
  std::uint32_t joint_batches_split = 0;      // batches made of skinned meshes with more joints than that
  std::uint64_t skinned_batches_drawn = 0;    // glDraw* calls with a joint palette
  std::uint64_t gpu_morphed_draws = 0;        // draws morphed in the vertex shader
  std::uint64_t cpu_morphed_draws = 0;        // draws morphed on the CPU (too few attributes for the targets)
  std::uint64_t cpu_deformed_flat_draws = 0;  // flat draws of deformed meshes, deformed on the CPU
  std::size_t deformation_scratch_bytes = 0;  // CPU memory those take, sized once per mesh
  std::uint64_t dynamic_bytes_uploaded = 0;   // vertex bytes update_mesh sent (mesh buffers and flat variants)
  // A screen context's frames (GlContext::screen).
  std::uint64_t screen_frames_direct = 0;    // drawn straight into the default framebuffer
  std::uint64_t screen_frames_resolved = 0;  // drawn offscreen, resolved into it by the GPU pass
};

class Gles2Backend final : public Backend {
 public:
  // device_unavailable, naming the EGL or GL call, where there is no GL ES 2.0
  // context to be had (no EGL display, no driver) or the driver lacks what ES 2.0
  // guarantees.
  static Result<std::unique_ptr<Gles2Backend>> create(const Gles2BackendDesc& desc = {});
  ~Gles2Backend() override;
  Gles2Backend(const Gles2Backend&) = delete;
  Gles2Backend& operator=(const Gles2Backend&) = delete;

  const char* name() const override { return "gles2"; }

  BackendStats stats() const override;
  const Gles2Info& info() const;
  GlContext& context();

 private:
  const MeshFacts* find_mesh(MeshHandle mesh) const override;
  bool has_texture(TextureHandle texture) const override;
  const TextureFacts* find_texture_facts(TextureHandle texture) const override;
  const MaterialDesc* find_material(MaterialHandle material) const override;
  // A screen context's frames: a target with no pixels, of the screen's logical
  // size (invalid_argument otherwise); else the contract's check.
  Status check_target(const RenderTarget& target) const override;

  Result<MeshHandle> do_create_mesh(const MeshDesc& desc) override;
  void do_destroy_mesh(MeshHandle mesh) override;
  // Rewrites a dynamic mesh's copy and sends the updated vertices to GL; it
  // allocates nothing. device_unavailable where the context cannot be made
  // current.
  Status do_update_mesh(MeshHandle mesh, const MeshUpdateDesc& update) override;
  Result<TextureHandle> do_create_texture(const TextureDesc& desc) override;
  void do_destroy_texture(TextureHandle texture) override;
  // glTexSubImage2D of the rectangle (and into the copy, where kept).
  Status do_update_texture(TextureHandle texture, const TextureUpdateDesc& update) override;
  Result<MaterialHandle> do_create_material(const MaterialDesc& desc) override;
  void do_destroy_material(MaterialHandle material) override;
  // Makes the context current (recreating it and uploading every resource again
  // where it was lost) and sizes the framebuffer to the target.
  Status do_begin_frame(const RenderTarget& target, const FrameDesc& frame) override;
  // Issues the draw. A failure (a shader that does not compile, a resource lost
  // with its copy) is kept, the first of the frame, for end_frame.
  void do_draw(const DrawDesc& draw) override;
  // Reads the framebuffer back into the target.
  Status do_end_frame() override;

  struct State;
  explicit Gles2Backend(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace facet::gles2

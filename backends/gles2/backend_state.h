// Gles2Backend's state, shared by the files that implement it by the steps it
// takes: gles2_backend.cpp (creation, the context), gles2_resources.cpp
// (meshes, textures, materials, their upload and restore after a context
// loss), gles2_frame.cpp (a frame's framebuffer, viewport, clear and read
// back or resolve to a screen) and draw_binding.cpp (a draw's program, uniforms and attributes).
// Internal to backends/gles2.
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <memory>
#include <vector>

#include "backends/gles2/frame_lights.h"
#include "backends/gles2/gl_caps.h"
#include "backends/gles2/gl_state.h"
#include "backends/gles2/gles2_backend.h"
#include "backends/gles2/gles2_mesh.h"
#include "backends/gles2/gles2_texture.h"
#include "backends/gles2/offscreen_target.h"
#include "backends/gles2/screen_resolve.h"
#include "backends/gles2/shader_cache.h"
#include "runtime/backend/validate.h"
#include "runtime/core/handle_pool.h"

namespace facet::gles2 {

enum class FramePath : std::uint8_t {
  offscreen = 0,   // read back into the target's pixels
  screen_resolve,  // drawn offscreen, then resolved (anti-aliasing, 565 dither) into the screen by a GPU pass
  screen_direct,   // drawn into the screen's default framebuffer
};

struct Gles2Texture {
  TextureFacts facts;  // what the contract's checks read (validate.h)
  TextureData data;    // pixels emptied after upload without keep_copies
  bool has_copy = true;
  GpuTexture gpu;
};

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
  ScreenResolve screen_resolve;
  bool screen565 = false;              // a screen context's default framebuffer holds 5-6-5 bits
  std::uint32_t generation = 0;        // the context generation the GL objects belong to
  std::uint32_t morph_attributes = 0;  // attributes from attribute_morph_first on, for GPU morphing
  std::vector<glm::vec4> joint_rows;   // a palette's upload: 3 rows a joint, palette_joints joints

  // The frame.
  RenderTarget target;
  FrameDesc frame;
  Rect region;               // the target's pixels the frame may write, in surface coordinates
  glm::vec4 viewport{0.0f};  // the shaders' u_viewport
  std::int32_t k = 1;
  // Where the frame goes (screen_turn.h): the offscreen framebuffer (read back,
  // or resolved to the screen at end_frame), or the screen's default
  // framebuffer directly, turned by the projection.
  FramePath path = FramePath::offscreen;
  glm::mat4 projection{1.0f};  // the camera's, turned for the screen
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

  // The frame's steps (gles2_frame.cpp).
  Status check_size(std::int32_t width, std::int32_t height) const;
  Status prepare_framebuffer(const RenderTarget& target, std::int32_t width, std::int32_t height);
  void place_viewport(const RenderTarget& target);
  void clear(const RenderTarget& target, const FrameDesc& frame);
  void set_line_width() const;
  FramePath path_of(const RenderTarget& target) const;
  void place_on_screen(const RenderTarget& target);
  Status resolve_to_screen();
};

}  // namespace facet::gles2

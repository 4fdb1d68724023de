// One glTF scene uploaded to GLES2 the plain way an application would: one vertex
// buffer (positions, normals, colours, texcoords one block after another) and one
// index buffer per primitive, one GL texture per glTF texture with its sampler's
// filters and wraps, and each frame the frame's lights as uniforms and one draw
// per (node, primitive). Opaque and MASK primitives draw in scene order (depth
// first, as the front end walks them), BLEND ones after them back to front by the
// view depth of their bounds' centre, as runtime/render/front_end.h orders them.
// Culling follows doubleSided (mirrored nodes swap the front face), depth test
// LESS, no depth writes for BLEND.
#pragma once

#include <GLES2/gl2.h>
#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <vector>

#include "bench/mesa_reference/shaders.h"
#include "runtime/core/error.h"
#include "runtime/render/backend.h"
#include "runtime/scene/scene.h"

namespace facet::mesa_reference {

struct GlSceneOptions {
  bool linear = false;        // skip the sRGB decode and encode (shaders.h)
  bool uint_indices = false;  // the context has GL_OES_element_index_uint
};

class GlScene {
 public:
  // Uploads scene `scene_index` of `scene` (which must outlive this object).
  // unsupported for 32-bit indices without GL_OES_element_index_uint, or an image
  // format GLES2 cannot take; device_unavailable when the program does not build.
  static Result<std::unique_ptr<GlScene>> upload(const Scene& scene, std::uint32_t scene_index,
                                                 const GlSceneOptions& options);
  ~GlScene();
  GlScene(const GlScene&) = delete;
  GlScene& operator=(const GlScene&) = delete;

  // Clears and draws one frame into the bound framebuffer (no glFinish).
  void draw(const FrameDesc& frame) const;

 private:
  struct Primitive {
    GLuint vertices = 0, indices = 0;
    GLintptr normals = -1, colors = -1, texcoords = -1;  // byte offsets; -1: absent
    GLenum mode = GL_TRIANGLES;
    GLenum index_type = 0;  // 0: unindexed
    GLsizei count = 0;
  };
  struct Item {
    std::uint32_t node = 0;
    std::uint32_t primitive = 0;  // into primitives_
    std::uint32_t material = scene_no_index;
    bool blend = false;
    glm::vec3 centre = {0, 0, 0};  // of the primitive's bounds, object space
  };

  explicit GlScene(const Scene& scene) : scene_(scene) {}
  Status upload_textures();
  Status upload_primitives(bool uint_indices);
  void collect_items(std::uint32_t scene_index);
  void set_frame_uniforms(const FrameDesc& frame) const;
  void draw_item(const Item& item, const CameraDesc& camera) const;
  void bind_material(const SceneMaterial& material, bool has_normals) const;

  const Scene& scene_;
  ShaderProgram program_;
  bool linear_ = false;
  std::vector<GLuint> textures_;        // per glTF texture
  std::vector<Primitive> primitives_;   // every mesh's primitives, mesh after mesh
  std::vector<std::uint32_t> first_primitive_;  // per mesh
  std::vector<Item> items_;             // scene order
  mutable std::vector<std::pair<float, std::uint32_t>> blend_queue_;  // (-depth, item), reserved at upload
};

}  // namespace facet::mesa_reference

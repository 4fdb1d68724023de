// The render front end: between a Scene (runtime/scene/) and a Backend. It uploads a
// scene's meshes, materials and textures once, and each frame walks the chosen
// scene's nodes, culls every primitive's world-space bounds against the view
// frustum, orders the survivors and hands them to the backend as flat DrawDesc
// records. Backends never see the scene graph.
//
// Draw order, the one every backend receives (docs/SCENE.md, "The front
// end"): first OPAQUE and MASK primitives front to back by the view depth of their
// bounds' centre, then BLEND primitives back to front; equal depths keep scene order
// (depth-first node order from the scene's roots, then primitive order in the mesh).
//
// Animation (runtime/animation/): a skinned node's primitives are drawn with the
// identity as model matrix and its skin's joint matrices (skinning.h),
// recomputed each frame from the joints' world transforms; a primitive with
// joints on a node without a skin is drawn rigidly, every joint at the node. A
// node's morph weights (SceneNode::weights, else the mesh's) go with each draw.
// Culling uses bounds that hold the deformed mesh: each morph target's
// displacement box scaled by its weight added to the primitive's bounds, then,
// skinned, the union through every joint matrix.
//
// Particles (runtime/particles/, particle_draws.h): the systems given to
// upload_particles are drawn after every opaque draw, among the blended ones
// back to front by the view depth of their bounds' centre (a primitive before
// a system at equal depth), each system's own particles sorted back to front
// when alpha-blended. Their quads are written to the backend before
// begin_frame.
//
// Memory is decided at upload: the draw list holds one entry per (node, primitive)
// of the scene and the joint matrices one per joint of each skinned node, so
// frames allocate nothing.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "runtime/backend/backend.h"
#include "runtime/core/error.h"
#include "runtime/render/particle_draws.h"
#include "runtime/scene/bounds.h"
#include "runtime/scene/scene.h"

namespace facet {

struct FrontEndStats {
  std::uint32_t candidates = 0;               // (node, primitive) pairs walked
  std::uint32_t culled = 0;                   // outside the view frustum
  std::uint32_t drawn = 0;                    // handed to the backend
  std::uint32_t particle_systems_drawn = 0;   // of drawn
  std::uint32_t particle_systems_culled = 0;  // not counted in culled
};

class RenderFrontEnd {
 public:
  explicit RenderFrontEnd(Backend& backend) : backend_(backend) {}
  ~RenderFrontEnd() { release(); }
  RenderFrontEnd(const RenderFrontEnd&) = delete;
  RenderFrontEnd& operator=(const RenderFrontEnd&) = delete;

  // Uploads every mesh primitive, material and texture of `scene` (releasing what was
  // uploaded before) and sizes the draw list for scene `scene_index`. The scene must
  // have passed link_node_hierarchy and stays referenced: each frame reads its
  // nodes' world matrices, so it must outlive the upload and keep its structure,
  // while transforms may change. invalid_argument for a scene index that is not a
  // scene or a texture whose image was released (image_release.h), validate_scene's
  // status, or the backend's (nothing stays uploaded then). A texture whose image
  // is unsampled gets no backend texture: nothing may sample it.
  Status upload(const Scene& scene, std::uint32_t scene_index);

  // Makes the backend resources of `particles` (after upload(), which drops
  // them): from now on every frame draws them as they are then. They must
  // outlive the front end's use and keep their systems. The backend's error,
  // or invalid_argument for a texture index that is not the scene's.
  Status upload_particles(const SceneParticles& particles);

  // Destroys every backend resource the upload created; does nothing when none.
  void release();

  // One frame: begin_frame(target, frame), the culled and ordered draws, end_frame.
  // frame.camera is the view culled against. Needs an upload and up-to-date world
  // transforms (FACET_CHECK). Returns the backend's failure, if any.
  Status render(const RenderTarget& target, const FrameDesc& frame);

  // The last frame's counts.
  FrontEndStats stats() const { return stats_; }
  // Entries of the draw list, fixed at upload.
  std::uint32_t draw_capacity() const { return static_cast<std::uint32_t>(items_.size()); }
  // The particle systems' geometry buffers (bytes), fixed at upload_particles.
  std::size_t particle_bytes() const { return particles_.bytes(); }
  // Joint matrices the front end keeps for the skinned nodes, fixed at upload.
  std::uint32_t joint_matrix_capacity() const { return static_cast<std::uint32_t>(joint_matrices_.size()); }
  // The backend resources of the scene's objects, for tests and tools.
  MeshHandle primitive_mesh(std::uint32_t mesh, std::uint32_t primitive) const;
  MaterialHandle material(std::uint32_t material) const;  // scene_no_index: the default material

  // What draw call k of the last frame drew (in the order render() made them,
  // which the backend records): the node and the mesh primitive; all three
  // scene_no_index for a particle system's draw or k past the frame's draws.
  // The soft backend's polygon ids name draws this way (docs/PICKING.md).
  struct DrawSource {
    std::uint32_t node = scene_no_index;
    std::uint32_t mesh = scene_no_index;
    std::uint32_t primitive = scene_no_index;
  };
  DrawSource draw_source(std::uint32_t k) const;

 private:
  // One (node, primitive) of the chosen scene, in scene order.
  struct DrawItem {
    std::uint32_t node = 0;
    std::uint32_t scene_mesh = 0, scene_primitive = 0;  // the scene's indices
    MeshHandle mesh;
    MaterialHandle material;
    bool blend = false;
    Aabb bounds;  // object space
    // Skinned (or a mesh with joints on a node without a skin): its palette in
    // joint_matrices_, joint_count of them; no_palette otherwise.
    std::uint32_t palette = no_palette;
    std::uint32_t joint_count = 0;
    // Morph targets: their displacement boxes in target_bounds_ from first_target.
    std::uint32_t first_target = 0;
    std::uint32_t targets = 0;
    const std::vector<float>* default_weights = nullptr;  // the mesh's
  };
  static constexpr std::uint32_t no_palette = 0xFFFFFFFFu;
  // A node whose joint matrices are computed once a frame for all its primitives.
  struct Palette {
    std::uint32_t node = 0;
    std::uint32_t skin = scene_no_index;  // none: every joint at the node (rigid)
    std::uint32_t first = 0;              // into joint_matrices_
    std::uint32_t count = 0;
  };
  // A draw that survived culling, with the depth it sorts by.
  struct QueuedDraw {
    bool blend = false;
    float sort_key = 0;      // view depth (opaque) or its negation (blend): ascending
    std::uint32_t item = 0;  // scene order
  };

  Status upload_textures(const Scene& scene);
  Status upload_materials(const Scene& scene);
  Status upload_meshes(const Scene& scene);
  void collect_draw_items(const Scene& scene, std::uint32_t scene_index);
  std::uint32_t palette_for(const Scene& scene, std::uint32_t node, std::uint32_t joint_count);
  void update_palettes();
  Aabb world_bounds(const DrawItem& item) const;
  std::span<const float> morph_weights(const DrawItem& item) const;
  void queue_visible_draws(const CameraDesc& camera);

  Backend& backend_;
  const Scene* scene_ = nullptr;
  std::vector<TextureHandle> textures_;  // per scene texture
  std::vector<MaterialHandle> materials_;
  MaterialHandle default_material_;
  std::vector<MeshHandle> primitives_;          // every mesh's primitives, mesh after mesh
  std::vector<std::uint32_t> first_primitive_;  // per mesh, into primitives_
  std::vector<DrawItem> items_;
  std::vector<Palette> palettes_;
  std::vector<glm::mat4> joint_matrices_;
  std::vector<Aabb> target_bounds_;  // per morph target of each item
  std::vector<QueuedDraw> queue_;    // capacity items_.size() + particle systems, reserved at upload
  ParticleDraws particles_;          // queued as items items_.size() + k
  FrontEndStats stats_;
};

}  // namespace facet

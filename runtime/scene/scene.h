// The scene model: plain data, no rendering and no I/O. It has the shape of a
// glTF 2.0 document (nodes, meshes of primitives, materials, textures, samplers,
// images, cameras, KHR_lights_punctual lights, skins, animations, particle
// emitters, several scenes of root nodes) so
// that the glTF loader fills it directly, and procedural scenes are built by hand.
// Everything refers to everything else by index into the Scene's arrays; a mesh
// may be referenced by many nodes. The render front end (runtime/render/
// front_end.h) turns it into backend resources and draws; backends never see it.
//
// After building or loading: link_node_hierarchy() (hierarchy.h) checks the
// parent/child links and fills the parent indices and the update order, and
// validate_scene() (runtime/assets/validate_scene.h) checks every other index.
#pragma once

#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "runtime/backend/backend_types.h"
#include "runtime/scene/animation_clip.h"
#include "runtime/scene/bounds.h"
#include "runtime/scene/mesh_data.h"
#include "runtime/scene/particle_desc.h"

namespace facet {

// "No object": the value of an optional index (a node without a mesh, a material
// without a texture, a root node's parent).
inline constexpr std::uint32_t scene_no_index = 0xFFFFFFFFu;

// ---- images, samplers, textures ---------------------------------------------

// Decoded texels in the storage the device's texture policy chose (the glTF
// loader's TexturePolicy): rgba8 is 4 bytes a texel, rgb565 one native-endian
// uint16 a texel (texel_bytes, backend.h); no other format. Rows top to bottom;
// texcoord (0,0) is the first texel.
struct SceneImage {
  std::string name;
  std::uint32_t width = 0, height = 0;
  TextureFormat format = TextureFormat::rgba8;
  std::vector<std::uint8_t> pixels;                   // width * height * texel_bytes(format)
  std::uint32_t source_width = 0, source_height = 0;  // as encoded in the file, before downscaling
  bool placeholder = false;                           // the file's image could not be used; this stands in for it
  // No material or particle emitter samples it, so the loader read its size but
  // did not decode it (GltfLoadOptions::decode_unsampled_images): width and
  // height 0, no pixels. Its textures get no backend texture.
  bool unsampled = false;
  // Its pixels were freed once the backend held its own copy
  // (release_image_pixels, image_release.h): the size stays, the pixels are gone,
  // and the scene cannot be uploaded again.
  bool released = false;
};

// glTF's sampler (the enums are the backend contract's, runtime/backend/backend.h),
// passed on to the backend whole. glTF leaves undefined filters to the renderer:
// facet's choice is these defaults, bilinear magnification and trilinear
// minification (mipmaps built by the backend), also for a texture with no sampler.
struct SceneSampler {
  TextureFilter mag_filter = TextureFilter::linear;
  TextureFilter min_filter = TextureFilter::linear;
  MipmapFilter mipmap_filter = MipmapFilter::linear;
  TextureWrapMode wrap_s = TextureWrapMode::repeat;
  TextureWrapMode wrap_t = TextureWrapMode::repeat;
};

struct SceneTexture {
  std::uint32_t image = scene_no_index;    // required
  std::uint32_t sampler = scene_no_index;  // none: glTF's default (repeat, filters up to the renderer)
};

// ---- materials --------------------------------------------------------------

enum class AlphaMode : std::uint8_t { opaque = 0, mask, blend };

struct SceneMaterial {
  std::string name;
  glm::vec4 base_color = {1, 1, 1, 1};  // linear rgba (glTF baseColorFactor)
  std::uint32_t base_color_texture = scene_no_index;
  AlphaMode alpha_mode = AlphaMode::opaque;
  float alpha_cutoff = 0.5f;  // used with AlphaMode::mask
  bool double_sided = false;
  bool unlit = false;              // KHR_materials_unlit
  glm::vec3 emissive = {0, 0, 0};  // linear (glTF emissiveFactor); KHR_materials_emissive_strength is not read
  // glTF pbrMetallicRoughness factors, in [0, 1]; the front end maps them to a
  // Blinn-Phong highlight (front_end.cpp). Their texture is not sampled.
  float metallic = 1.0f;
  float roughness = 1.0f;
};

// ---- meshes -----------------------------------------------------------------

// One draw's worth of triangles, lines or points (MeshData::topology). The vertex
// and index arrays are owned here, in MeshDesc's layout (MeshData::desc()); indices
// are 16-bit where they fit (narrow_indices, index_narrowing.h). A loader bakes a
// texture transform (KHR_texture_transform) into the texcoords, since a primitive
// has one material.
struct ScenePrimitive {
  MeshData data;
  std::uint32_t material = scene_no_index;  // none: glTF's default material (white, opaque, single-sided)
  Aabb bounds;                              // object space (aabb_of_points on the positions)
};

struct SceneMesh {
  std::string name;
  std::vector<ScenePrimitive> primitives;
  // Default morph target weights (glTF mesh.weights), one a target; every
  // primitive has this many targets. Empty: no targets, or all weights 0.
  std::vector<float> weights;
};

// ---- skins --------------------------------------------------------------------

// glTF skin: the joints' nodes and their inverse bind matrices (identity when the
// file has none). A skinned vertex lands in world space at
// sum_i w_i * world(joints[j_i]) * inverse_bind_matrices[j_i] * p, the skinned
// node's own transform ignored (glTF 2.0 "Skins"). Joint matrices are affine.
struct SceneSkin {
  std::string name;
  std::vector<std::uint32_t> joints;
  std::vector<glm::mat4> inverse_bind_matrices;  // one per joint
  std::uint32_t skeleton = scene_no_index;       // the common root, informative only
};

// ---- cameras and lights -----------------------------------------------------

enum class CameraType : std::uint8_t { perspective = 0, orthographic };

// glTF camera. Perspective: yfov (radians), aspect_ratio (0: the target's),
// znear > 0, zfar (0: infinite). Orthographic: xmag, ymag are half the width and
// height of the view volume, 0 <= znear < zfar. See camera.h for the matrices.
struct SceneCamera {
  std::string name;
  CameraType type = CameraType::perspective;
  float yfov = 0.8f;
  float aspect_ratio = 0.0f;
  float xmag = 1.0f, ymag = 1.0f;
  float znear = 0.1f;
  float zfar = 0.0f;
};

enum class PunctualLightType : std::uint8_t { directional = 0, point, spot };

// KHR_lights_punctual. A light shines down its node's local -Z (directional, spot).
struct SceneLight {
  std::string name;
  PunctualLightType type = PunctualLightType::directional;
  glm::vec3 color = {1, 1, 1};                    // linear
  float intensity = 1.0f;                         // lux (directional) or candela (point, spot)
  float range = 0.0f;                             // 0: infinite (point, spot)
  float inner_cone_angle = 0.0f;                  // radians, spot only
  float outer_cone_angle = 0.78539816339744831f;  // radians (pi / 4), spot only
};

// ---- nodes and scenes -------------------------------------------------------

struct SceneNode {
  std::string name;
  std::vector<std::uint32_t> children;
  // Local transform: T * R * S, or `matrix` when use_matrix (glTF allows either).
  glm::vec3 translation = {0, 0, 0};
  glm::quat rotation = glm::quat(1, 0, 0, 0);  // unit quaternion; glm's order is (w, x, y, z)
  glm::vec3 scale = {1, 1, 1};
  bool use_matrix = false;
  glm::mat4 matrix = glm::mat4(1.0f);

  std::uint32_t mesh = scene_no_index;
  std::uint32_t camera = scene_no_index;
  std::uint32_t light = scene_no_index;
  std::uint32_t skin = scene_no_index;  // with a mesh whose primitives carry joints and weights
  // A particle emitter at this node (Scene::particle_emitters; glTF's
  // FACET_particle_emitter): it moves with the node (runtime/particles/).
  std::uint32_t particle_emitter = scene_no_index;
  // Morph target weights of the node's mesh (glTF node.weights, else the mesh's
  // defaults): what "weights" animation channels write. Empty: the mesh's own.
  std::vector<float> weights;

  // Filled by link_node_hierarchy / update_world_transforms (hierarchy.h).
  std::uint32_t parent = scene_no_index;
  glm::mat4 world = glm::mat4(1.0f);  // object -> world
};

// One glTF scene: the root nodes drawn together.
struct SceneRoots {
  std::string name;
  std::vector<std::uint32_t> nodes;
};

struct Scene {
  std::vector<SceneNode> nodes;
  std::vector<SceneMesh> meshes;
  std::vector<SceneMaterial> materials;
  std::vector<SceneTexture> textures;
  std::vector<SceneSampler> samplers;
  std::vector<SceneImage> images;
  std::vector<SceneCamera> cameras;
  std::vector<SceneLight> lights;
  std::vector<SceneSkin> skins;
  std::vector<AnimationClip> animations;
  // Particle systems, each placed by the nodes whose particle_emitter names it;
  // a desc's render.texture is an index into `textures`.
  std::vector<ParticleSystemDesc> particle_emitters;
  std::vector<SceneRoots> scenes;
  std::uint32_t default_scene = 0;

  // Every node once, each after its parent (link_node_hierarchy fills it).
  std::vector<std::uint32_t> update_order;
  // Set whenever a local transform changes; update_world_transforms clears it.
  bool world_transforms_dirty = true;
};

}  // namespace facet

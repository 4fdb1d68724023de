// The backend contract's types: the resource descriptors (meshes, textures,
// materials), the handles that name created resources, the frame and draw
// records and the counters that the Backend interface (backend.h) takes and
// gives. Plain structs whose zero value is valid (sokol style). They are apart
// from the interface because the scene model and the animation code describe
// their data in these terms (topologies, texture formats, sampler filters, the
// deformation limits) without ever calling a backend.
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "runtime/backend/handles.h"
#include "runtime/backend/target.h"

namespace facet {

// ---- resources ------------------------------------------------------------

// What the indices of a mesh make. Strips, fans and loops are expanded to these
// lists by whoever builds the mesh (the glTF loader), so a backend draws three
// kinds only.
enum class PrimitiveTopology : std::uint8_t {
  triangles = 0,  // every 3 indices a triangle
  lines,          // every 2 indices a line segment, 1 pixel wide
  points,         // every index a point, one pixel
};

// One morph target's displacements (glTF "Morph Targets").
struct MorphTargetDesc {
  const float* positions = nullptr;  // xyz per vertex, or null (none)
  const float* normals = nullptr;    // xyz per vertex, or null (none)
};

// Most morph targets a mesh may have, and most joints a skinned mesh may index.
constexpr std::uint32_t max_morph_targets = 8;
constexpr std::uint32_t max_mesh_joints = 1024;

// Vertex data is copied (and converted to facet::real) at creation; the pointers
// need only live for the call. Triangles are counter-clockwise when front-facing,
// as in glTF and OpenGL.
//
// Deformation (book 6.3, glTF 2.0 "Skins" and "Morph Targets"), per draw:
// morphing first, p' = p + sum_t w_t dp_t and n' = n + sum_t w_t dn_t (w_t the
// draw's morph weights), then linear-blend skinning, p'' = sum_i w_i J[j_i] p'
// and n'' = sum_i w_i J[j_i] n' through the upper 3x3 of each joint matrix, n''
// normalized where it is lit. A mesh with joints needs joint matrices in every
// draw; face normals of flat shading come from the deformed positions.
struct MeshDesc {
  const float* positions = nullptr;  // xyz per vertex; required
  const float* normals = nullptr;    // xyz per vertex; optional (lighting needs them)
  const float* colors = nullptr;     // linear rgba per vertex; optional (white)
  const float* texcoords = nullptr;  // uv per vertex; optional
  std::uint32_t vertex_count = 0;
  const std::uint16_t* indices16 = nullptr;  // at most one of indices16/indices32;
  const std::uint32_t* indices32 = nullptr;  // neither: vertices 0, 1, 2, ... in order
  std::uint32_t index_count = 0;             // a multiple of 3 (triangles) or 2 (lines)
  PrimitiveTopology topology = PrimitiveTopology::triangles;
  const char* label = nullptr;  // named in error messages
  // Skinning: 4 joint indices (each < joint_count) and 4 weights (finite, >= 0,
  // not all 0, summing to about 1: they are used as given) per vertex, or both
  // null. An influence of weight 0 is ignored whatever its joint.
  const std::uint16_t* joints = nullptr;
  const float* weights = nullptr;
  std::uint32_t joint_count = 0;                   // 1..max_mesh_joints with joints
  const MorphTargetDesc* morph_targets = nullptr;  // morph_target_count of them
  std::uint32_t morph_target_count = 0;            // 0..max_morph_targets
  // Dynamic: its vertices are rewritten between frames by update_mesh (particle
  // billboards). vertex_count is then the capacity, and the data given here
  // (positions may be null: all zero) its first contents. A dynamic mesh has
  // positions, colours and texcoords (given or not, each is stored), no normals,
  // joints or morph targets, and its indices are fixed at creation.
  bool dynamic = false;
};

// New contents for the first vertex_count vertices of a dynamic mesh
// (update_mesh); vertices past them keep what they had. Each array is
// vertex_count long, or null to leave that attribute as it was.
struct MeshUpdateDesc {
  const float* positions = nullptr;  // xyz per vertex
  const float* colors = nullptr;     // linear rgba per vertex
  const float* texcoords = nullptr;  // uv per vertex
  std::uint32_t vertex_count = 0;    // <= the mesh's vertex_count
};

enum class TextureFormat : std::uint8_t {
  rgba8 = 0,  // 4 bytes a texel: r, g, b, a
  rgb565,     // one native-endian uint16 a texel: r in bits 15..11, g 10..5, b 4..0; opaque
  l8,         // 1 byte a texel: luminance, sampled as (l, l, l, 255)
  la88,       // 2 bytes a texel: luminance, alpha, sampled as (l, l, l, a)
};

// Bytes a texel of the format takes in TextureDesc::pixels (and in a scene
// image's, SceneImage): 4 (rgba8), 2 (rgb565, la88), 1 (l8); 0 for a value that
// is no TextureFormat.
constexpr std::uint32_t texel_bytes(TextureFormat format) {
  switch (format) {
    case TextureFormat::rgba8: return 4;
    case TextureFormat::rgb565: return 2;
    case TextureFormat::l8: return 1;
    case TextureFormat::la88: return 2;
  }
  return 0;
}

enum class TextureWrapMode : std::uint8_t { repeat = 0, clamp_to_edge, mirrored_repeat };
// glTF's (and GL's) sampler filters.
enum class TextureFilter : std::uint8_t { nearest = 0, linear };
enum class MipmapFilter : std::uint8_t {
  none = 0,  // no mipmaps: the base level only
  nearest,   // the nearest level
  linear,    // between the two nearest levels (with min_filter linear: trilinear)
};

// What a texture's stored values mean (docs/MATERIALS.md, "Colour pipeline").
enum class TextureColorSpace : std::uint8_t {
  srgb = 0,  // sRGB-encoded colour (glTF's base colour textures): filtered as stored, then decoded to linear
  linear,    // linear values, used as stored
};

struct TextureDesc {
  const void* pixels = nullptr;  // rows top to bottom; texcoord (0,0) is the first texel
  std::uint32_t width = 0, height = 0;
  TextureFormat format = TextureFormat::rgba8;
  TextureWrapMode wrap_s = TextureWrapMode::repeat;  // along u (columns)
  TextureWrapMode wrap_t = TextureWrapMode::repeat;  // along v (rows)
  TextureFilter mag_filter = TextureFilter::nearest;
  TextureFilter min_filter = TextureFilter::nearest;
  MipmapFilter mipmap_filter = MipmapFilter::none;  // not none: the backend builds the mipmaps at creation
  TextureColorSpace color_space = TextureColorSpace::srgb;
  const char* label = nullptr;
  // Dynamic: its texels are rewritten in place between frames by update_texture
  // (a camera's frames), the handle and the storage staying the same. A dynamic
  // texture has no mipmaps (mipmap_filter none); pixels are its first contents.
  bool dynamic = false;
};

// New texels for a rectangle of a dynamic texture (update_texture): width x
// height texels whose top left is texel (x, y), rows top to bottom and tightly
// packed (width * texel_bytes(format) bytes a row), in the texture's format.
// Texels outside the rectangle keep what they had. The pointer need only live
// for the call.
struct TextureUpdateDesc {
  const void* pixels = nullptr;
  std::uint32_t x = 0, y = 0;
  std::uint32_t width = 0, height = 0;
};

enum class CullMode : std::uint8_t { back = 0, none, front };
enum class CompareFunc : std::uint8_t { less = 0, lequal, equal, gequal, greater, notequal, always, never };
enum class Shading : std::uint8_t {
  gouraud = 0,  // colour computed per vertex, interpolated per pixel
  flat,         // one colour per triangle, lit with the face normal
  phong,        // lit per pixel from the interpolated normal and position (soft: pixel_lighting.h)
};

// How a fragment's colour meets the target's (straight alpha, on stored values).
enum class BlendMode : std::uint8_t {
  opaque = 0,  // written as computed (alpha included)
  alpha,       // src * a + dst * (1 - a); the target's alpha becomes a + dst_a * (1 - a)
  additive,    // src * a + dst, saturating (effects, particles); target alpha as for alpha
};

struct MaterialDesc {
  glm::vec4 base_color = {1, 1, 1, 1};  // linear rgba, multiplies vertex colours
  BlendMode blend = BlendMode::opaque;
  // Alpha test (glTF MASK): fragments whose alpha is below the cutoff are
  // discarded, colour and depth. 0 disables it.
  float alpha_cutoff = 0.0f;
  Shading shading = Shading::gouraud;
  bool unlit = false;  // true: base colour x vertex colour, no lights
  // Linear light the surface gives off, added to the lit colour (after the lights,
  // before the final clamp to [0, 1]), as glTF's emissiveFactor; unlit materials
  // ignore it (KHR_materials_unlit has no emission).
  glm::vec3 emissive = {0, 0, 0};
  CullMode cull = CullMode::back;
  CompareFunc depth_compare = CompareFunc::less;
  bool depth_test = true;
  bool depth_write = true;
  TextureHandle base_color_texture;  // optional
  const char* label = nullptr;
  // Blinn-Phong specular (book 4.4): per light, specular x (n.h)^shininess, h the
  // half vector between the light and the viewer (at the view-space origin); none
  // where n.l <= 0 and none from ambient light. GL's single-colour model: it is
  // added to the lit colour before the texture modulates it. Specular 0 is no
  // highlight at all. Specular is clamped to [0, 1], shininess to [1, 2048].
  glm::vec3 specular = {0, 0, 0};  // linear rgb
  float shininess = 32.0f;
  // glTF doubleSided: a back face is lit with its normal reversed. Off, back faces
  // (drawn when cull allows) are lit as the front.
  bool two_sided_lighting = false;
};

// ---- frames ---------------------------------------------------------------

struct CameraDesc {
  glm::mat4 view = glm::mat4(1.0f);        // world -> view (right-handed, looking down -Z)
  glm::mat4 projection = glm::mat4(1.0f);  // view -> clip, OpenGL conventions (NDC z in [-1,1])
};

enum class LightType : std::uint8_t { directional = 0, ambient, point, spot };

// Point and spot lights fall off as glTF's KHR_lights_punctual says: intensity /
// d^2, times the window clamp(1 - (d / range)^4, 0, 1) when range > 0; a spot
// also by its cone, smoothly from inner to outer.
struct LightDesc {
  LightType type = LightType::directional;
  glm::vec3 color = {1, 1, 1};         // linear, already multiplied by intensity
  glm::vec3 direction = {0, 0, -1};    // world space, the direction the light travels (directional, spot)
  glm::vec3 position = {0, 0, 0};      // world space (point, spot)
  float range = 0.0f;                  // point, spot: 0 is infinite
  float inner_cone_cos = 1.0f;         // spot: cosines of the inner and outer cone angles,
  float outer_cone_cos = 0.70710678f;  // inner > outer; full light inside inner, none outside outer
};

constexpr std::uint32_t max_lights = 8;

struct LightSet {
  LightDesc lights[max_lights];
  std::uint32_t count = 0;
};

struct ClearDesc {
  bool color = true;
  Rgba8 color_value = {0, 0, 0, 0xFF};  // in the target's encoding, written unchanged
  bool depth = true;
};

// Shading chosen for the whole frame, over each material's: flat materials stay
// flat, unlit ones unlit.
enum class ShadingOverride : std::uint8_t {
  none = 0,  // each material's shading
  gouraud,   // every lit non-flat material per vertex
  phong,     // every lit non-flat material per pixel
};

// Anti-aliasing of a frame (book 4.3): ordered-grid supersampling, k x k samples
// a pixel on a regular grid, each pixel the rounded mean of its samples. The
// software backend renders the samples band by band (backends/soft/sample_resolve.h);
// lines and points are k samples wide, one pixel.
enum class AntiAliasing : std::uint8_t {
  none = 0,
  grid2x2,  // 4 samples a pixel
  grid4x4,  // 16 samples a pixel
};

struct FrameDesc {
  ClearDesc clear;
  CameraDesc camera;
  LightSet lights;
  ShadingOverride shading_override = ShadingOverride::none;
  AntiAliasing anti_aliasing = AntiAliasing::none;
};

struct DrawDesc {
  MeshHandle mesh;
  std::uint32_t first_index = 0;
  std::uint32_t index_count = 0;  // 0: to the end of the mesh
  MaterialHandle material;
  glm::mat4 model = glm::mat4(1.0f);  // object -> world
  // The model matrix mirrors (negative determinant), so front faces wind
  // clockwise: culling swaps back and front (glTF 2.0, "Transformations").
  bool mirrored = false;
  // A skinned mesh's joint matrices, the mesh's joint_count of them, each
  // joint -> object space for `model` (the front end passes world(joint) x
  // inverse bind matrix, with model the identity). Affine: the bottom row is
  // taken as (0, 0, 0, 1). Read during draw() only.
  const glm::mat4* joint_matrices = nullptr;
  // Morph weights, morph_weight_count (at most the mesh's targets) of them,
  // missing ones 0; null: all 0, the base mesh. Read during draw() only.
  const float* morph_weights = nullptr;
  std::uint32_t morph_weight_count = 0;
};

// The triangle counters count triangles only; line and point draws add to
// draws and pixels_written.
struct BackendStats {
  std::uint64_t draws = 0;
  std::uint64_t triangles_submitted = 0;
  std::uint64_t triangles_rasterized = 0;  // after culling and clipping
  // Dropped whole before setup as behind what was already drawn (the software
  // backend's coarse depth test); neither culled nor rasterized.
  std::uint64_t triangles_hidden = 0;
  std::uint64_t pixels_written = 0;  // colour writes that passed every test
};

}  // namespace facet

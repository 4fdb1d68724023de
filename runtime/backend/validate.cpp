#include "runtime/backend/validate.h"

#include <cmath>
#include <string>

#include "runtime/core/check.h"

namespace facet {
namespace {

std::string label_of(const char* label, const char* kind) {
  return label ? std::string(kind) + " '" + label + "'" : std::string(kind);
}

Error invalid(const std::string& what, const std::string& why) {
  return make_error(ErrorCode::invalid_argument, what + ": " + why);
}

// An enum value outside the ones this version knows: a newer caller, or memory
// that was never a descriptor. Refused like an unknown pixel format.
Error unknown(const std::string& what, const char* field, unsigned value) {
  return make_error(ErrorCode::unsupported, what + ": unknown " + field + " " + std::to_string(value));
}

const char* topology_name(PrimitiveTopology topology) {
  switch (topology) {
    case PrimitiveTopology::triangles: return "triangles";
    case PrimitiveTopology::lines: return "lines";
    case PrimitiveTopology::points: return "points";
  }
  return "unknown";
}

bool known_wrap(TextureWrapMode mode) {
  return mode == TextureWrapMode::repeat || mode == TextureWrapMode::clamp_to_edge ||
         mode == TextureWrapMode::mirrored_repeat;
}

bool known_filter(TextureFilter filter) { return filter == TextureFilter::nearest || filter == TextureFilter::linear; }

bool known_mipmap_filter(MipmapFilter filter) {
  return filter == MipmapFilter::none || filter == MipmapFilter::nearest || filter == MipmapFilter::linear;
}

// What a dynamic mesh cannot have: update_mesh rewrites positions, colours and
// texcoords only, so normals would go stale and deformation has nothing to
// rewrite from.
Status validate_dynamic(const MeshDesc& desc, const std::string& what) {
  if (desc.normals) return invalid(what, "a dynamic mesh has no normals");
  if (desc.joints || desc.weights) return invalid(what, "a dynamic mesh has no joints or weights");
  if (desc.morph_targets || desc.morph_target_count) return invalid(what, "a dynamic mesh has no morph targets");
  return {};
}

}  // namespace

Status validate_mesh_desc(const MeshDesc& desc) {
  const std::string what = label_of(desc.label, "mesh");
  if (!desc.positions && !desc.dynamic) return invalid(what, "no positions");
  if (desc.vertex_count == 0) return invalid(what, "vertex_count is 0");
  const std::uint32_t per_primitive = indices_per_primitive(desc.topology);
  if (per_primitive == 0) return unknown(what, "topology", unsigned(desc.topology));
  if (desc.indices16 && desc.indices32) return invalid(what, "both 16- and 32-bit indices given");
  const bool indexed = desc.indices16 || desc.indices32;
  const std::uint32_t count = indexed ? desc.index_count : desc.vertex_count;
  if (indexed && desc.index_count == 0) return invalid(what, "indices given but index_count is 0");
  if (!indexed && desc.index_count != 0) return invalid(what, "index_count given without indices");
  // Points take any count: vertex_count and index_count are already known to be above 0.
  if (count % per_primitive != 0)
    return invalid(what, std::to_string(count) + " indices is not a multiple of " + std::to_string(per_primitive) +
                             " (" + topology_name(desc.topology) + ")");
  for (std::uint32_t i = 0; indexed && i < desc.index_count; ++i) {
    const std::uint32_t index = desc.indices16 ? desc.indices16[i] : desc.indices32[i];
    if (index >= desc.vertex_count)
      return make_error(ErrorCode::out_of_range, what + ": index " + std::to_string(index) + " at position " +
                                                     std::to_string(i) + " is not below vertex_count " +
                                                     std::to_string(desc.vertex_count));
  }
  if (desc.dynamic)
    if (Status s = validate_dynamic(desc, what); !s) return s;
  return validate_mesh_deformation(desc);
}

Status validate_mesh_update(const MeshUpdateDesc& update, const char* label, bool dynamic, std::uint32_t capacity) {
  // The strings are made only on refusal: a particle system updates every frame.
  if (!dynamic) return invalid(label_of(label, "mesh"), "update_mesh of a mesh that is not dynamic");
  if (update.vertex_count > capacity)
    return invalid(label_of(label, "mesh"), "update of " + std::to_string(update.vertex_count) +
                                                " vertices, over its capacity of " + std::to_string(capacity));
  return {};
}

Status validate_mesh_deformation(const MeshDesc& desc) {
  const std::string what = label_of(desc.label, "mesh");
  if (bool(desc.joints) != bool(desc.weights)) return invalid(what, "joints and weights come together");
  if (desc.joints) {
    if (desc.joint_count == 0 || desc.joint_count > max_mesh_joints)
      return make_error(ErrorCode::out_of_range, what + ": joint_count " + std::to_string(desc.joint_count) +
                                                     " is not in 1.." + std::to_string(max_mesh_joints));
    for (std::uint32_t i = 0; i < 4 * desc.vertex_count; ++i) {
      const float w = desc.weights[i];
      if (!(w >= 0.0f) || !std::isfinite(w))
        return invalid(what, "weight " + std::to_string(i % 4) + " of vertex " + std::to_string(i / 4) +
                                 " is not a finite number >= 0");
      if (w > 0.0f && desc.joints[i] >= desc.joint_count)
        return make_error(ErrorCode::out_of_range, what + ": joint " + std::to_string(desc.joints[i]) + " of vertex " +
                                                       std::to_string(i / 4) + " is not below joint_count " +
                                                       std::to_string(desc.joint_count));
      // All four 0 would put the vertex at the origin whatever the pose.
      if (i % 4 == 3 && !(desc.weights[i - 3] + desc.weights[i - 2] + desc.weights[i - 1] + w > 0.0f))
        return invalid(what, "the weights of vertex " + std::to_string(i / 4) + " are all 0");
    }
  } else if (desc.joint_count != 0) {
    return invalid(what, "joint_count given without joints");
  }
  if (desc.morph_target_count > max_morph_targets)
    return make_error(ErrorCode::out_of_range, what + ": " + std::to_string(desc.morph_target_count) +
                                                   " morph targets, at most " + std::to_string(max_morph_targets));
  if (desc.morph_target_count && !desc.morph_targets) return invalid(what, "morph_target_count given without targets");
  for (std::uint32_t t = 0; t < desc.morph_target_count; ++t) {
    for (const float* values : {desc.morph_targets[t].positions, desc.morph_targets[t].normals}) {
      for (std::uint32_t i = 0; values && i < 3 * desc.vertex_count; ++i)
        if (!std::isfinite(values[i]))
          return invalid(what, "morph target " + std::to_string(t) + " has a value that is not finite at vertex " +
                                   std::to_string(i / 3));
    }
  }
  return {};
}

MeshFacts mesh_facts_of(const MeshDesc& desc) {
  MeshFacts facts;
  facts.vertex_count = desc.vertex_count;
  facts.index_count = desc.indices16 || desc.indices32 ? desc.index_count : desc.vertex_count;
  facts.topology = desc.topology;
  facts.joint_count = desc.joints ? desc.joint_count : 0;
  facts.morph_target_count = desc.morph_target_count;
  facts.dynamic = desc.dynamic;
  facts.labelled = desc.label != nullptr;
  if (desc.label) facts.label = desc.label;
  return facts;
}

void check_draw(const DrawDesc& draw, const MeshFacts& mesh, bool texture_live) {
  const std::uint32_t count = resolved_index_count(draw, mesh.index_count);
  FACET_CHECK(draw.first_index <= mesh.index_count && count <= mesh.index_count - draw.first_index,
              "draw: index range outside the mesh");
  const std::uint32_t per_primitive = indices_per_primitive(mesh.topology);
  FACET_CHECK(count % per_primitive == 0 && draw.first_index % per_primitive == 0,
              "draw: index range is not whole primitives");
  FACET_CHECK(texture_live, "draw: the material's texture was destroyed");
  FACET_CHECK(mesh.joint_count == 0 || draw.joint_matrices, "draw: a skinned mesh needs joint matrices");
  FACET_CHECK(draw.morph_weight_count <= mesh.morph_target_count, "draw: more morph weights than the mesh has targets");
  FACET_CHECK(draw.morph_weight_count == 0 || draw.morph_weights, "draw: morph_weight_count without weights");
}

Status validate_frame_desc(const FrameDesc& frame) {
  if (frame.anti_aliasing > AntiAliasing::grid4x4)
    return make_error(ErrorCode::invalid_argument, "frame: unknown anti_aliasing");
  return {};
}

Status validate_texture_desc(const TextureDesc& desc) {
  const std::string what = label_of(desc.label, "texture");
  if (!desc.pixels) return invalid(what, "no pixels");
  if (desc.width == 0 || desc.height == 0) return invalid(what, "zero size");
  if (desc.width > 8192 || desc.height > 8192)
    return make_error(ErrorCode::out_of_range, what + ": larger than 8192 texels on a side");
  if (texel_bytes(desc.format) == 0) return unknown(what, "format", unsigned(desc.format));
  if (!known_wrap(desc.wrap_s)) return unknown(what, "wrap_s", unsigned(desc.wrap_s));
  if (!known_wrap(desc.wrap_t)) return unknown(what, "wrap_t", unsigned(desc.wrap_t));
  if (!known_filter(desc.mag_filter)) return unknown(what, "mag_filter", unsigned(desc.mag_filter));
  if (!known_filter(desc.min_filter)) return unknown(what, "min_filter", unsigned(desc.min_filter));
  if (!known_mipmap_filter(desc.mipmap_filter)) return unknown(what, "mipmap_filter", unsigned(desc.mipmap_filter));
  if (desc.color_space > TextureColorSpace::linear) return unknown(what, "color_space", unsigned(desc.color_space));
  if (desc.dynamic && desc.mipmap_filter != MipmapFilter::none)
    return invalid(what, "a dynamic texture has no mipmaps (mipmap_filter must be none)");
  return {};
}

TextureFacts texture_facts_of(const TextureDesc& desc) {
  TextureFacts facts;
  facts.width = desc.width;
  facts.height = desc.height;
  facts.format = desc.format;
  facts.dynamic = desc.dynamic;
  facts.labelled = desc.label != nullptr;
  if (desc.label) facts.label = desc.label;
  return facts;
}

Status validate_texture_update(const TextureUpdateDesc& update, const TextureFacts& texture) {
  // The strings are made only on refusal: a camera updates every frame.
  const char* label = texture.label_or_null();
  if (!texture.dynamic) return invalid(label_of(label, "texture"), "update_texture of a texture that is not dynamic");
  if (!update.pixels) return invalid(label_of(label, "texture"), "update_texture with no pixels");
  if (update.width == 0 || update.height == 0)
    return invalid(label_of(label, "texture"), "update_texture of zero size");
  if (std::uint64_t(update.x) + update.width > texture.width ||
      std::uint64_t(update.y) + update.height > texture.height)
    return make_error(ErrorCode::out_of_range,
                      label_of(label, "texture") + ": update_texture of " + std::to_string(update.width) + "x" +
                          std::to_string(update.height) + " texels at (" + std::to_string(update.x) + ", " +
                          std::to_string(update.y) + ") is outside its " + std::to_string(texture.width) + "x" +
                          std::to_string(texture.height));
  return {};
}

Status validate_render_target(const RenderTarget& target) {
  const ColorSurface& c = target.color;
  if (!c.pixels) return invalid("render target", "colour surface has no pixels");
  const int bpp = bytes_per_pixel(c.format);
  if (bpp == 0) return make_error(ErrorCode::unsupported, "render target: unknown pixel format");
  if (c.width <= 0 || c.height <= 0) return invalid("render target", "colour surface has no size");
  if (c.stride_bytes != 0 && c.stride_bytes < c.width * bpp)
    return invalid("render target", "stride " + std::to_string(c.stride_bytes) + " is shorter than a row");
  const Rect& v = target.viewport;
  if (!v.empty() && (v.width > max_viewport_size || v.height > max_viewport_size))
    return make_error(ErrorCode::out_of_range,
                      "render target: viewport larger than " + std::to_string(max_viewport_size) + " pixels");
  if (v.empty() && (c.width > max_viewport_size || c.height > max_viewport_size))
    return make_error(ErrorCode::out_of_range,
                      "render target: surface larger than " + std::to_string(max_viewport_size) + " pixels");
  if (target.depth.pixels && target.depth.stride_bytes != 0 &&
      target.depth.stride_bytes < c.width * (target.depth.format == DepthFormat::d16 ? 2 : 4))
    return invalid("render target", "depth stride is shorter than a row");
  return {};
}

std::uint32_t indices_per_primitive(PrimitiveTopology topology) {
  switch (topology) {
    case PrimitiveTopology::triangles: return 3;
    case PrimitiveTopology::lines: return 2;
    case PrimitiveTopology::points: return 1;
  }
  return 0;
}

std::uint32_t resolved_index_count(const DrawDesc& draw, std::uint32_t mesh_index_count) {
  if (draw.index_count != 0) return draw.index_count;
  return draw.first_index < mesh_index_count ? mesh_index_count - draw.first_index : 0;
}

Status validate_material_desc(const MaterialDesc& desc) {
  if (!(desc.alpha_cutoff >= 0.0f))
    return make_error(ErrorCode::invalid_argument, "material: alpha_cutoff must be 0 or more (and not NaN)");
  if (desc.blend > BlendMode::additive) return make_error(ErrorCode::invalid_argument, "material: unknown blend mode");
  if (desc.shading > Shading::phong) return make_error(ErrorCode::invalid_argument, "material: unknown shading");
  if (!(desc.specular.r >= 0.0f && desc.specular.g >= 0.0f && desc.specular.b >= 0.0f))
    return make_error(ErrorCode::invalid_argument, "material: specular must be 0 or more (and not NaN)");
  if (!(desc.shininess >= 0.0f))
    return make_error(ErrorCode::invalid_argument, "material: shininess must be 0 or more (and not NaN)");
  return {};
}

}  // namespace facet

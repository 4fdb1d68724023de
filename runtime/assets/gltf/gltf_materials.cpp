// Samplers, textures and materials (glTF 2.0 "Materials", "Textures"), with
// emissiveFactor, metallicFactor and roughnessFactor, KHR_materials_unlit and
// KHR_texture_transform. Every texture reference is
// checked, used or not, so a broken file is refused whichever parts facet draws.
#include <algorithm>
#include <cmath>

#include "runtime/assets/gltf/gltf_images.h"
#include "runtime/assets/gltf/gltf_import.h"

namespace facet::gltf {
namespace {

TextureWrapMode wrap_mode(ImportContext& ctx, int wrap, const std::string& at) {
  switch (wrap) {
    case TINYGLTF_TEXTURE_WRAP_REPEAT: return TextureWrapMode::repeat;
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE: return TextureWrapMode::clamp_to_edge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT: return TextureWrapMode::mirrored_repeat;
    default:
      ctx.warn(at, "unknown wrap mode " + std::to_string(wrap) + ", using REPEAT");
      return TextureWrapMode::repeat;
  }
}

SceneSampler sampler(ImportContext& ctx, const tinygltf::Sampler& s, const std::string& at) {
  SceneSampler out;
  out.mag_filter = s.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST ? TextureFilter::nearest : TextureFilter::linear;
  switch (s.minFilter) {
    // NEAREST and LINEAR sample the base level only: no mipmaps.
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
      out.min_filter = TextureFilter::nearest, out.mipmap_filter = MipmapFilter::none;
      break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR: out.mipmap_filter = MipmapFilter::none; break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
      out.min_filter = TextureFilter::nearest, out.mipmap_filter = MipmapFilter::nearest;
      break;
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
      out.min_filter = TextureFilter::nearest, out.mipmap_filter = MipmapFilter::linear;
      break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST: out.mipmap_filter = MipmapFilter::nearest; break;
    case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_LINEAR: out.mipmap_filter = MipmapFilter::linear; break;
    default: break;  // undefined: the renderer's choice, SceneSampler's trilinear
  }
  out.wrap_s = wrap_mode(ctx, s.wrapS, at + "/wrapS");
  out.wrap_t = wrap_mode(ctx, s.wrapT, at + "/wrapT");
  return out;
}

Status check_texture_index(const ImportContext& ctx, int index, const std::string& at) {
  if (index == -1 || names_one_of(index, ctx.model.textures.size())) return {};
  return ctx.fail(at + "/index", "texture " + std::to_string(index) + " does not exist");
}

// KHR_texture_transform: offset, rotation, scale as T * R * S on (u, v, 1).
Result<UvMapping> uv_mapping(const ImportContext& ctx, const tinygltf::TextureInfo& info, const std::string& at) {
  UvMapping m;
  m.set = info.texCoord;
  const auto ext = info.extensions.find("KHR_texture_transform");
  if (ext == info.extensions.end()) return m;
  const std::string where = at + "/extensions/KHR_texture_transform";
  double offset[2] = {0, 0};
  double scale[2] = {1, 1};
  double rotation = 0;
  if (!read_numbers(ext->second, "offset", 2, offset) || !read_numbers(ext->second, "scale", 2, scale) ||
      !read_numbers(ext->second, "rotation", 1, &rotation))
    return ctx.fail(where, "offset, rotation and scale must be finite numbers");
  if (ext->second.Has("texCoord") && ext->second.Get("texCoord").IsInt())
    m.set = ext->second.Get("texCoord").GetNumberAsInt();
  const float c = float(std::cos(rotation)), s = float(std::sin(rotation));
  // Counter-clockwise in UV space: u' = cos u + sin v, v' = -sin u + cos v, as the
  // extension's worked example (offset [0, 1], rotation pi/2, scale 0.5 picks the
  // lower-left quadrant) and three.js, Babylon and Blender have it; the GLSL listing
  // in the extension's text, read column-major, turns the other way (glTF issue
  // 1563). glm takes columns.
  const glm::mat3 t(1, 0, 0, 0, 1, 0, static_cast<float>(offset[0]), static_cast<float>(offset[1]), 1);
  const glm::mat3 r(c, -s, 0, s, c, 0, 0, 0, 1);
  const glm::mat3 sc(static_cast<float>(scale[0]), 0, 0, 0, static_cast<float>(scale[1]), 0, 0, 0, 1);
  m.transform = t * r * sc;
  return m;
}

Status check_other_textures(const ImportContext& ctx, const tinygltf::Material& m, const std::string& at) {
  const std::pair<int, std::string> refs[] = {
      {m.pbrMetallicRoughness.metallicRoughnessTexture.index, at + "/pbrMetallicRoughness/metallicRoughnessTexture"},
      {m.normalTexture.index, at + "/normalTexture"},
      {m.occlusionTexture.index, at + "/occlusionTexture"},
      {m.emissiveTexture.index, at + "/emissiveTexture"}};
  for (const auto& [index, where] : refs)
    if (Status s = check_texture_index(ctx, index, where); !s) return s;
  return {};
}

// emissiveFactor: 3 finite numbers (tinygltf fills in the default [0, 0, 0]).
// KHR_materials_emissive_strength, which scales it past 1, is not read: facet has
// no exposure to bring such light back into [0, 1], so the factor is used alone.
Status read_emissive(ImportContext& ctx, const tinygltf::Material& m, const std::string& at, glm::vec3& out) {
  const std::vector<double>& e = m.emissiveFactor;
  if (e.size() != 3) return ctx.fail(at + "/emissiveFactor", "needs 3 numbers");
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(e[std::size_t(i)])) return ctx.fail(at + "/emissiveFactor", "not finite");
    out[i] = float(e[std::size_t(i)]);
  }
  if (m.extensions.count("KHR_materials_emissive_strength") != 0)
    ctx.warn(at + "/extensions/KHR_materials_emissive_strength", "not supported; emissiveFactor is used alone");
  return {};
}

// The maps facet does not sample: a warning for each one a material names.
void warn_unsampled_maps(ImportContext& ctx, const tinygltf::Material& m, const std::string& at) {
  const std::pair<int, const char*> maps[] = {
      {m.pbrMetallicRoughness.metallicRoughnessTexture.index, "pbrMetallicRoughness/metallicRoughnessTexture"},
      {m.normalTexture.index, "normalTexture"},
      {m.occlusionTexture.index, "occlusionTexture"},
      {m.emissiveTexture.index, "emissiveTexture"}};
  for (const auto& [index, map] : maps)
    if (index >= 0)
      ctx.warn(at + "/" + map, "material '" + m.name + "': " + map + " is not sampled; the factors alone are used");
}

// metallicFactor, roughnessFactor: finite (tinygltf fills in the default 1);
// outside [0, 1] clamped into it with a warning.
Status read_factor(ImportContext& ctx, double value, const std::string& at, float& out) {
  if (!std::isfinite(value)) return ctx.fail(at, "not finite");
  if (value < 0.0 || value > 1.0) ctx.warn(at, "outside [0, 1], clamped");
  out = float(std::clamp(value, 0.0, 1.0));
  return {};
}

Result<SceneMaterial> material(ImportContext& ctx, const tinygltf::Material& m, const std::string& at) {
  SceneMaterial out;
  out.name = m.name;
  const std::vector<double>& f = m.pbrMetallicRoughness.baseColorFactor;
  if (f.size() != 4) return ctx.fail(at + "/pbrMetallicRoughness/baseColorFactor", "needs 4 numbers");
  for (int i = 0; i < 4; ++i) {
    if (!std::isfinite(f[std::size_t(i)])) return ctx.fail(at + "/pbrMetallicRoughness/baseColorFactor", "not finite");
    out.base_color[i] = float(f[std::size_t(i)]);
  }
  if (Status s = read_emissive(ctx, m, at, out.emissive); !s) return s.error();
  const std::string pbr_at = at + "/pbrMetallicRoughness";
  if (Status s = read_factor(ctx, m.pbrMetallicRoughness.metallicFactor, pbr_at + "/metallicFactor", out.metallic); !s)
    return s.error();
  if (Status s = read_factor(ctx, m.pbrMetallicRoughness.roughnessFactor, pbr_at + "/roughnessFactor", out.roughness);
      !s)
    return s.error();
  const tinygltf::TextureInfo& base = m.pbrMetallicRoughness.baseColorTexture;
  const std::string base_at = at + "/pbrMetallicRoughness/baseColorTexture";
  if (Status s = check_texture_index(ctx, base.index, base_at); !s) return s.error();
  if (Status s = check_other_textures(ctx, m, at); !s) return s.error();
  warn_unsampled_maps(ctx, m, at);
  out.base_color_texture = base.index >= 0 ? std::uint32_t(base.index) : scene_no_index;
  if (m.alphaMode == "MASK") {
    out.alpha_mode = AlphaMode::mask;
  } else if (m.alphaMode == "BLEND") {
    out.alpha_mode = AlphaMode::blend;
  } else if (m.alphaMode != "OPAQUE") {
    ctx.warn(at + "/alphaMode", "unknown alpha mode '" + m.alphaMode + "', drawn OPAQUE");
  }
  if (!std::isfinite(m.alphaCutoff) || m.alphaCutoff < 0) return ctx.fail(at + "/alphaCutoff", "not a number >= 0");
  out.alpha_cutoff = float(m.alphaCutoff);
  out.double_sided = m.doubleSided;
  out.unlit = m.extensions.count("KHR_materials_unlit") != 0;
  Result<UvMapping> uv = uv_mapping(ctx, base, base_at);
  if (!uv) return uv.error();
  ctx.material_uv.push_back(*uv);
  return out;
}

}  // namespace

bool read_numbers(const tinygltf::Value& object, const char* key, std::size_t count, double* out) {
  if (!object.IsObject() || !object.Has(key)) return true;
  const tinygltf::Value& v = object.Get(key);
  if (count == 1 && v.IsNumber()) {
    out[0] = v.GetNumberAsDouble();
    return std::isfinite(out[0]);
  }
  if (!v.IsArray() || v.ArrayLen() != count) return false;
  for (std::size_t i = 0; i < count; ++i) {
    const tinygltf::Value& e = v.Get(int(i));
    if (!e.IsNumber()) return false;
    out[i] = e.GetNumberAsDouble();
    if (!std::isfinite(out[i])) return false;
  }
  return true;
}

Status import_samplers_textures(ImportContext& ctx) {
  const tinygltf::Model& m = ctx.model;
  Scene& scene = ctx.out.scene;
  for (std::size_t i = 0; i < m.samplers.size(); ++i)
    scene.samplers.push_back(sampler(ctx, m.samplers[i], ptr("samplers", i)));
  for (std::size_t i = 0; i < m.textures.size(); ++i) {
    const tinygltf::Texture& t = m.textures[i];
    const std::string at = ptr("textures", i);
    if (t.sampler != -1 && !names_one_of(t.sampler, m.samplers.size()))
      return ctx.fail(at + "/sampler", "sampler " + std::to_string(t.sampler) + " does not exist");
    if (t.source != -1 && !names_one_of(t.source, m.images.size()))
      return ctx.fail(at + "/source", "image " + std::to_string(t.source) + " does not exist");
    SceneTexture texture;
    texture.sampler = t.sampler >= 0 ? std::uint32_t(t.sampler) : scene_no_index;
    if (t.source >= 0) {
      texture.image = std::uint32_t(t.source);
    } else {
      // No source facet can read (e.g. only an extension's, like KHR_texture_basisu).
      ctx.warn(at, "no image source facet reads; a placeholder stands in for it");
      texture.image = std::uint32_t(scene.images.size());
      scene.images.push_back(placeholder_image(t.name, ctx.options.textures.storage));
    }
    scene.textures.push_back(texture);
  }
  return {};
}

Status import_materials(ImportContext& ctx) {
  for (std::size_t i = 0; i < ctx.model.materials.size(); ++i) {
    Result<SceneMaterial> m = material(ctx, ctx.model.materials[i], ptr("materials", i));
    if (!m) return m.error();
    ctx.out.scene.materials.push_back(std::move(*m));
  }
  return {};
}

}  // namespace facet::gltf

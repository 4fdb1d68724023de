#include "runtime/assets/validate_scene.h"

#include <string>

#include "runtime/animation/pose.h"
#include "runtime/backend/validate.h"
#include "runtime/particles/emitter.h"
#include "runtime/particles/particle_system.h"

namespace facet {
namespace {

Error scene_error(std::string message) { return make_error(ErrorCode::bad_format, std::move(message)); }

bool names_one_of(std::uint32_t index, std::size_t count) { return index < count; }
bool optional_names_one_of(std::uint32_t index, std::size_t count) { return index == scene_no_index || index < count; }

std::string n(std::size_t value) { return std::to_string(value); }

Status validate_nodes(const Scene& scene) {
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const SceneNode& node = scene.nodes[i];
    if (!optional_names_one_of(node.mesh, scene.meshes.size()))
      return scene_error("node " + n(i) + ": mesh " + n(node.mesh) + " is not a mesh");
    if (!optional_names_one_of(node.camera, scene.cameras.size()))
      return scene_error("node " + n(i) + ": camera " + n(node.camera) + " is not a camera");
    if (!optional_names_one_of(node.light, scene.lights.size()))
      return scene_error("node " + n(i) + ": light " + n(node.light) + " is not a light");
    if (!optional_names_one_of(node.skin, scene.skins.size()))
      return scene_error("node " + n(i) + ": skin " + n(node.skin) + " is not a skin");
    if (!optional_names_one_of(node.particle_emitter, scene.particle_emitters.size()))
      return scene_error("node " + n(i) + ": particle emitter " + n(node.particle_emitter) +
                         " is not a particle emitter");
  }
  return {};
}

// A mesh's morph target count: its primitives', else its default weights'.
std::size_t morph_targets_of(const SceneMesh& mesh) {
  return mesh.primitives.empty() ? mesh.weights.size() : mesh.primitives[0].data.morph_targets.size();
}

// What a node asks of its mesh: joints enough in its skin for every primitive,
// one morph weight a target.
Status validate_node_deformation(const Scene& scene) {
  for (std::size_t i = 0; i < scene.nodes.size(); ++i) {
    const SceneNode& node = scene.nodes[i];
    if (node.mesh == scene_no_index) {
      if (node.skin != scene_no_index) return scene_error("node " + n(i) + ": a skin without a mesh");
      continue;
    }
    const SceneMesh& mesh = scene.meshes[node.mesh];
    if (!node.weights.empty() && node.weights.size() != morph_targets_of(mesh))
      return scene_error("node " + n(i) + ": " + n(node.weights.size()) + " morph weights for the " +
                         n(morph_targets_of(mesh)) + " targets of mesh " + n(node.mesh));
    if (node.skin == scene_no_index) continue;
    const std::size_t joints = scene.skins[node.skin].joints.size();
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p)
      if (mesh.primitives[p].data.joint_count > joints)
        return scene_error("node " + n(i) + ": mesh " + n(node.mesh) + " primitive " + n(p) + " indexes " +
                           n(mesh.primitives[p].data.joint_count) + " joints, skin " + n(node.skin) + " has " +
                           n(joints));
  }
  return {};
}

Status validate_skins(const Scene& scene) {
  for (std::size_t i = 0; i < scene.skins.size(); ++i) {
    const SceneSkin& skin = scene.skins[i];
    const std::string what = "skin " + n(i);
    if (skin.joints.empty() || skin.joints.size() > max_mesh_joints)
      return scene_error(what + ": " + n(skin.joints.size()) + " joints, not in 1.." + n(max_mesh_joints));
    for (std::size_t j = 0; j < skin.joints.size(); ++j)
      if (!names_one_of(skin.joints[j], scene.nodes.size()))
        return scene_error(what + ": joint " + n(j) + " is node " + n(skin.joints[j]) + ", which is not a node");
    if (skin.inverse_bind_matrices.size() != skin.joints.size())
      return scene_error(what + ": " + n(skin.inverse_bind_matrices.size()) + " inverse bind matrices for " +
                         n(skin.joints.size()) + " joints");
    if (!optional_names_one_of(skin.skeleton, scene.nodes.size()))
      return scene_error(what + ": skeleton " + n(skin.skeleton) + " is not a node");
  }
  return {};
}

Status validate_animations(const Scene& scene) {
  for (std::size_t i = 0; i < scene.animations.size(); ++i)
    if (Status s = validate_clip(scene.animations[i], scene); !s)
      return scene_error("animation " + n(i) + ": " + s.message());
  return {};
}

Status validate_primitive_data(const MeshData& data, const std::string& what) {
  if (data.positions.size() % 3 != 0) return scene_error(what + ": positions are not xyz triples");
  const std::size_t vertices = data.vertex_count();
  if (!data.normals.empty() && data.normals.size() != 3 * vertices)
    return scene_error(what + ": normals do not match the positions");
  if (!data.colors.empty() && data.colors.size() != 4 * vertices)
    return scene_error(what + ": colours do not match the positions");
  if (!data.texcoords.empty() && data.texcoords.size() != 2 * vertices)
    return scene_error(what + ": texcoords do not match the positions");
  if (!data.indices16.empty() && !data.indices32.empty()) return scene_error(what + ": both 16-bit and 32-bit indices");
  if (!data.joints.empty() && (data.joints.size() != 4 * vertices || data.weights.size() != 4 * vertices))
    return scene_error(what + ": joints and weights are not 4 a vertex");
  if (data.joints.empty() && !data.weights.empty()) return scene_error(what + ": weights without joints");
  for (std::size_t t = 0; t < data.morph_targets.size(); ++t) {
    const MorphTargetData& target = data.morph_targets[t];
    if ((!target.positions.empty() && target.positions.size() != 3 * vertices) ||
        (!target.normals.empty() && target.normals.size() != 3 * vertices))
      return scene_error(what + ": morph target " + n(t) + " does not match the positions");
  }
  std::vector<MorphTargetDesc> targets;
  if (Status s = validate_mesh_desc(data.desc(what.c_str(), &targets)); !s) return scene_error(s.message());
  return {};
}

Status validate_meshes(const Scene& scene) {
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const SceneMesh& mesh = scene.meshes[m];
    if (!mesh.weights.empty() && mesh.weights.size() != morph_targets_of(mesh))
      return scene_error("mesh " + n(m) + ": " + n(mesh.weights.size()) + " default weights for " +
                         n(morph_targets_of(mesh)) + " morph targets");
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const std::string what = "mesh " + n(m) + " primitive " + n(p);
      const ScenePrimitive& primitive = mesh.primitives[p];
      if (primitive.data.morph_targets.size() != morph_targets_of(mesh))
        return scene_error(what + ": " + n(primitive.data.morph_targets.size()) + " morph targets, primitive 0 has " +
                           n(morph_targets_of(mesh)));
      if (!optional_names_one_of(primitive.material, scene.materials.size()))
        return scene_error(what + ": material " + n(primitive.material) + " is not a material");
      if (Status s = validate_primitive_data(primitive.data, what); !s) return s;
    }
  }
  return {};
}

// A texture something samples must have an image that was decoded; the
// textures and images are checked first, so `texture` names both.
Status validate_sampled(const Scene& scene, std::uint32_t texture, const std::string& what) {
  if (texture == scene_no_index) return {};
  const std::uint32_t image = scene.textures[texture].image;
  if (!scene.images[image].unsampled) return {};
  return scene_error(what + ": texture " + n(texture) + " has image " + n(image) +
                     ", which was left undecoded as unsampled");
}

Status validate_image(const SceneImage& image, std::size_t i) {
  // An unsampled image has no size of its own (only its source's); a released one
  // keeps the size it was uploaded at. Neither holds pixels.
  if (image.unsampled || image.released) {
    if (!image.pixels.empty()) return scene_error("image " + n(i) + ": unsampled or released, yet holds pixels");
    if (image.unsampled) return {};
  }
  if (image.width == 0 || image.height == 0) return scene_error("image " + n(i) + ": empty");
  if (image.format != TextureFormat::rgba8 && image.format != TextureFormat::rgb565)
    return scene_error("image " + n(i) + ": unknown texel format");
  if (image.released) return {};
  if (image.pixels.size() != std::size_t(image.width) * image.height * texel_bytes(image.format))
    return scene_error("image " + n(i) + ": pixel data is not width * height texels of its format");
  return {};
}

Status validate_materials_and_textures(const Scene& scene) {
  for (std::size_t i = 0; i < scene.materials.size(); ++i) {
    const std::uint32_t texture = scene.materials[i].base_color_texture;
    if (!optional_names_one_of(texture, scene.textures.size()))
      return scene_error("material " + n(i) + ": base colour texture " + n(texture) + " is not a texture");
  }
  for (std::size_t i = 0; i < scene.textures.size(); ++i) {
    const SceneTexture& texture = scene.textures[i];
    if (!names_one_of(texture.image, scene.images.size()))
      return scene_error("texture " + n(i) + ": image " + n(texture.image) + " is not an image");
    if (!optional_names_one_of(texture.sampler, scene.samplers.size()))
      return scene_error("texture " + n(i) + ": sampler " + n(texture.sampler) + " is not a sampler");
  }
  for (std::size_t i = 0; i < scene.images.size(); ++i)
    if (Status s = validate_image(scene.images[i], i); !s) return s;
  for (std::size_t i = 0; i < scene.materials.size(); ++i)
    if (Status s = validate_sampled(scene, scene.materials[i].base_color_texture, "material " + n(i)); !s) return s;
  return {};
}

Status validate_camera(const SceneCamera& camera, const std::string& what) {
  if (camera.type == CameraType::perspective) {
    if (!(camera.yfov > 0.0f && camera.yfov < 3.14159265f)) return scene_error(what + ": yfov outside (0, pi)");
    if (!(camera.aspect_ratio >= 0.0f)) return scene_error(what + ": negative aspect ratio");
    if (!(camera.znear > 0.0f)) return scene_error(what + ": znear is not positive");
    if (!(camera.zfar == 0.0f || camera.zfar > camera.znear)) return scene_error(what + ": zfar is not beyond znear");
    return {};
  }
  if (!(camera.xmag != 0.0f && camera.ymag != 0.0f)) return scene_error(what + ": xmag or ymag is zero");
  if (!(camera.znear >= 0.0f && camera.zfar > camera.znear)) return scene_error(what + ": needs 0 <= znear < zfar");
  return {};
}

Status validate_cameras(const Scene& scene) {
  for (std::size_t i = 0; i < scene.cameras.size(); ++i)
    if (Status s = validate_camera(scene.cameras[i], "camera " + n(i)); !s) return s;
  return {};
}

// Each desc as ParticleSystem::create would take it (validate_particle_desc,
// then the emitter's shape), and its texture a scene texture or none.
Status validate_particle_emitters(const Scene& scene) {
  for (std::size_t i = 0; i < scene.particle_emitters.size(); ++i) {
    const ParticleSystemDesc& desc = scene.particle_emitters[i];
    const std::string what = "particle emitter " + n(i);
    if (!optional_names_one_of(desc.render.texture, scene.textures.size()))
      return scene_error(what + ": texture " + n(desc.render.texture) + " is not a texture");
    if (Status s = validate_sampled(scene, desc.render.texture, what); !s) return s;
    if (Status s = validate_particle_desc(desc); !s) return scene_error(what + ": " + s.message());
    if (Result<Emitter> emitter = Emitter::create(desc.emitter, desc.label); !emitter)
      return scene_error(what + ": " + emitter.error().message);
  }
  return {};
}

Status validate_scene_roots(const Scene& scene) {
  if (!scene.scenes.empty() && scene.default_scene >= scene.scenes.size())
    return scene_error("default scene " + n(scene.default_scene) + " is not a scene");
  for (std::size_t s = 0; s < scene.scenes.size(); ++s) {
    for (const std::uint32_t root : scene.scenes[s].nodes) {
      if (!names_one_of(root, scene.nodes.size()))
        return scene_error("scene " + n(s) + ": root " + n(root) + " is not a node");
      if (scene.nodes[root].parent != scene_no_index)
        return scene_error("scene " + n(s) + ": root node " + n(root) + " has a parent");
    }
  }
  return {};
}

}  // namespace

Status validate_scene(const Scene& scene) {
  for (auto check : {validate_nodes, validate_meshes, validate_materials_and_textures, validate_cameras, validate_skins,
                     validate_node_deformation, validate_scene_roots, validate_animations, validate_particle_emitters})
    if (Status s = check(scene); !s) return s;
  return {};
}

}  // namespace facet

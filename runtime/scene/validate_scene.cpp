#include "runtime/scene/validate_scene.h"

#include <string>

#include "runtime/render/validate.h"

namespace facet {
namespace {

Error scene_error(std::string message) { return make_error(ErrorCode::bad_format, std::move(message)); }

bool names_one_of(std::uint32_t index, std::size_t count) { return index < count; }
bool optional_names_one_of(std::uint32_t index, std::size_t count) {
  return index == scene_no_index || index < count;
}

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
  }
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
  if (!data.indices16.empty() && !data.indices32.empty())
    return scene_error(what + ": both 16-bit and 32-bit indices");
  if (Status s = validate_mesh_desc(data.desc(what.c_str())); !s) return scene_error(s.message());
  return {};
}

Status validate_meshes(const Scene& scene) {
  for (std::size_t m = 0; m < scene.meshes.size(); ++m) {
    const SceneMesh& mesh = scene.meshes[m];
    for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
      const std::string what = "mesh " + n(m) + " primitive " + n(p);
      const ScenePrimitive& primitive = mesh.primitives[p];
      if (!optional_names_one_of(primitive.material, scene.materials.size()))
        return scene_error(what + ": material " + n(primitive.material) + " is not a material");
      if (Status s = validate_primitive_data(primitive.data, what); !s) return s;
    }
  }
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
  for (std::size_t i = 0; i < scene.images.size(); ++i) {
    const SceneImage& image = scene.images[i];
    if (image.width == 0 || image.height == 0) return scene_error("image " + n(i) + ": empty");
    if (image.format != TextureFormat::rgba8 && image.format != TextureFormat::rgb565)
      return scene_error("image " + n(i) + ": unknown texel format");
    if (image.pixels.size() != std::size_t(image.width) * image.height * texel_bytes(image.format))
      return scene_error("image " + n(i) + ": pixel data is not width * height texels of its format");
  }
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
  if (!(camera.znear >= 0.0f && camera.zfar > camera.znear))
    return scene_error(what + ": needs 0 <= znear < zfar");
  return {};
}

Status validate_cameras(const Scene& scene) {
  for (std::size_t i = 0; i < scene.cameras.size(); ++i)
    if (Status s = validate_camera(scene.cameras[i], "camera " + n(i)); !s) return s;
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
  for (auto check : {validate_nodes, validate_meshes, validate_materials_and_textures, validate_cameras,
                     validate_scene_roots})
    if (Status s = check(scene); !s) return s;
  return {};
}

}  // namespace facet

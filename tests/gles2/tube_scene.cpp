#include "tests/gles2/tube_scene.h"

#include <glm/gtc/matrix_transform.hpp>
#include <vector>

namespace facet::gles2::test {
namespace {

FrameDesc tube_frame_desc(const TubeFrame& f) {
  FrameDesc frame;
  frame.clear.color_value = {0x18, 0x20, 0x28, 0xFF};
  frame.camera.view = glm::lookAt(glm::vec3(0.0f, 0.6f, 1.9f), glm::vec3(0.05f, 0.25f, 0.0f), glm::vec3(0, 1, 0));
  frame.camera.projection = glm::perspective(0.8f, float(f.width) / float(f.height), 0.1f, 100.0f);
  frame.lights.lights[0].type = LightType::directional;
  frame.lights.lights[0].direction = glm::vec3(-0.4f, -0.6f, -0.7f);
  frame.lights.lights[0].color = glm::vec3(0.9f);
  frame.lights.lights[1].type = LightType::ambient;
  frame.lights.lights[1].color = glm::vec3(0.15f);
  frame.lights.count = 2;
  return frame;
}

// The plain mesh of the deformed vertices: the tube's, without joints and targets.
MeshDesc reference_desc(const MeshDesc& deformed, const std::vector<float>& positions,
                        const std::vector<float>& normals) {
  MeshDesc d = deformed;
  d.positions = positions.data();
  d.normals = normals.data();
  d.joints = nullptr;
  d.weights = nullptr;
  d.joint_count = 0;
  d.morph_targets = nullptr;
  d.morph_target_count = 0;
  d.label = "tube reference";
  return d;
}

}  // namespace

Result<Image> render_tube(Backend& backend, TubeModel& tube, const TubeFrame& f) {
  std::vector<glm::mat4> joints;
  tube_pose(tube, f.phase, joints);
  const MeshDesc desc = tube.desc();
  std::vector<float> positions, normals;
  if (f.reference)
    deform_on_cpu(desc, joints.data(), tube_weights.data(), f.morphed ? tube_targets : 0, positions, normals);
  Result<MeshHandle> mesh = backend.create_mesh(f.reference ? reference_desc(desc, positions, normals) : desc);
  if (!mesh) return mesh.error();
  MaterialDesc m;
  m.shading = f.shading;
  m.specular = glm::vec3(0.3f);
  m.shininess = 24.0f;
  Result<MaterialHandle> material = backend.create_material(m);
  if (!material) {
    backend.destroy_mesh(*mesh);
    return material.error();
  }
  Result<Image> image = Image::create(f.width, f.height, PixelFormat::xrgb8888);
  if (!image) return image.error();
  RenderTarget target;
  target.color = image->surface();
  DrawDesc draw;
  draw.mesh = *mesh;
  draw.material = *material;
  if (!f.reference) {
    draw.joint_matrices = joints.data();
    draw.morph_weights = f.morphed ? tube_weights.data() : nullptr;
    draw.morph_weight_count = f.morphed ? tube_targets : 0;
  }
  Status status = backend.begin_frame(target, tube_frame_desc(f));
  if (status) {
    if (f.split_at == 0) {
      backend.draw(draw);
    } else {
      DrawDesc first = draw, rest = draw;
      first.index_count = f.split_at;
      rest.first_index = f.split_at;
      backend.draw(first);
      backend.draw(rest);
    }
    status = backend.end_frame();
  }
  backend.destroy_material(*material);
  backend.destroy_mesh(*mesh);
  if (!status) return status.error();
  return image;
}

}  // namespace facet::gles2::test

#include "tests/soft/deform_scene.h"

#include <glm/gtc/matrix_transform.hpp>
#include <vector>

#include "runtime/math/transform.h"

namespace facet::test {
namespace {

constexpr int columns = 12, rows = 3;

// The arm's vertex arrays: a grid over x in [-1, 1], y in [-0.2, 0.2], with
// joint 0 below the elbow (x < -0.3), joint 1 beyond it (x > 0.3), both
// between; and its two morph targets.
struct Arm {
  std::vector<float> positions, normals, colors, bulge, bulge_normals, tilt_normals, weights;
  std::vector<std::uint16_t> joints, indices, outline;
  MorphTargetDesc targets[2];

  Arm() {
    for (int r = 0; r <= rows; ++r)
      for (int c = 0; c <= columns; ++c) add_vertex(-1.0f + 2.0f * float(c) / columns, -0.2f + 0.4f * float(r) / rows);
    for (int r = 0; r < rows; ++r)
      for (int c = 0; c < columns; ++c) {
        const auto at = [](int cc, int rr) { return std::uint16_t(rr * (columns + 1) + cc); };
        indices.insert(indices.end(),
                       {at(c, r), at(c + 1, r), at(c + 1, r + 1), at(c, r), at(c + 1, r + 1), at(c, r + 1)});
      }
    for (int c = 0; c < columns; ++c) outline.insert(outline.end(), {std::uint16_t(c), std::uint16_t(c + 1)});
    targets[0] = {bulge.data(), bulge_normals.data()};
    targets[1] = {nullptr, tilt_normals.data()};
  }
  void add_vertex(float x, float y) {
    positions.insert(positions.end(), {x, y, 0});
    normals.insert(normals.end(), {0, 0, 1});
    colors.insert(colors.end(), {0.6f + 0.4f * x, 0.5f, 0.5f - 0.4f * x, 1});
    bulge.insert(bulge.end(), {0, 0.1f * y, 0.3f * (1 - x * x)});
    bulge_normals.insert(bulge_normals.end(), {-0.5f * x, 0, 0});
    tilt_normals.insert(tilt_normals.end(), {0, 0.4f, 0});
    const float t = x < -0.3f ? 0.0f : x > 0.3f ? 1.0f : (x + 0.3f) / 0.6f;
    weights.insert(weights.end(), {1 - t, t, 0, 0});
    joints.insert(joints.end(), {0, 1, 7, 65535});  // the zero weights' joints are out of range
  }
  MeshDesc desc(bool with_normals) const {
    MeshDesc d;
    d.positions = positions.data();
    d.normals = with_normals ? normals.data() : nullptr;
    d.colors = colors.data();
    d.vertex_count = std::uint32_t(positions.size() / 3);
    d.indices16 = indices.data();
    d.index_count = std::uint32_t(indices.size());
    d.joints = joints.data();
    d.weights = weights.data();
    d.joint_count = DeformScene::joints;
    d.morph_targets = targets;
    d.morph_target_count = 2;
    return d;
  }
};

}  // namespace

DeformScene::DeformScene(Backend& backend) : backend_(backend) {
  const Arm arm;
  MeshDesc d = arm.desc(true);
  arm_vertices_ = d.vertex_count;
  arm_ = *backend.create_mesh(d);
  d = arm.desc(false);
  d.joints = nullptr, d.weights = nullptr, d.joint_count = 0;  // morphed only
  facets_ = *backend.create_mesh(d);
  d = arm.desc(false);
  d.colors = nullptr;
  d.indices16 = arm.outline.data();
  d.index_count = std::uint32_t(arm.outline.size());
  d.topology = PrimitiveTopology::lines;
  d.morph_targets = nullptr, d.morph_target_count = 0;  // skinned only
  outline_vertices_ = d.vertex_count;
  outline_ = *backend.create_mesh(d);

  MaterialDesc m;
  m.cull = CullMode::none;
  m.specular = {0.3f, 0.3f, 0.3f};
  gouraud_ = *backend.create_material(m);
  m.shading = Shading::flat;
  flat_ = *backend.create_material(m);
  m.unlit = true;
  m.base_color = {1, 1, 0.2f, 1};
  wire_ = *backend.create_material(m);

  frame_.camera.projection = math::perspective(0.9f, 1.5f, 0.5f, 20.0f);
  frame_.camera.view = glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -2));
  frame_.lights.count = 2;
  frame_.lights.lights[0].direction = {0.3f, -0.4f, -1};
  frame_.lights.lights[1].type = LightType::ambient;
  frame_.lights.lights[1].color = {0.15f, 0.15f, 0.15f};
  frame_.clear.color_value = {20, 30, 40, 255};
}

// Joint 0 lifts the arm, joint 1 bends it at the elbow (x = 0) on top of that,
// joint 2 scales (no vertex uses it).
void DeformScene::pose(float angle, float lift) {
  joint_matrices_[0] = glm::translate(glm::mat4(1.0f), glm::vec3(0.1f, lift, 0));
  joint_matrices_[1] = joint_matrices_[0] * math::rotate(angle, {0, 0, 1}) * math::rotate(0.5f * angle, {1, 0, 0});
  joint_matrices_[2] = glm::scale(glm::mat4(1.0f), glm::vec3(1.5f));
}

void DeformScene::draw(int f) {
  const float morph[2] = {0.6f + 0.05f * float(f % 8), 0.5f};
  DrawDesc d;
  d.mesh = arm_;
  d.material = gouraud_;
  d.joint_matrices = joint_matrices_;
  d.morph_weights = morph;
  d.morph_weight_count = 2;
  pose(0.2f + 0.1f * float(f % 10), 0.55f);
  backend_.draw(d);
  pose(-0.5f - 0.05f * float(f % 10), -0.45f);  // the same array, rewritten: another pose
  backend_.draw(d);
  d.mesh = outline_;
  d.material = wire_;
  d.morph_weights = nullptr, d.morph_weight_count = 0;
  backend_.draw(d);
  DrawDesc facets;
  facets.mesh = facets_;
  facets.material = flat_;
  facets.model = glm::translate(glm::mat4(1.0f), glm::vec3(0.2f, 0.1f, -0.8f));
  facets.morph_weights = morph;
  facets.morph_weight_count = 1;
  backend_.draw(facets);
  facets.morph_weights = nullptr, facets.morph_weight_count = 0;  // the base mesh: not deformed
  facets.model = glm::translate(glm::mat4(1.0f), glm::vec3(-0.3f, -1.1f, -1.5f));
  backend_.draw(facets);
}

std::uint32_t DeformScene::deformed_vertices() const { return 3 * arm_vertices_ + outline_vertices_; }

}  // namespace facet::test

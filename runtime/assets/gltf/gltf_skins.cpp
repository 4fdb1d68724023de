// Skins (glTF 2.0 "Skins"): joints and inverse bind matrices into
// Scene::skins, and every joint index a skinned node's mesh carries checked
// against the node's skin, so that a joint matrix exists for each. Runs after
// the meshes and nodes (SceneNode::skin is set by gltf_nodes.cpp).
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include "runtime/assets/gltf/gltf_accessors.h"
#include "runtime/assets/gltf/gltf_import.h"

namespace facet::gltf {
namespace {

Status check_references(const ImportContext& ctx, const tinygltf::Skin& skin, const std::string& at) {
  const tinygltf::Model& m = ctx.model;
  if (skin.joints.empty()) return ctx.fail(at + "/joints", "a skin needs joints");
  if (skin.joints.size() > max_mesh_joints)
    return ctx.fail(
        at + "/joints",
        std::to_string(skin.joints.size()) + " joints; facet skins with at most " + std::to_string(max_mesh_joints),
        ErrorCode::unsupported);
  for (std::size_t j = 0; j < skin.joints.size(); ++j)
    if (!names_one_of(skin.joints[j], m.nodes.size()))
      return ctx.fail(at + "/joints/" + std::to_string(j),
                      "node " + std::to_string(skin.joints[j]) + " does not exist");
  if (skin.skeleton != -1 && !names_one_of(skin.skeleton, m.nodes.size()))
    return ctx.fail(at + "/skeleton", "node " + std::to_string(skin.skeleton) + " does not exist");
  return {};
}

// The file's matrices, or the identity for each joint when it has none (spec:
// "each matrix is a 4x4 identity matrix").
Result<std::vector<glm::mat4>> inverse_bind_matrices(ImportContext& ctx, const tinygltf::Skin& skin,
                                                     const std::string& at) {
  const std::string where = at + "/inverseBindMatrices";
  if (Status s = ctx.charge(skin.joints.size() * sizeof(glm::mat4), where); !s) return s.error();
  std::vector<glm::mat4> out(skin.joints.size(), glm::mat4(1.0f));
  if (skin.inverseBindMatrices == -1) return out;
  if (!names_one_of(skin.inverseBindMatrices, ctx.model.accessors.size()))
    return ctx.fail(where, "accessor " + std::to_string(skin.inverseBindMatrices) + " does not exist");
  const tinygltf::Accessor& a = ctx.model.accessors[std::size_t(skin.inverseBindMatrices)];
  if (a.type != TINYGLTF_TYPE_MAT4 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
    return ctx.fail(where, "must be a MAT4 of floats");
  if (a.count < skin.joints.size())
    return ctx.fail(where, std::to_string(a.count) + " matrices for " + std::to_string(skin.joints.size()) + " joints");
  if (!carries_data(ctx, skin.inverseBindMatrices)) {
    // Zero matrices would fold the mesh to a point.
    ctx.warn(where, "the matrices are not in the file (no buffer data): identity matrices stand in");
    return out;
  }
  Result<std::vector<float>> values =
      read_floats(ctx, skin.inverseBindMatrices, where, 16, {TINYGLTF_COMPONENT_TYPE_FLOAT});
  if (!values) return values.error();
  bool affine = true;
  for (std::size_t j = 0; j < out.size(); ++j) {
    out[j] = glm::make_mat4(values->data() + 16 * j);  // column-major, as glTF stores it
    for (int c = 0; c < 4; ++c) affine = affine && std::fabs(out[j][c][3] - (c == 3 ? 1.0f : 0.0f)) <= 1e-5f;
    for (int c = 0; c < 4; ++c) out[j][c][3] = c == 3 ? 1.0f : 0.0f;
  }
  // Joint matrices are affine (DrawDesc::joint_matrices); the spec requires it too.
  if (!affine) ctx.warn(where, "a matrix whose last row is not (0, 0, 0, 1); taken as if it were");
  return out;
}

Result<SceneSkin> skin(ImportContext& ctx, const tinygltf::Skin& s, const std::string& at) {
  if (Status st = check_references(ctx, s, at); !st) return st.error();
  SceneSkin out;
  out.name = s.name;
  out.joints.assign(s.joints.begin(), s.joints.end());
  out.skeleton = s.skeleton >= 0 ? std::uint32_t(s.skeleton) : scene_no_index;
  Result<std::vector<glm::mat4>> matrices = inverse_bind_matrices(ctx, s, at);
  if (!matrices) return matrices.error();
  out.inverse_bind_matrices = std::move(*matrices);
  return out;
}

// A skinned node's mesh: each JOINTS_n value names one of the skin's joints,
// whatever its weight (the validator's rule too).
Status check_joint_indices(const ImportContext& ctx, const tinygltf::Node& node) {
  const std::size_t joints = ctx.model.skins[std::size_t(node.skin)].joints.size();
  const tinygltf::Mesh& mesh = ctx.model.meshes[std::size_t(node.mesh)];
  for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
    for (const auto& [name, index] : mesh.primitives[p].attributes) {
      if (name.rfind("JOINTS_", 0) != 0) continue;
      const std::string at =
          ptr("meshes", std::size_t(node.mesh)) + "/primitives/" + std::to_string(p) + "/attributes/" + name;
      Result<std::vector<std::uint32_t>> values = read_unsigned(ctx, index, at, 4);
      if (!values) return values.error();
      for (std::uint32_t v : *values)
        if (v >= joints)
          return ctx.fail(
              at, "joint " + std::to_string(v) + " is not one of the skin's " + std::to_string(joints) + " joints");
    }
  }
  return {};
}

bool has_joints(const SceneMesh& mesh) {
  for (const ScenePrimitive& p : mesh.primitives)
    if (!p.data.joints.empty()) return true;
  return false;
}

}  // namespace

Status import_skins(ImportContext& ctx) {
  for (std::size_t i = 0; i < ctx.model.skins.size(); ++i) {
    Result<SceneSkin> s = skin(ctx, ctx.model.skins[i], ptr("skins", i));
    if (!s) return s.error();
    ctx.out.scene.skins.push_back(std::move(*s));
  }
  for (std::size_t i = 0; i < ctx.model.nodes.size(); ++i) {
    const tinygltf::Node& node = ctx.model.nodes[i];
    if (node.skin < 0 || node.mesh < 0) continue;
    if (Status s = check_joint_indices(ctx, node); !s) return s;
    SceneNode& out = ctx.out.scene.nodes[i];
    if (!has_joints(ctx.out.scene.meshes[out.mesh])) {
      ctx.warn(ptr("nodes", i) + "/skin",
               "mesh " + std::to_string(node.mesh) + " has no JOINTS_0 and WEIGHTS_0: drawn unskinned");
      out.skin = scene_no_index;
    }
  }
  return {};
}

}  // namespace facet::gltf

// Skins and animations are checked, not yet used (skinning and playback come
// with the animation work): every reference they hold is resolved and every
// joint index a skinned mesh carries is checked against its skin, so that a file
// facet accepts today stays safe to play later.
#include "runtime/assets/gltf/gltf_accessors.h"
#include "runtime/assets/gltf/gltf_import.h"

namespace facet::gltf {
namespace {

Status check_skin(const ImportContext& ctx, const tinygltf::Skin& skin, const std::string& at) {
  const tinygltf::Model& m = ctx.model;
  if (skin.joints.empty()) return ctx.fail(at + "/joints", "a skin needs joints");
  for (std::size_t j = 0; j < skin.joints.size(); ++j)
    if (!names_one_of(skin.joints[j], m.nodes.size()))
      return ctx.fail(at + "/joints/" + std::to_string(j), "node " + std::to_string(skin.joints[j]) + " does not exist");
  if (skin.skeleton != -1 && !names_one_of(skin.skeleton, m.nodes.size()))
    return ctx.fail(at + "/skeleton", "node " + std::to_string(skin.skeleton) + " does not exist");
  if (skin.inverseBindMatrices != -1) {
    if (!names_one_of(skin.inverseBindMatrices, m.accessors.size()))
      return ctx.fail(at + "/inverseBindMatrices", "accessor " + std::to_string(skin.inverseBindMatrices) + " does not exist");
    const tinygltf::Accessor& a = m.accessors[std::size_t(skin.inverseBindMatrices)];
    if (a.type != TINYGLTF_TYPE_MAT4 || a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT)
      return ctx.fail(at + "/inverseBindMatrices", "must be a MAT4 of floats");
    if (a.count < skin.joints.size())
      return ctx.fail(at + "/inverseBindMatrices", std::to_string(a.count) + " matrices for " +
                                                        std::to_string(skin.joints.size()) + " joints");
  }
  return {};
}

// A skinned node's mesh: each JOINTS_n value names one of the skin's joints.
Status check_joint_indices(const ImportContext& ctx, const tinygltf::Node& node) {
  const std::size_t joints = ctx.model.skins[std::size_t(node.skin)].joints.size();
  const tinygltf::Mesh& mesh = ctx.model.meshes[std::size_t(node.mesh)];
  for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
    for (const auto& [name, index] : mesh.primitives[p].attributes) {
      if (name.rfind("JOINTS_", 0) != 0) continue;
      const std::string at = ptr("meshes", std::size_t(node.mesh)) + "/primitives/" + std::to_string(p) + "/attributes/" + name;
      Result<std::vector<std::uint32_t>> values = read_unsigned(ctx, index, at, 4);
      if (!values) return values.error();
      for (std::uint32_t v : *values)
        if (v >= joints)
          return ctx.fail(at, "joint " + std::to_string(v) + " is not one of the skin's " + std::to_string(joints) + " joints");
    }
  }
  return {};
}

}  // namespace

Status check_skins(const ImportContext& ctx) {
  for (std::size_t i = 0; i < ctx.model.skins.size(); ++i)
    if (Status s = check_skin(ctx, ctx.model.skins[i], ptr("skins", i)); !s) return s;
  for (const tinygltf::Node& node : ctx.model.nodes)
    if (node.skin >= 0 && node.mesh >= 0)
      if (Status s = check_joint_indices(ctx, node); !s) return s;
  return {};
}

Status check_animations(const ImportContext& ctx) {
  const tinygltf::Model& m = ctx.model;
  for (std::size_t a = 0; a < m.animations.size(); ++a) {
    const tinygltf::Animation& anim = m.animations[a];
    const std::string at = ptr("animations", a);
    for (std::size_t s = 0; s < anim.samplers.size(); ++s) {
      const std::string where = at + "/samplers/" + std::to_string(s);
      if (!names_one_of(anim.samplers[s].input, m.accessors.size()))
        return ctx.fail(where + "/input", "accessor " + std::to_string(anim.samplers[s].input) + " does not exist");
      if (!names_one_of(anim.samplers[s].output, m.accessors.size()))
        return ctx.fail(where + "/output", "accessor " + std::to_string(anim.samplers[s].output) + " does not exist");
    }
    for (std::size_t c = 0; c < anim.channels.size(); ++c) {
      const tinygltf::AnimationChannel& ch = anim.channels[c];
      const std::string where = at + "/channels/" + std::to_string(c);
      if (!names_one_of(ch.sampler, anim.samplers.size()))
        return ctx.fail(where + "/sampler", "sampler " + std::to_string(ch.sampler) + " does not exist");
      if (ch.target_node != -1 && !names_one_of(ch.target_node, m.nodes.size()))
        return ctx.fail(where + "/target/node", "node " + std::to_string(ch.target_node) + " does not exist");
    }
  }
  return {};
}

}  // namespace facet::gltf

// Morph targets (glTF 2.0 "Morph Targets"): POSITION and NORMAL displacements,
// float or, as KHR_mesh_quantization allows, (normalized) byte or short, and
// the mesh's default weights. A mesh has one weight per target for all its
// primitives, so every primitive must have the same number of targets.
#include <cmath>

#include "runtime/assets/gltf/gltf_accessors.h"
#include "runtime/assets/gltf/gltf_deformation.h"

namespace facet::gltf {
namespace {

Result<MorphTargetData> morph_target(ImportContext& ctx, const std::map<std::string, int>& target,
                                     const std::string& at, const MeshData& mesh) {
  MorphTargetData out;
  for (const auto& [name, accessor] : target) {
    const std::string where = at + "/" + name;
    if (name == "POSITION") {
      Result<std::vector<float>> d = read_floats(ctx, accessor, where, 3, {FLOAT, BYTE, SHORT});
      if (!d) return d.error();
      out.positions = std::move(*d);
    } else if (name == "NORMAL") {
      if (mesh.normals.empty()) {
        // Flat or unlit: no per-vertex normal for the displacement to move.
        ctx.warn(where, "NORMAL displacements for a primitive without NORMAL: ignored");
        continue;
      }
      Result<std::vector<float>> d = read_floats(ctx, accessor, where, 3, {FLOAT, BYTE, SHORT});
      if (!d) return d.error();
      out.normals = std::move(*d);
    } else if (name != "TANGENT") {  // tangents: facet has no normal maps to bend
      ctx.warn(where, "a morph target attribute facet does not read: ignored");
    }
  }
  return out;
}

}  // namespace

Status read_morph_targets(ImportContext& ctx, const tinygltf::Primitive& p, const std::string& at, MeshData& mesh) {
  for (std::size_t t = 0; t < p.targets.size(); ++t) {
    Result<MorphTargetData> target = morph_target(ctx, p.targets[t], at + "/targets/" + std::to_string(t), mesh);
    if (!target) return target.error();
    mesh.morph_targets.push_back(std::move(*target));
  }
  return {};
}

Result<std::vector<float>> read_mesh_weights(const ImportContext& ctx, const tinygltf::Mesh& mesh, std::size_t index) {
  const std::string at = ptr("meshes", index);
  const std::string named = mesh.name.empty() ? "" : " (mesh '" + mesh.name + "')";
  const std::size_t targets = mesh.primitives.empty() ? 0 : mesh.primitives[0].targets.size();
  for (std::size_t p = 1; p < mesh.primitives.size(); ++p)
    if (mesh.primitives[p].targets.size() != targets)
      return ctx.fail(at + "/primitives/" + std::to_string(p) + "/targets",
                      std::to_string(mesh.primitives[p].targets.size()) + " morph targets, primitive 0 has " +
                          std::to_string(targets) + " (every primitive of a mesh has the same number)");
  if (targets > max_morph_targets)
    return ctx.fail(at + "/primitives/0/targets",
                    std::to_string(targets) + " morph targets" + named + "; facet morphs at most " +
                        std::to_string(max_morph_targets),
                    ErrorCode::unsupported);
  if (mesh.weights.empty()) return std::vector<float>(targets, 0.0f);
  if (mesh.weights.size() != targets)
    return ctx.fail(at + "/weights",
                    std::to_string(mesh.weights.size()) + " weights for " + std::to_string(targets) + " morph targets");
  std::vector<float> out;
  for (double w : mesh.weights) {
    if (!std::isfinite(w)) return ctx.fail(at + "/weights", "a weight that is not finite");
    out.push_back(float(w));
  }
  return out;
}

}  // namespace facet::gltf

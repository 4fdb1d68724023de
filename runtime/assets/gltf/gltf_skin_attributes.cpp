// JOINTS_n/WEIGHTS_n (glTF 2.0 "Skinned Mesh Attributes"): joints unsigned
// byte or short, weights float or normalized unsigned byte or short, in sets of
// four. facet's vertex carries one set (MeshDesc::joints), so several sets are
// merged into the four largest influences of each vertex.
#include <algorithm>
#include <cmath>
#include <map>

#include "runtime/assets/gltf/gltf_accessors.h"
#include "runtime/assets/gltf/gltf_deformation.h"

namespace facet::gltf {
namespace {

// A weight sum this far from 1 is a file error worth a warning; closer, it is
// quantization or float rounding, renormalized quietly.
constexpr float weight_sum_tolerance = 0.01f;

struct Sets {
  std::vector<int> joints, weights;  // accessor of set n
};

// The set number of "JOINTS_<n>" or "WEIGHTS_<n>" (n plain decimal), or -1.
int set_of(const std::string& name, const std::string& prefix) {
  if (name.rfind(prefix, 0) != 0 || name.size() == prefix.size() || name.size() > prefix.size() + 4) return -1;
  int n = 0;
  for (std::size_t i = prefix.size(); i < name.size(); ++i) {
    if (name[i] < '0' || name[i] > '9') return -1;
    n = n * 10 + (name[i] - '0');
  }
  return n;
}

// The sets, in pairs and numbered from 0 without gaps (spec "Meshes").
Result<Sets> find_sets(const ImportContext& ctx, const tinygltf::Primitive& p, const std::string& at) {
  std::map<int, int> joints, weights;
  for (const auto& [name, index] : p.attributes) {
    if (const int n = set_of(name, "JOINTS_"); n >= 0) joints[n] = index;
    if (const int n = set_of(name, "WEIGHTS_"); n >= 0) weights[n] = index;
  }
  Sets sets;
  for (int n = 0; n < int(std::max(joints.size(), weights.size())); ++n) {
    const std::string j = "JOINTS_" + std::to_string(n), w = "WEIGHTS_" + std::to_string(n);
    if (!joints.count(n) && !weights.count(n))
      return ctx.fail(at + "/attributes", "skinning sets must be numbered from 0 without gaps; there is no " + j);
    if (!weights.count(n)) return ctx.fail(at + "/attributes/" + j, j + " has no " + w + " beside it");
    if (!joints.count(n)) return ctx.fail(at + "/attributes/" + w, w + " has no " + j + " beside it");
    sets.joints.push_back(joints[n]);
    sets.weights.push_back(weights[n]);
  }
  return sets;
}

Result<std::vector<std::uint32_t>> read_joints(const ImportContext& ctx, int accessor, const std::string& at) {
  const int type = ctx.model.accessors[std::size_t(accessor)].componentType;
  if (type != UBYTE && type != USHORT)
    return ctx.fail(at, "accessor " + std::to_string(accessor) + ": joints must be unsigned byte or unsigned short");
  return read_unsigned(ctx, accessor, at, 4);
}

Result<std::vector<float>> read_weights(const ImportContext& ctx, int accessor, const std::string& at) {
  const tinygltf::Accessor& a = ctx.model.accessors[std::size_t(accessor)];
  if (a.componentType != FLOAT && !a.normalized)
    return ctx.fail(at, "accessor " + std::to_string(accessor) + ": integer weights must be normalized");
  Result<std::vector<float>> w = read_floats(ctx, accessor, at, 4, {FLOAT, UBYTE, USHORT});
  if (!w) return w;
  for (std::size_t i = 0; i < w->size(); ++i)
    if ((*w)[i] < 0.0f)
      return ctx.fail(
          at, "the weight of vertex " + std::to_string(i / 4) + " is negative (" + std::to_string((*w)[i]) + ")");
  return w;
}

struct Influence {
  std::uint32_t joint;
  float weight;
};

// What the merge met, warned once a primitive.
struct MergeNotes {
  std::uint32_t off_sum = 0, all_zero = 0;
};

// One vertex's four influences from all its sets: as given for one set, else the
// four largest (ties: the earlier set and slot), empty slots joint 0 weight 0.
void pick_influences(const std::vector<std::vector<std::uint32_t>>& joints,
                     const std::vector<std::vector<float>>& weights, std::size_t v, Influence out[4]) {
  const std::size_t sets = joints.size();
  if (sets == 1) {
    for (std::size_t k = 0; k < 4; ++k) out[k] = {joints[0][4 * v + k], weights[0][4 * v + k]};
    return;
  }
  std::vector<Influence> all;
  for (std::size_t s = 0; s < sets; ++s)
    for (std::size_t k = 0; k < 4; ++k) all.push_back({joints[s][4 * v + k], weights[s][4 * v + k]});
  std::stable_sort(all.begin(), all.end(), [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
  for (std::size_t k = 0; k < 4; ++k) out[k] = all[k].weight > 0.0f ? all[k] : Influence{0, 0.0f};
}

// Weights to sum 1: divided by their sum, or all on the first joint when they are
// all 0 (so that the vertex follows a joint instead of collapsing to the origin).
void normalize(Influence in[4], float file_sum, std::uint32_t first_joint, MergeNotes& notes) {
  float sum = in[0].weight + in[1].weight + in[2].weight + in[3].weight;
  if (!std::isfinite(sum)) {
    // Finite weights whose sum overflows (four of 1e38): scaled by the largest
    // first, or dividing by an infinite sum would make them all 0.
    const float largest = std::max(std::max(in[0].weight, in[1].weight), std::max(in[2].weight, in[3].weight));
    for (int k = 0; k < 4; ++k) in[k].weight /= largest;
    sum = in[0].weight + in[1].weight + in[2].weight + in[3].weight;
  }
  if (!(sum > 0.0f)) {
    ++notes.all_zero;
    in[0] = {first_joint, 1.0f};
    for (int k = 1; k < 4; ++k) in[k] = {in[k].joint, 0.0f};
    return;
  }
  if (std::fabs(file_sum - 1.0f) > weight_sum_tolerance) ++notes.off_sum;
  if (sum != 1.0f)
    for (int k = 0; k < 4; ++k) in[k].weight /= sum;
}

Status merge(ImportContext& ctx, const std::vector<std::vector<std::uint32_t>>& joints,
             const std::vector<std::vector<float>>& weights, const std::string& at, std::uint32_t vertices,
             MeshData& mesh) {
  if (Status s = ctx.charge(std::uint64_t(vertices) * 4 * (sizeof(std::uint16_t) + sizeof(float)), at); !s) return s;
  mesh.joints.resize(std::size_t(vertices) * 4);
  mesh.weights.resize(std::size_t(vertices) * 4);
  MergeNotes notes;
  std::uint32_t largest = 0;
  for (std::size_t v = 0; v < vertices; ++v) {
    Influence in[4];
    pick_influences(joints, weights, v, in);
    float file_sum = 0.0f;
    for (const std::vector<float>& set : weights)
      file_sum += set[4 * v] + set[4 * v + 1] + set[4 * v + 2] + set[4 * v + 3];
    normalize(in, file_sum, joints[0][4 * v], notes);
    for (std::size_t k = 0; k < 4; ++k) {
      if (in[k].joint >= max_mesh_joints)
        return ctx.fail(at + "/attributes",
                        "joint " + std::to_string(in[k].joint) + " of vertex " + std::to_string(v) +
                            "; facet skins with at most " + std::to_string(max_mesh_joints) + " joints",
                        ErrorCode::unsupported);
      largest = std::max(largest, in[k].joint);
      mesh.joints[4 * v + k] = std::uint16_t(in[k].joint);
      mesh.weights[4 * v + k] = in[k].weight;
    }
  }
  mesh.joint_count = largest + 1;
  if (joints.size() > 1)
    ctx.warn(at + "/attributes", std::to_string(joints.size()) +
                                     " sets of JOINTS_n/WEIGHTS_n; each vertex keeps its "
                                     "4 largest weights, renormalized");
  if (notes.off_sum)
    ctx.warn(at + "/attributes/WEIGHTS_0",
             std::to_string(notes.off_sum) + " vertices' weights do not sum to 1; renormalized");
  if (notes.all_zero)
    ctx.warn(
        at + "/attributes/WEIGHTS_0",
        std::to_string(notes.all_zero) + " vertices have all weights 0; each bound to its first joint with weight 1");
  return {};
}

}  // namespace

Status read_skin_attributes(ImportContext& ctx, const tinygltf::Primitive& p, const std::string& at,
                            std::uint32_t vertices, MeshData& mesh) {
  Result<Sets> sets = find_sets(ctx, p, at);
  if (!sets) return sets.error();
  if (sets->joints.empty()) return {};
  std::vector<std::vector<std::uint32_t>> joints;
  std::vector<std::vector<float>> weights;
  for (std::size_t n = 0; n < sets->joints.size(); ++n) {
    const std::string attrs = at + "/attributes/";
    Result<std::vector<std::uint32_t>> j = read_joints(ctx, sets->joints[n], attrs + "JOINTS_" + std::to_string(n));
    if (!j) return j.error();
    Result<std::vector<float>> w = read_weights(ctx, sets->weights[n], attrs + "WEIGHTS_" + std::to_string(n));
    if (!w) return w.error();
    joints.push_back(std::move(*j));
    weights.push_back(std::move(*w));
  }
  return merge(ctx, joints, weights, at, vertices, mesh);
}

}  // namespace facet::gltf

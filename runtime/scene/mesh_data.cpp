#include "runtime/scene/mesh_data.h"

#include <cstddef>

#include "runtime/core/check.h"

namespace facet {

std::uint32_t MeshData::element_count() const {
  if (!indices16.empty()) return static_cast<std::uint32_t>(indices16.size());
  if (!indices32.empty()) return static_cast<std::uint32_t>(indices32.size());
  return vertex_count();
}

std::uint32_t MeshData::index(std::uint32_t k) const {
  if (!indices16.empty()) return indices16[k];
  if (!indices32.empty()) return indices32[k];
  return k;
}

MeshDesc MeshData::desc(const char* label, std::vector<MorphTargetDesc>* targets) const {
  const std::uint32_t vertices = vertex_count();
  MeshDesc d;
  d.positions = positions.data();
  d.normals = normals.size() == 3 * std::size_t{vertices} ? normals.data() : nullptr;
  d.colors = colors.size() == 4 * std::size_t{vertices} ? colors.data() : nullptr;
  d.texcoords = texcoords.size() == 2 * std::size_t{vertices} ? texcoords.data() : nullptr;
  d.vertex_count = vertices;
  d.indices16 = indices16.empty() ? nullptr : indices16.data();
  d.indices32 = indices32.empty() ? nullptr : indices32.data();
  d.index_count = indices16.empty() && indices32.empty() ? 0 : element_count();
  d.topology = topology;
  d.label = label;
  if (joints.size() == 4 * std::size_t{vertices} && weights.size() == joints.size()) {
    d.joints = joints.data();
    d.weights = weights.data();
    d.joint_count = joint_count;
  }
  if (!morph_targets.empty()) {
    FACET_CHECK(targets, "MeshData::desc: a mesh with morph targets needs their descriptor array");
    targets->clear();
    for (const MorphTargetData& t : morph_targets)
      targets->push_back({t.positions.size() == 3 * std::size_t{vertices} ? t.positions.data() : nullptr,
                          t.normals.size() == 3 * std::size_t{vertices} ? t.normals.data() : nullptr});
    d.morph_targets = targets->data();
    d.morph_target_count = std::uint32_t(targets->size());
  }
  return d;
}

}  // namespace facet

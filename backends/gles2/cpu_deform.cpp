#include "backends/gles2/cpu_deform.h"

#include <algorithm>

namespace facet::gles2 {
namespace {

// p' = p + sum_t w_t dp_t, n' = n + sum_t w_t dn_t; n null: the position only.
void morph_vertex(const InterleavedMesh& d, std::uint32_t v, const MorphWeights& w, float* p, float* n) {
  const float* vertex = &d.vertices[std::size_t(v) * std::size_t(d.layout.stride)];
  std::copy_n(vertex + d.layout.position, 3, p);
  if (n) std::copy_n(vertex + d.layout.normal, 3, n);
  for (std::uint32_t t = 0; t < d.morph.targets; ++t) {
    if (w[t] == 0.0f) continue;
    if (const float* dp = morph_delta(d, v, t, false))
      for (int k = 0; k < 3; ++k) p[k] += w[t] * dp[k];
    if (const float* dn = n ? morph_delta(d, v, t, true) : nullptr)
      for (int k = 0; k < 3; ++k) n[k] += w[t] * dn[k];
  }
}

// p'' = M p', n'' = upper3x3(M) n', M = sum_i w_i J[j_i]: the joints blended
// first, as the vertex shader and the software backend blend them; J affine
// (its bottom row read as 0 0 0 1), weight-0 influences skipped.
void skin_vertex(const InterleavedMesh& d, std::uint32_t v, const glm::mat4* joints, float* p, float* n) {
  const float* vertex = &d.vertices[std::size_t(v) * std::size_t(d.layout.stride)];
  float m[3][4] = {};  // rows
  for (std::int32_t i = 0; i < 4; ++i) {
    const float w = vertex[d.layout.weights + i];
    if (!(w > 0.0f)) continue;
    const glm::mat4& j = joints[static_cast<std::uint32_t>(vertex[d.layout.joints + i])];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) m[r][c] += w * j[c][r];
  }
  float sp[3], sn[3];
  for (int r = 0; r < 3; ++r) {
    sp[r] = m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3];
    sn[r] = m[r][0] * n[0] + m[r][1] * n[1] + m[r][2] * n[2];
  }
  std::copy_n(sp, 3, p);
  std::copy_n(sn, 3, n);
}

}  // namespace

MorphWeights morph_weights_of(const DrawDesc& draw) {
  MorphWeights w{};
  if (draw.morph_weights)
    std::copy_n(draw.morph_weights, std::min<std::uint32_t>(draw.morph_weight_count, max_morph_targets), w.begin());
  return w;
}

void morph_vertices(const InterleavedMesh& data, const GpuMesh& gpu, const MorphWeights& weights, float* out) {
  const std::uint32_t floats = morphed_floats(data);
  for (std::uint32_t b = 0; b < gpu.vertex_count; ++b) {
    const std::uint32_t v = gpu.source_vertices.empty() ? b : gpu.source_vertices[b];
    float* p = out + std::size_t(b) * floats;
    morph_vertex(data, v, weights, p, floats == 6 ? p + 3 : nullptr);
  }
}

void deform_vertices(const InterleavedMesh& data, const MorphWeights& weights, const glm::mat4* joints, float* out) {
  const bool normals = data.layout.normal >= 0;
  for (std::uint32_t v = 0; v < data.vertex_count; ++v) {
    float* p = out + std::size_t(v) * 6;
    std::fill_n(p + 3, 3, 0.0f);
    morph_vertex(data, v, weights, p, normals ? p + 3 : nullptr);
    if (joints) skin_vertex(data, v, joints, p, p + 3);
  }
}

}  // namespace facet::gles2

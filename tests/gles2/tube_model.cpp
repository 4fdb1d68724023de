#include "tests/gles2/tube_model.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace facet::gles2::test {
namespace {

constexpr float radius = 0.08f;
constexpr float two_pi = 6.2831853f;
constexpr std::uint16_t out_of_range_joint = 0xFFFF;

void add3(std::vector<float>& v, float x, float y, float z) { v.insert(v.end(), {x, y, z}); }

// Displacements of target t at a vertex of angle `theta` around the tube, at x
// and at s (0..1) along it: a bulge, a squash, a wave, ridges.
void add_targets(TubeModel& tube, float theta, float x, float s) {
  const float c = std::cos(theta), n = std::sin(theta);
  const float bulge = 0.05f * std::sin(3.0f * 3.1415927f * s) * std::sin(3.0f * 3.1415927f * s);
  add3(tube.target_positions[0], 0, bulge * c, bulge * n);
  add3(tube.target_normals[0], 0, 0, 0);
  add3(tube.target_positions[1], 0, -0.5f * radius * c, 0);
  add3(tube.target_normals[1], 0, c, 0);
  add3(tube.target_positions[2], 0, 0, 0.12f * std::sin(10.0f * x));
  add3(tube.target_normals[2], -0.6f * std::cos(10.0f * x), 0, 0);
  const float ridge = 0.02f * std::cos(4.0f * theta);
  add3(tube.target_positions[3], 0, ridge * c, ridge * n);
  const float tilt = 0.3f * std::sin(4.0f * theta);
  add3(tube.target_normals[3], 0, -tilt * n, tilt * c);
}

// Ring i's influences: its joint and both neighbours', then weight 0.
void add_influences(TubeModel& tube, std::uint32_t i, std::uint32_t segments) {
  const std::uint32_t own = std::min(i, segments - 1);
  const std::uint32_t before = own > 0 ? own - 1 : own, after = std::min(own + 1, segments - 1);
  tube.joints.insert(tube.joints.end(),
                     {std::uint16_t(before), std::uint16_t(own), std::uint16_t(after), out_of_range_joint});
  tube.weights.insert(tube.weights.end(), {0.25f, 0.5f, 0.25f, 0.0f});
}

}  // namespace

MeshDesc TubeModel::desc(const char* label) {
  for (std::uint32_t t = 0; t < tube_targets; ++t) targets[t] = {target_positions[t].data(), target_normals[t].data()};
  MeshDesc d;
  d.positions = positions.data();
  d.normals = normals.data();
  d.colors = colors.data();
  d.vertex_count = vertex_count;
  d.indices32 = indices.data();
  d.index_count = std::uint32_t(indices.size());
  d.label = label;
  d.joints = joints.data();
  d.weights = weights.data();
  d.joint_count = joint_count;
  d.morph_targets = targets.data();
  d.morph_target_count = tube_targets;
  return d;
}

TubeModel make_tube(std::uint32_t segments, std::uint32_t ring) {
  TubeModel tube;
  tube.joint_count = segments;
  tube.start_x = -0.9f;
  tube.segment_length = 1.8f / float(segments);
  for (std::uint32_t i = 0; i <= segments; ++i) {
    const float s = float(i) / float(segments), x = tube.start_x + float(i) * tube.segment_length;
    for (std::uint32_t k = 0; k < ring; ++k) {
      const float theta = two_pi * float(k) / float(ring);
      add3(tube.positions, x, radius * std::cos(theta), radius * std::sin(theta));
      add3(tube.normals, 0, std::cos(theta), std::sin(theta));
      tube.colors.insert(tube.colors.end(),
                         {0.5f + 0.4f * std::sin(20.0f * s), 0.6f, 0.5f + 0.4f * std::cos(13.0f * s), 1.0f});
      add_targets(tube, theta, x, s);
      add_influences(tube, i, segments);
    }
  }
  tube.vertex_count = (segments + 1) * ring;
  for (std::uint32_t i = 0; i < segments; ++i)
    for (std::uint32_t k = 0; k < ring; ++k) {
      const std::uint32_t a = i * ring + k, b = i * ring + (k + 1) % ring, c = a + ring, d = b + ring;
      tube.indices.insert(tube.indices.end(), {a, b, c, b, d, c});  // counter-clockwise from outside
    }
  return tube;
}

void tube_pose(const TubeModel& tube, float phase, std::vector<glm::mat4>& out) {
  out.resize(tube.joint_count);
  glm::mat4 world = glm::translate(glm::mat4(1.0f), glm::vec3(tube.start_x, 0, 0));
  for (std::uint32_t j = 0; j < tube.joint_count; ++j) {
    if (j > 0) world = glm::translate(world, glm::vec3(tube.segment_length, 0, 0));
    world = glm::rotate(world, 0.025f * std::sin(0.045f * float(j) + phase), glm::vec3(0, 0, 1));
    world = glm::rotate(world, 0.012f * std::cos(0.03f * float(j) + phase), glm::vec3(0, 1, 0));
    const float bind_x = tube.start_x + float(j) * tube.segment_length;
    out[j] = world * glm::translate(glm::mat4(1.0f), glm::vec3(-bind_x, 0, 0));
  }
}

void deform_on_cpu(const MeshDesc& d, const glm::mat4* joints, const float* weights, std::uint32_t weight_count,
                   std::vector<float>& positions, std::vector<float>& normals) {
  positions.assign(d.positions, d.positions + 3 * std::size_t(d.vertex_count));
  normals.assign(3 * std::size_t(d.vertex_count), 0.0f);
  if (d.normals) normals.assign(d.normals, d.normals + 3 * std::size_t(d.vertex_count));
  for (std::uint32_t t = 0; t < std::min(weight_count, d.morph_target_count); ++t)
    for (std::size_t i = 0; i < 3 * std::size_t(d.vertex_count); ++i) {
      if (d.morph_targets[t].positions) positions[i] += weights[t] * d.morph_targets[t].positions[i];
      if (d.morph_targets[t].normals && d.normals) normals[i] += weights[t] * d.morph_targets[t].normals[i];
    }
  if (!joints || !d.joints) return;
  for (std::uint32_t v = 0; v < d.vertex_count; ++v) {
    const glm::vec4 p(positions[3 * v], positions[3 * v + 1], positions[3 * v + 2], 1.0f);
    const glm::vec3 n(normals[3 * v], normals[3 * v + 1], normals[3 * v + 2]);
    glm::vec3 sp(0.0f), sn(0.0f);
    for (std::uint32_t i = 0; i < 4; ++i) {
      const float w = d.weights[4 * v + i];
      if (w == 0.0f) continue;
      glm::mat4 j = joints[d.joints[4 * v + i]];
      j[0][3] = j[1][3] = j[2][3] = 0.0f;  // affine: the bottom row is 0 0 0 1
      j[3][3] = 1.0f;
      sp += w * glm::vec3(j * p);
      sn += w * (glm::mat3(j) * n);
    }
    for (int k = 0; k < 3; ++k) {
      positions[3 * v + k] = sp[k];
      normals[3 * v + k] = sn[k];
    }
  }
}

}  // namespace facet::gles2::test

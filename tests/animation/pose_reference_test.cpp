// facet's keyframe sampling (sampling.h), poses (pose.h) and joint matrices
// (skinning.h) against a reference that shares nothing with the runtime but the
// file: the Khronos sample models in tests/data/animation read again here (the
// JSON with nlohmann-json, accessors straight from the .bin bytes with the
// spec's normalization rules), and glTF 2.0 Appendix C's step, linear, slerp and
// cubic Hermite evaluated in double.
//
// Times: facet keeps key times on a grid of 1/48000 s (clip.h: each rounded
// once by ticks_from_seconds). The reference puts the file's key times on the
// same grid, which moves no key of these files by more than 0.17 of a tick, and
// samples at the same instants: before the first key, on every key, a tick
// before the next, at quarter and half intervals, after the last.
//
// Tolerances: 2e-5 absolute, relative beyond magnitude 1 (float keeps 24 bits);
// rotations compare as rotations (q and -q are the same one). Joint matrices,
// after a chain of float matrix products, 1e-4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <string>
#include <vector>

#include "runtime/animation/pose.h"
#include "runtime/animation/sampling.h"
#include "runtime/animation/skinning.h"
#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/backend/backend.h"
#include "runtime/scene/hierarchy.h"
#include "tests/support/test_paths.h"

namespace facet {
namespace {

using nlohmann::json;

const std::string data_dir = facet::test::source_dir() + "/tests/data/animation/";

// ---- the independent reader --------------------------------------------------------

struct Document {
  json doc;
  std::vector<std::vector<std::uint8_t>> buffers;
};

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  EXPECT_TRUE(in.good()) << "cannot read " << path;
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

Document read_document(const std::string& path) {
  Document d;
  const std::vector<std::uint8_t> text = file_bytes(path);
  d.doc = json::parse(text.begin(), text.end());
  const std::string dir = path.substr(0, path.find_last_of('/') + 1);
  for (const json& b : d.doc["buffers"]) {
    const std::string uri = b["uri"].get<std::string>();
    EXPECT_NE(uri.rfind("data:", 0), 0u) << "the reference reads .bin files only";
    d.buffers.push_back(file_bytes(dir + uri));
  }
  return d;
}

int components_of(const std::string& type) {
  static const std::map<std::string, int> n = {{"SCALAR", 1}, {"VEC2", 2}, {"VEC3", 3}, {"VEC4", 4}, {"MAT4", 16}};
  return n.at(type);
}

// One component as the spec reads it: floats as stored, normalized integers
// c / (2^n - 1), signed ones clamped at -1 (glTF 2.0 "Animations" table).
double component(const std::uint8_t* p, int type, bool normalized) {
  std::int8_t b;
  std::int16_t s;
  std::uint16_t us;
  float f;
  switch (type) {
    case 5120: std::memcpy(&b, p, 1); return normalized ? std::max(b / 127.0, -1.0) : b;
    case 5121: return normalized ? p[0] / 255.0 : p[0];
    case 5122: std::memcpy(&s, p, 2); return normalized ? std::max(s / 32767.0, -1.0) : s;
    case 5123: std::memcpy(&us, p, 2); return normalized ? us / 65535.0 : us;
    case 5126: std::memcpy(&f, p, 4); return f;
    default: ADD_FAILURE() << "component type " << type << " in an animation"; return 0;
  }
}

int component_size(int type) { return type == 5120 || type == 5121 ? 1 : type == 5122 || type == 5123 ? 2 : 4; }

// Accessor `index` as doubles, components of an element consecutive.
std::vector<double> read_accessor(const Document& d, int index) {
  const json& a = d.doc["accessors"][std::size_t(index)];
  EXPECT_FALSE(a.contains("sparse")) << "the reference reads no sparse accessors";
  const json& view = d.doc["bufferViews"][a["bufferView"].get<std::size_t>()];
  const int type = a["componentType"].get<int>();
  const bool normalized = a.value("normalized", false);
  const std::size_t n = std::size_t(components_of(a["type"].get<std::string>())), count = a["count"].get<std::size_t>();
  const std::size_t given_stride = view.value("byteStride", std::size_t(0));
  const std::size_t stride = given_stride ? given_stride : n * std::size_t(component_size(type));
  const std::vector<std::uint8_t>& buffer = d.buffers[view["buffer"].get<std::size_t>()];
  const std::size_t start = view.value("byteOffset", std::size_t(0)) + a.value("byteOffset", std::size_t(0));
  std::vector<double> out;
  for (std::size_t e = 0; e < count; ++e)
    for (std::size_t c = 0; c < n; ++c) {
      const std::size_t at = start + e * stride + c * std::size_t(component_size(type));
      EXPECT_LE(at + std::size_t(component_size(type)), buffer.size());
      out.push_back(component(buffer.data() + at, type, normalized));
    }
  return out;
}

// ---- glTF 2.0 Appendix C in double ---------------------------------------------------

struct RefSampler {
  std::vector<double> times;   // seconds, on facet's tick grid
  std::vector<Ticks> ticks;    // the same
  std::vector<double> values;  // components a key, x3 for CUBICSPLINE (in-tangent, value, out-tangent)
  std::size_t components = 0;
  std::string interpolation;
  bool rotation = false;
  double magnitude = 1;  // the largest value or interval-scaled tangent: the tolerance's scale
};

std::size_t morph_targets(const json& doc, const json& node) {
  if (!node.contains("mesh")) return 0;
  const json& primitive = doc["meshes"][node["mesh"].get<std::size_t>()]["primitives"][0];
  return primitive.contains("targets") ? primitive["targets"].size() : 0;
}

RefSampler ref_sampler(const Document& d, const json& animation, const json& channel) {
  const json& sampler = animation["samplers"][channel["sampler"].get<std::size_t>()];
  const std::string path = channel["target"]["path"].get<std::string>();
  RefSampler s;
  s.interpolation = sampler.value("interpolation", std::string("LINEAR"));
  s.rotation = path == "rotation";
  s.components = path == "rotation" ? 4
                 : path == "weights"
                     ? morph_targets(d.doc, d.doc["nodes"][channel["target"]["node"].get<std::size_t>()])
                     : 3;
  for (double t : read_accessor(d, sampler["input"].get<int>())) {
    s.ticks.push_back(ticks_from_seconds(t));
    s.times.push_back(seconds_from_ticks(s.ticks.back()));
  }
  s.values = read_accessor(d, sampler["output"].get<int>());
  double longest = 0;
  for (std::size_t k = 1; k < s.times.size(); ++k) longest = std::max(longest, s.times[k] - s.times[k - 1]);
  for (double v : s.values) s.magnitude = std::max(s.magnitude, std::fabs(v) * std::max(1.0, longest));
  return s;
}

std::vector<double> normalized(std::vector<double> q) {
  const double length = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= length;
  return q;
}

// Key k's value (the middle of the triplet for CUBICSPLINE), unit length for rotations.
std::vector<double> key(const RefSampler& s, std::size_t k) {
  const std::size_t at = (s.interpolation == "CUBICSPLINE" ? 3 * k + 1 : k) * s.components;
  std::vector<double> v(s.values.begin() + std::ptrdiff_t(at), s.values.begin() + std::ptrdiff_t(at + s.components));
  return s.rotation ? normalized(v) : v;
}

// Spherical linear interpolation the shorter way round.
std::vector<double> ref_slerp(std::vector<double> a, std::vector<double> b, double u) {
  double d = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  if (d < 0) {
    for (double& c : b) c = -c;
    d = -d;
  }
  std::vector<double> out(4);
  if (d > 1 - 1e-12) {
    for (int i = 0; i < 4; ++i) out[std::size_t(i)] = (1 - u) * a[std::size_t(i)] + u * b[std::size_t(i)];
    return normalized(out);
  }
  const double theta = std::acos(d), s = std::sin(theta);
  const double wa = std::sin((1 - u) * theta) / s, wb = std::sin(u * theta) / s;
  for (int i = 0; i < 4; ++i) out[std::size_t(i)] = wa * a[std::size_t(i)] + wb * b[std::size_t(i)];
  return normalized(out);
}

// The cubic Hermite spline of Appendix C, tangents times the interval td.
std::vector<double> hermite(const RefSampler& s, std::size_t k, double u, double td) {
  const std::size_t n = s.components;
  const double* v0 = &s.values[(3 * k + 1) * n];
  const double* b0 = &s.values[(3 * k + 2) * n];
  const double* a1 = &s.values[(3 * (k + 1)) * n];
  const double* v1 = &s.values[(3 * (k + 1) + 1) * n];
  const double u2 = u * u, u3 = u2 * u;
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i)
    out[i] = (2 * u3 - 3 * u2 + 1) * v0[i] + td * (u3 - 2 * u2 + u) * b0[i] + (-2 * u3 + 3 * u2) * v1[i] +
             td * (u3 - u2) * a1[i];
  return s.rotation ? normalized(out) : out;
}

std::vector<double> evaluate(const RefSampler& s, double t) {
  const std::size_t n = s.times.size();
  if (t <= s.times[0]) return key(s, 0);
  if (t >= s.times[n - 1]) return key(s, n - 1);
  std::size_t k = 0;
  while (!(s.times[k] <= t && t < s.times[k + 1])) ++k;
  if (s.interpolation == "STEP") return key(s, k);
  const double td = s.times[k + 1] - s.times[k], u = (t - s.times[k]) / td;
  if (s.interpolation == "CUBICSPLINE") return hermite(s, k, u, td);
  if (s.rotation) return ref_slerp(key(s, k), key(s, k + 1), u);
  std::vector<double> a = key(s, k), b = key(s, k + 1), out(s.components);
  for (std::size_t i = 0; i < s.components; ++i) out[i] = (1 - u) * a[i] + u * b[i];
  return out;
}

// Before the first key, on every key, a tick before the next, at 1/4, 1/2 and
// 3/4 of each interval, after the last.
std::vector<Ticks> sample_times(const RefSampler& s) {
  std::vector<Ticks> out = {s.ticks.front() - 12000, s.ticks.back() + 24000};
  for (std::size_t k = 0; k < s.ticks.size(); ++k) {
    out.push_back(s.ticks[k]);
    if (k + 1 == s.ticks.size()) break;
    const Ticks a = s.ticks[k], b = s.ticks[k + 1];
    out.insert(out.end(), {b - 1, a + (b - a) / 4, a + (b - a) / 2, a + 3 * (b - a) / 4});
  }
  return out;
}

void expect_close(const float* got, const std::vector<double>& want, const RefSampler& s, const std::string& what) {
  const double tolerance = 2e-5 * s.magnitude;
  double sign = 1;
  if (s.rotation) {
    double d = 0;
    for (std::size_t i = 0; i < 4; ++i) d += double(got[i]) * want[i];
    sign = d < 0 ? -1 : 1;  // q and -q: one rotation
  }
  for (std::size_t i = 0; i < want.size(); ++i)
    EXPECT_NEAR(double(got[i]), sign * want[i], tolerance) << what << " component " << i;
}

// ---- the models -------------------------------------------------------------------

struct Model {
  std::string name;
  std::string path;  // under tests/data/animation
};

void PrintTo(const Model& model, std::ostream* out) { *out << model.name; }

std::vector<Model> models() {
  std::vector<Model> out = {
      {"InterpolationTest", "sample-assets/InterpolationTest/InterpolationTest.gltf"},
      {"RiggedSimple", "sample-assets/RiggedSimple/RiggedSimple.gltf"},
      {"SimpleSkin", "sample-assets/SimpleSkin/SimpleSkin.gltf"},
      {"SimpleMorph", "sample-assets/SimpleMorph/SimpleMorph.gltf"},
      {"AnimatedMorphCube", "sample-assets/AnimatedMorphCube/AnimatedMorphCube.gltf"},
      {"BoxAnimated", "sample-assets/BoxAnimated/BoxAnimated.gltf"},
  };
  for (int i = 0; i < 6; ++i)
    out.push_back({"Animation_Node_0" + std::to_string(i),
                   "asset-generator/Animation_Node/Animation_Node_0" + std::to_string(i) + ".gltf"});
  for (int i = 0; i < 3; ++i)
    out.push_back({"Animation_SamplerType_0" + std::to_string(i),
                   "asset-generator/Animation_SamplerType/Animation_SamplerType_0" + std::to_string(i) + ".gltf"});
  return out;
}

AnimationPath path_of(const std::string& name) {
  if (name == "translation") return AnimationPath::translation;
  if (name == "rotation") return AnimationPath::rotation;
  if (name == "scale") return AnimationPath::scale;
  return AnimationPath::weights;
}

// What a channel wrote into its node, as floats in the sampler's order.
std::vector<float> node_property(const SceneNode& node, AnimationPath path) {
  switch (path) {
    case AnimationPath::translation: return {node.translation.x, node.translation.y, node.translation.z};
    case AnimationPath::rotation: return {node.rotation.x, node.rotation.y, node.rotation.z, node.rotation.w};
    case AnimationPath::scale: return {node.scale.x, node.scale.y, node.scale.z};
    default: return node.weights;
  }
}

class PoseReference : public ::testing::TestWithParam<Model> {
 protected:
  void SetUp() override {
    const std::string path = data_dir + GetParam().path;
    Result<LoadedScene> result = load_gltf(path);
    ASSERT_TRUE(result.ok()) << result.error().message;
    loaded_ = std::move(*result);
    doc_ = read_document(path);
  }
  LoadedScene loaded_;
  Document doc_;
};

// Every channel of the file reached the clip, aimed where the file aims it.
TEST_P(PoseReference, ClipsMirrorTheFile) {
  const json& animations = doc_.doc["animations"];
  ASSERT_EQ(loaded_.scene.animations.size(), animations.size());
  for (std::size_t a = 0; a < animations.size(); ++a) {
    const AnimationClip& clip = loaded_.scene.animations[a];
    ASSERT_EQ(clip.channels.size(), animations[a]["channels"].size()) << "animation " << a;
    Ticks end = 0;
    for (std::size_t c = 0; c < clip.channels.size(); ++c) {
      const json& channel = animations[a]["channels"][c];
      EXPECT_EQ(clip.channels[c].node, channel["target"]["node"].get<std::uint32_t>());
      EXPECT_EQ(clip.channels[c].path, path_of(channel["target"]["path"].get<std::string>()));
      const RefSampler ref = ref_sampler(doc_, animations[a], channel);
      EXPECT_EQ(clip.samplers[clip.channels[c].sampler].times, ref.ticks) << "animation " << a << " channel " << c;
      end = std::max(end, ref.ticks.back());
    }
    EXPECT_EQ(clip.duration, end) << "animation " << a;
  }
}

// sample() on each channel's sampler at every chosen time.
TEST_P(PoseReference, SamplesMatchAppendixC) {
  const json& animations = doc_.doc["animations"];
  for (std::size_t a = 0; a < loaded_.scene.animations.size(); ++a) {
    const AnimationClip& clip = loaded_.scene.animations[a];
    for (std::size_t c = 0; c < clip.channels.size(); ++c) {
      const json& channel = animations[a]["channels"][c];
      const RefSampler ref = ref_sampler(doc_, animations[a], channel);
      const AnimationSampler& sampler = clip.samplers[clip.channels[c].sampler];
      ASSERT_EQ(sampler.components, ref.components);
      for (Ticks t : sample_times(ref)) {
        float got[max_morph_targets > 4 ? max_morph_targets : 4] = {};
        sample(sampler, clip.channels[c].path, t, got);
        expect_close(got, evaluate(ref, seconds_from_ticks(t)), ref,
                     "animation " + std::to_string(a) + " channel " + std::to_string(c) + " (" + ref.interpolation +
                         " " + channel["target"]["path"].get<std::string>() + ") at tick " + std::to_string(t));
      }
    }
  }
}

// apply_clip writes each channel's value into its node, and nothing else moves.
TEST_P(PoseReference, ApplyClipPosesTheNodes) {
  const json& animations = doc_.doc["animations"];
  for (std::size_t a = 0; a < loaded_.scene.animations.size(); ++a) {
    const AnimationClip& clip = loaded_.scene.animations[a];
    std::vector<RefSampler> refs;
    std::set<Ticks> times;
    for (std::size_t c = 0; c < clip.channels.size(); ++c) {
      refs.push_back(ref_sampler(doc_, animations[a], animations[a]["channels"][c]));
      for (Ticks t : sample_times(refs.back())) times.insert(t);
    }
    Scene scene = loaded_.scene;
    for (Ticks t : times) {
      apply_clip(clip, t, scene);
      for (std::size_t c = 0; c < clip.channels.size(); ++c) {
        const std::vector<float> got = node_property(scene.nodes[clip.channels[c].node], clip.channels[c].path);
        ASSERT_EQ(got.size(), refs[c].components);
        expect_close(
            got.data(), evaluate(refs[c], seconds_from_ticks(t)), refs[c],
            "animation " + std::to_string(a) + " channel " + std::to_string(c) + " at tick " + std::to_string(t));
      }
    }
    for (std::size_t n = 0; n < scene.nodes.size(); ++n) {
      bool animated = false;
      for (const AnimationChannel& ch : clip.channels) animated = animated || ch.node == n;
      if (animated) continue;
      EXPECT_EQ(scene.nodes[n].translation, loaded_.scene.nodes[n].translation) << "node " << n;
      EXPECT_EQ(scene.nodes[n].rotation, loaded_.scene.nodes[n].rotation) << "node " << n;
      EXPECT_EQ(scene.nodes[n].scale, loaded_.scene.nodes[n].scale) << "node " << n;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, PoseReference, ::testing::ValuesIn(models()),
                         [](const ::testing::TestParamInfo<Model>& info) { return info.param.name; });

// ---- joint matrices -------------------------------------------------------------------

glm::dmat4 mat4_at(const std::vector<double>& v, std::size_t at) {
  glm::dmat4 m;
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = v[at + std::size_t(4 * c + r)];
  return m;
}

// The reference pose of every node at t: the file's TRS (or matrix), animated
// properties replaced by Appendix C's values, every animation in order.
struct RefNode {
  bool has_matrix = false;
  glm::dmat4 matrix{1.0};
  std::vector<double> t = {0, 0, 0}, r = {0, 0, 0, 1}, s = {1, 1, 1};
};

std::vector<RefNode> ref_pose(const Document& d, double time) {
  std::vector<RefNode> nodes;
  for (const json& n : d.doc["nodes"]) {
    RefNode out;
    if (n.contains("matrix")) {
      out.has_matrix = true;
      out.matrix = mat4_at(n["matrix"].get<std::vector<double>>(), 0);
    }
    if (n.contains("translation")) out.t = n["translation"].get<std::vector<double>>();
    if (n.contains("rotation")) out.r = n["rotation"].get<std::vector<double>>();
    if (n.contains("scale")) out.s = n["scale"].get<std::vector<double>>();
    nodes.push_back(out);
  }
  for (const json& animation : d.doc["animations"])
    for (const json& channel : animation["channels"]) {
      RefNode& node = nodes[channel["target"]["node"].get<std::size_t>()];
      const std::string path = channel["target"]["path"].get<std::string>();
      const std::vector<double> v = evaluate(ref_sampler(d, animation, channel), time);
      if (path == "translation") node.t = v;
      if (path == "rotation") node.r = v;
      if (path == "scale") node.s = v;
    }
  return nodes;
}

glm::dmat4 local(const RefNode& n) {
  if (n.has_matrix) return n.matrix;
  const glm::dquat q(n.r[3], n.r[0], n.r[1], n.r[2]);
  return glm::translate(glm::dmat4(1.0), glm::dvec3(n.t[0], n.t[1], n.t[2])) * glm::mat4_cast(q) *
         glm::scale(glm::dmat4(1.0), glm::dvec3(n.s[0], n.s[1], n.s[2]));
}

std::vector<glm::dmat4> ref_world(const Document& d, const std::vector<RefNode>& pose) {
  const json& nodes = d.doc["nodes"];
  std::vector<int> parent(nodes.size(), -1);
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (const json& c : nodes[i].value("children", json::array())) parent[c.get<std::size_t>()] = int(i);
  std::vector<glm::dmat4> world(nodes.size());
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    world[i] = local(pose[i]);
    for (int p = parent[i]; p != -1; p = parent[std::size_t(p)]) world[i] = local(pose[std::size_t(p)]) * world[i];
  }
  return world;
}

class JointMatrixReference : public ::testing::TestWithParam<Model> {};

// J = world(joint) x inverse bind matrix, after apply_all_clips and
// update_world_transforms, at times across (and past) the animation.
TEST_P(JointMatrixReference, JointMatricesMatchTheReferencePose) {
  const std::string path = data_dir + GetParam().path;
  Result<LoadedScene> loaded = load_gltf(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  const Document d = read_document(path);
  const json& skins = d.doc["skins"];
  ASSERT_EQ(loaded->scene.skins.size(), skins.size());
  for (double seconds : {0.0, 0.3, 0.55, 1.0, 1.7, 2.5, 4.1, 9.0}) {
    const Ticks t = ticks_from_seconds(seconds);
    Scene scene = loaded->scene;
    apply_all_clips(scene, t);
    update_world_transforms(scene);
    const std::vector<glm::dmat4> world = ref_world(d, ref_pose(d, seconds_from_ticks(t)));
    for (std::size_t s = 0; s < skins.size(); ++s) {
      const SceneSkin& skin = scene.skins[s];
      std::vector<glm::mat4> got(skin.joints.size());
      compute_joint_matrices(scene, skin, got.data());
      const std::vector<double> ibm = skins[s].contains("inverseBindMatrices")
                                          ? read_accessor(d, skins[s]["inverseBindMatrices"].get<int>())
                                          : std::vector<double>();
      for (std::size_t j = 0; j < skin.joints.size(); ++j) {
        const glm::dmat4 bind = ibm.empty() ? glm::dmat4(1.0) : mat4_at(ibm, 16 * j);
        const glm::dmat4 want = world[skins[s]["joints"][j].get<std::size_t>()] * bind;
        for (int c = 0; c < 4; ++c)
          for (int r = 0; r < 4; ++r)
            EXPECT_NEAR(double(got[j][c][r]), want[c][r], 1e-4 * std::max(1.0, std::fabs(want[c][r])))
                << "skin " << s << " joint " << j << " [" << c << "][" << r << "] at " << seconds << " s";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, JointMatrixReference,
                         ::testing::Values(Model{"RiggedSimple", "sample-assets/RiggedSimple/RiggedSimple.gltf"},
                                           Model{"SimpleSkin", "sample-assets/SimpleSkin/SimpleSkin.gltf"}),
                         [](const ::testing::TestParamInfo<Model>& info) { return info.param.name; });

}  // namespace
}  // namespace facet

// Cameras, KHR_lights_punctual lights, nodes and scenes (glTF 2.0 "Nodes and
// Hierarchy", "Cameras"). Every reference is checked here with its JSON pointer;
// the hierarchy's shape (two parents, cycles) is checked by link_node_hierarchy
// afterwards, before anything walks it.
#include <cmath>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <limits>

#include "runtime/assets/gltf/gltf_import.h"

namespace facet::gltf {
namespace {

// Finite as facet keeps it, in a float: 1e300 is a finite double but would be
// infinity once stored, and the camera or light it belongs to then nothing.
bool finite(double v) { return std::isfinite(v) && std::fabs(v) <= double(std::numeric_limits<float>::max()); }

// What "finite" means in the messages below.
constexpr const char* float_range = " (a float: at most 3.4e38 either way)";

constexpr double max_yfov = 3.0;  // radians, about 172 degrees

Result<SceneCamera> camera(ImportContext& ctx, const tinygltf::Camera& c, const std::string& at) {
  SceneCamera out;
  out.name = c.name;
  if (c.type == "perspective") {
    const tinygltf::PerspectiveCamera& p = c.perspective;
    const std::string where = at + "/perspective";
    if (!finite(p.yfov) || !(p.yfov > 0)) return ctx.fail(where + "/yfov", "must be a finite number > 0");
    out.yfov = float(p.yfov);
    if (!(p.yfov < max_yfov)) {
      // The spec says SHOULD be below pi; beyond it the projection turns inside out.
      ctx.warn(where + "/yfov", std::to_string(p.yfov) + " radians is not below pi; using " + std::to_string(max_yfov));
      out.yfov = float(max_yfov);
    }
    if (!finite(p.znear) || !(p.znear > 0)) return ctx.fail(where + "/znear", "must be a finite number > 0");
    if (!finite(p.zfar)) return ctx.fail(where + "/zfar", std::string("must be a finite number") + float_range);
    if (!(p.zfar == 0 || p.zfar > p.znear))
      return ctx.fail(where, "zfar must be beyond znear (or absent, for an infinite projection)");
    if (!finite(p.aspectRatio) || p.aspectRatio < 0) return ctx.fail(where + "/aspectRatio", "must be > 0");
    out.type = CameraType::perspective;
    out.znear = float(p.znear), out.zfar = float(p.zfar), out.aspect_ratio = float(p.aspectRatio);
    return out;
  }
  if (c.type == "orthographic") {
    const tinygltf::OrthographicCamera& o = c.orthographic;
    const std::string where = at + "/orthographic";
    if (!finite(o.xmag) || o.xmag == 0) return ctx.fail(where + "/xmag", "must be a finite number other than 0");
    if (!finite(o.ymag) || o.ymag == 0) return ctx.fail(where + "/ymag", "must be a finite number other than 0");
    if (!finite(o.znear) || o.znear < 0) return ctx.fail(where + "/znear", "must be a finite number >= 0");
    if (!finite(o.zfar)) return ctx.fail(where + "/zfar", std::string("must be a finite number") + float_range);
    if (!(o.zfar > o.znear)) return ctx.fail(where, "zfar must be beyond znear");
    out.type = CameraType::orthographic;
    out.xmag = float(o.xmag), out.ymag = float(o.ymag), out.znear = float(o.znear), out.zfar = float(o.zfar);
    return out;
  }
  return ctx.fail(at + "/type", "'" + c.type + "' is neither perspective nor orthographic");
}

Result<SceneLight> light(const ImportContext& ctx, const tinygltf::Light& l, const std::string& at) {
  SceneLight out;
  out.name = l.name;
  if (l.type == "directional") {
    out.type = PunctualLightType::directional;
  } else if (l.type == "point") {
    out.type = PunctualLightType::point;
  } else if (l.type == "spot") {
    out.type = PunctualLightType::spot;
  } else {
    return ctx.fail(at + "/type", "'" + l.type + "' is not directional, point or spot");
  }
  if (!l.color.empty()) {
    if (l.color.size() != 3) return ctx.fail(at + "/color", "needs 3 numbers");
    for (int i = 0; i < 3; ++i) {
      if (!finite(l.color[std::size_t(i)]) || l.color[std::size_t(i)] < 0)
        return ctx.fail(at + "/color", "must be finite and >= 0");
      out.color[i] = float(l.color[std::size_t(i)]);
    }
  }
  if (!finite(l.intensity) || l.intensity < 0) return ctx.fail(at + "/intensity", "must be finite and >= 0");
  if (!finite(l.range) || l.range < 0) return ctx.fail(at + "/range", "must be finite and > 0 (or absent: infinite)");
  out.intensity = float(l.intensity);
  out.range = float(l.range);
  if (out.type == PunctualLightType::spot) {
    const double inner = l.spot.innerConeAngle, outer = l.spot.outerConeAngle;
    if (!finite(inner) || !finite(outer) || inner < 0 || !(inner < outer) || outer > 3.14159265358979 / 2)
      return ctx.fail(at + "/spot", "needs 0 <= innerConeAngle < outerConeAngle <= pi/2");
    out.inner_cone_angle = float(inner), out.outer_cone_angle = float(outer);
  }
  return out;
}

// The light a node carries (KHR_lights_punctual's node extension), or -1.
Result<int> node_light(const ImportContext& ctx, const tinygltf::Node& n, const std::string& at) {
  const auto ext = n.extensions.find("KHR_lights_punctual");
  if (ext == n.extensions.end()) return -1;
  const std::string where = at + "/extensions/KHR_lights_punctual/light";
  if (!ext->second.IsObject() || !ext->second.Has("light") || !ext->second.Get("light").IsInt())
    return ctx.fail(where, "needs a light index");
  const int index = ext->second.Get("light").GetNumberAsInt();
  if (!names_one_of(index, ctx.model.lights.size()))
    return ctx.fail(where, "light " + std::to_string(index) + " does not exist");
  return index;
}

Status read_transform(ImportContext& ctx, const tinygltf::Node& n, const std::string& at, SceneNode& out) {
  auto all_finite = [](const std::vector<double>& v) {
    for (double x : v)
      if (!finite(x)) return false;
    return true;
  };
  if (!n.matrix.empty()) {
    if (n.matrix.size() != 16 || !all_finite(n.matrix))
      return ctx.fail(at + "/matrix", std::string("needs 16 finite numbers") + float_range);
    float m[16];
    for (int i = 0; i < 16; ++i) m[i] = float(n.matrix[std::size_t(i)]);
    out.use_matrix = true;
    out.matrix = glm::make_mat4(m);  // column-major, as glTF stores it
    return {};
  }
  if (!n.translation.empty()) {
    if (n.translation.size() != 3 || !all_finite(n.translation))
      return ctx.fail(at + "/translation", std::string("needs 3 finite numbers") + float_range);
    out.translation = glm::vec3(float(n.translation[0]), float(n.translation[1]), float(n.translation[2]));
  }
  if (!n.scale.empty()) {
    if (n.scale.size() != 3 || !all_finite(n.scale))
      return ctx.fail(at + "/scale", std::string("needs 3 finite numbers") + float_range);
    out.scale = glm::vec3(float(n.scale[0]), float(n.scale[1]), float(n.scale[2]));
  }
  if (!n.rotation.empty()) {
    if (n.rotation.size() != 4 || !all_finite(n.rotation))
      return ctx.fail(at + "/rotation", std::string("needs 4 finite numbers") + float_range);
    // glTF stores (x, y, z, w); glm's constructor takes (w, x, y, z).
    glm::quat q(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]), float(n.rotation[2]));
    const float length = glm::length(q);
    if (!(length > 0)) return ctx.fail(at + "/rotation", "a zero quaternion is no rotation");
    if (std::fabs(length - 1.0f) > 0.00001f) ctx.warn(at + "/rotation", "not a unit quaternion; normalized");
    out.rotation = q / length;
  }
  return {};
}

// The node's morph weights (node.weights), else a copy of its mesh's defaults:
// what a "weights" channel writes and a draw reads (SceneNode::weights).
Status read_weights(ImportContext& ctx, const tinygltf::Node& n, const std::string& at, SceneNode& out) {
  if (n.mesh < 0) {
    if (!n.weights.empty()) ctx.warn(at + "/weights", "weights on a node without a mesh: ignored");
    return {};
  }
  const std::vector<float>& defaults = ctx.out.scene.meshes[std::size_t(n.mesh)].weights;
  if (n.weights.empty()) {
    out.weights = defaults;
    return {};
  }
  if (n.weights.size() != defaults.size())
    return ctx.fail(at + "/weights", std::to_string(n.weights.size()) + " weights for the " +
                                         std::to_string(defaults.size()) + " morph targets of mesh " +
                                         std::to_string(n.mesh));
  for (double w : n.weights) {
    if (!std::isfinite(w)) return ctx.fail(at + "/weights", "a weight that is not finite");
    out.weights.push_back(float(w));
  }
  return {};
}

Result<SceneNode> node(ImportContext& ctx, const tinygltf::Node& n, const std::string& at) {
  const tinygltf::Model& m = ctx.model;
  SceneNode out;
  out.name = n.name;
  if (n.mesh != -1 && !names_one_of(n.mesh, m.meshes.size()))
    return ctx.fail(at + "/mesh", "mesh " + std::to_string(n.mesh) + " does not exist");
  if (n.camera != -1 && !names_one_of(n.camera, m.cameras.size()))
    return ctx.fail(at + "/camera", "camera " + std::to_string(n.camera) + " does not exist");
  if (n.skin != -1 && !names_one_of(n.skin, m.skins.size()))
    return ctx.fail(at + "/skin", "skin " + std::to_string(n.skin) + " does not exist");
  Result<int> light_index = node_light(ctx, n, at);
  if (!light_index) return light_index.error();
  out.mesh = n.mesh >= 0 ? std::uint32_t(n.mesh) : scene_no_index;
  out.camera = n.camera >= 0 ? std::uint32_t(n.camera) : scene_no_index;
  out.light = *light_index >= 0 ? std::uint32_t(*light_index) : scene_no_index;
  if (n.skin >= 0 && n.mesh < 0) ctx.warn(at + "/skin", "a skin on a node without a mesh: ignored");
  out.skin = n.skin >= 0 && n.mesh >= 0 ? std::uint32_t(n.skin) : scene_no_index;
  if (Status s = read_weights(ctx, n, at, out); !s) return s.error();
  for (std::size_t c = 0; c < n.children.size(); ++c) {
    const int child = n.children[c];
    if (!names_one_of(child, m.nodes.size()))
      return ctx.fail(at + "/children/" + std::to_string(c), "node " + std::to_string(child) + " does not exist");
    out.children.push_back(std::uint32_t(child));
  }
  if (Status s = read_transform(ctx, n, at, out); !s) return s.error();
  return out;
}

// Each node's level (a root is 1) from the acyclic parent links, without
// recursion: a walk up to a node whose level is known, then down the walk. The
// limit is what keeps every later walk of the hierarchy (transforms, draws,
// particles) short.
Status check_depth(const ImportContext& ctx, const std::vector<int>& parent) {
  std::vector<std::uint32_t> level(parent.size(), 0);  // 0: not known yet
  std::vector<std::size_t> walk;
  for (std::size_t start = 0; start < parent.size(); ++start) {
    walk.clear();
    int n = int(start);
    for (; n != -1 && level[std::size_t(n)] == 0; n = parent[std::size_t(n)]) walk.push_back(std::size_t(n));
    std::uint32_t above = n == -1 ? 0 : level[std::size_t(n)];
    for (auto it = walk.rbegin(); it != walk.rend(); ++it) {
      level[*it] = ++above;
      if (above > max_node_depth)
        return ctx.fail(ptr("nodes", *it), "node " + std::to_string(*it) + " lies " + std::to_string(above) +
                                               " levels deep in the node hierarchy, deeper than facet's limit of " +
                                               std::to_string(max_node_depth));
    }
  }
  return {};
}

Status check_parents(const ImportContext& ctx) {
  std::vector<int> parent(ctx.model.nodes.size(), -1);
  for (std::size_t i = 0; i < ctx.model.nodes.size(); ++i) {
    const std::vector<int>& children = ctx.model.nodes[i].children;
    for (std::size_t c = 0; c < children.size(); ++c) {
      const std::size_t child = std::size_t(children[c]);
      const std::string at = ptr("nodes", i) + "/children/" + std::to_string(c);
      if (child == i) return ctx.fail(at, "node " + std::to_string(i) + " is its own child");
      if (parent[child] != -1)
        return ctx.fail(at, "node " + std::to_string(child) + " already has parent " + std::to_string(parent[child]) +
                                " (a node has at most one)");
      parent[child] = int(i);
    }
  }
  // With one parent each, a cycle is a walk up the parents that comes back: mark
  // each walk's nodes, and stop at a root or at a node an earlier walk cleared.
  enum : std::uint8_t { unseen, on_walk, cleared };
  std::vector<std::uint8_t> state(parent.size(), unseen);
  for (std::size_t start = 0; start < parent.size(); ++start) {
    int n = int(start);
    while (n != -1 && state[std::size_t(n)] == unseen) {
      state[std::size_t(n)] = on_walk;
      n = parent[std::size_t(n)];
    }
    if (n != -1 && state[std::size_t(n)] == on_walk)
      return ctx.fail(ptr("nodes", std::size_t(n)),
                      "node " + std::to_string(n) + " is its own ancestor (a cycle in the node hierarchy)");
    for (n = int(start); n != -1 && state[std::size_t(n)] == on_walk; n = parent[std::size_t(n)])
      state[std::size_t(n)] = cleared;
  }
  return check_depth(ctx, parent);
}

Status import_scenes(ImportContext& ctx) {
  const tinygltf::Model& m = ctx.model;
  Scene& scene = ctx.out.scene;
  for (std::size_t s = 0; s < m.scenes.size(); ++s) {
    SceneRoots roots;
    roots.name = m.scenes[s].name;
    for (std::size_t k = 0; k < m.scenes[s].nodes.size(); ++k) {
      const int n = m.scenes[s].nodes[k];
      if (!names_one_of(n, m.nodes.size()))
        return ctx.fail(ptr("scenes", s) + "/nodes/" + std::to_string(k),
                        "node " + std::to_string(n) + " does not exist");
      roots.nodes.push_back(std::uint32_t(n));
    }
    scene.scenes.push_back(std::move(roots));
  }
  if (m.defaultScene != -1 && !names_one_of(m.defaultScene, m.scenes.size()))
    return ctx.fail("/scene", "scene " + std::to_string(m.defaultScene) + " does not exist");
  scene.default_scene = m.defaultScene >= 0 ? std::uint32_t(m.defaultScene) : 0;
  if (scene.scenes.empty() && !m.nodes.empty()) {
    // The spec leaves a file without scenes to the viewer: show every root node.
    ctx.warn("/scenes", "no scene; drawing every node without a parent");
    SceneRoots all;
    std::vector<bool> is_child(m.nodes.size(), false);
    for (const tinygltf::Node& n : m.nodes)
      for (int c : n.children) is_child[std::size_t(c)] = true;
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
      if (!is_child[i]) all.nodes.push_back(std::uint32_t(i));
    scene.scenes.push_back(std::move(all));
  }
  return {};
}

}  // namespace

Status import_cameras_lights(ImportContext& ctx) {
  for (std::size_t i = 0; i < ctx.model.cameras.size(); ++i) {
    Result<SceneCamera> c = camera(ctx, ctx.model.cameras[i], ptr("cameras", i));
    if (!c) return c.error();
    ctx.out.scene.cameras.push_back(std::move(*c));
  }
  for (std::size_t i = 0; i < ctx.model.lights.size(); ++i) {
    Result<SceneLight> l =
        light(ctx, ctx.model.lights[i], "/extensions/KHR_lights_punctual/lights/" + std::to_string(i));
    if (!l) return l.error();
    ctx.out.scene.lights.push_back(std::move(*l));
  }
  return {};
}

Status import_nodes_scenes(ImportContext& ctx) {
  ctx.out.scene.nodes.reserve(ctx.model.nodes.size());
  for (std::size_t i = 0; i < ctx.model.nodes.size(); ++i) {
    Result<SceneNode> n = node(ctx, ctx.model.nodes[i], ptr("nodes", i));
    if (!n) return n.error();
    ctx.out.scene.nodes.push_back(std::move(*n));
  }
  if (Status s = check_parents(ctx); !s) return s;
  return import_scenes(ctx);
}

}  // namespace facet::gltf

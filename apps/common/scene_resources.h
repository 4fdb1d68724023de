// What every demo scene does with its backend: create meshes, textures and
// materials, keep their handles, release them all when the scene goes; the aspect ratio of the
// target it is asked to draw into; the angle of an animation at a frame.
#pragma once

#include <cstdint>
#include <vector>

#include "apps/common/demo_scene.h"
#include "runtime/assets/primitives.h"
#include "runtime/backend/backend.h"
#include "runtime/core/error.h"
#include "runtime/scene/scene.h"

namespace facet::apps {

class SceneResources {
 public:
  explicit SceneResources(Backend& backend) : backend_(backend) {}
  ~SceneResources();
  SceneResources(const SceneResources&) = delete;
  SceneResources& operator=(const SceneResources&) = delete;

  Backend& backend() { return backend_; }
  Result<MeshHandle> add_mesh(const MeshData& mesh, const char* label);
  Result<TextureHandle> add_texture(const TextureDesc& desc);
  Result<MaterialHandle> add_material(const MaterialDesc& desc);

 private:
  Backend& backend_;
  std::vector<MeshHandle> meshes_;
  std::vector<TextureHandle> textures_;
  std::vector<MaterialHandle> materials_;
};

// A scene of one mesh drawn with one material: creates both, and draws a frame
// as begin_frame, one draw with the given model matrix, end_frame.
class SingleMeshScene : public DemoInstance {
 public:
  explicit SingleMeshScene(Backend& backend) : resources_(backend) {}

 protected:
  Status create_single(const MeshData& mesh, const MaterialDesc& material, const char* label);
  Status draw_single(const RenderTarget& target, const FrameDesc& frame, const glm::mat4& model = glm::mat4(1.0f));

 private:
  SceneResources resources_;
  MeshHandle mesh_;
  MaterialHandle material_;
};

// Width over height of the viewport a target draws into (the surface when the
// viewport is empty).
float target_aspect(const RenderTarget& target);

constexpr float pi = 3.14159265358979323846f;

// The angle of frame `frame` of an animation turning once every frames_per_turn
// frames. From frame % frames_per_turn, so frame 10^6 is as exact as frame 10.
float turn_angle(std::uint32_t frame, std::uint32_t frames_per_turn);

// A plain material of a built-in Scene: `color`, not metallic, this rough.
SceneMaterial plain_material(glm::vec4 color, float roughness);
// Appends a one-primitive mesh (its bounds computed) to a built-in Scene; its index.
std::uint32_t add_scene_mesh(Scene& scene, MeshData data, const char* name, std::uint32_t material);

// Appends a light to a frame's set (FACET_CHECK: at most max_lights).
void add_light(LightSet& lights, LightType type, glm::vec3 color, glm::vec3 direction = {0, 0, -1});

}  // namespace facet::apps

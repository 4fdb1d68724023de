// How every facet-* tool draws a loaded glTF scene: which of the file's scenes,
// seen from which camera, under which lights, through the render front end (the
// backend never sees the scene). facet-render, facet-bench and the tests share it,
// so one file looks the same in all of them.
//
// Scene: the one asked for, else the file's default scene.
//
// Camera (glTF "cameras"): camera N when asked for, at the first node that carries
// it, depth first in scene order (scene_query.h); otherwise the first node of the
// scene that carries any camera; otherwise framing_camera() around everything the
// scene draws (45 degrees, from the +Z side, 30 degrees round and 20 up), or around the box
// [-1, 1]^3 when it draws nothing. A perspective camera uses its own
// aspectRatio, or the target's when it has none; the viewport is the whole target.
//
// Lights: the scene's KHR_lights_punctual lights, each on its node, in scene
// order, at most max_lights. Directional and spot lights shine down the node's
// local -Z (direction = normalize(world * (0, 0, -1, 0))); point and spot lights
// stand at the node's world translation, with the light's range and the cosines
// of its cone angles (facet::math::cos). facet lights with colour x intensity in
// [0, 1] and has no exposure, while the extension gives lux for directional
// lights (sunlight is ~100000) and candela for point and spot lights, so the
// intensity is clamped to [0, 1] for every type: 1 lux, or 1 candela seen from 1
// unit away, or more is a full-strength light, and point and spot lights then fall
// off as intensity / d^2 in the backend. A light whose node squashes its direction
// (directional, spot) or has no finite position is ignored, as are lights past
// max_lights. A scene with no light drawn gets the headlight
// instead: ambient 0.25 plus a white directional light of 0.8 from the camera's
// upper left, behind it (view-space direction (1, -1, -1) / sqrt 3), so models
// that bring no lights, as most glTF samples do, are seen with shape.
//
// Particles (runtime/particles/): the view makes a SceneParticles for the
// chosen scene's emitter nodes (FACET_particle_emitter) and hands it to the
// front end, which draws the systems as they stand at each render. They start
// at time 0 with no particle; the caller steps them to each frame's time
// (frame_sequence.h's advance_particles) before rendering it.
#pragma once

#include <cstdint>
#include <optional>

#include "runtime/backend/backend.h"
#include "runtime/core/error.h"
#include "runtime/particles/scene_particles.h"
#include "runtime/render/front_end.h"
#include "runtime/scene/scene.h"

namespace facet::apps {

struct GltfViewOptions {
  std::optional<std::uint32_t> scene;               // a glTF scene index; none: the file's default scene
  std::optional<std::uint32_t> camera;              // a glTF camera index; none: the camera rules above
  Rgba8 background = {0, 0, 0, 0xFF};               // in the target's encoding, written unchanged
  ShadingOverride shading = ShadingOverride::none;  // FrameDesc::shading_override
  AntiAliasing anti_aliasing = AntiAliasing::none;  // FrameDesc::anti_aliasing
  // The framing camera (no camera chosen) frames these world bounds instead of
  // the scene's as it stands: an animation's whole motion (frame_sequence.h).
  std::optional<Aabb> framed_bounds;
};

// The headlight's parts (see the rules above).
inline constexpr float headlight_ambient = 0.25f;
inline constexpr float headlight_directional = 0.8f;

// The scene to draw. invalid_argument, naming the scenes there are, for an index
// that is not a scene, or a file with no scene at all.
Result<std::uint32_t> choose_scene(const Scene& scene, std::optional<std::uint32_t> requested);

// The camera by the rules above, for a target of `aspect` (width / height > 0).
// The scene must pass validate_scene with world transforms up to date.
// invalid_argument for a camera index that is not a camera or is on no node of the
// scene; out_of_range for a camera node whose transform gives no usable view (a
// zero scale) or bounds that cannot be framed.
Result<CameraDesc> choose_camera(const Scene& scene, std::uint32_t scene_index, std::optional<std::uint32_t> camera,
                                 float aspect, const std::optional<Aabb>& framed_bounds = std::nullopt);

struct SceneLighting {
  LightSet lights;
  std::uint32_t ignored = 0;  // lights on the scene's nodes not drawn: degenerate, past max_lights
  bool headlight = false;     // no light of the scene drawn: the headlight is used
};

// The lights by the rules above; `camera` places the headlight. Needs up-to-date
// world transforms.
SceneLighting choose_lights(const Scene& scene, std::uint32_t scene_index, const CameraDesc& camera);

// A loaded scene uploaded to a backend with its frame chosen, ready to draw.
class GltfView {
 public:
  explicit GltfView(Backend& backend) : front_end_(backend) {}

  // Uploads `scene` and chooses the scene, camera and lights for targets of
  // `aspect` (width / height). The scene must have its hierarchy linked and world
  // transforms up to date (what load_gltf returns), and outlive the view. Fails
  // with choose_scene's, choose_camera's, the upload's or the particle systems'
  // error (SceneParticles::create, upload_particles).
  Status prepare(const Scene& scene, const GltfViewOptions& options, float aspect);

  // One frame into `target`, whose aspect should be prepare's. Allocates nothing.
  Status render(const RenderTarget& target) { return front_end_.render(target, frame_); }

  std::uint32_t scene_index() const { return scene_index_; }
  const FrameDesc& frame() const { return frame_; }
  const SceneLighting& lighting() const { return lighting_; }
  const RenderFrontEnd& front_end() const { return front_end_; }
  // The chosen scene's particle systems (none for a scene without emitters).
  SceneParticles& particles() { return particles_; }
  const SceneParticles& particles() const { return particles_; }
  // What the particles hold: the systems' pools and the front end's geometry buffers.
  std::size_t particle_bytes() const { return particles_.bytes() + front_end_.particle_bytes(); }

 private:
  SceneParticles particles_;  // before the front end, which draws them until it goes
  RenderFrontEnd front_end_;
  std::uint32_t scene_index_ = 0;
  FrameDesc frame_;
  SceneLighting lighting_;
};

}  // namespace facet::apps

// Cameras in the scene: a camera node's view matrix and its camera's projection,
// as the glTF 2.0 specification defines them ("Projection Matrices"). The
// camera looks down its node's local -Z with +Y up; scale in the node's world
// matrix (its own or a parent's) is ignored, as the specification's "View Matrix"
// says.
#pragma once

#include <cstdint>
#include <glm/mat4x4.hpp>

#include "runtime/backend/backend_types.h"
#include "runtime/scene/scene.h"

namespace facet {

// World -> view: the inverse of the node's world matrix with each of its three
// axes scaled to unit length.
glm::mat4 camera_view(const SceneNode& node);

// View -> clip, GL conventions. Perspective: the camera's aspect ratio, or
// target_aspect (width / height) when it has none; zfar 0 gives glTF's infinite
// projection. Orthographic: xmag and ymag are half the width and height. The camera
// must pass validate_scene and target_aspect be positive (FACET_CHECK).
glm::mat4 camera_projection(const SceneCamera& camera, float target_aspect);

// Both, for the node `node` (which has a camera), from world transforms that are up
// to date (FACET_CHECK).
CameraDesc scene_camera(const Scene& scene, std::uint32_t node, float target_aspect);

}  // namespace facet

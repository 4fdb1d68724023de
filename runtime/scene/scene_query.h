// Questions a tool asks of one scene of a Scene before it draws it: which nodes it
// walks and in what order, which node carries a camera, how big the drawn world is,
// and a camera that frames it when the file brings none. Read-only; every walk is
// depth first in scene order, the order the render front end draws ties in.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "runtime/backend/backend_types.h"
#include "runtime/core/error.h"
#include "runtime/scene/bounds.h"
#include "runtime/scene/scene.h"

namespace facet {

// The nodes of scene `scene_index`, depth first: roots in order, each node before
// its children, children in order. The scene index must name a scene and the
// hierarchy be linked (FACET_CHECK).
std::vector<std::uint32_t> scene_node_order(const Scene& scene, std::uint32_t scene_index);

// The first node in scene_node_order that carries camera `camera` (a glTF camera
// index); scene_no_index when none does.
std::uint32_t find_camera_node(const Scene& scene, std::uint32_t scene_index, std::uint32_t camera);

// The first node in scene_node_order that carries any camera; scene_no_index when
// none does.
std::uint32_t first_camera_node(const Scene& scene, std::uint32_t scene_index);

// The world-space box around everything scene `scene_index` draws: the union of
// every primitive's bounds moved by its node's world matrix (transform_aabb), over
// every node that has a mesh and every primitive with vertices; a skinned
// primitive's bounds through each of its skin's joint matrices instead (morph
// targets at their rest weights are not added). nullopt when the scene draws
// nothing. Needs up-to-date world transforms (FACET_CHECK).
std::optional<Aabb> scene_world_bounds(const Scene& scene, std::uint32_t scene_index);

// The framing camera's vertical field of view: 45 degrees.
inline constexpr float framing_yfov = 0.78539816339744831f;

// A perspective camera (framing_yfov, the target's aspect) that shows all of
// `bounds`: it looks at the centre of the box's bounding sphere (centre the box's
// centre, radius its half diagonal) with +Y up, from 30 degrees round from +Z
// towards +X and 20 degrees above it, so boxes show three faces and flat models
// lying in a plane are not seen edge-on, just far enough away that the sphere fits both
// the vertical and the horizontal field of view, so it touches the tighter pair of
// frustum planes. znear and zfar are the sphere's nearest and furthest depths with
// 1% of the radius to spare, so depth precision goes to the model alone. A box of
// no size is framed as a sphere of radius 1. aspect must be positive (FACET_CHECK);
// out_of_range for bounds that are not finite or too large to square in float,
// and for a model too small for its distance from the origin to place the eye in
// float (a unit triangle translated by 1e8: eye and centre would round to one).
Result<CameraDesc> framing_camera(const Aabb& bounds, float aspect);

}  // namespace facet

// Checks that every index in a Scene names an object and every array has the size
// its counts imply, so that the front end and other users can index without
// checking. The glTF loader calls it after link_node_hierarchy (hierarchy.h); a
// scene built by hand should pass it too. Failures are bad_format with a message
// naming the object ("node 4: mesh 9 is not a mesh").
//
// Deformation: every primitive of a mesh has the same number of morph targets,
// and the mesh's and each node's weights are empty or one a target; a skin has
// 1..max_mesh_joints joints that are nodes and one inverse bind matrix each; a
// node's skin (only with a mesh) has at least the joint_count of each primitive;
// every animation passes validate_clip (runtime/animation/pose.h).
//
// Particles: a node's particle_emitter is one of Scene::particle_emitters; each
// desc passes validate_particle_desc and Emitter::create (what
// ParticleSystem::create checks, runtime/particles/) and its render.texture is
// a scene texture or none.
//
// It lives in assets, above scene, animation and particles, because a whole
// scene is checked by each part's own rules: the contract's for meshes
// (runtime/backend/validate.h), the clips' (runtime/animation/pose.h) and the
// emitters' (runtime/particles/). The loaders of assets and the render front
// end, above it, call it.
#pragma once

#include "runtime/core/error.h"
#include "runtime/scene/scene.h"

namespace facet {

// Needs a linked hierarchy: a scene's root nodes must have no parent (glTF).
Status validate_scene(const Scene& scene);

}  // namespace facet

// The per-vertex stage (book 4.1 steps 2-4, 4.4 lighting), in facet::real:
// object -> clip space through one model-view-projection matrix, and vertex
// lighting in view space (ambient plus Lambert-lit directional lights, each term
// clamped to [0, 1] as book 4.4 says for several lights).
#pragma once

#include <cstdint>

#include "backends/soft/raster_types.h"
#include "backends/soft/soft_mesh.h"
#include "runtime/render/backend.h"

namespace facet::soft {

// Lights prepared once per frame: directions towards the light, in view space.
struct FrameLights {
  rvec3 ambient = rvec3(real(0));
  rvec3 direction[max_lights];
  rvec3 color[max_lights];
  std::uint32_t directional_count = 0;
};

FrameLights prepare_lights(const LightSet& lights, const glm::mat4& view);

// Matrices and material colour prepared once per draw (float setup, then real).
struct DrawTransform {
  rmat4 model_view_projection;
  rmat3 normal_to_view;  // inverse transpose of the model-view's upper 3x3
  rvec4 base_color;
  bool lit = true;
};

DrawTransform prepare_draw(const CameraDesc& camera, const glm::mat4& model, const MaterialDesc& material);

// Base colour times c, clamped to [0, 1].
rvec4 unlit_color(const DrawTransform& t, const rvec4& color);
// Lit colour of a surface with normal n (object space) and colour c; unlit_color
// when the material is unlit.
rvec4 light_color(const DrawTransform& t, const FrameLights& lights, const rvec3& normal, const rvec4& color);

// Transforms and lights every vertex of the mesh into out (vertex_count entries).
// With flat set, varyings keep the unlit vertex colour: the face is lit later. A
// lit Gouraud draw needs normals: the backend draws meshes without them flat.
void transform_vertices(const SoftMesh& mesh, const DrawTransform& t, const FrameLights& lights, bool flat,
                        ClipVertex* out);

}  // namespace facet::soft

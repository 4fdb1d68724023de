// A draw's binding to GL: the program of its feature set, the pipeline state,
// the uniforms, the joint palette, the attribute arrays and the glDraw* calls,
// with the CPU's morphing and flat-face deformation where the GPU cannot.
#include <GLES2/gl2.h>

#include <algorithm>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <string>

#include "backends/gles2/backend_state.h"
#include "backends/gles2/cpu_deform.h"
#include "backends/gles2/gl_enums.h"

namespace facet::gles2 {
namespace {

// Blending on stored values (MATERIALS.md): alpha and additive take the
// target's alpha to a + dst_a (1 - a).
PipelineState pipeline_of(const MaterialDesc& m, bool mirrored) {
  PipelineState p;
  p.blend = m.blend != BlendMode::opaque;
  if (p.blend) {
    p.blend_src_rgb = GL_SRC_ALPHA;
    p.blend_dst_rgb = m.blend == BlendMode::additive ? GL_ONE : GL_ONE_MINUS_SRC_ALPHA;
    p.blend_src_alpha = GL_ONE;
    p.blend_dst_alpha = GL_ONE_MINUS_SRC_ALPHA;
  }
  // GL writes no depth with its test off: a test that always passes writes it.
  p.depth_test = m.depth_test || m.depth_write;
  p.depth_func = m.depth_test ? gl_compare(m.depth_compare) : GL_ALWAYS;
  p.depth_write = m.depth_write;
  p.cull = m.cull != CullMode::none;
  p.cull_face = m.cull == CullMode::front ? GL_FRONT : GL_BACK;
  // Counter-clockwise is the front in y-up NDC; GL draws the image y-down
  // (shader_source.cpp, on_pixel_grid), which turns it clockwise, and a
  // mirrored draw turns it back.
  p.front_face = mirrored ? GL_CCW : GL_CW;
  return p;
}

// The least 8-bit alpha a8 with a8 / 255 >= cutoff (MATERIALS.md, the alpha test).
float alpha_cutoff_8(float cutoff) {
  int a = 0;
  while (a <= 255 && float(a) / 255.0f < cutoff) ++a;
  return float(a);
}

}  // namespace

ShaderFeatures Gles2Backend::State::features_of(const Gles2Mesh& mesh, const MaterialDesc& m, bool& use_flat) {
  const bool triangles = mesh.data.topology == PrimitiveTopology::triangles;
  const bool lines = mesh.data.topology == PrimitiveTopology::lines;
  const bool lit = !m.unlit;
  Shading shading = m.shading;
  if (shading != Shading::flat && frame.shading_override != ShadingOverride::none)
    shading = frame.shading_override == ShadingOverride::phong ? Shading::phong : Shading::gouraud;
  // Flat faces, and lit faces without normals, are one colour each; flat lines
  // take their first vertex's colour (the software backend's provoking vertex).
  use_flat =
      (triangles && (shading == Shading::flat || (lit && !mesh.has_normals))) || (lines && shading == Shading::flat);
  ShaderFeatures f;
  if (lit) {
    if (use_flat) f.lighting = triangles || mesh.has_normals ? Lighting::face : Lighting::none;
    else if (!mesh.has_normals) f.lighting = Lighting::none;
    else f.lighting = triangles && shading == Shading::phong ? Lighting::pixel : Lighting::vertex;
  }
  f.textured = m.base_color_texture ? true : false;
  f.alpha_test = m.alpha_cutoff > 0.0f;
  if (f.lighting != Lighting::none) {
    f.two_sided = triangles && m.two_sided_lighting;
    f.specular = m.specular.r > 0.0f || m.specular.g > 0.0f || m.specular.b > 0.0f;
    f.directional_lights = lights.directional_count;
    f.point_lights = lights.point_count;
    f.spot_lights = lights.spot_count;
  }
  f.point_size = mesh.data.topology == PrimitiveTopology::points;
  f.lines = lines;
  f.mediump = !caps.has(extension_fragment_highp);
  f.area_lod = f.textured && caps.has(extension_standard_derivatives);
  f.slant_lod = f.textured && !f.area_lod && triangles && (mesh.has_normals || use_flat);
  // Per-pixel lighting over the fragment stage's limits is done per vertex.
  if (f.lighting == Lighting::pixel && (fragment_uniform_vectors(f) > caps.limits.fragment_uniform_vectors ||
                                        varying_vectors(f) > caps.limits.varying_vectors)) {
    f.lighting = Lighting::vertex;
    ++info.phong_fallbacks;
  }
  return f;
}

void Gles2Backend::State::set_uniforms(ShaderProgram& p, const DrawDesc& d, const MaterialDesc& m,
                                       const Gles2Texture* texture) {
  const glm::mat4 model_view = frame.camera.view * d.model;
  const glm::mat4 mvp = projection * model_view;
  glUniformMatrix4fv(p.model_view_projection, 1, GL_FALSE, glm::value_ptr(mvp));
  glUniform4fv(p.viewport, 1, glm::value_ptr(viewport));
  glUniform4fv(p.base_color, 1, glm::value_ptr(m.base_color));
  if (p.model_view >= 0) glUniformMatrix4fv(p.model_view, 1, GL_FALSE, glm::value_ptr(model_view));
  if (p.normal_to_view >= 0) {
    const glm::mat3 normal_to_view = glm::transpose(glm::inverse(glm::mat3(model_view)));
    glUniformMatrix3fv(p.normal_to_view, 1, GL_FALSE, glm::value_ptr(normal_to_view));
  }
  if (p.point_size >= 0) glUniform1f(p.point_size, float(k));
  // A perspective projection puts -z into w (its [2][3] is -1); an orthographic one 0.
  if (p.perspective >= 0) glUniform1f(p.perspective, frame.camera.projection[2][3] != 0.0f ? 1.0f : 0.0f);
  if (p.emissive >= 0) glUniform3fv(p.emissive, 1, glm::value_ptr(m.emissive));
  if (p.specular >= 0) {
    const glm::vec3 s = glm::clamp(m.specular, glm::vec3(0.0f), glm::vec3(1.0f));
    glUniform4f(p.specular, s.r, s.g, s.b, std::clamp(m.shininess, 1.0f, 2048.0f));
  }
  if (p.lights_frame != frame_id) {  // the lights are the frame's: once per program and frame
    p.lights_frame = frame_id;
    if (p.ambient >= 0) glUniform3fv(p.ambient, 1, glm::value_ptr(lights.ambient));
    if (p.directional >= 0) glUniform4fv(p.directional, 2 * lights.directional_count, &lights.directional[0].x);
    if (p.point >= 0) glUniform4fv(p.point, 2 * lights.point_count, &lights.point[0].x);
    if (p.spot >= 0) glUniform4fv(p.spot, 3 * lights.spot_count, &lights.spot[0].x);
  }
  if (p.alpha_cutoff >= 0) glUniform1f(p.alpha_cutoff, alpha_cutoff_8(m.alpha_cutoff));
  if (p.morph_weights >= 0) {
    const MorphWeights weights = morph_weights_of(d);
    glUniform4fv(p.morph_weights, GLsizei((p.features.morph_targets + 3) / 4), weights.data());
  }
  if (texture) {
    glUniform1i(p.texture_srgb, texture->data.desc.color_space == TextureColorSpace::srgb ? 1 : 0);
    if (p.texture_size >= 0) glUniform2f(p.texture_size, float(texture->gpu.width), float(texture->gpu.height));
    gl.bind_texture(texture->gpu.texture);
  }
}

// The vertex shader's deformation of a mesh drawn as it is (not flat): its
// palette, and its targets where they are attributes.
void Gles2Backend::State::add_deformation(ShaderFeatures& f, const Gles2Mesh& mesh) {
  f.skinned = mesh.data.joint_count > 0;
  f.joints = static_cast<std::uint16_t>(mesh.gpu.palette_size);
  const MorphData& morph = mesh.data.morph;
  if (morph.mode != MorphMode::gpu) return;
  f.morph_targets = static_cast<std::uint8_t>(morph.targets);
  f.morph_positions = morph.positions;
  f.morph_normals = morph.normals;
}

// Morphs into the mesh's morphed buffer, unless it holds these weights already.
void Gles2Backend::State::morph_on_cpu(Gles2Mesh& mesh, const DrawDesc& d) {
  ++info.cpu_morphed_draws;
  const MorphWeights weights = morph_weights_of(d);
  if (mesh.morphed_current && weights == mesh.morphed_weights) return;
  morph_vertices(mesh.data, mesh.gpu, weights, mesh.morphed.data());
  gl.bind_array_buffer(mesh.gpu.morphed);
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(mesh.morphed.size() * sizeof(float)), mesh.morphed.data());
  mesh.morphed_weights = weights;
  mesh.morphed_current = true;
}

// A deformed mesh drawn flat: every vertex deformed on the CPU, then the flat
// faces placed from the deformed positions (face normals) and normals (lines).
void Gles2Backend::State::deform_flat(Gles2Mesh& mesh, const DrawDesc& d) {
  ++info.cpu_deformed_flat_draws;
  const glm::mat4* joints = mesh.data.joint_count > 0 ? d.joint_matrices : nullptr;
  deform_vertices(mesh.data, morph_weights_of(d), joints, mesh.deformed.data());
  const float* normals = mesh.data.layout.normal >= 0 ? mesh.deformed.data() + 3 : nullptr;
  place_flat(mesh.data, mesh.deformed.data(), normals, 6, mesh.flat_vertices.data());
  gl.bind_array_buffer(mesh.flat.vertices);
  glBufferSubData(GL_ARRAY_BUFFER, 0, GLsizeiptr(mesh.flat_vertices.size() * sizeof(float)), mesh.flat_vertices.data());
}

// The palette's joints' matrices as the shader takes them: the top three rows
// of each (the bottom one is 0 0 0 1, backend.h).
void Gles2Backend::State::upload_palette(const ShaderProgram& p, const std::uint16_t* joints, std::uint32_t count,
                                         const glm::mat4* matrices) {
  for (std::uint32_t i = 0; i < count; ++i) {
    const glm::mat4& m = matrices[joints[i]];
    glm::vec4* rows = &joint_rows[3 * std::size_t(i)];
    for (int r = 0; r < 3; ++r) rows[r] = glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]);
  }
  glUniform4fv(p.joints, GLsizei(3 * count), &joint_rows[0].x);
  ++info.skinned_batches_drawn;
}

// Attribute arrays of the layout, from vertex `vertex_base` on; an attribute the
// mesh lacks reads a constant (white, no normal, texcoord 0), and the
// deformation's, unused, are off. morphed_floats > 0: the positions (and
// normals) come from the CPU's morphed buffer, that many floats a vertex.
void Gles2Backend::State::set_attributes(const VertexLayout& l, const GpuMesh& gpu, std::uint32_t morphed_floats,
                                         std::uint32_t vertex_base) {
  const auto array = [&](std::uint32_t index, std::int32_t offset, std::int32_t stride, GLint size,
                         const float* constant) {
    gl.enable_attribute_array(index, offset >= 0);
    if (offset >= 0) {
      const std::size_t bytes = (std::size_t(vertex_base) * std::size_t(stride) + std::size_t(offset)) * sizeof(float);
      glVertexAttribPointer(index, size, GL_FLOAT, GL_FALSE, GLsizei(stride * std::int32_t(sizeof(float))),
                            reinterpret_cast<const void*>(bytes));
    } else if (constant) {
      glVertexAttrib4fv(index, constant);
    }
  };
  static constexpr float white[4] = {1, 1, 1, 1}, zero[4] = {0, 0, 0, 1};
  const auto morphed_stride = std::int32_t(morphed_floats);
  if (morphed_floats > 0) {
    gl.bind_array_buffer(gpu.morphed);
    array(attribute_position, 0, morphed_stride, 3, zero);
    array(attribute_normal, morphed_floats == 6 ? 3 : -1, morphed_stride, 3, zero);
  }
  gl.bind_array_buffer(gpu.vertices);
  if (morphed_floats == 0) {
    array(attribute_position, l.position, l.stride, 3, zero);
    array(attribute_normal, l.normal, l.stride, 3, zero);
  }
  array(attribute_color, l.color, l.stride, 4, white);
  array(attribute_texcoord, l.texcoord, l.stride, 2, zero);
  array(attribute_light_position, l.light_position, l.stride, 3, zero);
  array(attribute_joints, l.joints, l.stride, 4, nullptr);
  array(attribute_weights, l.weights, l.stride, 4, nullptr);
  for (std::uint32_t slot = 0;
       slot < 2 * max_morph_targets && attribute_morph_first + slot < caps.limits.vertex_attributes; ++slot)
    array(attribute_morph_first + slot, std::int32_t(slot) < l.morph_slots ? l.morph + 3 * std::int32_t(slot) : -1,
          l.stride, 3, nullptr);
}

// Draws mesh indices [first, first + count): glDrawArrays for meshes without
// indices and flat variants, else each batch's share of the range, each batch
// with its palette where `joints` (the draw's joint matrices) are given.
void Gles2Backend::State::draw_batches(const Gles2Mesh& mesh, const GpuMesh& gpu, bool flat, std::uint32_t first,
                                       std::uint32_t count, const ShaderProgram& p, const glm::mat4* joints) {
  const GLenum mode = gl_mode(mesh.data.topology);
  const VertexLayout layout = flat ? flat_vertex_layout : mesh.data.layout;
  const std::uint32_t morphed = !flat && mesh.data.morph.mode == MorphMode::cpu ? morphed_floats(mesh.data) : 0u;
  if (gpu.batches.empty()) {
    set_attributes(layout, gpu, morphed, 0);
    if (joints) upload_palette(p, gpu.palette.data(), static_cast<std::uint32_t>(gpu.palette.size()), joints);
    glDrawArrays(mode, GLint(first), GLsizei(count));
    return;
  }
  gl.bind_element_buffer(gpu.indices);
  const std::uint32_t index_size = gpu.index_type == GL_UNSIGNED_INT ? 4 : 2;
  const std::uint32_t end = first + count;
  for (const IndexBatch& b : gpu.batches) {
    const std::uint32_t from = std::max(first, b.first), to = std::min(end, b.first + b.count);
    if (from >= to) continue;
    set_attributes(layout, gpu, morphed, b.vertex_base);
    if (joints) upload_palette(p, gpu.palette.data() + b.palette_first, b.palette_count, joints);
    const std::size_t offset = b.index_offset_bytes + std::size_t(from - b.first) * index_size;
    glDrawElements(mode, GLsizei(to - from), gpu.index_type, reinterpret_cast<const void*>(offset));
  }
}

void Gles2Backend::do_draw(const DrawDesc& d) {
  State& st = *state_;
  Gles2Mesh& mesh = *st.meshes.get(d.mesh.id);
  const MaterialDesc& material = *st.materials.get(d.material.id);
  const Gles2Texture* texture = material.base_color_texture ? st.textures.get(material.base_color_texture.id) : nullptr;
  st.frame_failure.keep(st.draw(mesh, material, texture, d));
}

Status Gles2Backend::State::draw(Gles2Mesh& mesh, const MaterialDesc& material, const Gles2Texture* texture,
                                 const DrawDesc& d) {
  const std::uint32_t count = resolved_index_count(d, mesh.facts.index_count);
  ++stats.draws;
  if (mesh.data.topology == PrimitiveTopology::triangles) stats.triangles_submitted += count / 3;
  if (count == 0) return {};

  bool use_flat = false;
  ShaderFeatures features = features_of(mesh, material, use_flat);
  // Flat faces of a deformed mesh come deformed from the CPU (deform_flat).
  const bool deform_on_cpu = use_flat && mesh.deformed_mesh();
  if (!use_flat) add_deformation(features, mesh);
  if (!mesh.gpu.vertices || (texture && !texture->gpu.texture))
    return make_error(ErrorCode::device_unavailable,
                      "gles2: the context was lost with " +
                          (mesh.gpu.vertices ? "texture '" + texture->data.label : "mesh '" + mesh.data.label) +
                          "', which has no copy to upload again (Gles2BackendDesc::keep_copies)");
  if (use_flat && !mesh.flat_ready) {
    if (Status s = upload_flat(mesh); !s) return s;
    gl.reset();
    update_memory();
  }
  if (deform_on_cpu) deform_flat(mesh, d);
  else if (mesh.data.morph.mode == MorphMode::cpu) morph_on_cpu(mesh, d);
  else if (features.morph_targets > 0) ++info.gpu_morphed_draws;
  const std::uint32_t built = shaders.built();
  Result<ShaderProgram*> program = shaders.get(features);
  if (!program) return program.error();
  if (shaders.built() != built) {
    gl.reset();  // linking left the new program current
    info.programs_built = shaders.built();
  }
  gl.use_program((*program)->program);
  // The screen's default framebuffer is not mirrored as the offscreen one is
  // (screen_turn.h): its windings are the other way round.
  gl.set_pipeline(pipeline_of(material, d.mirrored != (path == FramePath::screen_direct)));
  set_uniforms(**program, d, material, texture);
  const glm::mat4* joints = features.skinned ? d.joint_matrices : nullptr;
  draw_batches(mesh, use_flat ? mesh.flat : mesh.gpu, use_flat, d.first_index, count, **program, joints);
  return {};
}

}  // namespace facet::gles2

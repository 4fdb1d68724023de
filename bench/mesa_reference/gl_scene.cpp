#include "bench/mesa_reference/gl_scene.h"

#include <GLES2/gl2ext.h>
#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <glm/matrix.hpp>
#include <string>

#include "runtime/scene/scene_query.h"

namespace facet::mesa_reference {
namespace {

// backends/soft/vertex_stage.h's limits: the nearest falloff distance is in the
// shader; a spot's cone is at least this wide in cosine (glTF's guard).
constexpr float min_cone_width = 0.001f;

GLint gl_wrap(TextureWrapMode mode) {
  switch (mode) {
    case TextureWrapMode::clamp_to_edge: return GL_CLAMP_TO_EDGE;
    case TextureWrapMode::mirrored_repeat: return GL_MIRRORED_REPEAT;
    case TextureWrapMode::repeat: break;
  }
  return GL_REPEAT;
}

GLint gl_min_filter(const SceneSampler& s) {
  const bool linear = s.min_filter == TextureFilter::linear;
  switch (s.mipmap_filter) {
    case MipmapFilter::nearest: return linear ? GL_LINEAR_MIPMAP_NEAREST : GL_NEAREST_MIPMAP_NEAREST;
    case MipmapFilter::linear: return linear ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST_MIPMAP_LINEAR;
    case MipmapFilter::none: break;
  }
  return linear ? GL_LINEAR : GL_NEAREST;
}

struct GlPixels {
  GLenum format = GL_RGBA, type = GL_UNSIGNED_BYTE;
  GLint alignment = 4;
};

GlPixels gl_pixels(TextureFormat format) {
  switch (format) {
    case TextureFormat::rgb565: return {GL_RGB, GL_UNSIGNED_SHORT_5_6_5, 2};
    case TextureFormat::l8: return {GL_LUMINANCE, GL_UNSIGNED_BYTE, 1};
    case TextureFormat::la88: return {GL_LUMINANCE_ALPHA, GL_UNSIGNED_BYTE, 2};
    case TextureFormat::rgba8: break;
  }
  return {};
}

glm::vec3 unit_or_zero(const glm::vec3& v) {
  const float length2 = glm::dot(v, v);
  return length2 > 0.0f ? v / std::sqrt(length2) : glm::vec3(0.0f);
}

// The frame's lights in view space, in the shader's uniforms' form, as
// backends/soft/vertex_stage.cpp (prepare_lights, local_light) prepares them.
struct ShaderLights {
  glm::vec3 ambient = glm::vec3(0.0f);
  GLint directional = 0, local = 0;
  glm::vec3 direction[shader_max_lights], color[shader_max_lights];  // towards the light
  glm::vec3 position[shader_max_lights], local_color[shader_max_lights], toward[shader_max_lights];
  glm::vec2 cone[shader_max_lights];
  float range[shader_max_lights] = {};
};

ShaderLights shader_lights(const FrameDesc& frame) {
  ShaderLights out;
  const glm::mat3 view3(frame.camera.view);
  for (std::uint32_t i = 0; i < frame.lights.count && i < max_lights; ++i) {
    const LightDesc& l = frame.lights.lights[i];
    if (l.type == LightType::ambient) {
      out.ambient += l.color;
    } else if (l.type == LightType::directional) {
      out.direction[out.directional] = unit_or_zero(view3 * -l.direction);
      out.color[out.directional++] = l.color;
    } else {
      const GLint k = out.local++;
      out.position[k] = glm::vec3(frame.camera.view * glm::vec4(l.position, 1.0f));
      out.local_color[k] = l.color;
      out.range[k] = l.range > 0.0f ? l.range : 0.0f;  // NaN or negative: infinite
      out.toward[k] = l.type == LightType::spot ? unit_or_zero(view3 * -l.direction) : glm::vec3(0.0f);
      const float width = l.inner_cone_cos - l.outer_cone_cos;
      out.cone[k] = glm::vec2(l.outer_cone_cos, 1.0f / (width > min_cone_width ? width : min_cone_width));
    }
  }
  return out;
}

// GL takes one buffer for all attributes: each present attribute is a block.
GLintptr append(std::vector<float>& buffer, const std::vector<float>& attribute) {
  if (attribute.empty()) return -1;
  const GLintptr offset = static_cast<GLintptr>(buffer.size() * sizeof(float));
  buffer.insert(buffer.end(), attribute.begin(), attribute.end());
  return offset;
}

void bind_attribute(Attribute location, GLint size, GLintptr offset, const float* absent) {
  if (offset < 0) {
    glDisableVertexAttribArray(location);
    glVertexAttrib4fv(location, absent);
    return;
  }
  glEnableVertexAttribArray(location);
  glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, 0, reinterpret_cast<const void*>(offset));
}

}  // namespace

Result<std::unique_ptr<GlScene>> GlScene::upload(const Scene& scene, std::uint32_t scene_index,
                                                 const GlSceneOptions& options) {
  std::unique_ptr<GlScene> gl(new GlScene(scene));
  gl->linear_ = options.linear;
  Result<ShaderProgram> program = build_shader_program();
  if (!program) return program.error();
  gl->program_ = *program;
  if (Status s = gl->upload_textures(); !s) return s.error();
  if (Status s = gl->upload_primitives(options.uint_indices); !s) return s.error();
  gl->collect_items(scene_index);
  return gl;
}

GlScene::~GlScene() {
  for (const Primitive& p : primitives_) {
    glDeleteBuffers(1, &p.vertices);
    if (p.indices) glDeleteBuffers(1, &p.indices);
  }
  if (!textures_.empty()) glDeleteTextures(static_cast<GLsizei>(textures_.size()), textures_.data());
  if (program_.program) glDeleteProgram(program_.program);
}

Status GlScene::upload_textures() {
  for (const SceneTexture& texture : scene_.textures) {
    const SceneImage& image = scene_.images[texture.image];
    const SceneSampler sampler = texture.sampler == scene_no_index ? SceneSampler{} : scene_.samplers[texture.sampler];
    const GlPixels pixels = gl_pixels(image.format);
    GLuint name = 0;
    glGenTextures(1, &name);
    textures_.push_back(name);
    glBindTexture(GL_TEXTURE_2D, name);
    glPixelStorei(GL_UNPACK_ALIGNMENT, pixels.alignment);
    // Row 0 is texcoord v = 0 in both glTF and GL: the rows go up as stored.
    glTexImage2D(GL_TEXTURE_2D, 0, static_cast<GLint>(pixels.format), static_cast<GLsizei>(image.width),
                 static_cast<GLsizei>(image.height), 0, pixels.format, pixels.type, image.pixels.data());
    if (sampler.mipmap_filter != MipmapFilter::none) glGenerateMipmap(GL_TEXTURE_2D);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, gl_min_filter(sampler));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                    sampler.mag_filter == TextureFilter::linear ? GL_LINEAR : GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, gl_wrap(sampler.wrap_s));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, gl_wrap(sampler.wrap_t));
    if (glGetError() != GL_NO_ERROR)
      return make_error(ErrorCode::unsupported, "glTexImage2D: the driver refuses image '" + image.name + "' (" +
                                                    std::to_string(image.width) + "x" +
                                                    std::to_string(image.height) + ")");
  }
  return {};
}

Status GlScene::upload_primitives(bool uint_indices) {
  std::vector<float> block;
  for (const SceneMesh& mesh : scene_.meshes) {
    first_primitive_.push_back(static_cast<std::uint32_t>(primitives_.size()));
    for (const ScenePrimitive& scene_primitive : mesh.primitives) {
      const MeshData& data = scene_primitive.data;
      if (!data.indices32.empty() && !uint_indices)
        return make_error(ErrorCode::unsupported, "mesh '" + mesh.name +
                                                      "' has 32-bit indices and the context lacks "
                                                      "GL_OES_element_index_uint");
      Primitive p;
      block.clear();
      append(block, data.positions);
      p.normals = append(block, data.normals);
      p.colors = append(block, data.colors);
      p.texcoords = append(block, data.texcoords);
      glGenBuffers(1, &p.vertices);
      glBindBuffer(GL_ARRAY_BUFFER, p.vertices);
      glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(block.size() * sizeof(float)), block.data(),
                   GL_STATIC_DRAW);
      p.mode = data.topology == PrimitiveTopology::lines    ? GL_LINES
               : data.topology == PrimitiveTopology::points ? GL_POINTS
                                                            : GL_TRIANGLES;
      p.count = static_cast<GLsizei>(data.element_count());
      const bool wide = !data.indices32.empty();
      if (wide || !data.indices16.empty()) {
        glGenBuffers(1, &p.indices);
        glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, p.indices);
        const GLsizeiptr bytes = wide ? GLsizeiptr(data.indices32.size() * 4) : GLsizeiptr(data.indices16.size() * 2);
        glBufferData(GL_ELEMENT_ARRAY_BUFFER, bytes,
                     wide ? static_cast<const void*>(data.indices32.data()) : data.indices16.data(), GL_STATIC_DRAW);
        p.index_type = wide ? GL_UNSIGNED_INT : GL_UNSIGNED_SHORT;
      }
      primitives_.push_back(p);
    }
  }
  return {};
}

void GlScene::collect_items(std::uint32_t scene_index) {
  for (const std::uint32_t n : scene_node_order(scene_, scene_index)) {
    const SceneNode& node = scene_.nodes[n];
    if (node.mesh == scene_no_index) continue;
    const std::vector<ScenePrimitive>& primitives = scene_.meshes[node.mesh].primitives;
    for (std::uint32_t p = 0; p < primitives.size(); ++p) {
      const std::uint32_t material = primitives[p].material;
      const bool blend = material != scene_no_index && scene_.materials[material].alpha_mode == AlphaMode::blend;
      items_.push_back({n, first_primitive_[node.mesh] + p, material, blend, primitives[p].bounds.center()});
    }
  }
  blend_queue_.reserve(items_.size());
}

void GlScene::set_frame_uniforms(const FrameDesc& frame) const {
  const ShaderProgram& p = program_;
  const ShaderLights l = shader_lights(frame);
  glUniform1i(p.linear, linear_ ? 1 : 0);
  glUniform3fv(p.ambient, 1, glm::value_ptr(l.ambient));
  glUniform1i(p.directional_count, l.directional);
  if (l.directional > 0) {
    glUniform3fv(p.directional_direction, l.directional, glm::value_ptr(l.direction[0]));
    glUniform3fv(p.directional_color, l.directional, glm::value_ptr(l.color[0]));
  }
  glUniform1i(p.local_count, l.local);
  if (l.local > 0) {
    glUniform3fv(p.local_position, l.local, glm::value_ptr(l.position[0]));
    glUniform3fv(p.local_color, l.local, glm::value_ptr(l.local_color[0]));
    glUniform1fv(p.local_range, l.local, l.range);
    glUniform3fv(p.local_toward, l.local, glm::value_ptr(l.toward[0]));
    glUniform2fv(p.local_cone, l.local, glm::value_ptr(l.cone[0]));
  }
}

void GlScene::bind_material(const SceneMaterial& m, bool has_normals) const {
  const ShaderProgram& p = program_;
  glUniform4fv(p.base_color, 1, glm::value_ptr(m.base_color));
  glUniform3fv(p.emissive, 1, glm::value_ptr(m.emissive));
  glUniform1i(p.lit, !m.unlit && has_normals ? 1 : 0);
  glUniform1f(p.alpha_cutoff, m.alpha_mode == AlphaMode::mask ? m.alpha_cutoff : 0.0f);
  const bool textured = m.base_color_texture != scene_no_index;
  glUniform1i(p.textured, textured ? 1 : 0);
  if (textured) glBindTexture(GL_TEXTURE_2D, textures_[m.base_color_texture]);
  if (m.double_sided) {
    glDisable(GL_CULL_FACE);
  } else {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
  }
  const bool blend = m.alpha_mode == AlphaMode::blend;
  glDepthMask(blend ? GL_FALSE : GL_TRUE);
  if (blend) {
    // Straight alpha "over" on stored values, the target's alpha a + dst_a (1 - a).
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
  } else {
    glDisable(GL_BLEND);
  }
}

void GlScene::draw_item(const Item& item, const CameraDesc& camera) const {
  const ShaderProgram& p = program_;
  const Primitive& primitive = primitives_[item.primitive];
  const glm::mat4& model = scene_.nodes[item.node].world;
  const glm::mat4 model_view = camera.view * model;
  const glm::mat4 model_view_projection = camera.projection * model_view;
  const glm::mat3 normal_to_view = glm::transpose(glm::inverse(glm::mat3(model_view)));
  glUniformMatrix4fv(p.model_view_projection, 1, GL_FALSE, glm::value_ptr(model_view_projection));
  glUniformMatrix4fv(p.model_view, 1, GL_FALSE, glm::value_ptr(model_view));
  glUniformMatrix3fv(p.normal_to_view, 1, GL_FALSE, glm::value_ptr(normal_to_view));
  bind_material(item.material == scene_no_index ? SceneMaterial{} : scene_.materials[item.material],
                primitive.normals >= 0);
  // A mirroring node turns its front faces clockwise (glTF 2.0, "Transformations").
  glFrontFace(glm::determinant(glm::mat3(model)) < 0.0f ? GL_CW : GL_CCW);

  static constexpr float zero[4] = {0, 0, 0, 0}, white[4] = {1, 1, 1, 1};
  glBindBuffer(GL_ARRAY_BUFFER, primitive.vertices);
  bind_attribute(attribute_position, 3, 0, zero);
  bind_attribute(attribute_normal, 3, primitive.normals, zero);
  bind_attribute(attribute_color, 4, primitive.colors, white);
  bind_attribute(attribute_texcoord, 2, primitive.texcoords, zero);
  if (primitive.index_type == 0) {
    glDrawArrays(primitive.mode, 0, primitive.count);
    return;
  }
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, primitive.indices);
  glDrawElements(primitive.mode, primitive.count, primitive.index_type, nullptr);
}

void GlScene::draw(const FrameDesc& frame) const {
  const Rgba8 c = frame.clear.color_value;
  glClearColor(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f);
  glClearDepthf(1.0f);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glUseProgram(program_.program);
  set_frame_uniforms(frame);
  blend_queue_.clear();
  for (std::uint32_t i = 0; i < items_.size(); ++i) {
    const Item& item = items_[i];
    if (!item.blend) {
      draw_item(item, frame.camera);
      continue;
    }
    const glm::vec4 centre = frame.camera.view * scene_.nodes[item.node].world * glm::vec4(item.centre, 1.0f);
    const float depth = -centre.z;
    blend_queue_.emplace_back(depth == depth ? -depth : 0.0f, i);  // farthest first; ties in scene order
  }
  std::sort(blend_queue_.begin(), blend_queue_.end());
  for (const auto& [key, i] : blend_queue_) draw_item(items_[i], frame.camera);
}

}  // namespace facet::mesa_reference

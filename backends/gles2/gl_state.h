// The GL state the backend sets, cached so that a call that would not change
// it is skipped (and counted). Everything is unknown after reset(): a new or
// recreated context, or GL calls made outside this cache.
#pragma once

#include <GLES2/gl2.h>

#include <cstdint>

namespace facet::gles2 {

// The fixed-function state of one draw.
struct PipelineState {
  bool blend = false;
  GLenum blend_src_rgb = GL_ONE, blend_dst_rgb = GL_ZERO, blend_src_alpha = GL_ONE, blend_dst_alpha = GL_ZERO;
  bool depth_test = false;
  GLenum depth_func = GL_LESS;
  bool depth_write = true;
  bool cull = false;
  GLenum cull_face = GL_BACK;
  GLenum front_face = GL_CCW;
  friend bool operator==(const PipelineState&, const PipelineState&) = default;
};

class GlState {
 public:
  void reset();
  void use_program(GLuint program);
  void bind_array_buffer(GLuint buffer);
  void bind_element_buffer(GLuint buffer);
  void bind_texture(GLuint texture);  // unit 0
  void set_pipeline(const PipelineState& state);
  // Attribute arrays on (their pointers are set per draw) or off (a constant value).
  void enable_attribute_array(std::uint32_t index, bool enabled);

  std::uint64_t made() const { return made_; }
  std::uint64_t skipped() const { return skipped_; }

 private:
  // Whether `cached` already is `value` (known); if not, it becomes it.
  template <class T>
  bool same(bool& known, T& cached, const T& value);
  void set_capability(GLenum capability, bool enabled);

  bool known_program_ = false, known_array_ = false, known_element_ = false, known_texture_ = false;
  bool known_pipeline_ = false;
  GLuint program_ = 0, array_buffer_ = 0, element_buffer_ = 0, texture_ = 0;
  PipelineState pipeline_;
  std::uint32_t known_attributes_ = 0, enabled_attributes_ = 0;  // bit per attribute
  std::uint64_t made_ = 0, skipped_ = 0;
};

}  // namespace facet::gles2

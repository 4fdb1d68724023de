#include "backends/gles2/gl_state.h"

namespace facet::gles2 {

void GlState::reset() {
  const std::uint64_t made = made_, skipped = skipped_;
  *this = GlState();
  made_ = made;
  skipped_ = skipped;
}

template <class T>
bool GlState::same(bool& known, T& cached, const T& value) {
  if (known && cached == value) {
    ++skipped_;
    return true;
  }
  known = true;
  cached = value;
  ++made_;
  return false;
}

void GlState::use_program(GLuint program) {
  if (!same(known_program_, program_, program)) glUseProgram(program);
}

void GlState::bind_array_buffer(GLuint buffer) {
  if (!same(known_array_, array_buffer_, buffer)) glBindBuffer(GL_ARRAY_BUFFER, buffer);
}

void GlState::bind_element_buffer(GLuint buffer) {
  if (!same(known_element_, element_buffer_, buffer)) glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffer);
}

void GlState::bind_texture(GLuint texture) {
  if (!same(known_texture_, texture_, texture)) glBindTexture(GL_TEXTURE_2D, texture);
}

void GlState::set_capability(GLenum capability, bool enabled) {
  if (enabled) glEnable(capability);
  else glDisable(capability);
}

// One comparison for the whole record: draws of one material repeat all of it.
void GlState::set_pipeline(const PipelineState& s) {
  const PipelineState before = pipeline_;
  const bool was_known = known_pipeline_;
  if (same(known_pipeline_, pipeline_, s)) return;
  const auto changed = [&](auto member) { return !was_known || before.*member != s.*member; };
  if (changed(&PipelineState::blend)) set_capability(GL_BLEND, s.blend);
  if (s.blend && (changed(&PipelineState::blend_src_rgb) || changed(&PipelineState::blend_dst_rgb) ||
                  changed(&PipelineState::blend_src_alpha) || changed(&PipelineState::blend_dst_alpha) ||
                  changed(&PipelineState::blend)))
    glBlendFuncSeparate(s.blend_src_rgb, s.blend_dst_rgb, s.blend_src_alpha, s.blend_dst_alpha);
  if (changed(&PipelineState::depth_test)) set_capability(GL_DEPTH_TEST, s.depth_test);
  if (changed(&PipelineState::depth_func)) glDepthFunc(s.depth_func);
  if (changed(&PipelineState::depth_write)) glDepthMask(s.depth_write ? GL_TRUE : GL_FALSE);
  if (changed(&PipelineState::cull)) set_capability(GL_CULL_FACE, s.cull);
  if (changed(&PipelineState::cull_face)) glCullFace(s.cull_face);
  if (changed(&PipelineState::front_face)) glFrontFace(s.front_face);
}

void GlState::enable_attribute_array(std::uint32_t index, bool enabled) {
  const std::uint32_t bit = 1u << index;
  const bool known = (known_attributes_ & bit) != 0;
  if (known && ((enabled_attributes_ & bit) != 0) == enabled) {
    ++skipped_;
    return;
  }
  known_attributes_ |= bit;
  enabled_attributes_ = enabled ? (enabled_attributes_ | bit) : (enabled_attributes_ & ~bit);
  ++made_;
  if (enabled) glEnableVertexAttribArray(index);
  else glDisableVertexAttribArray(index);
}

}  // namespace facet::gles2

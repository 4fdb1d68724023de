// Shader programs built per feature set (shader_source.h) on first use and kept
// for the context's life. A compile or link failure comes back with the
// driver's log and the feature set, so a report names what to fix.
#pragma once

#include <GLES2/gl2.h>

#include <cstdint>
#include <deque>
#include <string>

#include "backends/gles2/shader_source.h"
#include "runtime/core/error.h"

namespace facet::gles2 {

struct ShaderProgram {
  ShaderFeatures features;
  GLuint program = 0;
  GLint model_view_projection = -1, viewport = -1, model_view = -1, normal_to_view = -1;
  GLint base_color = -1, point_size = -1, perspective = -1;
  GLint ambient = -1, emissive = -1, specular = -1;
  GLint directional = -1, point = -1, spot = -1;
  GLint texture = -1, texture_srgb = -1, texture_size = -1, alpha_cutoff = -1;
  GLint joints = -1, morph_weights = -1;
  std::uint64_t lights_frame = 0;  // the frame whose lights the program holds
};

// Compiles and links the two sources into a program with the fixed attribute
// locations. unsupported, with the stage, `what` and the driver's log, where
// either does not compile or they do not link.
Result<ShaderProgram> build_program(const std::string& vertex_source, const std::string& fragment_source,
                                    const std::string& what);

class ShaderCache {
 public:
  // The program of `features`, built now if it is new (which leaves it the
  // current program).
  Result<ShaderProgram*> get(const ShaderFeatures& features);
  std::uint32_t built() const { return built_; }
  // Deletes every program (the context is current), or forgets them (lost: the
  // names died with it).
  void clear(bool context_alive);

 private:
  std::deque<ShaderProgram> programs_;  // a deque: pointers stay valid as it grows
  std::uint32_t built_ = 0;
};

}  // namespace facet::gles2

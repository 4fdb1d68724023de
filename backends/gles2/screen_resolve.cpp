#include "backends/gles2/screen_resolve.h"

#include <glm/mat4x4.hpp>
#include <string>

#include "backends/gles2/screen_turn.h"
#include "backends/gles2/shader_cache.h"

namespace facet::gles2 {
namespace {

// Corners of the unit square, as a strip: scaled to the region per frame.
constexpr GLfloat unit_quad[8] = {0, 0, 1, 0, 0, 1, 1, 1};

constexpr const char* vertex_source = R"(
attribute vec2 a_position;  // a corner of the unit square
uniform vec4 u_region;      // the logical pixels written: x, y, width, height (y down)
uniform vec2 u_image_size;  // the logical image
uniform mat2 u_turn;        // logical NDC to the screen's (screen_turn.cpp)
varying vec2 v_logical;     // logical pixel coordinates, y down
void main() {
  v_logical = u_region.xy + a_position * u_region.zw;
  vec2 ndc = vec2(2.0 * v_logical.x / u_image_size.x - 1.0, 1.0 - 2.0 * v_logical.y / u_image_size.y);
  gl_Position = vec4(u_turn * ndc, 0.0, 1.0);
}
)";

// Bytes throughout, as floats holding whole numbers, none over 2048, so that
// every step is exact even in mediump's 11 bits (GLSL ES 1.00 4.5.2): the mean
// of K x K samples as floor((sum + S / 2) / S), S = K K, taken row by row, the
// quotient and the remainder of each row's sum (at most 4 x 255) apart.
constexpr const char* fragment_source = R"(
uniform sampler2D u_image;  // the offscreen colour: K x K samples a pixel, row 0 the top
uniform vec2 u_texel;       // 1 / its size in samples
uniform vec4 u_background;  // the bytes left undithered, or -1
varying vec2 v_logical;

// The 4x4 Bayer matrix of pixel_codec.h from the coordinates' two low bits:
// 8 (x0 ^ y0) + 4 y0 + 2 (x1 ^ y1) + y1.
float bayer4(vec2 p) {
  vec2 b0 = mod(p, 2.0), b1 = mod(floor(p / 2.0), 2.0);
  return 8.0 * abs(b0.x - b0.y) + 4.0 * b0.y + 2.0 * abs(b1.x - b1.y) + b1.y;
}

void main() {
  const float samples = float(K * K);
  vec2 pixel = floor(v_logical);
  vec4 quotient = vec4(0.0), remainder = vec4(0.0);
  for (int sy = 0; sy < K; ++sy) {
    vec4 row = vec4(0.0);
    for (int sx = 0; sx < K; ++sx) {
      vec2 sample_at = (pixel * float(K) + vec2(float(sx), float(sy)) + 0.5) * u_texel;
      row += floor(texture2D(u_image, sample_at) * 255.0 + 0.5);
    }
    vec4 q = floor(row / samples);
    quotient += q;
    remainder += row - q * samples;
  }
  vec4 c = quotient + floor((remainder + floor(samples / 2.0)) / samples);
#ifdef FORMAT565
#ifdef DITHER565
  if (any(notEqual(c, u_background))) {
    float t = bayer4(pixel);
    c.rgb = min(c.rgb + floor(vec3(t / 2.0, t / 4.0, t / 2.0)), 255.0);
  }
#endif
  vec3 levels = floor(c.rgb / vec3(8.0, 4.0, 8.0));
#ifdef SCREEN565
  gl_FragColor = vec4(levels / vec3(31.0, 63.0, 31.0), 1.0);
#else
  // The 565 value decoded as pixel_codec.h decodes it: the high bits repeated.
  vec3 bytes = levels * vec3(8.0, 4.0, 8.0) + floor(levels / vec3(4.0, 16.0, 4.0));
  gl_FragColor = vec4(bytes / 255.0, 1.0);
#endif
#else
  gl_FragColor = c / 255.0;
#endif
}
)";

int k_index(std::int32_t k) { return k == 4 ? 2 : k == 2 ? 1 : 0; }

std::string defines(const ScreenResolveDesc& d) {
  std::string text = d.highp ? "precision highp float;\n" : "precision mediump float;\n";
  text += "#define K " + std::to_string(d.k) + "\n";
  if (d.format565) text += "#define FORMAT565 1\n";
  if (d.format565 && d.dither565) text += "#define DITHER565 1\n";
  if (d.screen565) text += "#define SCREEN565 1\n";
  return text;
}

// The screen's turn for a shader that does not negate y (clip_turn's matrix
// with its y row negated back), as GL's column-major mat2.
void turn_matrix(Rotation rotation, GLfloat out[4]) {
  const glm::mat4 m = clip_turn(true, rotation);
  out[0] = m[0][0];
  out[1] = -m[0][1];
  out[2] = m[1][0];
  out[3] = -m[1][1];
}

}  // namespace

Result<ScreenResolve::Program*> ScreenResolve::program_for(const ScreenResolveDesc& d) {
  const int format = d.format565 ? (d.dither565 ? 2 : 1) : 0;
  Program& p = programs_[std::size_t(k_index(d.k) * 3 + format)];
  if (p.program) return &p;
  const std::string head = defines(d);
  Result<ShaderProgram> built = build_program("precision highp float;\n" + std::string(vertex_source),
                                              head + fragment_source, "screen resolve K=" + std::to_string(d.k));
  if (!built) return built.error();
  p.program = built->program;
  p.image = glGetUniformLocation(p.program, "u_image");
  p.texel = glGetUniformLocation(p.program, "u_texel");
  p.region = glGetUniformLocation(p.program, "u_region");
  p.image_size = glGetUniformLocation(p.program, "u_image_size");
  p.turn = glGetUniformLocation(p.program, "u_turn");
  p.background = glGetUniformLocation(p.program, "u_background");
  ++built_;
  return &p;
}

Status ScreenResolve::draw(const ScreenResolveDesc& d, GlState& gl) {
  if (d.region.empty()) return {};
  Result<Program*> found = program_for(d);
  if (!found) return found.error();
  const Program& p = **found;
  if (!quad_) {
    glGenBuffers(1, &quad_);
    glBindBuffer(GL_ARRAY_BUFFER, quad_);
    glBufferData(GL_ARRAY_BUFFER, sizeof unit_quad, unit_quad, GL_STATIC_DRAW);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  const Rect whole{0, 0, d.width, d.height};
  const Rect viewport = window_rect(d.rotation, d.width, d.height, whole);
  const Rect scissor = window_rect(d.rotation, d.width, d.height, d.region);
  glViewport(viewport.x, viewport.y, viewport.width, viewport.height);
  glEnable(GL_SCISSOR_TEST);
  glScissor(scissor.x, scissor.y, scissor.width, scissor.height);
  gl.set_pipeline(PipelineState{});
  gl.use_program(p.program);
  gl.bind_texture(d.image);
  glUniform1i(p.image, 0);
  glUniform2f(p.texel, 1.0f / float(d.image_width), 1.0f / float(d.image_height));
  glUniform4f(p.region, float(d.region.x), float(d.region.y), float(d.region.width), float(d.region.height));
  glUniform2f(p.image_size, float(d.width), float(d.height));
  GLfloat turn[4];
  turn_matrix(d.rotation, turn);
  glUniformMatrix2fv(p.turn, 1, GL_FALSE, turn);
  const Rgba8 b = d.background ? *d.background : Rgba8{};
  if (d.background) glUniform4f(p.background, float(b.r), float(b.g), float(b.b), float(b.a));
  else glUniform4f(p.background, -1.0f, -1.0f, -1.0f, -1.0f);
  gl.bind_array_buffer(quad_);
  gl.enable_attribute_array(0, true);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  gl.reset();  // the next frame binds its own
  return {};
}

void ScreenResolve::release(bool context_alive) {
  for (Program& p : programs_) {
    if (context_alive && p.program) glDeleteProgram(p.program);
    p = Program{};
  }
  if (context_alive && quad_) glDeleteBuffers(1, &quad_);
  quad_ = 0;
}

}  // namespace facet::gles2

#include "backends/gles2/shader_source.h"

#include <algorithm>

#include "runtime/backend/backend.h"

namespace facet::gles2 {
namespace {

// Light uniforms are vec4 arrays, per light: directional (to the light, 0),
// (colour, 0); point (view position, range), (colour, 0); spot as point, then
// (to the light along the axis, outer cosine), with the cone scale
// 1 / max(inner - outer, 0.001) in the colour's w. Range 0 is no window.
constexpr const char* lighting_source = R"(
#if DIRECTIONAL_LIGHTS > 0
uniform vec4 u_directional[2 * DIRECTIONAL_LIGHTS];
#endif
#if POINT_LIGHTS > 0
uniform vec4 u_point[2 * POINT_LIGHTS];
#endif
#if SPOT_LIGHTS > 0
uniform vec4 u_spot[3 * SPOT_LIGHTS];
#endif
uniform vec3 u_ambient;
uniform vec3 u_emissive;
#ifdef SPECULAR
uniform vec4 u_specular;  // rgb, shininess
#endif

struct Received {
  vec3 diffuse;
  vec3 specular;
};

float highlight(vec3 n, vec3 l, vec3 v) {
#ifdef SPECULAR
  return pow(max(dot(n, normalize(l + v)), 0.0), u_specular.w);
#else
  return 0.0;
#endif
}

// A point or spot light at distance d (at least 1/16) in direction l, times
// factor: the range window, then the cone, then colour / d / d (MATERIALS.md).
vec3 reaching(vec4 position_range, vec4 color_scale, vec4 toward_outer, bool spot, float d, vec3 l, float factor) {
  if (position_range.w > 0.0) {
    float r = d / position_range.w;
    if (r >= 1.0) return vec3(0.0);
    factor *= 1.0 - r * r * r * r;
  }
  if (spot) {
    float cone = clamp((dot(toward_outer.xyz, l) - toward_outer.w) * color_scale.w, 0.0, 1.0);
    factor *= cone * cone;
  }
  return color_scale.rgb / d / d * factor;
}

void add_local(inout Received r, vec4 position_range, vec4 color_scale, vec4 toward_outer, bool spot, vec3 p, vec3 n,
               vec3 v) {
  vec3 to_light = position_range.xyz - p;
  float distance = length(to_light);
  if (!(distance > 0.0)) return;
  vec3 l = to_light / distance;
  float d = max(distance, 0.0625);
  float lambert = dot(n, l);
  r.diffuse += reaching(position_range, color_scale, toward_outer, spot, d, l, max(lambert, 0.0));
#ifdef SPECULAR
  if (lambert > 0.0) r.specular += reaching(position_range, color_scale, toward_outer, spot, d, l, highlight(n, l, v));
#endif
}

// The lit colour of surface colour c at view position p, unit normal n:
// c x clamp(diffuse) + specular x highlights + emissive, clamped.
vec4 lit(vec4 c, vec3 p, vec3 n) {
  Received r;
  r.diffuse = u_ambient;
  r.specular = vec3(0.0);
  vec3 v = normalize(-p);
#if DIRECTIONAL_LIGHTS > 0
  for (int i = 0; i < DIRECTIONAL_LIGHTS; ++i) {
    vec3 l = u_directional[2 * i].xyz;
    float lambert = dot(n, l);
    r.diffuse += u_directional[2 * i + 1].rgb * max(lambert, 0.0);
#ifdef SPECULAR
    if (lambert > 0.0) r.specular += u_directional[2 * i + 1].rgb * highlight(n, l, v);
#endif
  }
#endif
#if POINT_LIGHTS > 0
  for (int i = 0; i < POINT_LIGHTS; ++i)
    add_local(r, u_point[2 * i], u_point[2 * i + 1], vec4(0.0), false, p, n, v);
#endif
#if SPOT_LIGHTS > 0
  for (int i = 0; i < SPOT_LIGHTS; ++i)
    add_local(r, u_spot[3 * i], u_spot[3 * i + 1], u_spot[3 * i + 2], true, p, n, v);
#endif
  vec3 rgb = c.rgb * clamp(r.diffuse, 0.0, 1.0) + u_emissive;
#ifdef SPECULAR
  rgb += u_specular.rgb * r.specular;
#endif
  return vec4(clamp(rgb, 0.0, 1.0), c.a);
}
)";

// What the vertex stage hands the fragment stage: one declaration for both, so
// the two can never disagree.
constexpr const char* varyings_source = R"(
varying vec4 v_color;
varying vec2 v_texcoord;
#ifdef SLANT_LOD
varying float v_lod_bias;
#endif
#ifdef LIT_PER_PIXEL
varying vec3 v_position;
varying vec3 v_normal;
#endif
#if defined(TWO_SIDED) && defined(LIT_PER_VERTEX)
varying vec4 v_back_color;
#endif
)";

// Linear-blend skinning (backend.h): the joints' matrices blended by the
// weights first, sum_i w_i J[j_i], then applied once, which is the same sum.
// A weight-0 influence's index was made 0 at creation (gles2_mesh.cpp), so it
// adds 0 x a palette entry.
constexpr const char* skinning_source = R"(
#ifdef SKINNED
attribute vec4 a_joints;  // palette indices, integers held as floats
attribute vec4 a_weights;
uniform vec4 u_joints[3 * JOINTS];  // per joint, the top three rows of its affine matrix

struct Skin {
  vec4 x, y, z;  // rows
};

Skin skin_matrix() {
  ivec4 k = ivec4(a_joints + 0.5) * 3;
  vec4 w = a_weights;
  Skin s;
  s.x = w.x * u_joints[k.x] + w.y * u_joints[k.y] + w.z * u_joints[k.z] + w.w * u_joints[k.w];
  s.y = w.x * u_joints[k.x + 1] + w.y * u_joints[k.y + 1] + w.z * u_joints[k.z + 1] + w.w * u_joints[k.w + 1];
  s.z = w.x * u_joints[k.x + 2] + w.y * u_joints[k.y + 2] + w.z * u_joints[k.z + 2] + w.w * u_joints[k.w + 2];
  return s;
}

vec3 skin_point(Skin s, vec3 p) {
  vec4 h = vec4(p, 1.0);
  return vec3(dot(s.x, h), dot(s.y, h), dot(s.z, h));
}

vec3 skin_direction(Skin s, vec3 n) { return vec3(dot(s.x.xyz, n), dot(s.y.xyz, n), dot(s.z.xyz, n)); }
#endif
)";

constexpr const char* vertex_main = R"(
attribute vec3 a_position;
attribute vec4 a_color;
attribute vec2 a_texcoord;
uniform mat4 u_model_view_projection;
uniform vec4 u_viewport;  // window position = NDC x xy + zw, in image pixels (y down)
uniform vec4 u_base_color;
#ifdef POINT_SIZE
uniform float u_point_size;
#endif
#ifdef HAS_NORMAL
attribute vec3 a_normal;
uniform mat4 u_model_view;
uniform mat3 u_normal_to_view;
#endif
#ifdef SLANT_LOD
uniform float u_perspective;  // 1: a perspective camera, 0: orthographic

// Without derivatives, the software backend's level of detail is estimated from
// the surface's slant: a pixel's footprint on a plane at angle theta to the line
// of sight is 1 / cos(theta) times longer one way than the other, so log2 of
// its area, halved, is log2 of its longer axis (GL's level of detail) plus
// log2(cos(theta)) / 2. Exact where the texture maps the surface without
// stretching it.
float slant_lod_bias(vec3 p, vec3 n) {
  vec3 sight = u_perspective > 0.5 ? -p : vec3(0.0, 0.0, 1.0);
  if (!(dot(sight, sight) > 0.0) || !(dot(n, n) > 0.0)) return 0.0;
  return 0.5 * log2(max(abs(dot(normalize(n), normalize(sight))), 1.0 / 4096.0));
}
#endif
#ifdef LIT_PER_FACE
attribute vec3 a_light_position;
#endif

// The clip position GL is given: a vertex in front of the eye snapped to the
// software backend's 1/16-pixel grid (book 4.2: 28.4 window coordinates, ties up),
// so both rasterize the same edges; y negated, so that GL's row 0 is the
// image's top row and both break ties at edges towards the same side.
vec4 on_pixel_grid(vec4 clip) {
  if (clip.w > 0.0) {
    vec2 window = clip.xy / clip.w * u_viewport.xy + u_viewport.zw;
    window = floor(window * 16.0 + 0.5) / 16.0;
#if defined(POINT_SIZE) || defined(LINES)
    // Ties (book 4.9.1, backends/soft/line_rasterizer.h): a line through the
    // corner two pixels' diamonds share, or a point on a pixel edge, goes to the
    // pixel below and to the right, as GL's "tiny perturbation" leaves open:
    // nudged by GL's own sub-pixel step, a sixteenth of the software grid's.
    window += vec2(1.0 / 256.0);
#endif
    clip.xy = (window - u_viewport.zw) / u_viewport.xy * clip.w;
  }
  return vec4(clip.x, -clip.y, clip.zw);
}

void main() {
  // The deformed vertex (backend.h): morphed, then skinned.
  vec3 position = a_position;
  morph_position(position);
#ifdef HAS_NORMAL
  vec3 normal = a_normal;
  morph_normal(normal);
#endif
#ifdef SKINNED
  Skin skin = skin_matrix();
  position = skin_point(skin, position);
#ifdef HAS_NORMAL
  normal = skin_direction(skin, normal);
#endif
#endif
  gl_Position = on_pixel_grid(u_model_view_projection * vec4(position, 1.0));
#ifdef POINT_SIZE
  gl_PointSize = u_point_size;
#endif
  vec4 c = clamp(u_base_color * a_color, 0.0, 1.0);
  v_texcoord = a_texcoord;
#ifdef SLANT_LOD
  v_lod_bias = slant_lod_bias((u_model_view * vec4(position, 1.0)).xyz, u_normal_to_view * normal);
#endif
#ifdef LIT_PER_PIXEL
  v_position = (u_model_view * vec4(position, 1.0)).xyz;
  // Unit per vertex, interpolated, unit again per pixel (the software backend's Phong).
  vec3 to_view = u_normal_to_view * normal;
  v_normal = dot(to_view, to_view) > 0.0 ? normalize(to_view) : vec3(0.0);
  v_color = c;
#elif defined(LIT_PER_VERTEX)
#ifdef LIT_PER_FACE
  vec3 p = (u_model_view * vec4(a_light_position, 1.0)).xyz;
#else
  vec3 p = (u_model_view * vec4(position, 1.0)).xyz;
#endif
  vec3 to_view = u_normal_to_view * normal;
  vec3 n = dot(to_view, to_view) > 0.0 ? normalize(to_view) : vec3(0.0);
  v_color = lit(c, p, n);
#ifdef TWO_SIDED
  v_back_color = lit(c, p, -n);
#endif
#else
  v_color = c;
#endif
}
)";

constexpr const char* fragment_main = R"(
#ifdef TEXTURED
uniform sampler2D u_texture;
uniform bool u_texture_srgb;
#endif
#ifdef AREA_LOD
uniform vec2 u_texture_size;

// The bias that turns GL's level of detail, log2 of the longer axis of the
// pixel's footprint in texels, into the software backend's, log2 of the
// footprint's area over the pixel's, halved (MATERIALS.md, "Level of detail").
float area_lod_bias(vec2 texcoord) {
  vec2 t = texcoord * u_texture_size;
  vec2 dx = dFdx(t), dy = dFdy(t);
  float longer = max(dot(dx, dx), dot(dy, dy));
  float area = abs(dx.x * dy.y - dx.y * dy.x);
  if (!(longer > 0.0) || !(area > 0.0)) return 0.0;
  return 0.5 * (log2(area) - log2(longer));
}
#endif
#ifdef ALPHA_TEST
uniform float u_alpha_cutoff;  // the least 8-bit alpha kept
#endif

// IEC 61966-2-1, exactly.
vec3 srgb_to_linear(vec3 s) {
  vec3 low = s / 12.92;
  vec3 high = pow((s + 0.055) / 1.055, vec3(2.4));
  return vec3(s.r <= 0.04045 ? low.r : high.r, s.g <= 0.04045 ? low.g : high.g, s.b <= 0.04045 ? low.b : high.b);
}

vec3 linear_to_srgb(vec3 l) {
  l = clamp(l, 0.0, 1.0);
  vec3 low = 12.92 * l;
  vec3 high = 1.055 * pow(l, vec3(1.0 / 2.4)) - 0.055;
  return vec3(l.r <= 0.0031308 ? low.r : high.r, l.g <= 0.0031308 ? low.g : high.g,
              l.b <= 0.0031308 ? low.b : high.b);
}

void main() {
#if defined(TWO_SIDED) && defined(LIT_PER_VERTEX)
  vec4 c = gl_FrontFacing ? v_color : v_back_color;
#else
  vec4 c = v_color;
#endif
#ifdef LIT_PER_PIXEL
  vec3 n = dot(v_normal, v_normal) > 0.0 ? normalize(v_normal) : vec3(0.0);
#ifdef TWO_SIDED
  if (!gl_FrontFacing) n = -n;
#endif
  c = lit(c, v_position, n);
#endif
#ifdef TEXTURED
  // Filtered on stored values, then decoded (MATERIALS.md, colour pipeline).
#ifdef AREA_LOD
  vec4 texel = texture2D(u_texture, v_texcoord, area_lod_bias(v_texcoord));
#elif defined(SLANT_LOD)
  vec4 texel = texture2D(u_texture, v_texcoord, v_lod_bias);
#else
  vec4 texel = texture2D(u_texture, v_texcoord);
#endif
  c = vec4(c.rgb * (u_texture_srgb ? srgb_to_linear(texel.rgb) : texel.rgb), c.a * texel.a);
#endif
#ifdef ALPHA_TEST
  if (floor(c.a * 255.0 + 0.5) < u_alpha_cutoff) discard;
#endif
  gl_FragColor = vec4(linear_to_srgb(c.rgb), c.a);
}
)";

// Whether the vertex shader reads the normal: lit, or estimating the level of
// detail from the slant.
bool uses_normal(const ShaderFeatures& f) {
  return f.lighting != Lighting::none || (f.textured && !f.area_lod && f.slant_lod);
}

// GPU morphing, written out per target (GLSL ES 1.00 has no attribute arrays):
// the weights as vec4s, an attribute a_morph<slot> a displacement (morph_slot),
// and morph_position / morph_normal adding sum_t w_t d_t (empty without).
std::string morph_source(const ShaderFeatures& f) {
  std::string declarations, positions, normals;
  const std::uint32_t targets = f.morph_targets;
  if (targets > 0) declarations = "uniform vec4 u_morph_weights[" + std::to_string((targets + 3) / 4) + "];\n";
  const auto add = [&](std::uint32_t t, bool normal, std::string& body) {
    const std::string slot = std::to_string(morph_slot(t, normal, f.morph_positions, f.morph_normals));
    declarations += "attribute vec3 a_morph" + slot + ";\n";
    body += std::string("  ") + (normal ? "n" : "p") + " += u_morph_weights[" + std::to_string(t / 4) + "]." +
            "xyzw"[t % 4] + " * a_morph" + slot + ";\n";
  };
  for (std::uint32_t t = 0; t < targets; ++t) {
    if (f.morph_positions) add(t, false, positions);
    if (f.morph_normals && uses_normal(f)) add(t, true, normals);
  }
  return declarations + "void morph_position(inout vec3 p) {\n" + positions + "}\nvoid morph_normal(inout vec3 n) {\n" +
         normals + "}\n";
}

std::string light_defines(const ShaderFeatures& f) {
  return "#define DIRECTIONAL_LIGHTS " + std::to_string(f.directional_lights) + "\n#define POINT_LIGHTS " +
         std::to_string(f.point_lights) + "\n#define SPOT_LIGHTS " + std::to_string(f.spot_lights) + "\n";
}

std::string feature_defines(const ShaderFeatures& f) {
  std::string d;
  const auto define = [&d](bool on, const char* name) {
    if (on) d += std::string("#define ") + name + "\n";
  };
  define(f.lighting == Lighting::vertex || f.lighting == Lighting::face, "LIT_PER_VERTEX");
  define(f.lighting == Lighting::face, "LIT_PER_FACE");
  define(f.lighting == Lighting::pixel, "LIT_PER_PIXEL");
  define(f.textured, "TEXTURED");
  define(f.alpha_test, "ALPHA_TEST");
  define(f.lighting != Lighting::none && f.two_sided, "TWO_SIDED");
  define(f.lighting != Lighting::none && f.specular, "SPECULAR");
  define(f.point_size, "POINT_SIZE");
  define(f.lines, "LINES");
  define(f.textured && f.area_lod, "AREA_LOD");
  define(f.textured && !f.area_lod && f.slant_lod, "SLANT_LOD");
  define(uses_normal(f), "HAS_NORMAL");
  define(f.skinned, "SKINNED");
  if (f.skinned) d += "#define JOINTS " + std::to_string(f.joints) + "\n";
  return d + light_defines(f);
}

std::uint32_t light_vectors(const ShaderFeatures& f) {
  // ambient, emissive, the highlight's colour and power, and the lights.
  return 2u + (f.specular ? 1u : 0u) + 2u * f.directional_lights + 2u * f.point_lights + 3u * f.spot_lights;
}

}  // namespace

std::uint64_t ShaderFeatures::key() const {
  const std::uint64_t deformation = std::uint64_t(skinned) | std::uint64_t(joints) << 1 |
                                    std::uint64_t(morph_targets) << 12 | std::uint64_t(morph_positions) << 16 |
                                    std::uint64_t(morph_normals) << 17;
  return deformation << 32 | std::uint32_t(lighting) | std::uint32_t(textured) << 2 | std::uint32_t(alpha_test) << 3 |
         std::uint32_t(two_sided) << 4 | std::uint32_t(specular) << 5 | std::uint32_t(point_size) << 6 |
         std::uint32_t(mediump) << 7 | std::uint32_t(directional_lights) << 8 | std::uint32_t(point_lights) << 12 |
         std::uint32_t(spot_lights) << 16 | std::uint32_t(area_lod) << 20 | std::uint32_t(slant_lod) << 21 |
         std::uint32_t(lines) << 22;
}

std::string describe(const ShaderFeatures& f) {
  static constexpr const char* lighting_names[] = {"unlit", "gouraud", "phong", "flat"};
  std::string text = lighting_names[static_cast<int>(f.lighting)];
  const auto add = [&text](bool on, const char* name) {
    if (on) text += std::string(" ") + name;
  };
  add(f.textured, "textured");
  add(f.alpha_test, "alpha_test");
  add(f.two_sided, "two_sided");
  add(f.specular, "specular");
  add(f.point_size, "points");
  add(f.lines, "lines");
  add(f.mediump, "mediump");
  add(f.area_lod, "area_lod");
  add(f.slant_lod, "slant_lod");
  if (f.directional_lights) text += " " + std::to_string(f.directional_lights) + " directional";
  if (f.point_lights) text += " " + std::to_string(f.point_lights) + " point";
  if (f.spot_lights) text += " " + std::to_string(f.spot_lights) + " spot";
  if (f.skinned) text += " skinned " + std::to_string(f.joints);
  if (f.morph_targets)
    text += " morph " + std::to_string(f.morph_targets) + (f.morph_positions ? " positions" : "") +
            (f.morph_normals ? " normals" : "");
  return text;
}

std::uint32_t vertex_uniform_vectors(const ShaderFeatures& f) {
  std::uint32_t n = 4 + 2;  // model-view-projection, viewport, base colour
  if (f.point_size) n += 1;
  const bool slant_lod = f.textured && !f.area_lod && f.slant_lod;
  if (f.lighting != Lighting::none || slant_lod) n += 4 + 3;  // model-view, normal-to-view
  if (slant_lod) n += 1;                                      // perspective
  if (f.lighting == Lighting::vertex || f.lighting == Lighting::face) n += light_vectors(f);
  if (f.skinned) n += 3u * f.joints;
  n += (f.morph_targets + 3u) / 4u;  // the weights, four a vector
  return n;
}

std::uint32_t palette_joints(std::uint32_t limit) {
  ShaderFeatures most;
  most.lighting = Lighting::vertex;
  most.specular = most.point_size = most.textured = most.slant_lod = true;
  most.spot_lights = max_lights;
  most.morph_targets = max_morph_targets;
  const std::uint32_t rest = vertex_uniform_vectors(most);
  return limit > rest ? std::min((limit - rest) / 3u, max_mesh_joints) : 0u;
}

std::uint32_t fragment_uniform_vectors(const ShaderFeatures& f) {
  std::uint32_t n = 0;
  if (f.textured) n += 1;                // u_texture_srgb (the sampler is not a vector)
  if (f.textured && f.area_lod) n += 1;  // u_texture_size
  if (f.alpha_test) n += 1;              // u_alpha_cutoff
  if (f.lighting == Lighting::pixel) n += light_vectors(f);
  return n;
}

std::uint32_t varying_vectors(const ShaderFeatures& f) {
  std::uint32_t n = 2;  // colour, texcoord
  if (f.lighting == Lighting::pixel) n += 2;
  if (f.two_sided && (f.lighting == Lighting::vertex || f.lighting == Lighting::face)) n += 1;
  if (f.textured && !f.area_lod && f.slant_lod) n += 1;
  return n;
}

std::string vertex_shader_source(const ShaderFeatures& f) {
  std::string s = "#version 100\nprecision highp float;\n" + feature_defines(f);
  if (f.lighting == Lighting::vertex || f.lighting == Lighting::face) s += lighting_source;
  return s + varyings_source + morph_source(f) + skinning_source + vertex_main;
}

std::string fragment_shader_source(const ShaderFeatures& f) {
  // highp is optional in ES 2.0 fragment shaders: mediump where the driver lacks
  // it or strict mode holds the shaders to the minimum.
  std::string s = std::string("#version 100\n") +
                  (f.textured && f.area_lod ? "#extension GL_OES_standard_derivatives : enable\n" : "") + "precision " +
                  (f.mediump ? "mediump" : "highp") + " float;\n" + feature_defines(f);
  if (f.lighting == Lighting::pixel) s += lighting_source;
  return s + varyings_source + fragment_main;
}

}  // namespace facet::gles2

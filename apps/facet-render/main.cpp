// facet-render: renders one frame of a glTF 2.0 file, or of a built-in demo scene,
// to a PNG file.
//
//   facet-render SCENE.gltf|SCENE.glb --out FILE.png [--size WxH] [--camera N] [--scene N]
//                [--background RRGGBB[AA]] [--shading material|gouraud|phong] [--format NAME]
//                [--time SECONDS] [--animation N] [--backend soft|gles2] [--dither]
//                [--max-texture N] [--texture-storage rgba8888|rgb565] [SEQUENCE OPTIONS] [OUTPUT OPTIONS]
//   facet-render --scene NAME --out FILE.png [--size WxH] [--format NAME] [--frame N]
//                [--backend soft|gles2] [--dither] [SEQUENCE OPTIONS] [OUTPUT OPTIONS]
//   SEQUENCE OPTIONS: [--frames N] [--fps F] [--sheet COLSxROWS]
//   OUTPUT OPTIONS: [--visibility full|band:N|scanline[:N]] [--threads N] [--aa none|2x2|4x4]
//                   [--depth d32|d16] [--rotate 0|90|180|270] [--stats]
//
// Animation (runtime/animation): --time renders a file with every animation
// sampled at that time in seconds (all play from 0, holding their first and
// last poses outside their keys; later animations win where two animate the
// same property); --animation N samples only animation N. --frames N renders
// N frames, 1/F s apart (--fps, default 30) from --time (a built-in scene:
// frames --frame, --frame + 1, ...), into files named by --out's pattern, one
// printf conversion %d or %0Nd ("frame_%04d.png", frame numbers from 0); a
// terminal shows a progress bar. --sheet COLSxROWS writes the frames as tiles
// of one contact-sheet PNG at --out instead, left to right, top to bottom
// (--frames defaults to COLS x ROWS; unused tiles are the background). The
// camera is chosen for the pose of the first frame and stays put. --time and
// a sequence's last frame lie within +-max_sequence_seconds (frame_sequence.h,
// an hour), else exit 2: time is stepped from 0, so an unbounded one never ends.
//
// Particles (runtime/particles/, FACET_particle_emitter): a file's emitter
// nodes run their particle systems from time 0, and each frame shows them at
// its time: --time T renders the particles as they are T seconds in (without
// --time, at 0, before any is born: a warning says so). Before every fixed
// particle step the scene is posed at that step's time, so an emitter on an
// animated node moves exactly as the node does whatever --fps is; a sequence's
// frames step on from the frame before. The framing camera frames the
// particles at the frames' times too. The built-in particles scenes take
// --frame as the others do (their --help lines give its time).
//
// With a file, --scene is a glTF scene index (default: the file's default scene),
// --camera a glTF camera index, and the scene, camera and lights follow
// apps/common/gltf_view.h: camera N at the first node carrying it (depth first),
// else the scene's first camera node, else a camera framing everything the scene
// draws from the front (+Z), 30 degrees to the right and 20 up; its
// KHR_lights_punctual lights, or a headlight (ambient plus a light from the
// camera's upper left) when it has none. The
// background (default opaque black) is written unchanged in the output's encoding.
// The loader's warnings go to stderr as "facet-render: warning: ...". --frame and
// --scene NAME are for built-in scenes, --camera, --background and --shading for
// files. --shading gouraud or phong lights every lit, non-flat material per vertex
// or per pixel (FrameDesc::shading_override); material (the default) keeps each
// material's own.
//
// --visibility picks how the software backend resolves visibility
// (backends/soft/soft_backend.h): one depth buffer for the image (full); bands
// of N rows rendered one after another into band-sized buffers and copied to the
// output as each is done (band:N); or the book's scanline Z-buffer, a band of one
// row (or N) whose opaque pixels are resolved by polygon id and shaded once each
// (scanline, scanline:N); bands on --threads threads. Every mode writes the same
// bytes. --aa anti-aliases by ordered-grid supersampling, 2x2 or 4x4 samples a
// pixel (FrameDesc::anti_aliasing), the same in every mode. --depth d16 keeps
// 16 bits of depth a pixel instead of 32 (half the depth buffer's bytes; nearer
// surfaces may then tie). --rotate turns the output clockwise for a portrait panel: the PNG
// is HEIGHTxWIDTH for 90 and 270 and is the image turned exactly; --size stays
// the size the scene is framed for, and dither stays keyed to it. Band mode
// copies each band to its turned place, with no full-size buffer but the
// output's. --stats renders the frame 10 more times and prints one line:
//
//   facet-render stats visibility=band:16 threads=2 aa=none first_frame_ms=.. median_ms=..
//     memory_bytes=.. color=.. depth=.. samples=.. ids=.. vertices=.. triangles=.. tiles=..
//     draws=.. pipeline=.. [max_texture=.. texture_storage=.. budget_bytes=.. image_bytes=..
//     released_image_bytes=..] particle_bytes=.. peak_rss_kb=..
//
// memory_bytes is what the backend holds for rendering beyond the scene's own
// resources (SoftMemory), the others its terms; particle_bytes what the
// particle systems hold (their pools and tables, SceneParticles::bytes) plus
// the front end's particle geometry buffers (0 without particles), fixed at
// load; peak_rss_kb the process's. With a file, max_texture, texture_storage and
// budget_bytes are the texture budget it was loaded with, and image_bytes and
// released_image_bytes the decoded images' bytes the scene still holds and those
// freed once the backend held its copy (release_image_pixels).
//
// Textures (apps/common/texture_budget.h): a file is loaded with images halved
// until they fit --max-texture N texels a side (default 1024) and stored as
// --texture-storage (rgba8888, the default, or rgb565); images nothing samples
// are not decoded, and the scene's decoded images are freed after the upload.
//
// --backend gles2 draws through the OpenGL ES 2.0 backend (backends/gles2) on a
// headless EGL context: Mesa's llvmpipe with LIBGL_ALWAYS_SOFTWARE=1, else the
// machine's GPU driver. --aa, --depth, --format, --dither and --rotate work as
// with soft (the picture is read back, then turned as soft's is); --visibility
// and --threads are the software backend's and are refused with gles2 (exit 2).
// Where EGL or GL ES 2.0 cannot start (no EGL vendor, no display, no driver) it
// exits 5 naming the EGL call that failed. Its --stats line is
//
//   facet-render stats backend=gles2 aa=none first_frame_ms=.. median_ms=.. memory_bytes=..
//     draws=.. triangles_submitted=.. context="EGL surfaceless" renderer="llvmpipe (..)"
//     version=".." extensions=".." strict=0 max_vertex_attributes=.. ... programs_built=..
//     ... gpu_bytes=.. resource_copy_bytes=.. [texture fields] particle_bytes=.. peak_rss_kb=..
//
// with Gles2Info's fields (apps/common/tool_backend.h); memory_bytes there is
// gpu_bytes + resource_copy_bytes, which count the scene's resources too.
//
// Exit statuses are those of every facet-* tool (apps/common/exit_status.h): 2 for a
// bad command line (a malformed --background included), 3 for a file that cannot be
// loaded and for a --camera or --scene the file does not have; each failure names
// its cause on stderr.
#include <sys/resource.h>

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "apps/common/color_option.h"
#include "apps/common/demo_scene.h"
#include "apps/common/exit_status.h"
#include "apps/common/frame_sequence.h"
#include "apps/common/frame_timing.h"
#include "apps/common/gltf_view.h"
#include "apps/common/output_path.h"
#include "apps/common/texture_budget.h"
#include "apps/common/tool_backend.h"
#include "apps/common/tool_main.h"
#include "apps/common/tool_options.h"
#include "backends/display/png/png_io.h"
#include "runtime/assets/gltf/gltf_loader.h"
#include "runtime/backend/image.h"
#include "runtime/backend/rotation.h"
#include "runtime/particles/simulation_cost.h"
#include "runtime/scene/image_release.h"

namespace facet::apps {
namespace {

struct Options {
  std::string gltf_path;
  std::string scene;
  std::string out;
  std::string size = "320x240";
  std::string format = "XRGB8888";
  std::uint32_t frame = 0;
  std::uint32_t camera = 0;
  std::string background = "000000";
  std::string shading = "material";
  std::string backend = "soft";
  bool dither = false;
  std::string visibility = "full";
  std::uint32_t threads = 1;
  std::string rotate = "0";
  std::string aa = "none";
  std::string depth = "d32";
  bool stats = false;
  double time = 0.0;
  std::uint32_t animation = 0;
  std::uint32_t frames = 1;
  double fps = 30.0;
  std::string sheet;
  std::uint32_t max_texture = tool_max_texture;
  std::string texture_storage = tool_texture_storage;
  // Which of the options that depend on the kind of scene were given.
  CLI::Option* time_option = nullptr;
  CLI::Option* animation_option = nullptr;
  CLI::Option* frames_option = nullptr;
  CLI::Option* frame_option = nullptr;
  CLI::Option* camera_option = nullptr;
  CLI::Option* background_option = nullptr;
  CLI::Option* shading_option = nullptr;
};

// What the command line asks for, once every value is checked.
struct Request {
  const DemoScene* demo = nullptr;  // nullptr: the glTF file
  GltfViewOptions view;
  GltfLoadOptions load;  // the tools' texture budget (texture_budget.h) or the command line's
  Size size;
  PixelFormat format = PixelFormat::xrgb8888;
  VisibilityOption visibility;
  Rotation rotation = Rotation::none;
  AntiAliasing anti_aliasing = AntiAliasing::none;
  DepthFormat depth = DepthFormat::d32;
  // Animation and sequences.
  bool animated = false;  // a file posed at frame times (--time, --animation or --frames)
  std::optional<std::uint32_t> animation;
  std::uint32_t frames = 1;
  std::optional<FramePattern> pattern;  // --frames > 1 without --sheet
  std::optional<SheetLayout> sheet;
};

int fail(ExitStatus status, const std::string& message) {
  std::fprintf(stderr, "facet-render: %s\n", message.c_str());
  return exit_code(status);
}

void warn(const std::string& message) { std::fprintf(stderr, "facet-render: warning: %s\n", message.c_str()); }

std::string help_footer() {
  std::string text = "Scenes (--scene NAME, without a file):\n";
  for (const DemoScene& scene : demo_scenes()) text += "  " + std::string(scene.name) + ": " + scene.summary + "\n";
  text += "\nFormats: " + render_format_names() + "\n";
  text +=
      "\nglTF files: --scene N picks scene N (default: the file's default scene). Camera:\n"
      "--camera N at the first node carrying it (depth first), else the scene's first\n"
      "camera node, else a 45-degree camera framing the whole scene from the front\n"
      "(+Z), 30 degrees to the right and 20 up. A perspective camera keeps its\n"
      "aspectRatio (else the image's). Lights: the scene's directional, point and spot\n"
      "lights (intensity clamped to 1); a scene without lights gets a headlight\n"
      "(ambient 0.25 and 0.8 from the camera's upper left). --background is written\n"
      "unchanged.\n";
  text +=
      "\nExit status: 0 success, 2 bad command line, 3 input that cannot be rendered\n"
      "(also a --camera or --scene the file lacks), 4 output not writable, 5 backend\n"
      "unavailable (gles2: not in this build, or no EGL/OpenGL ES 2.0 on this machine).\n";
  return text;
}

void add_options(CLI::App& app, Options& o) {
  app.add_option("gltf", o.gltf_path, "glTF 2.0 file to render (.gltf or .glb)");
  app.add_option("--scene", o.scene, "with a file: glTF scene index; without: built-in scene (listed below)");
  app.add_option("--out", o.out, "PNG file to write; required");
  app.add_option("--size", o.size, "image size WIDTHxHEIGHT, each 1..8192")->capture_default_str();
  app.add_option("--format", o.format, "pixel format to render in (listed below)")->capture_default_str();
  o.frame_option = app.add_option("--frame", o.frame, "frame number of a built-in scene's animation");
  o.camera_option = app.add_option("--camera", o.camera, "glTF camera index (cameras/N) to render from");
  o.background_option =
      app.add_option("--background", o.background, "clear colour RRGGBB or RRGGBBAA (hex), glTF only");
  o.shading_option = app.add_option("--shading", o.shading,
                                    "material, gouraud or phong: per-vertex or per-pixel lighting for every "
                                    "lit material, glTF only")
                         ->capture_default_str();
  app.add_option("--backend", o.backend, "renderer: soft, or gles2 (OpenGL ES 2.0 on a headless EGL context)")
      ->capture_default_str();
  app.add_flag("--dither", o.dither, "ordered dither when rendering to a 565 format");
  app.add_option("--visibility", o.visibility,
                 "soft backend: full (one depth buffer), band:N (bands of N rows) or scanline[:N]")
      ->capture_default_str();
  app.add_option("--threads", o.threads, "soft backend, band and scanline modes: bands rendered at once, 1..16")
      ->capture_default_str();
  app.add_option("--aa", o.aa, "anti-aliasing: none, or 2x2 or 4x4 samples a pixel")->capture_default_str();
  app.add_option("--depth", o.depth, "depth buffer: d32 or d16 bits a pixel")->capture_default_str();
  app.add_option("--rotate", o.rotate, "turn the output clockwise: 0, 90, 180 or 270")->capture_default_str();
  app.add_flag("--stats", o.stats, "render 10 more frames and print memory and time per frame");
  o.time_option = app.add_option("--time", o.time,
                                 "glTF: seconds at which every animation is sampled; it and a sequence's last frame "
                                 "within +-" +
                                     std::to_string(int(max_sequence_seconds)));
  o.animation_option = app.add_option("--animation", o.animation, "glTF: sample only animation N");
  o.frames_option = app.add_option("--frames", o.frames, "frames to render, 1..10000, into --out's %04d pattern");
  app.add_option("--fps", o.fps, "frames a second of a sequence")->capture_default_str();
  app.add_option("--sheet", o.sheet, "write the frames as one COLSxROWS contact sheet at --out");
  app.add_option("--max-texture", o.max_texture,
                 "glTF: largest texture edge kept; larger images are halved until they fit")
      ->check(CLI::Range(1, 8192))
      ->capture_default_str();
  app.add_option("--texture-storage", o.texture_storage, "glTF: how textures are stored, rgba8888 or rgb565")
      ->check(CLI::IsMember({"rgba8888", "rgb565"}))
      ->capture_default_str();
  app.footer(help_footer());
}

std::optional<std::uint32_t> parse_index(const std::string& text) {
  std::uint32_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (text.empty() || error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
  return value;
}

// The file's half of the checks.
Result<GltfViewOptions> check_gltf(const Options& o) {
  if (o.frame_option->count())
    return bad_option("--frame is for built-in scenes; a glTF file's animations take --time");
  GltfViewOptions view;
  if (!o.scene.empty()) {
    view.scene = parse_index(o.scene);
    if (!view.scene) return bad_option("--scene '" + o.scene + "': with a glTF file --scene is a scene index");
  }
  if (o.camera_option->count()) view.camera = o.camera;
  const std::optional<Rgba8> background = parse_hex_color(o.background);
  if (!background) return bad_option("--background '" + o.background + "' is not RRGGBB or RRGGBBAA in hex");
  view.background = *background;
  const std::optional<ShadingOverride> shading = parse_shading(o.shading);
  if (!shading) return bad_option("--shading '" + o.shading + "' is not material, gouraud or phong");
  view.shading = *shading;
  return view;
}

// The built-in scene's half of the checks.
Result<const DemoScene*> check_demo(const Options& o) {
  if (o.camera_option->count() || o.background_option->count())
    return bad_option("--camera and --background need a glTF file");
  if (o.shading_option->count()) return bad_option("--shading needs a glTF file");
  if (o.time_option->count() || o.animation_option->count())
    return bad_option("--time and --animation are for glTF files; a built-in scene takes --frame");
  if (o.scene.empty()) return bad_option("--scene or a glTF file is required (try --help)");
  const DemoScene* demo = find_demo_scene(o.scene);
  if (!demo) return bad_option("unknown scene '" + o.scene + "' (scenes: " + demo_scene_names() + ")");
  return demo;
}

// --time, --animation, --frames, --fps and --sheet.
Status check_sequence(const Options& o, Request& request) {
  const std::string limit = std::to_string(int(max_sequence_seconds));
  if (!(std::fabs(o.time) <= max_sequence_seconds))  // false for NaN too
    return bad_option("--time must be a number of seconds within +-" + limit);
  if (!(o.fps > 0.0 && o.fps <= 1000.0)) return bad_option("--fps must be above 0 and at most 1000");
  if (o.animation_option->count()) request.animation = o.animation;
  request.frames = o.frames;
  if (!o.sheet.empty()) {
    request.sheet = parse_sheet_layout(o.sheet);
    if (!request.sheet) return bad_option("--sheet '" + o.sheet + "' is not COLSxROWS with each in 1..64");
    const std::uint32_t tiles = request.sheet->columns * request.sheet->rows;
    if (!o.frames_option->count()) request.frames = tiles;
    if (request.frames > tiles)
      return bad_option("--frames " + std::to_string(request.frames) + " do not fit a " + o.sheet + " sheet");
  }
  if (request.frames < 1 || request.frames > 10000) return bad_option("--frames must be 1..10000");
  if (const double last = o.time + double(request.frames - 1) / o.fps; !(last <= max_sequence_seconds))
    return bad_option("--frames " + std::to_string(request.frames) + " at --fps " + std::to_string(o.fps) + " end at " +
                      std::to_string(last) + " s, past " + limit + " s");
  if (request.frames > 1 && !request.sheet) {
    request.pattern = parse_frame_pattern(o.out);
    if (!request.pattern)
      return bad_option("--out '" + o.out + "': a sequence needs a file name with one %d or %0Nd (frame_%04d.png)");
  }
  if (o.stats && (request.frames > 1 || request.sheet))
    return bad_option("--stats times one frame; not with --frames or --sheet");
  request.animated =
      !o.gltf_path.empty() && (o.time_option->count() || o.animation_option->count() || request.frames > 1);
  return {};
}

// The checks CLI11 does not do.
Result<Request> check(const Options& o) {
  if (o.out.empty()) return bad_option("--out is required (try --help)");
  Request request;
  if (o.gltf_path.empty()) {
    Result<const DemoScene*> demo = check_demo(o);
    if (!demo) return demo.error();
    request.demo = *demo;
  } else {
    Result<GltfViewOptions> view = check_gltf(o);
    if (!view) return view.error();
    request.view = *view;
  }
  request.load.textures.max_size = o.max_texture;
  request.load.textures.storage = *parse_texture_storage(o.texture_storage);  // CLI11 checked the name
  const std::optional<Size> size = parse_size(o.size);
  if (!size) return bad_option("--size '" + o.size + "' is not WIDTHxHEIGHT with each in 1..8192");
  request.size = *size;
  const std::optional<PixelFormat> format = parse_render_format(o.format);
  if (!format) return bad_option("unknown --format '" + o.format + "' (formats: " + render_format_names() + ")");
  request.format = *format;
  const std::optional<VisibilityOption> visibility = parse_visibility(o.visibility);
  if (!visibility)
    return bad_option("--visibility '" + o.visibility + "' is not full, band:N or scanline[:N] (N in 1..8192)");
  request.visibility = *visibility;
  if (o.threads < 1 || o.threads > 16) return bad_option("--threads must be 1..16");
  if (o.backend != "soft" && (visibility->mode != soft::Visibility::full || o.threads > 1))
    return bad_option("--visibility and --threads are options of the soft backend, not of --backend " + o.backend);
  if (o.threads > 1 && visibility->mode == soft::Visibility::full)
    return bad_option("--threads renders bands at once: it needs --visibility band:N or scanline");
  const std::optional<Rotation> rotation = parse_rotation(o.rotate);
  if (!rotation) return bad_option("--rotate '" + o.rotate + "' is not 0, 90, 180 or 270");
  request.rotation = *rotation;
  const std::optional<AntiAliasing> aa = parse_anti_aliasing(o.aa);
  if (!aa) return bad_option("--aa '" + o.aa + "' is not none, 2x2 or 4x4");
  request.anti_aliasing = *aa;
  request.view.anti_aliasing = *aa;
  const std::optional<DepthFormat> depth = parse_depth_format(o.depth);
  if (!depth) return bad_option("--depth '" + o.depth + "' is not d32 or d16");
  request.depth = *depth;
  if (Status s = check_sequence(o, request); !s) return s.error();
  if (Status s = request.pattern ? Status{} : check_output_path(o.out); !s)
    return make_error(s.code(), "--out " + s.message());
  return request;
}

// The frames' times, and what the backend held and counted after the last one,
// taken while the scene's resources were still alive (the GLES2 backend's memory
// counts them; they are released before --stats prints).
struct Measured : FrameTimes {
  std::size_t memory_bytes = 0;
  BackendStats stats;
  std::string gles2_fields;        // gles2_info_fields
  std::size_t particle_bytes = 0;  // the particle systems' and their geometry's
  std::string texture_fields;      // a file's: the texture budget, the image bytes held and released after upload
};

// What happens to each finished frame: written to its file, or placed on the sheet.
using FrameDone = std::function<Status(std::uint32_t frame)>;

// Renders `count` frames with render_frame(i), timing each into `measured`, and
// hands frames below request.frames to done(i) (--stats renders one frame 11
// times and keeps it once).
template <class RenderFrame>
Status render_frames(std::uint32_t count, std::uint32_t kept, const Backend& backend, Measured& measured,
                     RenderFrame&& render_frame, const FrameDone& done) {
  ProgressBar progress(stderr, "facet-render", kept);
  for (std::uint32_t i = 0; i < count; ++i) {
    const FrameClock::time_point start = FrameClock::now();
    if (Status s = render_frame(i); !s) return s;
    const double ms = ms_between(start, FrameClock::now());
    if (i == 0) measured.first_frame_ms = ms;
    else measured.frame_ms.push_back(ms);
    if (i < kept) {
      if (Status s = done(i); !s) return s;
      progress.update(i + 1);
    }
  }
  progress.finish();
  measured.memory_bytes = backend_memory_bytes(backend);
  measured.stats = backend.stats();
  measured.gles2_fields = gles2_info_fields(backend);
  return {};
}

std::uint32_t frames_to_render(const Options& o, const Request& request) { return o.stats ? 11 : request.frames; }

// The built-in scene's frames o.frame, o.frame + 1, ... into `target`.
Status render_demo(const Options& o, const Request& request, Backend& backend, const RenderTarget& target,
                   Measured& measured, const FrameDone& done) {
  Result<std::unique_ptr<DemoInstance>> scene = request.demo->load(backend);
  if (!scene) return make_error(scene.code(), "scene '" + o.scene + "': " + scene.error().message);
  (*scene)->anti_aliasing = request.anti_aliasing;
  const std::uint32_t kept = std::min(request.frames, frames_to_render(o, request));
  auto frame = [&](std::uint32_t i) { return (*scene)->render(target, o.stats ? o.frame : o.frame + i); };
  if (Status s = render_frames(frames_to_render(o, request), kept, backend, measured, frame, done); !s)
    return make_error(s.code(), "scene '" + o.scene + "': " + s.message());
  measured.particle_bytes = (*scene)->particle_bytes();
  return {};
}

// The file loaded, its warnings printed, and its frames into `target`.
Status render_gltf(const Options& o, const Request& request, Backend& backend, const RenderTarget& target,
                   Measured& measured, const FrameDone& done) {
  Result<LoadedScene> loaded = load_gltf(o.gltf_path, request.load);
  if (!loaded) return loaded.status();
  for (const std::string& warning : loaded->warnings) warn(warning);
  Scene& scene = loaded->scene;
  if (request.animation && *request.animation >= scene.animations.size())
    return make_error(ErrorCode::invalid_argument, o.gltf_path + ": --animation " + std::to_string(*request.animation) +
                                                       ": the file has " + std::to_string(scene.animations.size()) +
                                                       " animation(s)");
  // A framing camera frames the whole motion of the frames rendered, the
  // particles' included, and stays put.
  GltfViewOptions view_options = request.view;
  if (request.animated) {
    const Result<std::uint32_t> index = choose_scene(scene, request.view.scene);
    if (index) {
      Result<SceneParticles> particles = SceneParticles::create(scene, *index);
      if (!particles) return make_error(particles.code(), o.gltf_path + ": " + particles.error().message);
      // Refused before a step (exit 3) when reaching the last frame costs past
      // the budget: the systems simulate from 0 (simulation_cost.h).
      const Ticks last = frame_time(o.time, o.fps, request.frames - 1);
      if (Status s = check_simulation_budget(*particles, last); !s)
        return make_error(s.code(), o.gltf_path + ": " + s.message());
      SceneParticles* framed = particles->systems().empty() ? nullptr : &*particles;
      view_options.framed_bounds =
          bounds_over_frames(scene, *index, o.time, o.fps, request.frames, request.animation, framed);
    }
  }
  GltfView view(backend);
  const float aspect = static_cast<float>(request.size.width) / static_cast<float>(request.size.height);
  if (Status s = view.prepare(scene, view_options, aspect); !s)
    return make_error(s.code(), o.gltf_path + ": " + s.message());
  // The backend holds its own copy of every texture now (soft: the mip chain;
  // gles2: the upload, and its copy where keep_copies asks): the scene's decoded
  // images would only double them.
  const std::uint64_t released = release_image_pixels(scene);
  measured.texture_fields = texture_budget_fields(request.load) + " image_bytes=" + std::to_string(image_bytes(scene)) +
                            " released_image_bytes=" + std::to_string(released);
  if (view.lighting().ignored > 0)
    warn(o.gltf_path + ": " + std::to_string(view.lighting().ignored) +
         " light(s) not drawn: degenerate, or past the " + std::to_string(max_lights) + " a frame takes");
  if (!view.particles().systems().empty() && !request.animated)
    warn(o.gltf_path + ": " + std::to_string(view.particles().systems().size()) +
         " particle system(s) drawn at time 0, before any particle is born (try --time 2)");
  const std::uint32_t kept = std::min(request.frames, frames_to_render(o, request));
  auto frame = [&](std::uint32_t i) {
    // The particles stepped on to the frame's time, the scene posed at each
    // step, then at the frame itself; a scene not animated stays as loaded.
    const std::uint32_t f = o.stats ? 0 : i;
    advance_particles(scene, view.particles(), frame_time(o.time, o.fps, f), request.animated, request.animation);
    return view.render(target);
  };
  if (Status s = render_frames(frames_to_render(o, request), kept, backend, measured, frame, done); !s)
    return make_error(s.code(), o.gltf_path + ": " + s.message());
  measured.particle_bytes = view.particle_bytes();
  return {};
}

long peak_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return long(usage.ru_maxrss);
}

// The texture fields and a space, or nothing for a built-in scene.
std::string texture_fields(const Measured& measured) {
  return measured.texture_fields.empty() ? std::string() : measured.texture_fields + " ";
}

// "facet-render stats backend=gles2 ..." (see the top of this file).
void print_gles2_stats(const Request& request, const Measured& measured) {
  std::printf(
      "facet-render stats backend=gles2 aa=%s first_frame_ms=%.3f median_ms=%.3f memory_bytes=%zu draws=%llu "
      "triangles_submitted=%llu %s %sparticle_bytes=%zu peak_rss_kb=%ld\n",
      anti_aliasing_name(request.anti_aliasing), measured.first_frame_ms, median(measured.frame_ms),
      measured.memory_bytes, static_cast<unsigned long long>(measured.stats.draws),
      static_cast<unsigned long long>(measured.stats.triangles_submitted), measured.gles2_fields.c_str(),
      texture_fields(measured).c_str(), measured.particle_bytes, peak_rss_kb());
}

// "facet-render stats ..." (see the top of this file).
void print_stats(const Request& request, const Backend& backend, const Measured& measured) {
  if (std::string_view(backend.name()) == "gles2") return print_gles2_stats(request, measured);
  const auto* soft = dynamic_cast<const soft::SoftBackend*>(&backend);
  const soft::SoftMemory m = soft ? soft->memory() : soft::SoftMemory{};
  std::printf(
      "facet-render stats visibility=%s threads=%u aa=%s first_frame_ms=%.3f median_ms=%.3f memory_bytes=%zu "
      "color=%zu depth=%zu samples=%zu ids=%zu vertices=%zu triangles=%zu tiles=%zu draws=%zu pipeline=%zu "
      "%sparticle_bytes=%zu peak_rss_kb=%ld\n",
      visibility_name(request.visibility).c_str(), soft ? soft->threads() : 1u,
      anti_aliasing_name(request.anti_aliasing), measured.first_frame_ms, median(measured.frame_ms), m.total(), m.color,
      m.depth, m.samples, m.ids, m.vertices, m.triangles, m.tiles, m.draws, m.pipeline,
      texture_fields(measured).c_str(), measured.particle_bytes, peak_rss_kb());
}

// The output image, the size the rotation turns the logical one to.
Result<Image> create_output(const Request& request) {
  const bool turned = request.rotation == Rotation::cw90 || request.rotation == Rotation::cw270;
  const Size& s = request.size;
  return Image::create(turned ? s.height : s.width, turned ? s.width : s.height, request.format);
}

// Where finished frames go: one PNG, a numbered PNG each, or tiles of a sheet.
struct Delivery {
  const Options& o;
  const Request& request;
  Image& output;
  std::optional<ContactSheet> sheet;

  Status operator()(std::uint32_t frame) {
    if (sheet) {
      sheet->place(frame, output.surface());
      return {};
    }
    return write_file(request.pattern ? frame_path(*request.pattern, frame) : o.out, output.surface());
  }
  Status finish() { return sheet ? write_file(o.out, sheet->image().surface()) : Status{}; }
  // A frame's own path is checked as it comes: --out was, but a sequence's
  // names are new for each frame.
  static Status write_file(const std::string& path, const ColorSurface& surface) {
    if (Status s = check_output_path(path); !s) return s;
    return write_png(path, surface);
  }
};

int render(const Options& o, const Request& request) {
  Result<Image> output = create_output(request);
  if (!output) return fail(ExitStatus::unrenderable_input, output.error().message);
  const RotatedOutput turned{output->surface(), request.rotation, request.size.width, request.size.height};
  const bool band = request.visibility.mode != soft::Visibility::full;
  soft::SoftBackendDesc desc;
  desc.visibility = request.visibility.mode;
  desc.band_lines = request.visibility.band_lines;
  desc.threads = o.threads;
  desc.flush = soft::flush_to_output;
  desc.flush_user = const_cast<RotatedOutput*>(&turned);
  Result<std::unique_ptr<Backend>> backend = create_backend(o.backend, desc);
  if (!backend) return fail(exit_status_for(backend.code(), ToolStep::backend), backend.error().message);
  // Full mode renders into the output itself, or, turned, into a logical image
  // copied to it; band mode has no image of its own.
  std::optional<Image> logical;
  RenderTarget target;
  target.color = {nullptr, 0, request.size.width, request.size.height, request.format};
  if (!band && request.rotation == Rotation::none) target.color = output->surface();
  if (!band && request.rotation != Rotation::none) {
    Result<Image> image = Image::create(request.size.width, request.size.height, request.format);
    if (!image) return fail(ExitStatus::unrenderable_input, image.error().message);
    logical = std::move(*image);
    target.color = logical->surface();
  }
  target.dither = o.dither;
  target.depth.format = request.depth;
  Delivery delivery{o, request, *output, std::nullopt};
  if (request.sheet) {
    Result<ContactSheet> sheet =
        ContactSheet::create(*request.sheet, output->width, output->height, request.format, request.view.background);
    if (!sheet) return fail(ExitStatus::bad_command_line, "--sheet: " + sheet.error().message);
    delivery.sheet = std::move(*sheet);
  }
  const FrameDone done = [&](std::uint32_t frame) -> Status {
    if (logical)
      copy_rotated(turned, logical->pixels.data(), logical->stride_bytes, {0, 0, logical->width, logical->height});
    return delivery(frame);
  };
  Measured measured;
  const Status rendered = request.demo ? render_demo(o, request, **backend, target, measured, done)
                                       : render_gltf(o, request, **backend, target, measured, done);
  if (!rendered) return fail(exit_status_for(rendered.code()), rendered.message());
  if (Status s = delivery.finish(); !s) return fail(exit_status_for(s.code()), s.message());
  if (o.stats) print_stats(request, **backend, measured);
  return exit_code(ExitStatus::success);
}

int run(int argc, char** argv) {
  CLI::App app{"Renders one frame of a glTF 2.0 file or a built-in facet scene to a PNG file.", "facet-render"};
  Options options;
  add_options(app, options);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help is a ParseError with exit code 0; every real parse error is a bad command line.
    const int cli_status = app.exit(e);
    return cli_status == 0 ? exit_code(ExitStatus::success) : exit_code(ExitStatus::bad_command_line);
  }
  const Result<Request> request = check(options);
  if (!request) return fail(exit_status_for(request.code(), ToolStep::command_line), request.error().message);
  return render(options, *request);
}

}  // namespace
}  // namespace facet::apps

int main(int argc, char** argv) { return facet::apps::run_guarded("facet-render", facet::apps::run, argc, argv); }

#include "apps/common/render_run.h"

#include <cstdio>
#include <memory>
#include <optional>
#include <string>

#include "apps/common/exit_status.h"
#include "apps/common/frame_sequence.h"
#include "apps/common/output_path.h"
#include "apps/common/render_frames.h"
#include "apps/common/render_stats.h"
#include "apps/common/tool_backend.h"
#include "apps/common/tool_display.h"
#include "apps/common/touch_run.h"
#include "backends/display/png/png_io.h"
#include "runtime/backend/image.h"

namespace facet::apps {
namespace {

int fail(ExitStatus status, const std::string& message) {
  std::fprintf(stderr, "facet-render: %s\n", message.c_str());
  return exit_code(status);
}

// The output image, the size the rotation turns the logical one to.
Result<Image> create_output(const RenderRequest& request) {
  const bool turned = request.rotation == Rotation::cw90 || request.rotation == Rotation::cw270;
  const Size& s = request.settings.size;
  return Image::create(turned ? s.height : s.width, turned ? s.width : s.height, request.settings.format);
}

// Where finished frames go: one PNG, a numbered PNG each, or tiles of a sheet.
struct Delivery {
  const RenderCommand& command;
  const RenderRequest& request;
  Image& output;
  std::optional<ContactSheet> sheet;

  Status operator()(std::uint32_t frame) {
    if (sheet) {
      sheet->place(frame, output.surface());
      return {};
    }
    if (command.out.empty()) return {};  // to the display only
    return write_file(request.pattern ? request.pattern->name(frame) : command.out, output.surface());
  }
  Status finish() { return sheet ? write_file(command.out, sheet->image().surface()) : Status{}; }
  // A frame's own path is checked as it comes: --out was, but a sequence's
  // names are new for each frame.
  static Status write_file(const std::string& path, const ColorSurface& surface) {
    if (Status s = check_output_path(path); !s) return s;
    return write_png(path, surface);
  }
};

// What the backend renders into. Full mode: the output itself, or, turned, a
// logical image (`logical`) copied onto it; band mode: no image of its own.
Result<RenderTarget> create_target(const RenderCommand& c, const RenderRequest& request, Image& output,
                                   std::optional<Image>& logical) {
  const RenderSettings& settings = request.settings;
  const bool band = settings.visibility.mode != soft::Visibility::full;
  RenderTarget target;
  target.color = {nullptr, 0, settings.size.width, settings.size.height, settings.format};
  if (!band && request.rotation == Rotation::none) target.color = output.surface();
  if (!band && request.rotation != Rotation::none) {
    Result<Image> image = Image::create(settings.size.width, settings.size.height, settings.format);
    if (!image) return image.error();
    logical = std::move(*image);
    target.color = logical->surface();
  }
  target.dither = c.dither;
  target.depth.format = settings.depth;
  return target;
}

// The display, opened for the output image: unturned, as facet-render turns
// the picture itself (--rotate, display.rotation), so that it shows the PNG's
// pixels. Where --size is not given the render size is the display's logical
// size turned back, where --format is not its format.
Result<std::unique_ptr<display::Display>> open_render_display(const ToolDisplay& given, loop::Clock& clock,
                                                              RenderRequest& request) {
  ToolDisplay unturned = given;
  unturned.option.display.rotation = Rotation::none;
  const bool turned = request.rotation == Rotation::cw90 || request.rotation == Rotation::cw270;
  Size& size = request.settings.size;
  DisplayImage image{turned ? size.height : size.width, turned ? size.width : size.height, request.settings.format};
  Result<std::unique_ptr<display::Display>> opened = open_tool_display("facet-render", unturned, clock, image);
  size = turned ? Size{image.height, image.width} : Size{image.width, image.height};
  request.settings.format = image.format;
  return opened;
}

// The touch scene's frames through the frame loop, each to its file.
int run_touch_render(const RenderCommand& c, const RenderRequest& request) {
  const RenderSettings& settings = request.settings;
  Result<Image> output = Image::create(settings.size.width, settings.size.height, settings.format);
  if (!output) return fail(ExitStatus::unrenderable_input, output.error().message);
  const RotatedOutput unturned{output->surface(), Rotation::none, settings.size.width, settings.size.height};
  Result<std::unique_ptr<Backend>> backend = create_backend(settings.backend, soft_backend_desc(settings, unturned));
  if (!backend) return fail(exit_status_for(backend.code(), ToolStep::backend), backend.error().message);
  struct Files {
    const RenderCommand& command;
    const RenderRequest& request;
  } files{c, request};
  TouchRunDesc desc;
  desc.width = settings.size.width;
  desc.height = settings.size.height;
  desc.format = settings.format;
  desc.frames = request.frames;
  desc.fps = std::uint32_t(c.fps);
  desc.replay_path = c.replay;
  desc.record_path = c.record;
  desc.backend = backend->get();
  desc.user = &files;
  desc.frame_done = [](const ColorSurface& image, std::uint32_t frame, void* user) -> Status {
    const auto* f = static_cast<const Files*>(user);
    if (f->command.out.empty()) return {};
    return Delivery::write_file(f->request.pattern ? f->request.pattern->name(frame) : f->command.out, image);
  };
  if (Status s = run_touch_frames(desc); !s) return fail(exit_status_for(s.code()), s.message());
  return exit_code(ExitStatus::success);
}

}  // namespace

int run_render(const RenderCommand& c, const RenderRequest& given_request, const ToolDisplay* display_request) {
  if (given_request.touch) return run_touch_render(c, given_request);
  RenderRequest request = given_request;
  loop::SteadyClock clock;
  std::unique_ptr<display::Display> display;
  if (display_request) {
    Result<std::unique_ptr<display::Display>> opened = open_render_display(*display_request, clock, request);
    if (!opened) return fail(exit_status_for(opened.code(), ToolStep::backend), opened.error().message);
    display = std::move(*opened);
  }
  const RenderSettings& settings = request.settings;
  Result<Image> output = create_output(request);
  if (!output) return fail(ExitStatus::unrenderable_input, output.error().message);
  const RotatedOutput turned{output->surface(), request.rotation, settings.size.width, settings.size.height};
  Result<std::unique_ptr<Backend>> backend = create_backend(settings.backend, soft_backend_desc(settings, turned));
  if (!backend) return fail(exit_status_for(backend.code(), ToolStep::backend), backend.error().message);
  std::optional<Image> logical;
  Result<RenderTarget> target = create_target(c, request, *output, logical);
  if (!target) return fail(ExitStatus::unrenderable_input, target.error().message);
  Delivery delivery{c, request, *output, std::nullopt};
  if (request.sheet) {
    Result<ContactSheet> sheet =
        ContactSheet::create(*request.sheet, output->width, output->height, settings.format, request.view.background);
    if (!sheet) return fail(ExitStatus::bad_command_line, "--sheet: " + sheet.error().message);
    delivery.sheet = std::move(*sheet);
  }
  const FrameDone done = [&](std::uint32_t frame) -> Status {
    if (logical)
      copy_rotated(turned, logical->pixels.data(), logical->stride_bytes, {0, 0, logical->width, logical->height});
    if (Status s = delivery(frame); !s) return s;
    return display ? present_image(*display, output->surface()) : Status{};
  };
  RenderMeasure measure;
  if (Status s = render_scene_frames(c, request, **backend, *target, measure, done); !s)
    return fail(exit_status_for(s.code()), s.message());
  if (Status s = delivery.finish(); !s) return fail(exit_status_for(s.code()), s.message());
  if (display)
    if (Status s = settle_display(*display, clock); !s) return fail(exit_status_for(s.code()), s.message());
  if (display)
    if (Status s = hold_display(*display, display_request->option); !s)
      return fail(exit_status_for(s.code()), s.message());
  if (c.stats) std::printf("%s\n", render_stats_line(settings, **backend, measure).c_str());
  return exit_code(ExitStatus::success);
}

}  // namespace facet::apps

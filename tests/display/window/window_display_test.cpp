// The window display on an Xvfb server the test starts: the software
// backend's frame read back from the window (XGetImage) equals the offline
// render, byte for byte at x1 and as 2x2 blocks at x2, turned panels and band
// flushes included; RGB565 shown as SDL expands it; real X mouse and key events
// (XTest) and SDL's own pushed events arrive in the InputQueue as touches and
// evdev keys; the window's close ends the frame loop as SIGTERM does, the idle
// loop sleeping in poll() on the X connection until then.
#include <X11/keysym.h>
#include <gtest/gtest.h>
#include <linux/input-event-codes.h>
#include <sys/resource.h>

#include <csignal>
#include <cstring>

#include "apps/common/demo_scene.h"
#include "apps/common/display_option.h"
#include "backends/display/window/window_display.h"
#include "backends/loop/event_loop.h"
#include "backends/loop/frame_loop.h"
#include "backends/soft/soft_backend.h"
#include "runtime/backend/image.h"
#include "runtime/loop/clock.h"
#include "tests/display/window/x11_client.h"
#include "tests/display/window/xvfb_server.h"

namespace facet::window {
namespace {

using input::EventKind;
using input::InputEvent;
using testing::WindowPixels;
using testing::X11Client;
using testing::XvfbServer;

constexpr std::int32_t width = 96, height = 64;
constexpr std::int32_t q = input::touch_subpixels;
constexpr std::int64_t ms = 1'000'000;

class WindowDisplayTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<std::unique_ptr<XvfbServer>> server = XvfbServer::start();
    if (!server) {
      if (testing::xvfb_required()) FAIL() << server.error().message << " (FACET_REQUIRE_DEVICES=1 or CI=true)";
      GTEST_SKIP() << "no X server for the window display: " << server.error().message;
    }
    server_ = std::move(*server);
  }

  static WindowDisplayDesc desc(std::int32_t scale, PixelFormat format = PixelFormat::xrgb8888,
                                Rotation rotation = Rotation::none) {
    WindowDisplayDesc d;
    d.width = width;
    d.height = height;
    d.scale = scale;
    d.display.format = format;
    d.display.rotation = rotation;
    d.display.present = display::PresentMode::immediate;
    d.renderer = WindowRenderer::software;
    d.close_raises_sigterm = false;
    return d;
  }

  static std::unique_ptr<WindowDisplay> open(const WindowDisplayDesc& d) {
    Result<std::unique_ptr<WindowDisplay>> display = WindowDisplay::create(d);
    EXPECT_TRUE(display.ok()) << display.error().message;
    return display ? std::move(*display) : nullptr;
  }

  std::unique_ptr<XvfbServer> server_;
};

Image offline_frame(PixelFormat format) {
  soft::SoftBackend backend;
  auto scene = std::move(*apps::find_demo_scene("cube")->load(backend));
  Image image = *Image::create(width, height, format);
  RenderTarget target;
  target.color = image.surface();
  EXPECT_TRUE(scene->render(target, 3).ok());
  return image;
}

Image turned(const Image& logical, Rotation rotation) {
  const bool swap = rotation == Rotation::cw90 || rotation == Rotation::cw270;
  Image out = *Image::create(swap ? height : width, swap ? width : height, logical.format);
  copy_rotated({out.surface(), rotation, width, height}, logical.pixels.data(), logical.stride_bytes,
               {0, 0, width, height});
  return out;
}

// One frame of the cube scene through the display's cpu target: its colour
// image, or the turned output by band flushes.
void show_frame(WindowDisplay& display, soft::Visibility visibility = soft::Visibility::full) {
  RotatedOutput band_output;
  soft::SoftBackendDesc backend_desc;
  backend_desc.visibility = visibility;
  backend_desc.flush = soft::flush_to_output;
  backend_desc.flush_user = &band_output;
  soft::SoftBackend backend(backend_desc);
  auto scene = std::move(*apps::find_demo_scene("cube")->load(backend));
  Result<display::Target> target = display.acquire();
  ASSERT_TRUE(target.ok()) << target.error().message;
  RenderTarget render_target;
  render_target.color = target->cpu.color;
  display::PresentDesc present;
  if (visibility != soft::Visibility::full) {
    band_output = target->cpu.output;
    render_target.color.pixels = nullptr;
    present.written = display::CpuWritten::output;
  }
  ASSERT_TRUE(scene->render(render_target, 3).ok());
  ASSERT_TRUE(display.present(present).ok());
}

WindowPixels read_back(WindowDisplay& display) {
  auto client = X11Client::open(display.sdl_window());
  EXPECT_TRUE(client.ok()) << client.error().message;
  if (!client) return {};
  Result<WindowPixels> pixels = (*client)->read_pixels();
  EXPECT_TRUE(pixels.ok()) << pixels.error().message;
  return pixels ? std::move(*pixels) : WindowPixels{};
}

// The window's pixel (x, y) against image pixel (x / scale, y / scale): the
// colour bytes B, G, R of XRGB8888 (X keeps no pad byte of its own).
std::int32_t count_different(const WindowPixels& shown, const Image& expected, std::int32_t scale) {
  std::int32_t different = 0;
  for (std::int32_t y = 0; y < shown.height; ++y)
    for (std::int32_t x = 0; x < shown.width; ++x) {
      const std::uint8_t* want = expected.row(y / scale) + std::size_t(x / scale) * 4;
      if (std::memcmp(shown.at(x, y), want, 3) != 0) ++different;
    }
  return different;
}

TEST_F(WindowDisplayTest, ShowsTheSoftwareRenderByteForByteAtScaleOne) {
  auto display = open(desc(1));
  ASSERT_TRUE(display);
  EXPECT_EQ(display->info().driver, "window");
  EXPECT_EQ(display->info().device, "SDL2 x11 " + server_->display());
  EXPECT_EQ(display->info().width, width);
  EXPECT_GE(display->event_fd(), 0);
  show_frame(*display);
  const WindowPixels shown = read_back(*display);
  ASSERT_EQ(shown.width, width);
  ASSERT_EQ(shown.height, height);
  EXPECT_EQ(count_different(shown, offline_frame(PixelFormat::xrgb8888), 1), 0);
  EXPECT_EQ(display->timing().flips, 1u);
}

TEST_F(WindowDisplayTest, EachPixelIsABlockAtScaleTwoAndThree) {
  for (std::int32_t scale : {2, 3}) {
    auto display = open(desc(scale));
    ASSERT_TRUE(display);
    show_frame(*display);
    const WindowPixels shown = read_back(*display);
    ASSERT_EQ(shown.width, width * scale);
    ASSERT_EQ(shown.height, height * scale);
    EXPECT_EQ(count_different(shown, offline_frame(PixelFormat::xrgb8888), scale), 0) << "scale " << scale;
  }
}

TEST_F(WindowDisplayTest, ATurnedPanelShowsTheTurnedImageByColourAndByBands) {
  const Image logical = offline_frame(PixelFormat::xrgb8888);
  for (Rotation rotation : {Rotation::cw90, Rotation::cw270})
    for (soft::Visibility visibility : {soft::Visibility::full, soft::Visibility::band}) {
      auto display = open(desc(1, PixelFormat::xrgb8888, rotation));
      ASSERT_TRUE(display);
      EXPECT_EQ(display->info().mode_width, height);
      show_frame(*display, visibility);
      const WindowPixels shown = read_back(*display);
      ASSERT_EQ(shown.width, height);
      ASSERT_EQ(shown.height, width);
      EXPECT_EQ(count_different(shown, turned(logical, rotation), 1), 0)
          << "rotation " << rotation_degrees(rotation) << ", bands " << (visibility != soft::Visibility::full);
    }
}

// X has 8 bits a channel here: SDL's software blit widens each 565 channel to
// 8 bits (shifted, its low bits not always replicated as decode_pixel's are),
// so the top 5, 6, 5 bits of every pixel must be the render's own.
TEST_F(WindowDisplayTest, Rgb565ShowsEveryPixelsBits) {
  auto display = open(desc(1, PixelFormat::rgb565));
  ASSERT_TRUE(display);
  show_frame(*display);
  const WindowPixels shown = read_back(*display);
  const Image expected = offline_frame(PixelFormat::rgb565);
  ASSERT_EQ(shown.width, width);
  std::int32_t different = 0;
  for (std::int32_t y = 0; y < height; ++y)
    for (std::int32_t x = 0; x < width; ++x) {
      const std::uint8_t* p = shown.at(x, y);
      const auto back = std::uint16_t((p[2] >> 3) << 11 | (p[1] >> 2) << 5 | (p[0] >> 3));
      std::uint16_t want = 0;
      std::memcpy(&want, expected.row(y) + std::size_t(x) * 2, 2);
      if (back != want) ++different;
    }
  EXPECT_EQ(different, 0);
}

TEST_F(WindowDisplayTest, BlankedItShowsBlack) {
  auto display = open(desc(1));
  ASSERT_TRUE(display);
  ASSERT_TRUE(display->set_power(false).ok());
  EXPECT_FALSE(display->powered());
  show_frame(*display);
  const WindowPixels shown = read_back(*display);
  const std::uint8_t black[3] = {0, 0, 0};
  std::int32_t lit = 0;
  for (std::int32_t y = 0; y < shown.height; ++y)
    for (std::int32_t x = 0; x < shown.width; ++x) lit += std::memcmp(shown.at(x, y), black, 3) != 0;
  EXPECT_EQ(lit, 0);
}

// Polls the display's fd, as the frame loop does, until `count` events are
// queued or 3 s pass.
std::vector<InputEvent> wait_for_events(WindowDisplay& display, input::InputQueue& queue, std::size_t count) {
  std::vector<InputEvent> events;
  loop::SteadyClock clock;
  const std::int64_t give_up = clock.now_ns() + 3000 * ms;
  while (events.size() < count && clock.now_ns() < give_up) {
    pollfd fd{display.event_fd(), POLLIN, 0};
    ::poll(&fd, 1, 50);
    EXPECT_TRUE(display.dispatch_events().ok());
    InputEvent event;
    while (queue.pop(event)) events.push_back(event);
  }
  return events;
}

TEST_F(WindowDisplayTest, RealMouseAndKeysArriveAsTouchesAndEvdevKeys) {
  input::InputQueue queue(64);
  input::ActionMap actions;
  const std::int16_t up = *actions.intern("up");
  ASSERT_TRUE(actions.bind_key(KEY_UP, up).ok());
  WindowDisplayDesc d = desc(2);
  d.input = &queue;
  d.actions = &actions;
  auto display = open(d);
  ASSERT_TRUE(display);
  show_frame(*display);
  auto client = std::move(*X11Client::open(display->sdl_window()));
  client->move_pointer(20, 40);
  client->button(true);
  client->move_pointer(31, 41);
  client->button(false);
  client->key(XK_Up, true);
  client->key(XK_Up, false);
  client->flush();
  const std::vector<InputEvent> events = wait_for_events(*display, queue, 5);
  ASSERT_EQ(events.size(), 5u);
  EXPECT_EQ(events[0].kind, EventKind::touch_down);
  EXPECT_EQ(events[0].source, input::SourceKind::window);
  EXPECT_EQ(events[0].slot, 0);
  EXPECT_EQ(events[0].x, 10 * q + q / 4);  // window pixel 20 at x2: the left half of logical pixel 10
  EXPECT_EQ(events[0].y, 20 * q + q / 4);
  EXPECT_EQ(events[1].kind, EventKind::touch_move);
  EXPECT_EQ(events[1].x, 15 * q + 3 * q / 4);
  EXPECT_EQ(events[1].y, 20 * q + 3 * q / 4);
  EXPECT_EQ(events[2].kind, EventKind::touch_up);
  EXPECT_EQ(events[3].kind, EventKind::key);
  EXPECT_EQ(events[3].code, KEY_UP);
  EXPECT_EQ(events[3].value, 1);
  EXPECT_EQ(events[3].action, up);
  EXPECT_EQ(events[4].value, 0);
}

// Reads what X sends the new window for a moment and drops it.
void settle(WindowDisplay& display, input::InputQueue& queue) {
  for (int i = 0; i < 5; ++i) {
    pollfd fd{display.event_fd(), POLLIN, 0};
    ::poll(&fd, 1, 20);
    EXPECT_TRUE(display.dispatch_events().ok());
  }
  InputEvent event;
  while (queue.pop(event)) {
  }
}

SDL_Event pushed_button(const WindowDisplay& display, std::uint32_t type, std::int32_t x, std::int32_t y) {
  SDL_Event event{};
  event.button.type = type;
  event.button.windowID = SDL_GetWindowID(display.sdl_window());
  event.button.button = SDL_BUTTON_LEFT;
  event.button.state = type == SDL_MOUSEBUTTONDOWN ? SDL_PRESSED : SDL_RELEASED;
  event.button.x = x;
  event.button.y = y;
  return event;
}

TEST_F(WindowDisplayTest, PushedSdlEventsWithCtrlMakeTwoMirroredFingers) {
  input::InputQueue queue(64);
  WindowDisplayDesc d = desc(1, PixelFormat::xrgb8888, Rotation::cw90);
  d.input = &queue;
  auto display = open(d);
  ASSERT_TRUE(display);
  settle(*display, queue);  // the window's own first events (the pointer entering it) are not the test's
  SDL_Event ctrl{};
  ctrl.key.type = SDL_KEYDOWN;
  ctrl.key.windowID = SDL_GetWindowID(display->sdl_window());
  ctrl.key.state = SDL_PRESSED;
  ctrl.key.keysym.scancode = SDL_SCANCODE_LCTRL;
  ASSERT_EQ(SDL_PushEvent(&ctrl), 1);
  SDL_Event down = pushed_button(*display, SDL_MOUSEBUTTONDOWN, height - 1 - 7, 30);  // logical (30, 7)
  ASSERT_EQ(SDL_PushEvent(&down), 1);
  ASSERT_TRUE(display->dispatch_events().ok());
  std::vector<InputEvent> events;
  InputEvent event;
  while (queue.pop(event)) events.push_back(event);
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0].code, KEY_LEFTCTRL);
  EXPECT_EQ(events[1].kind, EventKind::touch_down);
  EXPECT_EQ(events[1].x, 30 * q + q / 2);
  EXPECT_EQ(events[1].y, 7 * q + q / 2);
  EXPECT_EQ(events[2].slot, 1);
  EXPECT_EQ(events[2].x, (width - 31) * q + q / 2);
  EXPECT_EQ(events[2].y, (height - 8) * q + q / 2);
}

double cpu_ms() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) * 1e3 +
         double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) / 1e3;
}

struct CloseApp {
  loop::FrameLoop* loop = nullptr;
  X11Client* client = nullptr;
  std::int64_t give_up_ns = 0;
  std::int32_t frames = 0;
};

// The loop idles in poll() after its first frame, which asks the window to
// close (the window manager's message) and to be woken at give_up_ns: the
// close, seen on the X fd, must end it first, as SIGTERM does.
TEST_F(WindowDisplayTest, ClosingTheWindowEndsTheIdleLoopAsSigtermDoes) {
  auto events = loop::EventLoop::create();  // before SDL starts: SIGTERM blocked, read from the signalfd
  ASSERT_TRUE(events.ok());
  WindowDisplayDesc d = desc(1);
  d.close_raises_sigterm = true;
  auto display = open(d);
  ASSERT_TRUE(display);
  auto client = std::move(*X11Client::open(display->sdl_window()));
  loop::SteadyClock clock;
  CloseApp app;
  app.client = client.get();
  app.give_up_ns = clock.now_ns() + 1500 * ms;
  loop::FrameLoopDesc loop_desc;
  loop_desc.display = display.get();
  loop_desc.events = events->get();
  loop_desc.clock = &clock;
  loop_desc.pacing.mode = loop::LoopMode::idle;
  loop_desc.max_frames = 2;  // a close never seen ends at the wake-up's frame instead of hanging
  loop_desc.app.user = &app;
  loop_desc.app.render = [](const display::Target&, display::PresentDesc&, void* user) -> Status {
    auto* self = static_cast<CloseApp*>(user);
    if (self->frames++ == 0) {
      self->client->ask_to_close();
      self->client->flush();
      self->loop->wake_at(self->give_up_ns);
    }
    return {};
  };
  auto loop = std::move(*loop::FrameLoop::create(loop_desc));
  app.loop = loop.get();
  const double cpu_before = cpu_ms();
  const std::int64_t wall_before = clock.now_ns();
  const Result<loop::LoopEnd> end = loop->run();
  ASSERT_TRUE(end.ok()) << end.error().message;
  EXPECT_EQ(*end, loop::LoopEnd::quit);
  EXPECT_EQ((*events)->quit_signal(), SIGTERM);
  EXPECT_TRUE(display->close_requested());
  EXPECT_EQ(app.frames, 1);
  std::printf("window close: loop ended after %.1f ms, %.1f ms CPU\n", double(clock.now_ns() - wall_before) / 1e6,
              cpu_ms() - cpu_before);
}

// The idle loop with the window open: one frame, a sleep in poll() until the
// deadline the app asked for, one frame; no timer of the display's wakes it.
TEST_F(WindowDisplayTest, AnIdleWindowLoopSleeps) {
  auto events = loop::EventLoop::create();
  ASSERT_TRUE(events.ok());
  auto display = open(desc(1));
  ASSERT_TRUE(display);
  loop::SteadyClock clock;
  struct Idle {
    loop::FrameLoop* loop = nullptr;
    std::int64_t end_ns = 0;
    loop::SteadyClock* clock = nullptr;
  } idle;
  loop::FrameLoopDesc loop_desc;
  loop_desc.display = display.get();
  loop_desc.events = events->get();
  loop_desc.clock = &clock;
  loop_desc.pacing.mode = loop::LoopMode::idle;
  loop_desc.app.user = &idle;
  loop_desc.app.render = [](const display::Target&, display::PresentDesc&, void* user) -> Status {
    auto* self = static_cast<Idle*>(user);
    if (self->clock->now_ns() >= self->end_ns) self->loop->stop();
    else self->loop->wake_at(self->end_ns);
    return {};
  };
  auto loop = std::move(*loop::FrameLoop::create(loop_desc));
  idle.loop = loop.get();
  idle.clock = &clock;
  const std::int64_t wall_before = clock.now_ns();
  idle.end_ns = wall_before + 300 * ms;
  const double cpu_before = cpu_ms();
  const Result<loop::LoopEnd> end = loop->run();
  const double idle_cpu_ms = cpu_ms() - cpu_before;
  ASSERT_TRUE(end.ok()) << end.error().message;
  EXPECT_EQ(*end, loop::LoopEnd::stopped);
  EXPECT_EQ(loop->stats().totals().frames, 2u);
  std::printf("idle window: %.1f ms CPU over %.0f ms, %llu wakeups\n", idle_cpu_ms,
              double(clock.now_ns() - wall_before) / 1e6,
              static_cast<unsigned long long>(loop->stats().totals().wakeups));
  EXPECT_LE(loop->stats().totals().wakeups, 3u);  // the deadline, and at most an X event or two of the window's
}

// The GLES2 path: an egl target on the window's OpenGL ES 2.0 context, what
// is drawn into its surface shown at present (a clear through the GL entry
// points SDL resolves, as the GLES2 backend would draw).
TEST_F(WindowDisplayTest, AGles2ContextsClearReachesTheWindow) {
  WindowDisplayDesc d = desc(1);
  d.renderer = WindowRenderer::gles2;
  auto display = open(d);
  ASSERT_TRUE(display);
  EXPECT_EQ(display->info().target, display::TargetKind::egl);
  Result<display::Target> target = display->acquire();
  ASSERT_TRUE(target.ok()) << target.error().message;
  ASSERT_EQ(target->kind, display::TargetKind::egl);
  EXPECT_NE(target->egl.egl_display, nullptr);
  EXPECT_NE(target->egl.egl_surface, nullptr);
  EXPECT_NE(target->egl.egl_context, nullptr);
  EXPECT_EQ(target->egl.width, width);
  using ClearColor = void (*)(float, float, float, float);
  using Clear = void (*)(unsigned int);
  auto clear_color = reinterpret_cast<ClearColor>(SDL_GL_GetProcAddress("glClearColor"));
  auto clear = reinterpret_cast<Clear>(SDL_GL_GetProcAddress("glClear"));
  ASSERT_TRUE(clear_color && clear);
  clear_color(1.0f, 0.0f, 0.0f, 1.0f);
  clear(0x4000);  // GL_COLOR_BUFFER_BIT
  ASSERT_TRUE(display->present().ok());
  const WindowPixels shown = read_back(*display);
  ASSERT_EQ(shown.width, width);
  const std::uint8_t red[3] = {0, 0, 0xFF};  // B, G, R
  std::int32_t different = 0;
  for (std::int32_t y = 0; y < shown.height; ++y)
    for (std::int32_t x = 0; x < shown.width; ++x) different += std::memcmp(shown.at(x, y), red, 3) != 0;
  EXPECT_EQ(different, 0);
  EXPECT_EQ(display->timing().flips, 1u);
  EXPECT_EQ(display->set_power(false).code(), ErrorCode::unsupported);
}

// What facet-render --display window:scale=2 opens: the tool's size, scaled
// (on SDL's software renderer: OpenGL under Xvfb is Mesa's, slow to start and
// in sanitizer builds a leak report of its own).
TEST_F(WindowDisplayTest, TheToolsDisplayOptionOpensAScaledWindow) {
  loop::SteadyClock clock;
  Result<apps::DisplayOption> option = apps::parse_display_option("window:scale=2:format=RGB565:renderer=software");
  ASSERT_TRUE(option.ok()) << option.error().message;
  Result<std::unique_ptr<display::Display>> opened = apps::open_display(*option, clock, width, height);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  auto* window = dynamic_cast<WindowDisplay*>(opened->get());
  ASSERT_NE(window, nullptr);
  EXPECT_EQ(window->info().width, width);
  EXPECT_EQ(window->info().format, PixelFormat::rgb565);
  EXPECT_EQ(window->scale(), 2);
  int shown_width = 0, shown_height = 0;
  SDL_GetWindowSize(window->sdl_window(), &shown_width, &shown_height);
  EXPECT_EQ(shown_width, 2 * width);
  EXPECT_EQ(shown_height, 2 * height);
  // Without hold=on the tool's hold returns at once, the window still open.
  EXPECT_TRUE(apps::hold_display(*window, *option).ok());
  EXPECT_FALSE(window->close_requested());
}

// mode=WxH is the panel's own size, unturned: a 120x80 panel turned 90 is a
// 120x80 window showing an 80x120 logical image; current is the desc's size.
TEST_F(WindowDisplayTest, AModeIsThePanelsSizeAndCurrentIsTheDescs) {
  WindowDisplayDesc d = desc(1, PixelFormat::xrgb8888, Rotation::cw90);
  d.display.mode = {display::ModeRequest::Kind::size, 120, 80, 0};
  auto panel = open(d);
  ASSERT_TRUE(panel);
  EXPECT_EQ(panel->info().width, 80);
  EXPECT_EQ(panel->info().height, 120);
  int shown_width = 0, shown_height = 0;
  SDL_GetWindowSize(panel->sdl_window(), &shown_width, &shown_height);
  EXPECT_EQ(shown_width, 120);
  EXPECT_EQ(shown_height, 80);
  panel.reset();
  WindowDisplayDesc current = desc(1);
  current.display.mode = {display::ModeRequest::Kind::current};
  auto window = open(current);
  ASSERT_TRUE(window);
  EXPECT_EQ(window->info().width, width);
  EXPECT_EQ(window->info().height, height);
}

// hold=on: the tool's wait after its last frame ends when the window is
// closed, and the close raises no SIGTERM (which would end this test).
TEST_F(WindowDisplayTest, HoldWaitsForTheWindowToBeClosed) {
  loop::SteadyClock clock;
  Result<apps::DisplayOption> option = apps::parse_display_option("window:hold=on:renderer=software");
  ASSERT_TRUE(option.ok()) << option.error().message;
  EXPECT_TRUE(option->window.hold);
  Result<std::unique_ptr<display::Display>> opened = apps::open_display(*option, clock, width, height);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  auto* window = dynamic_cast<WindowDisplay*>(opened->get());
  ASSERT_NE(window, nullptr);
  show_frame(*window);
  EXPECT_FALSE(window->close_requested());
  auto client = std::move(*X11Client::open(window->sdl_window()));
  client->ask_to_close();
  client->flush();
  ASSERT_TRUE(apps::hold_display(*window, *option).ok());
  EXPECT_TRUE(window->close_requested());
}

TEST(WindowDisplayErrors, NoDisplayNamesDisplayAndSuggestsHeadless) {
  ::unsetenv("DISPLAY");
  ::unsetenv("WAYLAND_DISPLAY");
  ::unsetenv("SDL_VIDEODRIVER");
  WindowDisplayDesc d;
  d.width = width;
  d.height = height;
  Result<std::unique_ptr<WindowDisplay>> display = WindowDisplay::create(d);
  ASSERT_FALSE(display.ok());
  EXPECT_EQ(display.code(), ErrorCode::device_unavailable);
  EXPECT_NE(display.error().message.find("DISPLAY"), std::string::npos) << display.error().message;
  EXPECT_NE(display.error().message.find("--display headless"), std::string::npos) << display.error().message;
}

TEST(WindowDisplayErrors, BadDescsAreRefusedNamingTheField) {
  WindowDisplayDesc d;
  d.width = width;
  d.height = height;
  d.scale = 9;
  Result<std::unique_ptr<WindowDisplay>> scaled = WindowDisplay::create(d);
  ASSERT_FALSE(scaled.ok());
  EXPECT_NE(scaled.error().message.find("scale 9"), std::string::npos) << scaled.error().message;
  d.scale = 1;
  d.display.format = PixelFormat::rgb565_be;
  Result<std::unique_ptr<WindowDisplay>> swapped = WindowDisplay::create(d);
  ASSERT_FALSE(swapped.ok());
  EXPECT_EQ(swapped.code(), ErrorCode::unsupported);
  EXPECT_NE(swapped.error().message.find("RGB565_BE"), std::string::npos) << swapped.error().message;
  d.display.format = PixelFormat::undefined;
  d.renderer = WindowRenderer::gles2;
  d.scale = 2;
  Result<std::unique_ptr<WindowDisplay>> scaled_gles2 = WindowDisplay::create(d);
  ASSERT_FALSE(scaled_gles2.ok());
  EXPECT_NE(scaled_gles2.error().message.find("renderer gles2: scale 2"), std::string::npos)
      << scaled_gles2.error().message;
  d.renderer = WindowRenderer::software;
  d.scale = 1;
  d.width = 0;
  EXPECT_EQ(WindowDisplay::create(d).code(), ErrorCode::invalid_argument);
}

}  // namespace
}  // namespace facet::window

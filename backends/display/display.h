// facet::display: the one interface every display driver implements (headless,
// DRM/KMS, and the ones to come), in LVGL's flush model. Per frame the frame
// loop asks the display for the next target (acquire: the wait for the previous
// flip happens there, at the top of the next frame, never inside a flush), the
// renderer draws into it, and present() queues it for scan-out without waiting.
// Flips complete later; their timing (sequence, time, missed flips) is read
// from timing(). A driver with kernel events (DRM page-flip events) gives an fd
// to poll; the loop calls dispatch_events() when it is readable.
//
// A target is one of two kinds behind one type:
// - cpu: for the software backend. `color` is the logical image in cached
//   memory (a shadow buffer, or the headless ring's slot); present() copies it
//   to the scan-out buffer, turned by the display's rotation. `output` is the
//   scan-out buffer itself, turned, for a band-mode renderer whose bands go
//   straight to the screen (soft::flush_to_output with user = &output): no
//   full-size shadow is then needed. Scan-out memory may be write-combined
//   (dumb buffers on VC4, Mali DP): write it, never read it.
// - egl: an EGL window surface for the GLES2 backend, with its context: the
//   GBM display's (backends/display/gbm). The backend draws into it through
//   gles2::EglTargetContext; present() swaps it.
//
// Errors are values (runtime/core/error.h). A display that went away (its
// connector unplugged, its device removed) answers ErrorCode::device_lost from
// acquire, present or dispatch_events: the loop recognises it, and the app may
// go on headless. A flip that never completes answers ErrorCode::timed_out
// from acquire after the display's flip timeout, instead of blocking forever.
//
// Threads: a Display is used from one thread (the frame loop's).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "runtime/backend/pixel_format.h"
#include "runtime/backend/rotation.h"
#include "runtime/backend/target.h"
#include "runtime/core/error.h"

namespace facet::display {

enum class TargetKind : std::uint8_t { cpu = 0, egl };

// How presented frames reach the screen (config key display.present):
// - vsync: each presented frame is shown for at least one refresh, in order;
//   acquire waits while no buffer is free (double buffering: until the flip).
// - mailbox: the newest presented frame replaces a queued one (needs 3 buffers
//   to avoid waiting); the loop never waits for a flip it will not see.
// - immediate: shown as soon as possible (async flip where the driver has it,
//   else as vsync); may tear. The low-latency, uncapped mode.
enum class PresentMode : std::uint8_t { vsync = 0, mailbox, immediate };

// "preferred" (the connector's preferred mode), "current" (whatever is set
// now: no modeset, a fast and flicker-free start), "WxH" or "WxH@Hz".
struct ModeRequest {
  enum class Kind : std::uint8_t { preferred = 0, current, size };
  Kind kind = Kind::preferred;
  std::int32_t width = 0, height = 0;  // Kind::size only
  std::int32_t refresh_hz = 0;         // Kind::size only; 0: any rate
  friend bool operator==(const ModeRequest&, const ModeRequest&) = default;
};

// What a driver is asked for; every field has a default meaning "choose".
// Drivers take the fields that concern them and ignore the rest.
struct DisplayDesc {
  std::string device;     // drm: a card path (/dev/dri/by-path/..., /dev/dri/cardN); empty: the first card with a
                          // connected connector
  std::string connector;  // drm: a kernel connector name (HDMI-A-1, Virtual-1); empty: the first connected one
  ModeRequest mode;
  Rotation rotation = Rotation::none;           // the panel's turn; the logical size is the mode's, swapped for 90/270
  PixelFormat format = PixelFormat::undefined;  // undefined: the driver's choice among what the output offers
  PresentMode present = PresentMode::vsync;
  std::int32_t buffers = 2;             // scan-out buffers (headless: the ring), 2 or 3
  std::int32_t flip_timeout_ms = 1000;  // the longest acquire waits for a flip before timed_out
};

// The logical image of a cpu target and where its pixels go.
struct CpuTarget {
  // The logical image (info().width x info().height, info().format), cached
  // memory the renderer may read back (blending). The software backend's
  // target in full mode. Null pixels where the display keeps no such image.
  ColorSurface color;
  // The scan-out buffer, turned by the display's rotation: for band flushes
  // (soft::flush_to_output). Null surface pixels where bands cannot go there.
  RotatedOutput output;
};

// An EGL window surface and its context; the handles are EGLDisplay,
// EGLSurface and EGLContext, opaque here so that this header needs no EGL.
struct EglTarget {
  void* egl_display = nullptr;
  void* egl_surface = nullptr;
  void* egl_context = nullptr;
  std::int32_t width = 0, height = 0;  // the surface, logical pixels
};

struct Target {
  TargetKind kind = TargetKind::cpu;
  CpuTarget cpu;            // kind cpu
  EglTarget egl;            // kind egl
  std::uint64_t frame = 0;  // the number present() will give this frame, counting from 1
  std::int32_t buffer = 0;  // which of info().buffer_count buffers it is
};

// Which part of a cpu target the renderer wrote this frame.
enum class CpuWritten : std::uint8_t {
  color = 0,  // the logical image: present() copies it to the scan-out buffer
  output,     // the scan-out buffer directly (bands): present() copies nothing
};

struct PresentDesc {
  CpuWritten written = CpuWritten::color;  // kind cpu only
};

// One completed flip: a presented frame that reached the screen.
struct Flip {
  std::uint64_t frame = 0;     // Target::frame of the frame now shown; 0: none yet
  std::uint64_t sequence = 0;  // the display's refresh counter at the flip (DRM: the vblank sequence)
  std::int64_t time_ns = 0;    // when it was shown, the loop clock's nanoseconds (CLOCK_MONOTONIC)
};

// Flip timing since the display was made. A frame's flip is missed when it
// comes later than the earliest refresh the frame could have made: the first
// after its acquire() returned, and after the previous frame's flip. `missed`
// counts those refreshes (a frame presented in time misses none; a loop that
// sat idle for a minute misses none either: its frame was not late).
struct FlipTiming {
  Flip last;
  std::uint64_t presented = 0;  // present() calls that succeeded
  std::uint64_t flips = 0;      // presented frames shown
  std::uint64_t dropped = 0;    // presented frames replaced before they were shown (mailbox)
  std::uint64_t missed = 0;     // refreshes missed, summed over all flips
  std::int32_t pending = 0;     // presented frames not yet shown
};

struct DisplayInfo {
  std::string driver;                  // "headless", "drm", ...
  std::string device;                  // what was opened ("/dev/dri/card0"; headless: "memory" or the PNG pattern)
  std::string connector;               // drm: the connector's kernel name; else empty
  std::int32_t width = 0, height = 0;  // the logical image (turned panels: swapped)
  std::int32_t mode_width = 0, mode_height = 0;  // the scan-out mode, unturned
  PixelFormat format = PixelFormat::xrgb8888;    // of the logical image and of the scan-out buffers
  Rotation rotation = Rotation::none;
  PresentMode present = PresentMode::vsync;
  TargetKind target = TargetKind::cpu;
  std::uint32_t refresh_mhz = 0;     // refresh rate in millihertz (59940 = 59.94 Hz); 0: unknown
  std::int32_t buffer_count = 0;     // scan-out buffers
  std::size_t bytes_per_buffer = 0;  // one scan-out buffer: pitch x mode height
  std::size_t shadow_bytes = 0;      // the cached logical image (cpu targets), 0 if none
  // What the display holds for its frames: buffer_count x bytes_per_buffer + shadow_bytes.
  std::size_t memory_bytes() const { return std::size_t(buffer_count) * bytes_per_buffer + shadow_bytes; }
  // One refresh in nanoseconds; 0 when the rate is unknown.
  std::int64_t refresh_period_ns() const {
    return refresh_mhz ? std::int64_t(1'000'000'000'000) / std::int64_t(refresh_mhz) : 0;
  }
};

class Display {
 public:
  virtual ~Display() = default;

  virtual const DisplayInfo& info() const = 0;

  // The next frame's target. Waits while no buffer is free (the previous
  // flip not yet done), at most the desc's flip_timeout_ms (timed_out), and
  // dispatches the events it waited for. device_lost when the output is gone.
  // The target stays valid until present(). Calling acquire twice without a
  // present in between is a caller's bug (FACET_CHECK).
  virtual Result<Target> acquire() = 0;

  // Queues the acquired frame for scan-out and returns without waiting for
  // the flip. device_lost when the output is gone.
  virtual Status present(const PresentDesc& desc = {}) = 0;

  // Whether acquire() would return without waiting for a flip.
  virtual bool target_ready() const = 0;

  virtual FlipTiming timing() const = 0;

  // An fd that becomes readable when the display has events (DRM page-flip
  // events), for the loop's poll() set; -1 when the display has none.
  virtual int event_fd() const = 0;
  // Handles the events that are there (never blocks). device_lost when the
  // output is gone.
  virtual Status dispatch_events() = 0;

  // Turns the output off (on = false: DPMS off, a blanked panel) or back on.
  // While it is off, acquire and present go on working and nothing reaches
  // the screen, so the loop treats an off display as a live one. unsupported
  // where the driver has no way to do it (the caller may draw black instead).
  virtual Status set_power(bool on);
  virtual bool powered() const { return true; }
};

// The names of the enums, as the config keys and the --display flag spell them.
const char* present_mode_name(PresentMode mode);
std::optional<PresentMode> parse_present_mode(std::string_view name);

// "preferred", "current", "WxH" or "WxH@Hz" (W, H 1..16384, Hz 1..1000);
// invalid_argument naming the text otherwise.
Result<ModeRequest> parse_mode_request(std::string_view text);
std::string mode_request_text(const ModeRequest& mode);

// Checks the fields every driver shares: buffers 2 or 3, a known format or
// undefined, flip_timeout_ms 1..60000. invalid_argument naming the field.
Status validate_display_desc(const DisplayDesc& desc);

}  // namespace facet::display

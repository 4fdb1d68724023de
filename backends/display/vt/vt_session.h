// The console around a full-screen program: while a VtSession lives, its VT
// is in KD_GRAPHICS (the console draws nothing over the scan-out and its
// cursor is off), with the keyboard in K_OFF (keys go to evdev readers only,
// never typed into the shell below), and the text cursor hidden; on close,
// and so on the exit a SIGINT or SIGTERM makes through the loop's quit, the
// mode, the keyboard mode and the cursor are put back as they were found.
//
// Where the process owns its VT (its stdin is /dev/ttyN), switching to
// another VT (Ctrl+Alt+Fn) is the process's to allow: VT_SETMODE VT_PROCESS,
// and the kernel's release and acquire signals (SIGUSR1, SIGUSR2) read from a
// signalfd in the loop's poll set, never in a handler. On release the
// `release` callback runs (drop DRM master: the other VT's console or
// compositor needs it) and VT_RELDISP lets the switch go on; on acquire the
// `acquire` callback runs (set master, modeset, redraw) after VT_ACKACQ.
// Where the VT is only the one in front (/dev/tty0: a service started
// without a tty) the console mode is kept but switching is left to the
// kernel; where there is no VT at all (no /dev/tty0, a serial console, a
// container) an info line says so and the session does nothing.
//
// Open it on the main thread before other threads start, as the event loop
// (SIGUSR1 and SIGUSR2 are blocked for the signalfd).
#pragma once

#include <signal.h>

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "backends/display/vt/vt_tty.h"
#include "runtime/core/error.h"
#include "runtime/loop/event_source.h"

namespace facet::vt {

// display.vt: automatic takes the process's VT, else the one in front, else
// none; off touches no console.
enum class VtUse : std::uint8_t { automatic = 0, off };

struct VtLog {
  void (*write)(void* user, std::string_view line) = nullptr;  // nullptr: stderr
  void* user = nullptr;
};

struct VtSessionDesc {
  VtUse use = VtUse::automatic;
  // The VT to take; empty: stdin where it is a VT, else /dev/tty0's. A VT
  // named here is the process's own (it handles switching).
  std::string tty;
  loop::EventSource* events = nullptr;    // where the switch signals are read; null: no switching
  void (*release)(void* user) = nullptr;  // the VT goes to the back: drop DRM master, stop flipping
  void (*acquire)(void* user) = nullptr;  // the VT is in front again: set master, show frames
  void* user = nullptr;
  VtLog log;
};

class VtSession {
 public:
  // device_unavailable naming the tty and the ioctl that failed (KDSETMODE
  // needs the tty's owner or CAP_SYS_TTY_CONFIG); a missing VT is no error.
  static Result<std::unique_ptr<VtSession>> open(const VtSessionDesc& desc);
  VtSession(const VtSession&) = delete;
  VtSession& operator=(const VtSession&) = delete;
  ~VtSession();

  VtOwner owner() const { return owner_; }
  const std::string& tty() const { return path_; }  // empty: none
  bool switching() const { return signal_fd_ >= 0; }
  bool in_front() const { return in_front_; }  // false between a release and the next acquire

 private:
  explicit VtSession(const VtSessionDesc& desc) : desc_(desc) {}
  Status find_vt();
  Status enter_graphics();
  Status take_switching();
  static void on_signal(int fd, std::uint32_t ready, void* user);
  void handle_signal(int signal);
  void restore();
  void log(const std::string& line) const;

  VtSessionDesc desc_;
  VtOwner owner_ = VtOwner::none;
  std::string path_;
  int fd_ = -1;
  bool close_fd_ = false;  // opened here (not stdin)
  int saved_kd_mode_ = -1;
  int saved_kb_mode_ = -1;
  bool graphics_ = false;
  bool process_mode_ = false;
  int signal_fd_ = -1;
  std::int32_t signal_watch_ = -1;
  sigset_t old_mask_{};
  bool restore_mask_ = false;
  bool in_front_ = true;
};

}  // namespace facet::vt

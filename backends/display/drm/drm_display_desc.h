// What the DRM/KMS dumb-buffer display is asked to drive: the display
// interface's DisplayDesc (card, connector, mode, rotation, format, present,
// buffers, flip timeout: the device configuration's display keys), whether it
// presents with atomic commits or legacy page flips, and the
// log callback every candidate card, connector, CRTC, mode and format is
// reported to.
#pragma once

#include <string_view>

#include "backends/display/display.h"
#include "backends/display/drm/drm_panel_orientation.h"
#include "backends/display/vt/vt_session.h"

namespace facet::drm {

// One line for the tools to print ("/dev/dri/card0: ..."), called only from
// the thread that opens and presents, never from a signal handler.
struct DrmLog {
  void (*write)(void* user, std::string_view line) = nullptr;  // nullptr: stderr
  void* user = nullptr;
};

// The DRM meaning of DisplayDesc's fields:
// - device: /dev/dri/cardN or a /dev/dri/by-path/... link to one; empty:
//   every /dev/dri/card* in turn, the first with the connector asked for;
// - connector: the kernel name ("HDMI-A-1", "Virtual-1"); empty: the card's
//   first connected connector;
// - mode: preferred (the connector's preferred mode, else its first), current
//   (the CRTC's mode and framebuffer as they are: no modeset), WxH[@Hz];
// - format: one the CRTC's primary plane offers; undefined: the first of
//   XRGB8888, ARGB8888, ABGR8888, RGB565, BGR565 it offers (current: the
//   format of the framebuffer found, which a page flip may not change);
// - atomic: how frames are presented (below);
// - present: vsync waits at acquire while both (all three) buffers are taken;
//   mailbox replaces a frame that waits for the queued flip; immediate flips
//   with DRM_MODE_PAGE_FLIP_ASYNC where the card has DRM_CAP_ASYNC_PAGE_FLIP
//   (vsync otherwise, logged).
// The present path: automatic takes atomic commits where the card accepts
// DRM_CLIENT_CAP_ATOMIC and has the properties they set (legacy page flips
// otherwise, and for present immediate on a card with
// DRM_CAP_ASYNC_PAGE_FLIP: an atomic commit may not be async before Linux
// 6.8); on fails where atomic is refused; off always flips the legacy way.
enum class AtomicUse { automatic, on, off };

// The panel orientation: where the connector has a "panel orientation"
// property, the display draws turned by it and then by display.rotation
// (drm_panel_orientation.h); `panel_orientation` false ignores the property.
// `properties` is where it is read (unset: the card).
//
// Power (Display::set_power): dpms turns the output off through the
// connector's DPMS property (legacy) or the CRTC's ACTIVE (atomic), the mode
// kept; black shows a black frame and keeps it there, for panels that ignore
// DPMS (their backlight stays on). dpms falls back to black where the driver
// refuses it.
enum class PowerOff { dpms, black };

// Hotplug (`hotplug` true): the display follows its connector. The kernel's
// uevents (drm_uevent.h) are read from event_fd()'s poll, and each acquire
// checks the connector as part 1's display does; a connector that goes away
// leaves the display headless inside (frames paced at the mode's rate, shown
// nowhere, counted as dropped) instead of device_lost, and when it comes back
// its modes are read again, the mode chosen again by the same request (a new
// monitor may give a new size: info() changes with it), and a modeset shows
// frames again. false: a lost connector answers device_lost.

struct DrmDisplayDesc {
  display::DisplayDesc display;
  AtomicUse atomic = AtomicUse::automatic;
  DrmLog log;
  bool panel_orientation = true;
  ConnectorProperties properties;
  PowerOff power_off = PowerOff::dpms;
  bool hotplug = false;
  // The console (display.vt): automatic opens a vt::VtSession with the
  // display (KD_GRAPHICS, keyboard off, put back when the display closes,
  // after the CRTC), for programs without a frame loop to switch VTs
  // through; off leaves it to the program (or to nobody).
  vt::VtUse vt = vt::VtUse::off;
};

}  // namespace facet::drm

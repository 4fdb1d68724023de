// facet::drm_display: the DRM/KMS dumb-buffer display for the software
// backend, a facet::display::Display (display.h). It opens the card by its
// connected connector, sets the mode once (none for `mode current`), keeps 2
// or 3 dumb buffers and a cached shadow image the backend renders into, and
// presents a frame by copying the shadow into the buffer acquire chose
// (turned for a rotated panel; nothing is copied when bands went straight to
// it) and a page flip with an event: an atomic commit of the primary plane's
// FB_ID where the card has atomic modesetting (drm_atomic.h), else
// drmModePageFlip with DRM_MODE_PAGE_FLIP_EVENT; never a modeset per frame. The wait for a flip's event is at the top
// of the next frame (acquire), bounded by flip_timeout_ms; events are read with drmHandleEvent when the card's fd is
// readable. A third buffer holds a frame presented while a flip is queued; it is flipped to when that flip's event
// comes. A connector that goes away answers device_lost, checked at each acquire and on a failed flip. Closing puts the
// CRTC back as it was found.
#pragma once

#include <xf86drmMode.h>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "backends/display/display.h"
#include "backends/display/drm/drm_atomic.h"
#include "backends/display/drm/drm_card.h"
#include "backends/display/drm/drm_display_desc.h"
#include "backends/display/drm/drm_dumb_buffer.h"
#include "backends/display/drm/drm_output.h"
#include "backends/display/drm/drm_uevent.h"
#include "runtime/core/error.h"

namespace facet::drm {

// What the kernel side was chosen to be, beside DisplayInfo: for logs and tests.
struct DrmOutputInfo {
  std::string path;  // as named or found (a by-path link stays as named)
  std::uint32_t connector_id = 0;
  CrtcChoice crtc;
  drmModeModeInfo mode{};
  std::uint32_t plane_id = 0;           // the CRTC's primary plane
  bool modeset = false;                 // false: `mode current` kept the CRTC's mode and framebuffer
  bool atomic = false;                  // presents with atomic commits; false: legacy page flips
  std::string panel_orientation;        // the connector's "panel orientation" honoured; empty: none
  PowerOff power_off = PowerOff::dpms;  // how set_power(false) darkens: black where DPMS was refused
  std::uint32_t framebuffers[3] = {};   // the dumb buffers' framebuffer ids
  struct {
    bool uevents = false;           // the uevent socket is in event_fd()'s poll
    std::uint64_t card_events = 0;  // uevents that named this card's hotplug
    std::uint64_t lost = 0, returned = 0, new_modes = 0;
  } hotplug;
};

class DrmDisplay final : public display::Display {
 public:
  // Opens, chooses, modesets (unless mode current): invalid_argument for a
  // bad desc, device_unavailable or unsupported naming the card and step.
  static Result<std::unique_ptr<DrmDisplay>> open(const DrmDisplayDesc& desc);
  DrmDisplay(const DrmDisplay&) = delete;
  DrmDisplay& operator=(const DrmDisplay&) = delete;
  ~DrmDisplay() override;

  const display::DisplayInfo& info() const override { return info_; }
  const DrmOutputInfo& output() const { return output_; }
  Result<display::Target> acquire() override;
  Status present(const display::PresentDesc& desc = {}) override;
  bool target_ready() const override;
  display::FlipTiming timing() const override;
  // The card's fd; with hotplug, an epoll fd over it and the uevent socket.
  int event_fd() const override { return events_.get() >= 0 ? events_.get() : card_.fd.get(); }
  Status dispatch_events() override;
  // Off: the flips queued are waited for, then DPMS off (or a black frame);
  // while off, acquire gives a buffer once a refresh and present shows
  // nothing (the frame counts as dropped), so no flip reaches an inactive
  // CRTC. On: the next present flips again (drm_display_power.cpp).
  Status set_power(bool on) override;
  bool powered() const override { return powered_; }
  // VT switching (backends/display/vt's release and acquire): suspend waits
  // for the flips queued and drops DRM master, the frames then go nowhere as
  // while off; resume sets master again and modesets (the other VT's console
  // or compositor changed the CRTC), and frames are shown again.
  Status suspend();
  Status resume();
  bool suspended() const { return suspended_; }

 private:
  explicit DrmDisplay(OpenCard card) : card_(std::move(card)) {}
  Status choose_output(const DrmDisplayDesc& desc);
  void choose_rotation(const DrmDisplayDesc& desc);
  Status choose_mode_and_format(const display::DisplayDesc& desc, const std::vector<std::uint32_t>& formats);
  Status keep_current_mode(PixelFormat& wanted);
  Status create_buffers(const display::DisplayDesc& desc);
  Status choose_present_path(const DrmDisplayDesc& desc);
  bool async_flips_wanted(const DrmDisplayDesc& desc) const;
  void choose_flip_flags(display::PresentMode present);
  Status set_mode();
  Status set_mode_legacy();
  Status queue_flip(std::uint32_t framebuffer);
  Status connector_present();
  Status wait_for_flip();
  Status flip(int buffer);
  Status lost_or(Error error);
  int free_buffer() const;
  RotatedOutput output_of(int buffer) const;
  void on_flip(unsigned int sequence, unsigned int seconds, unsigned int microseconds);
  void restore_crtc();
  bool shows_frames() const { return powered_ && connected_ && !suspended_; }
  void set_mode_info();
  Status open_hotplug();
  void read_uevents();
  Status follow_connector(bool probe);
  void lose_connector();
  Status connector_returned(bool probe);
  Status take_new_mode(const drmModeModeInfo& mode);
  Status settle_flips();
  Status set_dpms(bool on);
  Status set_dpms_legacy(bool on);
  Status show_black(int buffer);
  void wait_one_refresh();
  Status present_unshown(int buffer);
  static void page_flip_handler(int fd, unsigned int sequence, unsigned int seconds, unsigned int microseconds,
                                void* user);
  int fd() const { return card_.fd.get(); }

  OpenCard card_;
  std::unique_ptr<AtomicOutput> atomic_;  // null: legacy page flips; closed before the card
  DrmLog log_;
  display::DisplayInfo info_;
  DrmOutputInfo output_;
  display::FlipTiming timing_;
  std::uint32_t flip_flags_ = DRM_MODE_PAGE_FLIP_EVENT;
  std::int32_t flip_timeout_ms_ = 1000;
  CrtcState saved_;
  std::uint32_t fb_width_ = 0, fb_height_ = 0, origin_x_ = 0, origin_y_ = 0;
  std::vector<std::unique_ptr<DumbBuffer>> buffers_;
  std::vector<std::uint64_t> buffer_frames_;      // the frame number each buffer holds
  std::vector<std::int64_t> buffer_acquired_ns_;  // when its frame's acquire returned
  std::vector<std::uint32_t> shadow_;             // 32-bit words: aligned for every format
  std::int32_t shadow_stride_ = 0;
  std::uint64_t next_frame_ = 1;
  int acquired_ = -1;  // the buffer acquire chose, until present
  int front_ = -1;     // scanned out now (-1: the framebuffer found, mode current)
  int pending_ = -1;   // flipped to, its event not yet read
  int ready_ = -1;     // presented, waiting for the pending flip's event
  bool flip_ready_ = false;
  bool powered_ = true;
  bool suspended_ = false;
  bool black_due_ = false;               // powered off by black frames, the black one not yet flipped
  std::int64_t unshown_present_ns_ = 0;  // the last present while nothing is shown
  display::DisplayDesc display_desc_;    // the mode request and buffer count, for a connector that returns
  bool hotplug_ = false;
  bool connected_ = true;
  bool reprobe_ = false;  // a uevent named this card
  std::optional<UeventSocket> uevents_;
  CardFd events_;                           // epoll over the card and the uevent socket; -1 without hotplug
  std::unique_ptr<vt::VtSession> console_;  // desc.vt automatic; closed after the CRTC is put back
};

}  // namespace facet::drm

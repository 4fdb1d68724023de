// facet::gbm_display: DRM/KMS through GBM and EGL, for the GLES2 backend: a
// facet::display::Display whose targets are of the egl kind (display.h). The
// card, connector, CRTC, primary plane, mode and format are chosen by the DRM
// display's selection code (drm_card.h, drm_output.h, drm_choice.h); a
// gbm_surface of the mode's size is rendered into through an EGL window
// surface (gbm_egl.h). present() ends the frame with eglSwapBuffers, locks the
// buffer object it finished and queues one page flip to it with
// DRM_MODE_PAGE_FLIP_EVENT (the first frame sets the mode first, then flips,
// so that every frame has its event). A buffer object goes back to the
// surface (gbm_surface_release_buffer) once the flip that replaced it has
// come; each one's framebuffer is made once and kept with it
// (gbm_framebuffers.h). Double buffered: acquire waits for the queued flip's
// event, at most flip_timeout_ms (timed_out), so present mode vsync is what
// every request gets (mailbox and immediate are logged as such). A connector
// that goes away answers device_lost. Closing puts the CRTC back as found.
//
// The EGL context is the display's: the GLES2 backend draws with it
// (gles2::EglTargetContext over Target::egl), turned by info().rotation.
#pragma once

#include <gbm.h>

#include <cstdint>
#include <memory>

#include "backends/display/display.h"
#include "backends/display/drm/drm_card.h"
#include "backends/display/drm/drm_display_desc.h"
#include "backends/display/drm/drm_output.h"
#include "backends/display/gbm/gbm_egl.h"
#include "backends/display/gbm/gbm_framebuffers.h"
#include "runtime/core/error.h"

namespace facet::gbm {

// What was chosen and done, beside DisplayInfo: for logs and tests.
struct GbmOutputInfo {
  std::uint32_t connector_id = 0;
  drm::CrtcChoice crtc;
  drmModeModeInfo mode{};
  FramebufferCounts framebuffers;      // made once per buffer object, removed with it
  std::uint64_t buffers_released = 0;  // buffer objects given back after their flip
};

class GbmDisplay final : public display::Display {
 public:
  // Opens the card (desc.display: device, connector, mode, rotation, format,
  // flip timeout; desc.atomic is not used: legacy page flips), makes the GBM
  // device and surface and EGL on them. invalid_argument for a bad desc;
  // device_unavailable or unsupported naming the card and the step.
  static Result<std::unique_ptr<GbmDisplay>> open(const drm::DrmDisplayDesc& desc);
  GbmDisplay(const GbmDisplay&) = delete;
  GbmDisplay& operator=(const GbmDisplay&) = delete;
  ~GbmDisplay() override;

  const display::DisplayInfo& info() const override { return info_; }
  const GbmOutputInfo& output() const { return output_; }
  Result<display::Target> acquire() override;
  Status present(const display::PresentDesc& desc = {}) override;
  bool target_ready() const override { return pending_ == nullptr; }
  display::FlipTiming timing() const override;
  int event_fd() const override { return card_.fd.get(); }
  Status dispatch_events() override;

 private:
  explicit GbmDisplay(drm::OpenCard card) : card_(std::move(card)) {}
  Status choose_output(const drm::DrmDisplayDesc& desc);
  Status choose_mode_and_format(const display::DisplayDesc& desc, const drm::PrimaryPlane& plane);
  Result<PixelFormat> choose_scanout_format(PixelFormat wanted, const drm::PrimaryPlane& plane) const;
  void fill_info(const display::DisplayDesc& desc, PixelFormat format);
  Status create_surface();
  Status set_mode(std::uint32_t framebuffer);
  Status flip_to(gbm_bo* bo);
  Status wait_for_flip();
  Status connector_present();
  Status lost_or(Error error);
  void on_flip(unsigned int sequence, unsigned int seconds, unsigned int microseconds);
  static void page_flip_handler(int fd, unsigned int sequence, unsigned int seconds, unsigned int microseconds,
                                void* user);
  void restore_crtc();
  int fd() const { return card_.fd.get(); }

  drm::OpenCard card_;
  drm::DrmLog log_;
  display::DisplayInfo info_;
  GbmOutputInfo output_;
  display::FlipTiming timing_;
  drm::CrtcState saved_;
  std::int32_t flip_timeout_ms_ = 1000;
  gbm_device* device_ = nullptr;
  gbm_surface* surface_ = nullptr;
  std::unique_ptr<GbmEgl> egl_;
  bool mode_set_ = false;
  bool acquired_ = false;
  gbm_bo* front_ = nullptr;    // scanned out now
  gbm_bo* pending_ = nullptr;  // flipped to, its event not yet read
  std::uint64_t next_frame_ = 1;
  std::uint64_t pending_frame_ = 0;
  std::int64_t acquired_ns_ = 0;  // when the pending frame's acquire returned
};

}  // namespace facet::gbm

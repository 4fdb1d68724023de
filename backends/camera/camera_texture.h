// A camera as a texture any material can use: V4L2 capture (v4l2_camera.h),
// the CPU conversion (frame_convert.h; MJPEG through mjpeg_decoder.h) and the
// backend contract's dynamic texture, updated in place (Backend::update_texture),
// so it works the same on the software and GLES2 backends.
//
// Faults never stop the program: a camera that is missing, cannot give the
// format, or goes away mid-stream (ENODEV from VIDIOC_DQBUF, POLLERR on its fd)
// leaves a placeholder in the texture (a magenta and grey checkerboard), one
// warning naming the device and why, and a retry every retry_ns; the camera is
// picked up again when it comes back. The texture is the configured size, and a
// camera that gives another size is a format it cannot do.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "backends/camera/v4l2_camera.h"
#include "runtime/backend/backend.h"
#include "runtime/loop/event_source.h"

namespace facet::camera {

// Where warnings go: write(user, line), or stderr ("facet camera: ...") when null.
struct CameraLog {
  void (*write)(void* user, const std::string& line) = nullptr;
  void* user = nullptr;
};

struct CameraTextureDesc {
  V4l2CameraDesc camera;
  TextureFormat format = TextureFormat::rgba8;  // rgba8 or rgb565
  std::int64_t retry_ns = 1'000'000'000;        // between tries to open a camera that is not there
  CameraLog log;
  // Where the camera's fd is watched (the frame loop's poll set), or null; it
  // must outlive the camera texture.
  loop::EventSource* events = nullptr;
};

// What the texture shows.
enum class CameraState : std::uint8_t { placeholder = 0, live };

class CameraTexture {
 public:
  // Creates the texture (clamped, linear filters, sRGB, dynamic) and tries the
  // camera once (at now_ns). Fails only for what the camera cannot cause: a
  // descriptor out of range, the backend refusing the texture.
  static Result<std::unique_ptr<CameraTexture>> create(Backend& backend, const CameraTextureDesc& desc,
                                                       std::int64_t now_ns);
  ~CameraTexture();
  CameraTexture(const CameraTexture&) = delete;
  CameraTexture& operator=(const CameraTexture&) = delete;

  TextureHandle texture() const { return texture_; }
  // Once a frame, outside begin_frame/end_frame: the newest frame converted into
  // the texture, if one came; the camera tried again when it is not there and
  // its retry is due. Fails only when the backend refuses the update.
  Status update(std::int64_t now_ns);

  CameraState state() const { return state_; }
  // Why the placeholder shows (empty while live).
  const std::string& fault() const { return fault_; }
  // The open camera, or null.
  const V4l2Camera* camera() const { return camera_.get(); }
  std::uint32_t last_sequence() const { return last_sequence_; }  // of the frame shown last
  std::uint64_t frames_shown() const { return frames_shown_; }
  std::uint64_t reconnects() const { return reconnects_; }  // times the camera was picked up again
  // Frames that did not convert (a corrupt MJPEG frame, a short buffer): the
  // texture kept the frame before; the first one is warned.
  std::uint64_t frames_skipped() const { return frames_skipped_; }

 private:
  struct Decoder;
  CameraTexture(Backend& backend, const CameraTextureDesc& desc);
  void try_open(std::int64_t now_ns);
  Status show_placeholder(const std::string& why, std::int64_t now_ns);
  Status show_frame();
  void close_camera();
  static void on_ready(int fd, std::uint32_t ready, void* user);

  Backend& backend_;
  CameraTextureDesc desc_;
  TextureHandle texture_;
  std::vector<std::uint8_t> texels_;  // one converted frame, sized once
  std::vector<std::uint8_t> placeholder_;
  std::unique_ptr<Decoder> decoder_;  // MJPEG: the decoder and its Y'CbCr frame, made once
  std::unique_ptr<V4l2Camera> camera_;
  std::int32_t watch_ = -1;  // the fd's id in desc_.events
  bool hung_up_ = false;     // POLLERR/POLLHUP seen on the fd
  CameraState state_ = CameraState::placeholder;
  std::string fault_;
  std::int64_t retry_at_ns_ = 0;
  bool ever_live_ = false;
  std::uint32_t last_sequence_ = 0;
  std::uint64_t frames_shown_ = 0, reconnects_ = 0, frames_skipped_ = 0;
};

}  // namespace facet::camera

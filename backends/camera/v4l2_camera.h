// facet::camera's V4L2 capture, through the kernel's interface alone
// (linux/videodev2.h; FACET_WITH_V4L2): a capture node found by path or by its
// driver or card name, the format set with VIDIOC_S_FMT and then taken as the
// driver gave it (size, bytesperline, sizeimage, field, colorimetry), mmap
// streaming, and latest-frame semantics: each take drains every filled buffer
// with non-blocking VIDIOC_DQBUF, keeps the newest and queues the others again,
// so a frame shown is never older than one shown before, and the frames skipped
// are counted by the gaps in the driver's sequence numbers. Nothing is
// allocated per frame: a frame is read where the driver wrote it.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "backends/camera/frame_convert.h"
#include "backends/camera/ycbcr_rule.h"
#include "runtime/core/error.h"

namespace facet::camera {

// Four characters, as V4L2 spells a pixel format ("YUYV", "NV12", "MJPG").
constexpr std::uint32_t fourcc(const char (&code)[5]) {
  return std::uint32_t(std::uint8_t(code[0])) | std::uint32_t(std::uint8_t(code[1])) << 8 |
         std::uint32_t(std::uint8_t(code[2])) << 16 | std::uint32_t(std::uint8_t(code[3])) << 24;
}

struct V4l2CameraDesc {
  // A node ("/dev/video0"; starts with '/'), or the driver or card name
  // VIDIOC_QUERYCAP reports ("vivid", "uvcvideo"), tried on /dev/video0..63.
  std::string device;
  std::uint32_t fourcc = camera::fourcc("YUYV");  // YUYV, NV12 or MJPG
  std::uint32_t width = 640, height = 480;
  std::uint32_t fps = 30;     // asked with VIDIOC_S_PARM; a driver without it keeps its own rate
  std::uint32_t buffers = 4;  // 2..8 asked; the driver may give more
};

// What the driver agreed to.
struct CameraFormat {
  std::string path, driver, card;
  std::uint32_t fourcc = 0, width = 0, height = 0;
  std::uint32_t bytes_per_line = 0, size_image = 0;  // as VIDIOC_S_FMT returned them
  std::uint32_t field = 0;                           // enum v4l2_field
  bool mjpeg = false;                                // frames are JPEG images (then decoded to ycbcr444)
  FrameLayout layout = FrameLayout::yuyv;            // of a frame as the camera layer converts it
  YcbcrEncoding encoding = YcbcrEncoding::bt601;
  Quantization quantization = Quantization::limited;
  std::uint32_t buffers = 0;  // mapped
};

struct CameraFrame {
  const std::uint8_t* bytes = nullptr;  // in the mapped buffer, until the next take_latest
  std::size_t size = 0;                 // the buffer's bytesused
  std::uint32_t sequence = 0;           // the driver's frame count
  std::int64_t timestamp_ns = 0;        // when the driver captured it (its clock, usually CLOCK_MONOTONIC)
};

struct CaptureCounts {
  std::uint64_t frames = 0;   // frames taken
  std::uint64_t dropped = 0;  // frames never taken: the sequence's gaps (drained past, or the driver's own drops)
  std::uint64_t errors =
      0;  // buffers flagged V4L2_BUF_FLAG_ERROR, or not newer than the frame shown: queued again unseen
};

class V4l2Camera {
 public:
  // The node opened (O_NONBLOCK), the format set and checked, the buffers
  // mapped and queued, streaming on. file_not_found when no node matches,
  // unsupported when the driver gives a format facet cannot convert (another
  // pixel format, an odd size, fields apart), device_unavailable for a failed
  // ioctl or mmap; each message names the node and the call.
  static Result<std::unique_ptr<V4l2Camera>> open(const V4l2CameraDesc& desc);
  ~V4l2Camera();
  V4l2Camera(const V4l2Camera&) = delete;
  V4l2Camera& operator=(const V4l2Camera&) = delete;

  // The node's fd, for the loop's poll set (readable: a frame is filled;
  // POLLERR: unplugged).
  int fd() const;
  const CameraFormat& format() const;

  // Drains the filled buffers to the newest and holds it as frame(), queueing
  // the one held before. true when a newer frame is held, false when none came.
  // device_lost (ENODEV, EIO: unplugged) or device_unavailable, naming the node.
  Result<bool> take_latest();
  const CameraFrame& frame() const;
  const CaptureCounts& counts() const;

 private:
  struct State;
  explicit V4l2Camera(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

}  // namespace facet::camera

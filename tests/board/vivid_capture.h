// Video capture from vivid (the kernel's virtual video test driver) by mmap
// streaming: the capture node found by its driver name (no udev, so
// /dev/video0..15 are tried in turn), a format set, buffers mapped and queued,
// and frames dequeued.
#pragma once

#include "tests/board/board_device.h"

#include <linux/videodev2.h>

#include <cstdint>
#include <string>
#include <vector>

namespace facet::board {

class VideoCapture {
 public:
  // Opens the first capture node whose driver is `driver`; error() if none.
  explicit VideoCapture(const std::string& driver);
  VideoCapture(const VideoCapture&) = delete;
  VideoCapture& operator=(const VideoCapture&) = delete;
  ~VideoCapture();

  const std::string& error() const { return error_; }
  const std::string& path() const { return path_; }
  // Sets the format; false (and error()) when the driver refuses it. format()
  // is what the driver chose.
  bool set_format(std::uint32_t width, std::uint32_t height, std::uint32_t fourcc);
  const v4l2_pix_format& format() const { return format_.fmt.pix; }
  // Maps and queues `count` buffers and starts streaming.
  bool start(unsigned int count);
  // The bytes of the next frame, copied out, and its buffer queued again.
  bool next_frame(std::vector<std::uint8_t>& frame, int timeout_ms);

 private:
  bool fail(const std::string& what);
  struct Mapping {
    void* address = nullptr;
    std::size_t length = 0;
  };
  UniqueFd fd_;
  std::string path_;
  std::string error_;
  v4l2_format format_{};
  std::vector<Mapping> buffers_;
  bool streaming_ = false;
};

}  // namespace facet::board

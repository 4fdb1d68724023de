// Reading a CRTC's CRCs from DRM's debugfs files (drm_crc_capture.h).
#include "tests/board/drm_crc_capture.h"

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cstdio>

namespace facet::board {

CrcCapture::CrcCapture(int minor, int crtc_index, const std::string& source) {
  const std::string folder =
      "/sys/kernel/debug/dri/" + std::to_string(minor) + "/crtc-" + std::to_string(crtc_index) + "/crc";
  error_ = write_text(folder + "/control", source);
  if (!error_.empty()) {
    return;
  }
  data_path_ = folder + "/data";
  data_ = UniqueFd(::open(data_path_.c_str(), O_RDONLY | O_CLOEXEC));
  if (!data_.valid()) {
    error_ = errno_message("open " + data_path_);
  }
}

std::optional<FrameCrc> CrcCapture::next(int timeout_ms) {
  pollfd ready{data_.get(), POLLIN, 0};
  if (::poll(&ready, 1, timeout_ms) != 1) {
    error_ = "no CRC line from " + data_path_ + " within " + std::to_string(timeout_ms) + " ms";
    return std::nullopt;
  }
  // One read gives one whole line, its newline and a NUL.
  char line[128] = {};
  const ssize_t length = ::read(data_.get(), line, sizeof line - 1);
  FrameCrc entry;
  if (length <= 0 || std::sscanf(line, "0x%x 0x%x", &entry.frame, &entry.crc) != 2) {
    error_ = errno_message("read of a CRC line from " + data_path_ + " ('" + std::string(line) + "')");
    return std::nullopt;
  }
  return entry;
}

}  // namespace facet::board

// The CRCs a DRM driver computes of what a CRTC scans out, read from debugfs:
// writing the source ("auto" for vkms) to dri/<minor>/crtc-<index>/crc/control
// chooses it, opening crc/data starts the capture, and each line read from it
// is "0x<frame> 0x<crc>" (drm_debugfs_crc.c), one a composed frame.
#pragma once

#include "tests/board/board_device.h"

#include <cstdint>
#include <optional>
#include <string>

namespace facet::board {

struct FrameCrc {
  std::uint32_t frame = 0;
  std::uint32_t crc = 0;
};

class CrcCapture {
 public:
  // Starts capturing the CRTC's CRCs from `source`; error() says why not.
  CrcCapture(int minor, int crtc_index, const std::string& source);
  const std::string& error() const { return error_; }
  // The next frame's CRC, or nullopt (and error() set) when none came in time.
  std::optional<FrameCrc> next(int timeout_ms);

 private:
  std::string data_path_;
  UniqueFd data_;
  std::string error_;
};

}  // namespace facet::board

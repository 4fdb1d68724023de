// Opening the DRM card to drive: the node named (/dev/dri/cardN or a
// /dev/dri/by-path link), or every /dev/dri/card* in turn, never a number
// guessed. A node that is not a primary node, a card without KMS (a
// render-only GPU), a card without connectors or without the connector asked
// for is passed over with its reason logged; a node that cannot be opened for
// want of permission names the node and the `video` group.
#pragma once

#include <xf86drmMode.h>

#include <cstdint>
#include <string>
#include <vector>

#include "backends/display/drm/drm_display_desc.h"
#include "runtime/core/error.h"

namespace facet::drm {

// A file descriptor owned by one object (a card, an epoll set, a socket).
class CardFd {
 public:
  CardFd() = default;
  explicit CardFd(int fd) : fd_(fd) {}
  CardFd(CardFd&& other) noexcept : fd_(other.fd_) { other.fd_ = -1; }
  CardFd& operator=(CardFd&& other) noexcept;
  CardFd(const CardFd&) = delete;
  CardFd& operator=(const CardFd&) = delete;
  ~CardFd();
  int get() const { return fd_; }

 private:
  int fd_ = -1;
};

// A connected connector of a card, with what the kernel lists for it.
struct ConnectorChoice {
  std::uint32_t id = 0;
  std::string name;  // "Virtual-1"
  std::uint32_t current_encoder = 0;
  std::vector<std::uint32_t> encoders;
  std::vector<drmModeModeInfo> modes;
};

struct OpenCard {
  CardFd fd;
  std::string path;    // as named or found: /dev/dri/card0, /dev/dri/by-path/...
  std::string node;    // the node it is: /dev/dri/card0
  std::string driver;  // drmGetVersion's name ("vkms", "vc4")
  ConnectorChoice connector;
};

// Writes one line to the log (stderr without a callback).
void log_line(const DrmLog& log, const std::string& line);

// Why a card's node did not open, from open(2)'s errno: for EACCES and EPERM
// the node and the `video` group it usually belongs to (no udev seat here).
std::string open_failure_message(const std::string& path, int error);

// The card and connector to drive (desc.device and desc.connector), every
// candidate logged. device_unavailable with each candidate's reason when none
// fits; the node and the `video` group named when permission was denied.
Result<OpenCard> open_card(const DrmDisplayDesc& desc);

// DRM master of the card, which modesets and page flips need: the first
// opener is given it; otherwise drmSetMaster, which fails while another
// process (a compositor, X, another facet) holds it.
Status become_master(const OpenCard& card);

// Whether the connector is connected now, as the kernel last found it (no
// probe: DRM_IOCTL_MODE_GETCONNECTOR with room for one mode, as libdrm's
// drmModeGetConnectorCurrent does, and nothing allocated). A connector forced
// off through /sys/class/drm/<card>-<connector>/status reads disconnected.
Result<bool> connector_connected(int fd, std::uint32_t connector_id);

}  // namespace facet::drm

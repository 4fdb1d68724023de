// V4L2 capture by mmap streaming (v4l2_camera.h). References: the kernel's
// Documentation/userspace-api/media/v4l (VIDIOC_QUERYCAP, VIDIOC_S_FMT,
// VIDIOC_S_PARM, VIDIOC_REQBUFS, VIDIOC_QUERYBUF, VIDIOC_QBUF/DQBUF,
// VIDIOC_STREAMON) and videodev2.h's V4L2_MAP_*_DEFAULT macros.
#include "backends/camera/v4l2_camera.h"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

namespace facet::camera {
namespace {

constexpr int max_nodes = 64;

int xioctl(int fd, unsigned long request, void* argument) {
  int result;
  do {
    result = ::ioctl(fd, request, argument);
  } while (result != 0 && errno == EINTR);
  return result;
}

Error failure(ErrorCode code, const std::string& path, const std::string& what, int error) {
  return make_error(code, path + ": " + what + ": " + std::strerror(error));
}

std::string fourcc_text(std::uint32_t f) {
  std::string s;
  for (int i = 0; i < 4; ++i) s += char((f >> (8 * i)) & 0xFF);
  return s;
}

struct Mapping {
  void* address = MAP_FAILED;
  std::size_t length = 0;
};

// An open node and what QUERYCAP says of it; fd -1 where it is no streaming
// capture node (error: open's errno, or 0 for a node that is no such node).
struct Node {
  int fd = -1;
  std::string path, driver, card;
  int error = 0;
};

Node open_node(const std::string& path) {
  Node node{::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC), path, {}, {}, 0};
  if (node.fd < 0) {
    node.error = errno;
    return node;
  }
  v4l2_capability cap{};
  const std::uint32_t needed = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING;
  const bool usable =
      xioctl(node.fd, VIDIOC_QUERYCAP, &cap) == 0 &&
      ((cap.capabilities & V4L2_CAP_DEVICE_CAPS ? cap.device_caps : cap.capabilities) & needed) == needed;
  if (!usable) {
    ::close(node.fd);
    node.fd = -1;
    return node;
  }
  node.driver = reinterpret_cast<const char*>(cap.driver);
  node.card = reinterpret_cast<const char*>(cap.card);
  return node;
}

Result<Node> find_node(const std::string& device) {
  if (device.empty()) return make_error(ErrorCode::invalid_argument, "no device given (camera.device)");
  if (device[0] == '/') {
    Node node = open_node(device);
    if (node.fd >= 0) return node;
    if (node.error == ENOENT) return failure(ErrorCode::file_not_found, device, "cannot be opened", node.error);
    if (node.error == EACCES || node.error == EPERM)
      return failure(ErrorCode::device_unavailable, device,
                     "permission denied: the user must be in the node's group, usually `video` (ls -l " + device + ")",
                     node.error);
    if (node.error != 0) return failure(ErrorCode::device_unavailable, device, "cannot be opened", node.error);
    return make_error(ErrorCode::device_unavailable, device + ": not a streaming V4L2 capture node (VIDIOC_QUERYCAP)");
  }
  for (int n = 0; n < max_nodes; ++n) {
    Node node = open_node("/dev/video" + std::to_string(n));
    if (node.fd >= 0 && (node.driver == device || node.card == device)) return node;
    if (node.fd >= 0) ::close(node.fd);
  }
  return make_error(ErrorCode::file_not_found,
                    "no streaming capture node under /dev/video0..63 has the driver or card '" + device + "'");
}

// The colorimetry the driver reported, its defaults resolved as videodev2.h's
// V4L2_MAP_YCBCR_ENC_DEFAULT and V4L2_MAP_QUANTIZATION_DEFAULT say. xvYCC is
// BT.601's or BT.709's matrix; BT.2020 and SMPTE 240M are not converted.
Status set_colorimetry(const v4l2_pix_format& pix, CameraFormat& f) {
  if (f.mjpeg) {  // JFIF: BT.601's matrix, full range, whatever the fields say
    f.encoding = YcbcrEncoding::bt601;
    f.quantization = Quantization::full;
    return {};
  }
  std::uint32_t encoding = pix.ycbcr_enc;
  if (encoding == V4L2_YCBCR_ENC_DEFAULT) encoding = V4L2_MAP_YCBCR_ENC_DEFAULT(pix.colorspace);
  if (encoding == V4L2_YCBCR_ENC_601 || encoding == V4L2_YCBCR_ENC_XV601) {
    f.encoding = YcbcrEncoding::bt601;
  } else if (encoding == V4L2_YCBCR_ENC_709 || encoding == V4L2_YCBCR_ENC_XV709) {
    f.encoding = YcbcrEncoding::bt709;
  } else {
    return make_error(ErrorCode::unsupported, f.path + ": Y'CbCr encoding " + std::to_string(encoding) +
                                                  " (V4L2_YCBCR_ENC_*) is not BT.601 or BT.709");
  }
  std::uint32_t quantization = pix.quantization;
  if (quantization == V4L2_QUANTIZATION_DEFAULT)
    quantization = V4L2_MAP_QUANTIZATION_DEFAULT(false, pix.colorspace, encoding);
  f.quantization = quantization == V4L2_QUANTIZATION_FULL_RANGE ? Quantization::full : Quantization::limited;
  return {};
}

// VIDIOC_S_FMT, then the driver's answer taken as it is and checked.
Result<CameraFormat> set_format(const Node& node, const V4l2CameraDesc& desc) {
  v4l2_format fmt{};
  fmt.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  fmt.fmt.pix.width = desc.width;
  fmt.fmt.pix.height = desc.height;
  fmt.fmt.pix.pixelformat = desc.fourcc;
  fmt.fmt.pix.field = V4L2_FIELD_NONE;
  if (xioctl(node.fd, VIDIOC_S_FMT, &fmt) != 0)
    return failure(ErrorCode::device_unavailable, node.path, "VIDIOC_S_FMT " + fourcc_text(desc.fourcc), errno);
  const v4l2_pix_format& pix = fmt.fmt.pix;
  CameraFormat f;
  f.path = node.path;
  f.driver = node.driver;
  f.card = node.card;
  f.fourcc = pix.pixelformat;
  f.width = pix.width;
  f.height = pix.height;
  f.bytes_per_line = pix.bytesperline;
  f.size_image = pix.sizeimage;
  f.field = pix.field;
  if (f.fourcc == V4L2_PIX_FMT_YUYV) {
    f.layout = FrameLayout::yuyv;
  } else if (f.fourcc == V4L2_PIX_FMT_NV12) {
    f.layout = FrameLayout::nv12;
  } else if (f.fourcc == V4L2_PIX_FMT_MJPEG || f.fourcc == V4L2_PIX_FMT_JPEG) {
    f.mjpeg = true;
    f.layout = FrameLayout::ycbcr444;
    f.bytes_per_line = f.width * 3;  // of the decoded frame
  } else {
    return make_error(ErrorCode::unsupported, node.path + ": gives " + fourcc_text(f.fourcc) + " for " +
                                                  fourcc_text(desc.fourcc) + "; facet converts YUYV, NV12 and MJPG");
  }
  if (f.field != V4L2_FIELD_NONE && f.field != V4L2_FIELD_INTERLACED)
    return make_error(ErrorCode::unsupported, node.path + ": gives field order " + std::to_string(f.field) +
                                                  " (enum v4l2_field); facet takes whole frames");
  const FrameView whole{nullptr, 0, f.width, f.height, f.bytes_per_line, f.layout};
  if (frame_bytes(whole) == 0 || (!f.mjpeg && f.size_image < frame_bytes(whole)))
    return make_error(ErrorCode::unsupported, node.path + ": " + std::to_string(f.width) + "x" +
                                                  std::to_string(f.height) + ", " + std::to_string(pix.bytesperline) +
                                                  " bytes a line, sizeimage " + std::to_string(f.size_image) +
                                                  ": not a frame facet can convert");
  if (Status s = set_colorimetry(pix, f); !s) return s.error();
  return f;
}

// The frame rate, where the driver lets it be set (VIDIOC_S_PARM); one that
// cannot keeps its own.
void set_rate(int fd, std::uint32_t fps) {
  v4l2_streamparm parm{};
  parm.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  parm.parm.capture.timeperframe = {1, fps};
  xioctl(fd, VIDIOC_S_PARM, &parm);
}

}  // namespace

struct V4l2Camera::State {
  int fd = -1;
  CameraFormat format;
  std::vector<Mapping> buffers;
  bool streaming = false;
  CameraFrame frame;
  int held = -1;  // the buffer index frame() reads, or -1
  bool shown_any = false;
  CaptureCounts counts;

  ~State() {
    if (streaming) {
      int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
      xioctl(fd, VIDIOC_STREAMOFF, &type);
    }
    for (const Mapping& m : buffers) ::munmap(m.address, m.length);
    if (fd >= 0) ::close(fd);
  }

  Status queue(std::uint32_t index) {
    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    b.index = index;
    if (xioctl(fd, VIDIOC_QBUF, &b) == 0) return {};
    return failure(errno == ENODEV ? ErrorCode::device_lost : ErrorCode::device_unavailable, format.path, "VIDIOC_QBUF",
                   errno);
  }

  Status map_buffers(std::uint32_t count);
  Result<bool> dequeue(v4l2_buffer& b);
};

Status V4l2Camera::State::map_buffers(std::uint32_t count) {
  v4l2_requestbuffers request{};
  request.count = count;
  request.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  request.memory = V4L2_MEMORY_MMAP;
  if (xioctl(fd, VIDIOC_REQBUFS, &request) != 0)
    return failure(ErrorCode::device_unavailable, format.path, "VIDIOC_REQBUFS " + std::to_string(count), errno);
  if (request.count < 2)
    return make_error(ErrorCode::device_unavailable,
                      format.path + ": VIDIOC_REQBUFS gave " + std::to_string(request.count) + " buffers, 2 needed");
  buffers.reserve(request.count);
  for (std::uint32_t index = 0; index < request.count; ++index) {
    v4l2_buffer b{};
    b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    b.memory = V4L2_MEMORY_MMAP;
    b.index = index;
    if (xioctl(fd, VIDIOC_QUERYBUF, &b) != 0)
      return failure(ErrorCode::device_unavailable, format.path, "VIDIOC_QUERYBUF", errno);
    void* address = ::mmap(nullptr, b.length, PROT_READ, MAP_SHARED, fd, b.m.offset);
    if (address == MAP_FAILED)
      return failure(ErrorCode::device_unavailable, format.path, "mmap of buffer " + std::to_string(index), errno);
    buffers.push_back({address, b.length});
    if (Status s = queue(index); !s) return s;
  }
  format.buffers = request.count;
  return {};
}

// One filled buffer, non-blocking: true with `b` set, false when none is ready.
Result<bool> V4l2Camera::State::dequeue(v4l2_buffer& b) {
  b = {};
  b.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  b.memory = V4L2_MEMORY_MMAP;
  if (xioctl(fd, VIDIOC_DQBUF, &b) == 0) {
    if (b.index < buffers.size()) return true;
    return make_error(ErrorCode::device_unavailable, format.path + ": VIDIOC_DQBUF gave buffer " +
                                                         std::to_string(b.index) + " of " +
                                                         std::to_string(buffers.size()));
  }
  if (errno == EAGAIN) return false;
  return failure(errno == ENODEV || errno == EIO ? ErrorCode::device_lost : ErrorCode::device_unavailable, format.path,
                 "VIDIOC_DQBUF", errno);
}

Result<std::unique_ptr<V4l2Camera>> V4l2Camera::open(const V4l2CameraDesc& desc) {
  if (desc.buffers < 2 || desc.buffers > 8)
    return make_error(ErrorCode::invalid_argument,
                      "camera '" + desc.device + "': " + std::to_string(desc.buffers) + " buffers, not 2..8");
  Result<Node> node = find_node(desc.device);
  if (!node) return node.error();
  auto state = std::make_unique<State>();
  state->fd = node->fd;
  Result<CameraFormat> format = set_format(*node, desc);
  if (!format) return format.error();
  state->format = std::move(*format);
  set_rate(state->fd, desc.fps);
  if (Status s = state->map_buffers(desc.buffers); !s) return s.error();
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (xioctl(state->fd, VIDIOC_STREAMON, &type) != 0)
    return failure(ErrorCode::device_unavailable, state->format.path, "VIDIOC_STREAMON", errno);
  state->streaming = true;
  return std::unique_ptr<V4l2Camera>(new V4l2Camera(std::move(state)));
}

V4l2Camera::V4l2Camera(std::unique_ptr<State> state) : state_(std::move(state)) {}
V4l2Camera::~V4l2Camera() = default;

int V4l2Camera::fd() const { return state_->fd; }
const CameraFormat& V4l2Camera::format() const { return state_->format; }
const CameraFrame& V4l2Camera::frame() const { return state_->frame; }
const CaptureCounts& V4l2Camera::counts() const { return state_->counts; }

Result<bool> V4l2Camera::take_latest() {
  State& st = *state_;
  v4l2_buffer newest{}, b{};
  bool have = false;
  while (true) {
    Result<bool> got = st.dequeue(b);
    if (!got) return got.error();
    if (!*got) break;
    // A flagged buffer, or one not newer than what was shown, is never shown.
    const bool stale = st.shown_any && b.sequence <= st.frame.sequence;
    if ((b.flags & V4L2_BUF_FLAG_ERROR) || stale) {
      ++st.counts.errors;
      if (Status s = st.queue(b.index); !s) return s.error();
      continue;
    }
    if (have) {
      if (Status s = st.queue(newest.index); !s) return s.error();
    }
    newest = b;
    have = true;
  }
  if (!have) return false;
  if (st.held >= 0) {
    if (Status s = st.queue(std::uint32_t(st.held)); !s) return s.error();
  }
  if (st.shown_any) st.counts.dropped += newest.sequence - st.frame.sequence - 1;
  st.held = int(newest.index);
  st.shown_any = true;
  ++st.counts.frames;
  st.frame.bytes = static_cast<const std::uint8_t*>(st.buffers[newest.index].address);
  st.frame.size = std::min<std::size_t>(newest.bytesused, st.buffers[newest.index].length);
  st.frame.sequence = newest.sequence;
  st.frame.timestamp_ns = std::int64_t(newest.timestamp.tv_sec) * 1000000000 + newest.timestamp.tv_usec * 1000;
  return true;
}

}  // namespace facet::camera

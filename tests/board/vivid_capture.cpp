// mmap streaming capture through V4L2 (vivid_capture.h).
#include "tests/board/vivid_capture.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <sys/mman.h>

#include <cerrno>
#include <cstring>

namespace facet::board {

namespace {

constexpr int kMaxNodes = 16;

int xioctl(int fd, unsigned long request, void* argument) {
  int result;
  do {
    result = ::ioctl(fd, request, argument);
  } while (result != 0 && errno == EINTR);
  return result;
}

}  // namespace

VideoCapture::VideoCapture(const std::string& driver) {
  for (int n = 0; n < kMaxNodes && !fd_.valid(); ++n) {
    const std::string path = "/dev/video" + std::to_string(n);
    UniqueFd fd(::open(path.c_str(), O_RDWR | O_CLOEXEC));
    v4l2_capability capability{};
    if (!fd.valid() || xioctl(fd.get(), VIDIOC_QUERYCAP, &capability) != 0) {
      continue;
    }
    const std::uint32_t needed = V4L2_CAP_VIDEO_CAPTURE | V4L2_CAP_STREAMING;
    if (reinterpret_cast<const char*>(capability.driver) == driver && (capability.device_caps & needed) == needed) {
      fd_ = std::move(fd);
      path_ = path;
    }
  }
  if (!fd_.valid()) {
    error_ = "no streaming video capture node driven by " + driver + " under /dev/video0..15";
  }
}

VideoCapture::~VideoCapture() {
  if (streaming_) {
    int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
    xioctl(fd_.get(), VIDIOC_STREAMOFF, &type);
  }
  for (const Mapping& buffer : buffers_) {
    ::munmap(buffer.address, buffer.length);
  }
}

bool VideoCapture::fail(const std::string& what) {
  error_ = errno_message(path_ + ": " + what);
  return false;
}

bool VideoCapture::set_format(std::uint32_t width, std::uint32_t height, std::uint32_t fourcc) {
  format_ = {};
  format_.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  format_.fmt.pix.width = width;
  format_.fmt.pix.height = height;
  format_.fmt.pix.pixelformat = fourcc;
  format_.fmt.pix.field = V4L2_FIELD_NONE;
  return xioctl(fd_.get(), VIDIOC_S_FMT, &format_) == 0 || fail("VIDIOC_S_FMT");
}

bool VideoCapture::start(unsigned int count) {
  v4l2_requestbuffers request{};
  request.count = count;
  request.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  request.memory = V4L2_MEMORY_MMAP;
  if (xioctl(fd_.get(), VIDIOC_REQBUFS, &request) != 0 || request.count == 0) {
    return fail("VIDIOC_REQBUFS " + std::to_string(count) + " mmap buffers");
  }
  for (unsigned int index = 0; index < request.count; ++index) {
    v4l2_buffer buffer{};
    buffer.type = request.type;
    buffer.memory = V4L2_MEMORY_MMAP;
    buffer.index = index;
    if (xioctl(fd_.get(), VIDIOC_QUERYBUF, &buffer) != 0) {
      return fail("VIDIOC_QUERYBUF");
    }
    void* address = ::mmap(nullptr, buffer.length, PROT_READ, MAP_SHARED, fd_.get(), buffer.m.offset);
    if (address == MAP_FAILED) {
      return fail("mmap of buffer " + std::to_string(index));
    }
    buffers_.push_back({address, buffer.length});
    if (xioctl(fd_.get(), VIDIOC_QBUF, &buffer) != 0) {
      return fail("VIDIOC_QBUF");
    }
  }
  int type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  if (xioctl(fd_.get(), VIDIOC_STREAMON, &type) != 0) {
    return fail("VIDIOC_STREAMON");
  }
  streaming_ = true;
  return true;
}

bool VideoCapture::next_frame(std::vector<std::uint8_t>& frame, int timeout_ms) {
  pollfd ready{fd_.get(), POLLIN, 0};
  if (::poll(&ready, 1, timeout_ms) != 1) {
    error_ = path_ + ": no frame within " + std::to_string(timeout_ms) + " ms";
    return false;
  }
  v4l2_buffer buffer{};
  buffer.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  buffer.memory = V4L2_MEMORY_MMAP;
  if (xioctl(fd_.get(), VIDIOC_DQBUF, &buffer) != 0) {
    return fail("VIDIOC_DQBUF");
  }
  const auto* bytes = static_cast<const std::uint8_t*>(buffers_.at(buffer.index).address);
  frame.assign(bytes, bytes + buffer.bytesused);
  return xioctl(fd_.get(), VIDIOC_QBUF, &buffer) == 0 || fail("VIDIOC_QBUF");
}

}  // namespace facet::board

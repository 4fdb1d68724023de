// The kernel's framebuffer node behind FbDevice (fb_device.h).
#include "backends/display/fbdev/fb_device.h"

#include <fcntl.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <utility>

namespace facet::fbdev {
namespace {

// ioctl(2) restarted when a signal interrupts it.
int call(int fd, unsigned long request, void* argument) {
  int result = 0;
  do {
    result = ioctl(fd, request, argument);
  } while (result != 0 && errno == EINTR);
  return result == 0 ? 0 : errno;
}

class LinuxFbDevice final : public FbDevice {
 public:
  LinuxFbDevice(std::string path, int fd) : path_(std::move(path)), fd_(fd) {}
  LinuxFbDevice(const LinuxFbDevice&) = delete;
  LinuxFbDevice& operator=(const LinuxFbDevice&) = delete;
  ~LinuxFbDevice() override {
    if (mapping_) munmap(mapping_, mapped_);
    close(fd_);
  }

  const std::string& path() const override { return path_; }
  int get_fixed(fb_fix_screeninfo& fixed) override { return call(fd_, FBIOGET_FSCREENINFO, &fixed); }
  int get_variable(fb_var_screeninfo& variable) override { return call(fd_, FBIOGET_VSCREENINFO, &variable); }
  int put_variable(fb_var_screeninfo& variable) override { return call(fd_, FBIOPUT_VSCREENINFO, &variable); }
  int pan(const fb_var_screeninfo& variable) override {
    fb_var_screeninfo copy = variable;  // the kernel writes nothing back, but the ioctl takes a pointer
    return call(fd_, FBIOPAN_DISPLAY, &copy);
  }
  int wait_for_vsync() override {
    std::uint32_t output = 0;  // the first (only) output: the argument is the CRTC index
    return call(fd_, FBIO_WAITFORVSYNC, &output);
  }
  int blank(int mode) override {
    // FBIOBLANK takes the mode as the argument itself, not a pointer to it.
    return ioctl(fd_, FBIOBLANK, static_cast<unsigned long>(mode)) == 0 ? 0 : errno;
  }
  std::uint8_t* map(std::size_t length, int& error) override {
    if (mapping_) munmap(mapping_, mapped_);
    mapping_ = nullptr;
    void* memory = mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_SHARED, fd_, 0);
    if (memory == MAP_FAILED) {
      error = errno;
      return nullptr;
    }
    mapping_ = memory;
    mapped_ = length;
    return static_cast<std::uint8_t*>(memory);
  }

 private:
  std::string path_;
  int fd_ = -1;
  void* mapping_ = nullptr;
  std::size_t mapped_ = 0;
};

}  // namespace

std::string fb_error_text(const std::string& device, const std::string& what, int error) {
  return device + ": " + what + ": " + std::strerror(error);
}

Result<std::unique_ptr<FbDevice>> open_fb_device(const std::string& path) {
  const int fd = open(path.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    std::string message = "fbdev: " + fb_error_text(path, "cannot open", error);
    if (error == EACCES || error == EPERM)
      message += " (framebuffer nodes usually belong to the `video` group: add the user to it, or run as root)";
    return make_error(ErrorCode::device_unavailable, message);
  }
  return std::unique_ptr<FbDevice>(new LinuxFbDevice(path, fd));
}

}  // namespace facet::fbdev

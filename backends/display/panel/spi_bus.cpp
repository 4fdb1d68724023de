// Chunked SPI writes and the spidev bus (spi_bus.h), linux/spi/spidev.h.
#include "backends/display/panel/spi_bus.h"

#include <fcntl.h>
#include <linux/spi/spidev.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>
#include <utility>

namespace facet::panel {
namespace {

constexpr std::size_t spidev_default_bufsiz = 4096;

std::string failure(const std::string& device, const std::string& what, int error) {
  return "spidev: " + device + ": " + what + ": " + std::strerror(error);
}

class SpidevBus final : public SpiBus {
 public:
  SpidevBus(std::string device, int fd, std::uint32_t speed_hz, std::size_t max_transfer)
      : device_(std::move(device)), fd_(fd), speed_hz_(speed_hz), max_transfer_(max_transfer) {}
  SpidevBus(const SpidevBus&) = delete;
  SpidevBus& operator=(const SpidevBus&) = delete;
  ~SpidevBus() override { close(fd_); }

  std::size_t max_transfer() const override { return max_transfer_; }
  Status transfer(std::span<const std::uint8_t> bytes) override {
    spi_ioc_transfer message{};
    message.tx_buf = reinterpret_cast<std::uintptr_t>(bytes.data());
    message.len = std::uint32_t(bytes.size());
    message.speed_hz = speed_hz_;
    message.bits_per_word = 8;
    if (ioctl(fd_, SPI_IOC_MESSAGE(1), &message) < 0)
      return make_error(ErrorCode::device_unavailable,
                        failure(device_, "SPI_IOC_MESSAGE of " + std::to_string(bytes.size()) + " bytes", errno));
    return {};
  }

 private:
  std::string device_;
  int fd_;
  std::uint32_t speed_hz_;
  std::size_t max_transfer_;
};

}  // namespace

Status spi_write(SpiBus& bus, std::span<const std::uint8_t> bytes) {
  const std::size_t chunk = std::max<std::size_t>(bus.max_transfer(), 1);
  for (std::size_t at = 0; at < bytes.size(); at += chunk)
    if (Status sent = bus.transfer(bytes.subspan(at, std::min(chunk, bytes.size() - at))); !sent) return sent;
  return {};
}

std::size_t spidev_buffer_size(const std::string& sys_root) {
  std::ifstream file(sys_root + "/module/spidev/parameters/bufsiz");
  std::size_t size = 0;
  if (file >> size && size > 0) return size;
  return spidev_default_bufsiz;
}

Result<std::unique_ptr<SpiBus>> open_spidev(const SpidevDesc& desc) {
  const int fd = open(desc.device.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    std::string message = failure(desc.device, "cannot open", error);
    if (error == EACCES || error == EPERM)
      message += " (run as root, or give the node to a group with a udev rule: SUBSYSTEM==\"spidev\", GROUP=\"spi\")";
    return make_error(ErrorCode::device_unavailable, message);
  }
  std::uint8_t mode = desc.mode, bits = 8;
  std::uint32_t speed = desc.speed_hz;
  const char* step = nullptr;
  if (ioctl(fd, SPI_IOC_WR_MODE, &mode) < 0) step = "SPI_IOC_WR_MODE";
  else if (ioctl(fd, SPI_IOC_WR_BITS_PER_WORD, &bits) < 0) step = "SPI_IOC_WR_BITS_PER_WORD 8";
  else if (ioctl(fd, SPI_IOC_WR_MAX_SPEED_HZ, &speed) < 0) step = "SPI_IOC_WR_MAX_SPEED_HZ";
  if (step) {
    const int error = errno;
    close(fd);
    return make_error(ErrorCode::device_unavailable, failure(desc.device, step, error));
  }
  const std::size_t limit = desc.max_transfer ? desc.max_transfer : spidev_buffer_size(desc.sys_root);
  return std::unique_ptr<SpiBus>(new SpidevBus(desc.device, fd, desc.speed_hz, limit));
}

}  // namespace facet::panel

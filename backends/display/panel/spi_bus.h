// The SPI side of a MIPI-DBI panel (type C, 4-line: SCL, SDA, CSX and a D/C
// line): a bus that makes one write transfer of at most max_transfer() bytes,
// the D/C line as a callback (low: the byte is a command; high: parameters or
// pixels), and Linux spidev behind the bus. spidev refuses a message longer
// than its buffer (the module parameter bufsiz, 4096 bytes unless set:
// drivers/spi/spidev.c answers EMSGSIZE), so spi_write splits what it sends.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "runtime/core/error.h"

namespace facet::panel {

class SpiBus {
 public:
  virtual ~SpiBus() = default;
  virtual std::size_t max_transfer() const = 0;
  // One transfer with chip select held: bytes.size() <= max_transfer().
  virtual Status transfer(std::span<const std::uint8_t> bytes) = 0;
};

// Writes `bytes` in transfers of at most bus.max_transfer() bytes each.
Status spi_write(SpiBus& bus, std::span<const std::uint8_t> bytes);

// A GPIO output as a callback, so that backends/gpio, sysfs or a board's own
// register code can drive it: set(user, true) drives it high.
struct OutputLine {
  Status (*set)(void* user, bool high) = nullptr;  // nullptr: no line
  void* user = nullptr;
};

struct SpidevDesc {
  std::string device = "/dev/spidev0.0";
  std::uint32_t speed_hz = 32'000'000;  // ST7789 writes at up to 62.5 MHz (16 ns SCL cycle), ILI9341 at 10 MHz
  std::uint8_t mode = 0;                // SPI_MODE_0..3; MIPI-DBI type C is mode 0 (ST7789 also takes 3)
  // The kernel's limit on one message; 0: read /sys/module/spidev/parameters/bufsiz (4096 without it).
  std::size_t max_transfer = 0;
  std::string sys_root = "/sys";  // where that parameter is read: a test's tree
};

// Opens a spidev node and sets its mode, 8 bits a word and the speed
// (SPI_IOC_WR_MODE, SPI_IOC_WR_BITS_PER_WORD, SPI_IOC_WR_MAX_SPEED_HZ);
// device_unavailable naming the node and the step.
Result<std::unique_ptr<SpiBus>> open_spidev(const SpidevDesc& desc);

// spidev's bufsiz under `sys_root`, or 4096 where it cannot be read.
std::size_t spidev_buffer_size(const std::string& sys_root);

}  // namespace facet::panel

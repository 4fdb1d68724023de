// A chip through the uAPI v2 (uapi2_chip.h).
#include "backends/gpio/uapi2_chip.h"

#include <dirent.h>
#include <fcntl.h>
#include <linux/gpio.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "backends/gpio/uapi2_request.h"
#include "backends/gpio/unique_fd.h"

namespace facet::gpio {
namespace {

constexpr std::string_view dev_dir = "/dev/";

Error errno_error(ErrorCode code, const std::string& what, int error) {
  return make_error(code, what + ": " + std::strerror(error));
}

std::string text_of(const char* field, std::size_t size) { return std::string(field, strnlen(field, size)); }

// Opens `path` and reads its chip info: a node that is not a GPIO chip fails
// the ioctl (ENOTTY; ENOSYS under qemu-user).
Result<std::pair<UniqueFd, ChipInfo>> open_node(const std::string& path) {
  UniqueFd fd(::open(path.c_str(), O_RDWR | O_CLOEXEC));
  if (!fd) {
    const ErrorCode code = errno == ENOENT ? ErrorCode::file_not_found : ErrorCode::device_unavailable;
    return errno_error(code, "cannot open GPIO chip " + path, errno);
  }
  gpiochip_info raw{};
  if (::ioctl(fd.get(), GPIO_GET_CHIPINFO_IOCTL, &raw) != 0)
    return errno_error(ErrorCode::device_unavailable, path + ": GPIO_GET_CHIPINFO_IOCTL", errno);
  ChipInfo info{path, text_of(raw.name, sizeof raw.name), text_of(raw.label, sizeof raw.label), raw.lines};
  return std::pair{std::move(fd), std::move(info)};
}

bool is_number(std::string_view text) {
  return !text.empty() && std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::vector<std::string> chip_nodes() {
  std::vector<std::string> nodes;
  DIR* dir = ::opendir(std::string(dev_dir).c_str());
  if (dir == nullptr) return nodes;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string_view name = entry->d_name;
    if (name.starts_with("gpiochip") && is_number(name.substr(8)))
      nodes.push_back(std::string(dev_dir) + entry->d_name);
  }
  ::closedir(dir);
  std::sort(nodes.begin(), nodes.end());
  return nodes;
}

// The chip by path, name or number first (as gpiod_chip_open_lookup), then by label.
Result<std::pair<UniqueFd, ChipInfo>> look_up(std::string_view chip) {
  if (chip.starts_with('/')) return open_node(std::string(chip));
  if (is_number(chip)) return open_node(std::string(dev_dir) + "gpiochip" + std::string(chip));
  if (chip.starts_with("gpiochip") && is_number(chip.substr(8)))
    return open_node(std::string(dev_dir) + std::string(chip));
  for (const std::string& node : chip_nodes()) {
    auto opened = open_node(node);
    if (opened && opened->second.label == chip) return opened;
  }
  return make_error(ErrorCode::file_not_found, "no GPIO chip named or labelled \"" + std::string(chip) + "\"");
}

class Uapi2Chip final : public Chip {
 public:
  Uapi2Chip(UniqueFd fd, ChipInfo info) : fd_(std::move(fd)), info_(std::move(info)) {}
  const ChipInfo& info() const override { return info_; }

  Result<std::uint32_t> find_line(std::string_view name) override {
    for (std::uint32_t offset = 0; offset < info_.num_lines; ++offset) {
      gpio_v2_line_info line{};
      line.offset = offset;
      if (::ioctl(fd_.get(), GPIO_V2_GET_LINEINFO_IOCTL, &line) != 0)
        return errno_error(ErrorCode::device_unavailable,
                           info_.path + ": line " + std::to_string(offset) + ": GPIO_V2_GET_LINEINFO_IOCTL", errno);
      if (text_of(line.name, sizeof line.name) == name) return offset;
    }
    return make_error(ErrorCode::file_not_found,
                      info_.path + " (" + info_.label + ") has no line named \"" + std::string(name) + "\"");
  }

  Result<std::unique_ptr<LineRequest>> request_lines(const LineRequestDesc& desc) override {
    return request_uapi2_lines(fd_.get(), info_, desc);
  }

 private:
  UniqueFd fd_;
  ChipInfo info_;
};

}  // namespace

Result<std::unique_ptr<Chip>> open_uapi2_chip(std::string_view chip) {
  auto opened = look_up(chip);
  if (!opened) return opened.error();
  return std::unique_ptr<Chip>(new Uapi2Chip(std::move(opened->first), std::move(opened->second)));
}

}  // namespace facet::gpio

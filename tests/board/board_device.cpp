// The shared helpers of the in-guest device tests (board_device.h).
#include "tests/board/board_device.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

namespace facet::board {

bool devices_required() {
  const char* value = std::getenv("FACET_REQUIRE_DEVICES");
  return value != nullptr && std::string(value) == "1";
}

std::string errno_message(const std::string& what) { return what + ": " + std::strerror(errno); }

std::optional<std::string> read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    return std::nullopt;
  }
  std::ostringstream text;
  text << in.rdbuf();
  std::string result = text.str();
  while (!result.empty() && result.back() == '\n') {
    result.pop_back();
  }
  return result;
}

std::string write_text(const std::string& path, const std::string& text) {
  UniqueFd fd(::open(path.c_str(), O_WRONLY | O_CLOEXEC));
  if (!fd.valid()) {
    return errno_message("open " + path);
  }
  const ssize_t written = ::write(fd.get(), text.data(), text.size());
  if (written != static_cast<ssize_t>(text.size())) {
    return errno_message("write '" + text + "' to " + path);
  }
  return "";
}

UniqueFd& UniqueFd::operator=(UniqueFd&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) {
      ::close(fd_);
    }
    fd_ = other.release();
  }
  return *this;
}

UniqueFd::~UniqueFd() {
  if (fd_ >= 0) {
    ::close(fd_);
  }
}

int UniqueFd::release() {
  const int fd = fd_;
  fd_ = -1;
  return fd;
}

}  // namespace facet::board

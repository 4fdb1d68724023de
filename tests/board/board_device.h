// What every in-guest device test shares: the rule for a missing device (skip
// outside the board, fail on it), a file descriptor that closes itself, and
// sysfs/configfs/debugfs text files read and written whole.
#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <string>

namespace facet::board {

// True inside the emulated board, whose /init sets FACET_REQUIRE_DEVICES=1:
// there a device that is missing is a failure, not a reason to skip.
bool devices_required();

// "<what>: <strerror(errno)>", for messages that name the device and the error.
std::string errno_message(const std::string& what);

// The whole text of a file, without its trailing newline; nullopt if it cannot be read.
std::optional<std::string> read_text(const std::string& path);

// Writes text to a file in one write(2), as sysfs wants; "" on success, else why not.
std::string write_text(const std::string& path, const std::string& text);

// A file descriptor owned by one object.
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;
  UniqueFd(UniqueFd&& other) noexcept : fd_(other.release()) {}
  UniqueFd& operator=(UniqueFd&& other) noexcept;
  ~UniqueFd();
  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  int release();

 private:
  int fd_ = -1;
};

}  // namespace facet::board

// Skips the test outside the board when `found` is false, and fails it on the
// board; `why` names the device and what is missing.
#define FACET_REQUIRE_DEVICE(found, why)                                      \
  do {                                                                        \
    if (!(found)) {                                                           \
      if (::facet::board::devices_required()) {                               \
        FAIL() << (why);                                                      \
      }                                                                       \
      GTEST_SKIP() << (why) << " (not on the emulated board: docs/BOARD.md)"; \
    }                                                                         \
  } while (false)

// An Xvfb server of the test's own, on a display number Xvfb picks
// (-displayfd: it writes the number once it accepts connections), with
// DISPLAY set to it for SDL; stopped (SIGTERM, waited for) when the object
// goes. Where Xvfb is not installed the window tests skip with a message,
// unless the run must have it (FACET_REQUIRE_DEVICES=1 or CI=true): then
// they fail.
#pragma once

#include <sys/types.h>

#include <memory>
#include <string>

#include "runtime/core/error.h"

namespace facet::window::testing {

class XvfbServer {
 public:
  // file_not_found where no Xvfb is on PATH; device_unavailable where it does
  // not start within a few seconds (its exit status in the message).
  static Result<std::unique_ptr<XvfbServer>> start();
  ~XvfbServer();
  XvfbServer(const XvfbServer&) = delete;
  XvfbServer& operator=(const XvfbServer&) = delete;

  const std::string& display() const { return display_; }  // ":N"

 private:
  XvfbServer(pid_t pid, std::string display) : pid_(pid), display_(std::move(display)) {}
  pid_t pid_;
  std::string display_;
};

// Whether a missing Xvfb fails the test rather than skipping it.
bool xvfb_required();

}  // namespace facet::window::testing

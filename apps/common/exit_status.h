// Exit statuses shared by every facet-* tool, so scripts and CI can tell a typo
// from a bad input, a full disk or a missing GPU without reading stderr:
//
//   0  success
//   2  bad command line: an unknown option, a malformed or out-of-range value, an
//      unknown scene or format name (CLI11's parse errors all map here; --help is 0)
//   3  input that cannot be rendered: a file that cannot be read or decoded, a
//      scene the backend refuses, a render that fails
//   4  output not writable: the output file cannot be created or written
//   5  backend unavailable: a backend this build or this machine does not have
//
// 1 is left unused: it is what a crash wrapper reports. An exception that
// reaches a tool's main() is reported and exits 3 (tool_main.h).
#pragma once

#include "runtime/core/error.h"

namespace facet::apps {

enum class ExitStatus : int {
  success = 0,
  bad_command_line = 2,
  unrenderable_input = 3,
  output_unwritable = 4,
  backend_unavailable = 5,
};

constexpr int exit_code(ExitStatus status) { return static_cast<int>(status); }

// The status a tool exits with when a facet call fails with `code`.
constexpr ExitStatus exit_status_for(ErrorCode code) {
  switch (code) {
    case ErrorCode::ok:
      return ExitStatus::success;
    case ErrorCode::file_unwritable:
      return ExitStatus::output_unwritable;
    case ErrorCode::backend_unavailable:
    case ErrorCode::device_unavailable:
      return ExitStatus::backend_unavailable;
    default:
      return ExitStatus::unrenderable_input;
  }
}

}  // namespace facet::apps

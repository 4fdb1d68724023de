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

#include <cstdint>
#include <string>
#include <utility>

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

// Which step of a tool failed: the same code means another exit status at each
// (invalid_argument is a bad option on the command line or in the backend's
// options, but a scene the backend refuses while rendering).
enum class ToolStep : std::uint8_t {
  command_line,  // checking the options CLI11 does not: an --out that cannot be written is 4, the rest 2
  backend,       // creating the backend: an option it refuses is 2, a backend missing 5
  work,          // loading, rendering, writing
};

// The status a tool exits with when a facet call fails with `code` at `step`:
// the one mapping from error codes to exit statuses of every facet-* tool.
constexpr ExitStatus exit_status_for(ErrorCode code, ToolStep step = ToolStep::work) {
  if (code == ErrorCode::ok) return ExitStatus::success;
  switch (step) {
    case ToolStep::command_line:
      return code == ErrorCode::file_unwritable ? ExitStatus::output_unwritable : ExitStatus::bad_command_line;
    case ToolStep::backend:
      return code == ErrorCode::invalid_argument ? ExitStatus::bad_command_line : ExitStatus::backend_unavailable;
    case ToolStep::work: break;
  }
  switch (code) {
    case ErrorCode::file_unwritable: return ExitStatus::output_unwritable;
    case ErrorCode::backend_unavailable:
    case ErrorCode::device_unavailable: return ExitStatus::backend_unavailable;
    default: return ExitStatus::unrenderable_input;
  }
}

// An option the command line got wrong, the message naming it and why: what a
// tool's checks of its options return (exit status 2 at ToolStep::command_line).
inline Error bad_option(std::string message) { return make_error(ErrorCode::invalid_argument, std::move(message)); }

}  // namespace facet::apps

// Contract checks: FACET_CHECK(cond, message) catches a caller's bug (a destroyed
// handle, an index range outside its mesh). Run-time failures use Status (error.h).
// The handler is replaceable so an application can log and reboot, and tests can
// throw; if a handler returns, the process aborts, since the contract is broken.
#pragma once

namespace facet {

using CheckHandler = void (*)(const char* expression, const char* message, const char* file, int line);

// Installs a handler and returns the previous one; nullptr restores the default
// (print to stderr, abort).
CheckHandler set_check_handler(CheckHandler handler);

namespace detail {
[[noreturn]] void check_failed(const char* expression, const char* message, const char* file, int line);
}

}  // namespace facet

#define FACET_CHECK(condition, message)                                         \
  do {                                                                          \
    if (!(condition)) [[unlikely]]                                              \
      ::facet::detail::check_failed(#condition, (message), __FILE__, __LINE__); \
  } while (false)

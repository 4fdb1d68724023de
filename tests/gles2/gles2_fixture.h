// What every GLES2 test shares: creating the backend, or skipping the test where
// the machine has no GL ES 2.0 to give. A machine that must have one (CI, with
// Mesa installed) sets FACET_REQUIRE_GLES2=1, and a missing device fails there
// instead of passing as skipped.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <memory>

#include "backends/gles2/gles2_backend.h"

namespace facet::gles2::test {

inline bool env_is_one(const char* name) {
  const char* value = std::getenv(name);
  return value && std::strcmp(value, "1") == 0;
}

// The second ctest pass of every test (FACET_GLES2_STRICT=1): each backend is
// strict whatever its desc says, so a test must not expect an extension in use.
inline bool strict_run() { return env_is_one("FACET_GLES2_STRICT"); }

// Records why no backend came: a skip for device_unavailable (unless
// FACET_REQUIRE_GLES2=1), a failure for anything else.
inline void report_no_backend(const Error& error) {
  if (error.code != ErrorCode::device_unavailable) {
    ADD_FAILURE() << "Gles2Backend::create: " << error_code_name(error.code) << ": " << error.message;
    return;
  }
  if (env_is_one("FACET_REQUIRE_GLES2")) {
    ADD_FAILURE() << "FACET_REQUIRE_GLES2=1, but Gles2Backend::create: " << error.message;
    return;
  }
  GTEST_SKIP() << error.message;
}

// The backend, or nullptr once report_no_backend has said why: the caller
// returns then (GTEST_SKIP cannot return from the test for it).
inline std::unique_ptr<Gles2Backend> create_backend_or_skip(const Gles2BackendDesc& desc = {}) {
  Result<std::unique_ptr<Gles2Backend>> backend = Gles2Backend::create(desc);
  if (backend) return std::move(*backend);
  report_no_backend(backend.error());
  return nullptr;
}

}  // namespace facet::gles2::test

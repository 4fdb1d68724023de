#include "apps/common/tool_main.h"

#include <cstdio>
#include <exception>
#include <new>

#include "apps/common/exit_status.h"

namespace facet::apps {
namespace {

// std::fprintf allocates nothing for a plain %s, so it works after bad_alloc.
int report(const char* tool, const char* what) noexcept {
  std::fprintf(stderr, "%s: %s\n", tool, what);
  return exit_code(ExitStatus::unrenderable_input);
}

}  // namespace

int run_guarded(const char* tool, ToolRun run, int argc, char** argv) noexcept {
  try {
    return run(argc, argv);
  } catch (const std::bad_alloc&) {
    return report(tool, "out of memory: the input needs more memory than this machine gives the tool");
  } catch (const std::exception& e) {
    return report(tool, e.what());
  } catch (...) {
    return report(tool, "stopped by an unexpected error");
  }
}

}  // namespace facet::apps

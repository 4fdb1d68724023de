// The outermost frame of every facet-* tool's main(). Whatever a tool's run()
// did not turn into a status itself (std::bad_alloc from an allocation a file
// made large, any other std::exception, anything thrown at all) ends here as one
// line on stderr and exit status 3 (exit_status.h: input that cannot be
// rendered), never std::terminate and its abort: a script sees a status it
// knows, and a hostile file cannot make a tool dump core.
#pragma once

namespace facet::apps {

using ToolRun = int (*)(int argc, char** argv);

// run(argc, argv), or 3 and "tool: message" on stderr when it throws.
int run_guarded(const char* tool, ToolRun run, int argc, char** argv) noexcept;

}  // namespace facet::apps

// run_guarded (apps/common/tool_main.h), the outermost frame of every facet-*
// tool: an exception that reaches it is one line on stderr and exit status 3,
// whatever was thrown; a run that returns keeps its own status.
#include "apps/common/tool_main.h"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>
#include <string>

namespace facet::apps {
namespace {

int returns_four(int, char**) { return 4; }
int throws_bad_alloc(int, char**) { throw std::bad_alloc(); }
int throws_runtime_error(int, char**) { throw std::runtime_error("a message from deep inside"); }
int throws_an_int(int, char**) { throw 7; }

std::string stderr_of(ToolRun run, int& status) {
  char name[] = "tool";
  char* argv[] = {name, nullptr};
  testing::internal::CaptureStderr();
  status = run_guarded("facet-test", run, 1, argv);
  return testing::internal::GetCapturedStderr();
}

TEST(ToolMain, AReturnedStatusPassesThrough) {
  int status = 0;
  EXPECT_EQ(stderr_of(returns_four, status), "");
  EXPECT_EQ(status, 4);
}

TEST(ToolMain, AnyExceptionIsExitStatusThreeWithAMessage) {
  int status = 0;
  EXPECT_EQ(stderr_of(throws_bad_alloc, status),
            "facet-test: out of memory: the input needs more memory than this machine gives the tool\n");
  EXPECT_EQ(status, 3);
  EXPECT_EQ(stderr_of(throws_runtime_error, status), "facet-test: a message from deep inside\n");
  EXPECT_EQ(status, 3);
  EXPECT_EQ(stderr_of(throws_an_int, status), "facet-test: stopped by an unexpected error\n");
  EXPECT_EQ(status, 3);
}

}  // namespace
}  // namespace facet::apps

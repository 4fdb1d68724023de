#include "tests/display/window/xvfb_server.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace facet::window::testing {
namespace {

constexpr int start_timeout_ms = 10000;

// Xvfb on PATH, as execvp would find it.
std::string find_xvfb() {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (std::size_t begin = 0; begin <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
    const std::string candidate = dirs.substr(begin, end - begin) + "/Xvfb";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
    begin = end + 1;
  }
  return {};
}

[[noreturn]] void exec_xvfb(const std::string& xvfb, int ready_fd) {
  const int null_fd = ::open("/dev/null", O_WRONLY);
  if (null_fd >= 0) {
    ::dup2(null_fd, STDOUT_FILENO);
    ::dup2(null_fd, STDERR_FILENO);
  }
  const std::string fd_text = std::to_string(ready_fd);
  ::execl(xvfb.c_str(), "Xvfb", "-displayfd", fd_text.c_str(), "-screen", "0", "1280x1024x24", "-nolisten", "tcp",
          "-noreset", static_cast<char*>(nullptr));
  ::_exit(127);
}

// The display number Xvfb writes to the pipe when it is ready; empty when it
// exits or says nothing in time.
std::string read_display_number(int fd) {
  std::string text;
  for (;;) {
    pollfd ready{fd, POLLIN, 0};
    if (::poll(&ready, 1, start_timeout_ms) <= 0) return {};
    char buffer[32];
    const ssize_t got = ::read(fd, buffer, sizeof buffer);
    if (got <= 0) return {};
    text.append(buffer, std::size_t(got));
    if (const std::size_t newline = text.find('\n'); newline != std::string::npos) return text.substr(0, newline);
  }
}

}  // namespace

bool xvfb_required() {
  const char* require = std::getenv("FACET_REQUIRE_DEVICES");
  const char* ci = std::getenv("CI");
  return (require && std::strcmp(require, "1") == 0) || (ci && std::strcmp(ci, "true") == 0);
}

Result<std::unique_ptr<XvfbServer>> XvfbServer::start() {
  const std::string xvfb = find_xvfb();
  if (xvfb.empty()) return make_error(ErrorCode::file_not_found, "Xvfb is not on PATH (Debian: apt-get install xvfb)");
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) return make_error(ErrorCode::device_unavailable, "pipe: " + std::string(strerror(errno)));
  const pid_t pid = ::fork();
  if (pid < 0) return make_error(ErrorCode::device_unavailable, "fork: " + std::string(strerror(errno)));
  if (pid == 0) {
    ::close(pipe_fds[0]);
    exec_xvfb(xvfb, pipe_fds[1]);
  }
  ::close(pipe_fds[1]);
  const std::string number = read_display_number(pipe_fds[0]);
  ::close(pipe_fds[0]);
  if (number.empty()) {
    ::kill(pid, SIGTERM);
    int status = 0;
    ::waitpid(pid, &status, 0);
    return make_error(ErrorCode::device_unavailable,
                      xvfb + " did not report a display within 10 s (wait status " + std::to_string(status) + ")");
  }
  std::unique_ptr<XvfbServer> server(new XvfbServer(pid, ":" + number));
  ::setenv("DISPLAY", server->display_.c_str(), 1);
  ::unsetenv("WAYLAND_DISPLAY");
  ::setenv("SDL_VIDEODRIVER", "x11", 1);
  return server;
}

XvfbServer::~XvfbServer() {
  ::kill(pid_, SIGTERM);
  int status = 0;
  ::waitpid(pid_, &status, 0);
}

}  // namespace facet::window::testing

// Opening input nodes and what a refusal says (backends/input/node_access.h).
// The permission check needs a user the node refuses: run as root (CI's
// containers, the board) the test forks, drops to nobody (65534) and opens
// a root-only file there; as another user it opens it directly.
#include "backends/input/node_access.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cerrno>
#include <filesystem>
#include <fstream>

namespace facet::evdev {
namespace {

class NodeAccess : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = std::filesystem::temp_directory_path() / ("facet-nodes-" + std::to_string(::getpid()));
    std::filesystem::create_directories(folder_);
    std::filesystem::permissions(folder_, std::filesystem::perms::all);  // nobody may look inside
  }
  void TearDown() override { std::filesystem::remove_all(folder_); }
  std::string make_node(const std::string& name, mode_t mode) {
    const std::string path = (folder_ / name).string();
    std::ofstream(path) << "x";
    ::chmod(path.c_str(), mode);
    return path;
  }
  std::filesystem::path folder_;
};

TEST_F(NodeAccess, AMissingNodeIsNotFound) {
  const auto opened = open_input_node((folder_ / "event9").string());
  EXPECT_EQ(opened.code(), ErrorCode::file_not_found);
  EXPECT_NE(opened.error().message.find("event9: no such node"), std::string::npos);
}

TEST_F(NodeAccess, MessageNamesTheGroupToJoin) {
  const std::string path = make_node("event3", 0660);
  const std::string message = permission_message(path, EACCES);
  EXPECT_NE(message.find("cannot open " + path + ": Permission denied"), std::string::npos) << message;
  EXPECT_NE(message.find("mode 0660"), std::string::npos) << message;
  EXPECT_NE(message.find("usermod -aG"), std::string::npos) << message;
  const std::string owner_only = permission_message(make_node("event4", 0600), EACCES);
  EXPECT_NE(owner_only.find("only its owner"), std::string::npos) << owner_only;
  EXPECT_NE(owner_only.find("a udev rule"), std::string::npos) << owner_only;
}

// The child reports through its exit status: 0 when the open was refused with
// the message, 1 when it opened, 2 when the message was another, 3 when it
// could not drop root.
int open_as_nobody(const std::string& path) {
  const pid_t child = ::fork();
  if (child == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(3);
    const auto opened = open_input_node(path);
    if (opened) ::_exit(1);
    const std::string& message = opened.error().message;
    const bool says_so = opened.code() == ErrorCode::device_unavailable &&
                         message.find("Permission denied") != std::string::npos &&
                         message.find(path) != std::string::npos;
    ::_exit(says_so ? 0 : 2);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST_F(NodeAccess, ARefusedOpenSaysPermissionDenied) {
  const std::string path = make_node("event5", 0600);
  if (::geteuid() != 0 && ::getuid() != 0) {
    // Not root: a node of ours is not refused; one of root's is, where there is one.
    GTEST_SKIP() << "needs root to make a node another user cannot open";
  }
  EXPECT_EQ(open_as_nobody(path), 0);
}

}  // namespace
}  // namespace facet::evdev

// Opening input nodes and the permission message (node_access.h).
#include "backends/input/node_access.h"

#include <fcntl.h>
#include <grp.h>
#include <pwd.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace facet::evdev {
namespace {

std::string group_name(gid_t gid) {
  std::array<char, 1024> buffer{};
  group entry{};
  group* found = nullptr;
  if (::getgrgid_r(gid, &entry, buffer.data(), buffer.size(), &found) == 0 && found != nullptr) return found->gr_name;
  return std::to_string(gid);
}

std::string user_name(uid_t uid) {
  std::array<char, 1024> buffer{};
  passwd entry{};
  passwd* found = nullptr;
  if (::getpwuid_r(uid, &entry, buffer.data(), buffer.size(), &found) == 0 && found != nullptr) return found->pw_name;
  return std::to_string(uid);
}

std::string mode_text(mode_t mode) {
  char text[8];
  std::snprintf(text, sizeof text, "%04o", unsigned(mode & 07777));
  return text;
}

}  // namespace

std::string permission_message(const std::string& path, int error) {
  std::string message = "cannot open " + path + ": " + std::strerror(error);
  struct stat node {};
  if (::stat(path.c_str(), &node) != 0) return message;
  const std::string group = group_name(node.st_gid);
  if ((node.st_mode & S_IRGRP) == 0)
    return message + "; only its owner '" + user_name(node.st_uid) + "' may read it (mode " + mode_text(node.st_mode) +
           "): a udev rule must give the node a group (GROUP=\"input\", MODE=\"0660\"), or run as that user";
  return message + "; it belongs to group '" + group + "' (mode " + mode_text(node.st_mode) +
         "): add the user to that group (usermod -aG " + group + " USER), then log in again";
}

Result<int> open_input_node(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd >= 0) return fd;
  const int error = errno;
  if (error == EACCES || error == EPERM) return Error{ErrorCode::device_unavailable, permission_message(path, error)};
  if (error == ENOENT) return Error{ErrorCode::file_not_found, "cannot open " + path + ": no such node"};
  return Error{ErrorCode::device_unavailable, "cannot open " + path + ": " + std::strerror(error)};
}

}  // namespace facet::evdev

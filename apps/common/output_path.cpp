#include "apps/common/output_path.h"

#include <sys/stat.h>

namespace facet::apps {
namespace {

const char* kind_of(mode_t mode) {
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

Status check_output_path(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};  // ENOENT and the like: opening it will tell
  if (S_ISREG(st.st_mode)) return {};
  return make_error(ErrorCode::file_unwritable,
                    "'" + path + "' is " + kind_of(st.st_mode) + "; the output must be a regular file or a new path");
}

}  // namespace facet::apps

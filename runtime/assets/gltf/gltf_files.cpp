#include "runtime/assets/gltf/gltf_files.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>

namespace facet::gltf {
namespace {

// The file's canonical path (symbolic links resolved), or "" when it has none.
std::string canonical(const std::string& path) {
  char* resolved = ::realpath(path.c_str(), nullptr);
  if (!resolved) return {};
  std::string out(resolved);
  std::free(resolved);
  return out;
}

// The directory with one trailing slash, as tinygltf joins it to a URI ("/" stays "/").
std::string as_directory_prefix(const std::string& dir) { return !dir.empty() && dir.back() == '/' ? dir : dir + "/"; }

bool has_dot_dot_segment(const std::string& rel) {
  std::size_t start = 0;
  while (start <= rel.size()) {
    const std::size_t end = std::min(rel.find('/', start), rel.size());
    if (rel.compare(start, end - start, "..") == 0) return true;
    start = end + 1;
  }
  return false;
}

bool under_base_dir(const FileAccess& access, const std::string& path) {
  const std::string prefix = as_directory_prefix(access.base_dir);
  return path.compare(0, prefix.size(), prefix) == 0;
}

Error refused(const FileAccess& access, const std::string& path, const std::string& why,
              ErrorCode code = ErrorCode::file_unreadable) {
  return make_error(code, access.file + ": external file '" + path + "' refused: " + why);
}

// Why `path` (tinygltf's join of the base directory and a URI) may not be read;
// ok when it is a regular file under the base directory.
Status check_external(const FileAccess& access, const std::string& path) {
  if (access.base_dir.empty()) return refused(access, path, "this glTF was given without a directory");
  const std::string prefix = as_directory_prefix(access.base_dir);
  if (!under_base_dir(access, path)) return refused(access, path, "not under the glTF's directory");
  const std::string rel = path.substr(prefix.size());
  if (rel.empty()) return refused(access, path, "an empty URI");
  if (rel[0] == '/') return refused(access, path, "an absolute path");
  if (rel.find("://") != std::string::npos) return refused(access, path, "only relative paths and data URIs are read");
  if (has_dot_dot_segment(rel)) return refused(access, path, "'..' leads out of the glTF's directory");
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return refused(access, path, std::strerror(errno),
                   errno == ENOENT ? ErrorCode::file_not_found : ErrorCode::file_unreadable);
  if (!S_ISREG(st.st_mode)) return refused(access, path, "not a regular file");
  const std::string base = canonical(access.base_dir), real = canonical(path);
  if (base.empty() || real.compare(0, as_directory_prefix(base).size(), as_directory_prefix(base)) != 0)
    return refused(access, path, "a symbolic link leads out of the glTF's directory");
  return {};
}

// tinygltf asks about a file more than once: each refusal is told once.
void remember(FileAccess& access, const Error& error) {
  if (!access.refused) access.refusal = error;
  access.refused = true;
  if (std::find(access.refusals.begin(), access.refusals.end(), error.message) == access.refusals.end())
    access.refusals.push_back(error.message);
}

// tinygltf looks for a file under the glTF's directory, then under "." (the
// process's): facet reads only the first, so the second is not there, and no
// refusal to report beside the first's.
bool file_exists(const std::string& path, void* user) {
  FileAccess& access = *static_cast<FileAccess*>(user);
  if (!access.base_dir.empty() && !under_base_dir(access, path)) return false;
  Status s = check_external(access, path);
  if (!s) remember(access, s.error());
  return static_cast<bool>(s);
}

std::string expand_nothing(const std::string& path, void*) { return path; }

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  FileAccess& access = *static_cast<FileAccess*>(user);
  Status allowed = check_external(access, path);
  Result<std::vector<std::uint8_t>> bytes =
      allowed ? read_regular_file(path, *access.budget) : Result<std::vector<std::uint8_t>>(allowed.error());
  if (!bytes) {
    remember(access, bytes.error());
    if (err) *err += bytes.error().message + "\n";
    return false;
  }
  *out = std::move(*bytes);
  return true;
}

bool write_nothing(std::string* err, const std::string& path, const std::vector<unsigned char>&, void*) {
  if (err) *err += "facet does not write '" + path + "'\n";
  return false;
}

}  // namespace

tinygltf::FsCallbacks file_callbacks(FileAccess& access) {
  return {&file_exists, &expand_nothing, &read_whole_file, &write_nothing, &access};
}

Result<std::vector<std::uint8_t>> read_regular_file(const std::string& path, MemoryBudget& budget) {
  // O_NONBLOCK: opening a FIFO must not wait for a writer; it is refused below.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
    return make_error(errno == ENOENT ? ErrorCode::file_not_found : ErrorCode::file_unreadable,
                      "'" + path + "': " + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return make_error(ErrorCode::file_unreadable, "'" + path + "': " + std::strerror(errno));
  if (!S_ISREG(st.st_mode)) return make_error(ErrorCode::file_unreadable, "'" + path + "': not a regular file");
  const std::uint64_t size = static_cast<std::uint64_t>(st.st_size);
  if (Status s = budget.charge(size, "'" + path + "'"); !s) return s.error();
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::read(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0)
      return make_error(ErrorCode::file_unreadable,
                        "'" + path + "': read failed after " + std::to_string(done) + " bytes");
    done += static_cast<std::size_t>(n);
  }
  return bytes;
}

Status MemoryBudget::charge(std::uint64_t bytes, const std::string& what) {
  if (bytes > limit_ - used_)
    return make_error(ErrorCode::budget_exceeded, what + " needs " + std::to_string(bytes) +
                                                      " bytes, over the memory budget of " + std::to_string(limit_) +
                                                      " bytes (" + std::to_string(used_) + " already used)");
  used_ += bytes;
  if (used_ > peak_) peak_ = used_;
  return {};
}

}  // namespace facet::gltf

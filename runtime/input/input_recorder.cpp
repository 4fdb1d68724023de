#include "runtime/input/input_recorder.h"

#include <cerrno>
#include <cstring>

namespace facet::input {

Result<InputRecorder> InputRecorder::create(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (!file) return Error{ErrorCode::file_unwritable, path + ": " + std::strerror(errno)};
  return InputRecorder(path, file);
}

void InputRecorder::write(const char* text, std::size_t size) {
  if (!file_ || failure_.failed()) return;
  if (std::fwrite(text, 1, size, file_.get()) != size)
    failure_.keep(Error{ErrorCode::file_unwritable, path_ + ": write failed: " + std::strerror(errno)});
}

void InputRecorder::start(std::int64_t start_ns) {
  char header[160];
  write(header, format_record_header(start_ns, header, sizeof header));
}

void InputRecorder::record(std::int64_t tick, const InputEvent& event) {
  char line[max_record_line + 1];
  write(line, format_record_line({tick, event}, line, sizeof line));
  ++recorded_;
}

Status InputRecorder::finish() {
  if (file_) {
    const bool flushed = std::fflush(file_.get()) == 0;
    const bool closed = std::fclose(file_.release()) == 0;
    if (!flushed || !closed)
      failure_.keep(Error{ErrorCode::file_unwritable, path_ + ": write failed: " + std::strerror(errno)});
  }
  return failure_.take();
}

}  // namespace facet::input

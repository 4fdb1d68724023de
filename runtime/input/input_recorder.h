// InputRecorder: writes each event the frame consumes to an input record
// file (input_record.h), with the loop tick of the frame that popped it. It
// sits at the consumer (the loop's input stage), so it records what the frame
// saw from every producer, after coalescing and the action map. A line is
// formatted on the stack and written through stdio's buffer: nothing is
// allocated per event. A write that fails is kept and reported by finish(),
// and nothing more is written.
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>

#include "runtime/core/error.h"
#include "runtime/input/input_record.h"

namespace facet::input {

class InputRecorder {
 public:
  // The file, created or truncated; file_unwritable naming it.
  static Result<InputRecorder> create(const std::string& path);

  // The header, with the loop clock at the loop's start; once, before record().
  void start(std::int64_t start_ns);
  void record(std::int64_t tick, const InputEvent& event);
  // Flushes and closes; the first failure, naming the file.
  Status finish();

  std::uint64_t recorded() const { return recorded_; }
  const std::string& path() const { return path_; }

 private:
  InputRecorder(std::string path, std::FILE* file) : path_(std::move(path)), file_(file, std::fclose) {}
  void write(const char* text, std::size_t size);

  std::string path_;
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> file_;
  FirstFailure failure_;
  std::uint64_t recorded_ = 0;
};

}  // namespace facet::input

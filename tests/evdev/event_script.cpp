// Reading tests/evdev/streams files (event_script.h).
#include "tests/evdev/event_script.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "backends/input/scripted_reader.h"
#include "tests/support/test_paths.h"

namespace facet::evdev::test {

std::vector<input_event> load_stream(const std::string& name) {
  const std::string path = facet::test::source_dir() + "/tests/evdev/streams/" + name;
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::vector<input_event> events;
  int number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty() || line[0] == '#') continue;
    long seconds = 0, micros = 0;
    unsigned int type = 0, code = 0;
    int value = 0;
    if (std::sscanf(line.c_str(), "E: %ld.%ld %x %x %d", &seconds, &micros, &type, &code, &value) != 5) {
      ADD_FAILURE() << path << ":" << number << ": not an event line: " << line;
      continue;
    }
    events.push_back(make_event(std::int64_t(seconds) * 1000000 + micros, type, code, value));
  }
  return events;
}

}  // namespace facet::evdev::test

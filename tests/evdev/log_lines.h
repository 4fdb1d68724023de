// The evdev input's log (EvdevLog) kept as lines, for tests that look for
// what it said: the host tests (tests/evdev) and the board's.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "backends/input/evdev_input.h"

namespace facet::evdev::test {

struct LogLines {
  std::vector<std::string> lines;
  static void write(void* user, std::string_view line) { static_cast<LogLines*>(user)->lines.emplace_back(line); }
  EvdevLog sink() { return {write, this}; }
  bool has(const std::string& text) const {
    for (const std::string& line : lines)
      if (line.find(text) != std::string::npos) return true;
    return false;
  }
  std::string all() const {
    std::string text;
    for (const std::string& line : lines) text += line + "\n";
    return text;
  }
};

}  // namespace facet::evdev::test

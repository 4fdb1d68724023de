// Recorded evdev event streams for the host tests: text files of
// evemu-record's event lines, "E: <sec>.<usec> <type> <code> <value>" (type
// and code in hexadecimal, value decimal), '#' comments, blank lines skipped.
#pragma once

#include <linux/input.h>

#include <string>
#include <vector>

namespace facet::evdev::test {

// The events of tests/evdev/streams/<name>; a failed assertion names the
// file and line when one does not parse.
std::vector<input_event> load_stream(const std::string& name);

}  // namespace facet::evdev::test

// Output files the tools may write: a path that does not exist yet or names an
// existing regular file. A FIFO would block the tool in open(2) until a reader
// came (fifo(7)), a device or a directory is not an image file; they are
// refused before any pixel is drawn. The check is stat(2)'s word at that
// moment; the file can still change before it is opened (a caller that must be
// race-free opens with O_NONBLOCK and fstat()s instead).
#pragma once

#include <string>

#include "runtime/core/error.h"

namespace facet::apps {

// ok for a new path or an existing regular file (through symbolic links);
// file_unwritable, naming the path and what it is, for anything else.
Status check_output_path(const std::string& path);

}  // namespace facet::apps

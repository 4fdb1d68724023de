#include "check.h"

#include <cstdio>
#include <cstdlib>

namespace facet {
namespace {

void default_handler(const char* expression, const char* message, const char* file, int line) {
  std::fprintf(stderr, "facet: contract violated at %s:%d: %s (%s)\n", file, line, message, expression);
}

CheckHandler g_handler = default_handler;

}  // namespace

CheckHandler set_check_handler(CheckHandler handler) {
  CheckHandler previous = g_handler;
  g_handler = handler ? handler : default_handler;
  return previous;
}

namespace detail {
void check_failed(const char* expression, const char* message, const char* file, int line) {
  g_handler(expression, message, file, line);
  std::abort();
}
}  // namespace detail

}  // namespace facet

#include "tests/support/counting_allocator.h"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_allocations{0};
}

// GCC 12 flags free() on memory from a replaced operator new as a mismatch once
// it inlines both; here the pairing is exactly what is intended.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t size) { return operator new(size); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace facet::test {

long allocation_count() { return g_allocations.load(std::memory_order_relaxed); }

bool allocations_are_counted() {
  const long before = allocation_count();
  int* volatile probe = new int(7);  // volatile: the allocation cannot be elided
  delete probe;
  return allocation_count() - before == 1;
}

}  // namespace facet::test

// A replacement global operator new that counts every allocation, for tests that
// check "no heap allocation per frame". Linking counting_allocator.cpp into a test
// binary replaces operator new for that whole binary, so it gets a binary of its own.
#pragma once

namespace facet::test {

// Allocations made through operator new since the program started.
long allocation_count();

// True when the counter sees an allocation made here, i.e. the replacement
// operator new is really linked in, so a count of zero means something.
bool allocations_are_counted();

}  // namespace facet::test

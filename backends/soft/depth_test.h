// Depth compare functions of the integer depth buffer (book 4.2.3's Z-buffer,
// with GL's compare functions). Smaller is nearer; with `less`, of two equal
// depths the first drawn wins, so equal depths resolve by draw order.
#pragma once

#include "runtime/backend/backend.h"

namespace facet::soft {

template <class Depth>
inline bool depth_compare(CompareFunc func, Depth incoming, Depth stored) {
  switch (func) {
    case CompareFunc::less: return incoming < stored;
    case CompareFunc::lequal: return incoming <= stored;
    case CompareFunc::equal: return incoming == stored;
    case CompareFunc::gequal: return incoming >= stored;
    case CompareFunc::greater: return incoming > stored;
    case CompareFunc::notequal: return incoming != stored;
    case CompareFunc::always: return true;
    case CompareFunc::never: return false;
  }
  return false;
}

}  // namespace facet::soft

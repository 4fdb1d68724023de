#include "runtime/scene/index_narrowing.h"

#include <algorithm>

namespace facet {

bool narrow_indices(MeshData& data) {
  if (data.indices32.empty()) return false;
  if (*std::max_element(data.indices32.begin(), data.indices32.end()) > 0xFFFFu) return false;
  data.indices16.assign(data.indices32.begin(), data.indices32.end());
  data.indices32.clear();
  data.indices32.shrink_to_fit();
  return true;
}

}  // namespace facet

#include "backends/soft/point_rasterizer.h"

#include "backends/soft/fragment.h"
#include "backends/soft/int_div.h"
#include "runtime/backend/pixel_codec.h"

namespace facet::soft {

std::uint64_t rasterize_point(const ScreenVertex& point, const RasterState& state, const RasterTarget& target) {
  const std::int64_t px = floor_div(point.x, subpixel_one), py = floor_div(point.y, subpixel_one);
  const Rect& b = target.bounds;
  if (px < b.x || px >= b.x + b.width || py < b.y || py >= b.y + b.height) return 0;
  const auto shade = [&] {
    std::int64_t varyings[max_varyings];
    for (int i = 0; i < vertex_lit_varyings; ++i) varyings[i] = point.varyings[i];
    return fragment_color(state, varyings);
  };
  return pixel_codec::with_pixel_codec(target.format, [&](auto codec) -> std::uint64_t {
    using Codec = decltype(codec);
    const auto x = std::int32_t(px), y = std::int32_t(py);
    return target.depth_format == DepthFormat::d16
               ? write_fragment<Codec, std::uint16_t>(state, target, x, y, point.z, shade)
               : write_fragment<Codec, std::uint32_t>(state, target, x, y, point.z, shade);
  });
}

}  // namespace facet::soft
